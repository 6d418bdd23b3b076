#include "markup_escape.h"

#include <gtest/gtest.h>

#include <cmath>

#include "number_format.h"

namespace shadecheck {
namespace {

TEST(EscapeXml, ReplacesTheFiveSpecialCharacters) {
    EXPECT_EQ(escapeXml("<script>alert(1)</script>"), "&lt;script&gt;alert(1)&lt;/script&gt;");
    EXPECT_EQ(escapeXml("&\"'"), "&amp;&quot;&#39;");
    EXPECT_EQ(escapeXml("&amp;"), "&amp;amp;");  // escaped again, not trusted
    EXPECT_EQ(escapeHtml("a < b"), "a &lt; b");
}

TEST(EscapeXml, KeepsUtf8AndLineBreaks) {
    EXPECT_EQ(escapeXml("\xC3\xA9t\xC3\xA9 \xE2\x89\xA5 \xF0\x9F\x98\x80"),
              "\xC3\xA9t\xC3\xA9 \xE2\x89\xA5 \xF0\x9F\x98\x80");
    EXPECT_EQ(escapeXml("a\nb\tc\rd"), "a&#10;b&#9;c&#13;d");
}

TEST(EscapeXml, ReplacesWhatXmlCannotHold) {
    const std::string fffd = "\xEF\xBF\xBD";
    EXPECT_EQ(escapeXml(std::string("a\0b", 3)), "a" + fffd + "b");
    EXPECT_EQ(escapeXml("\x1b[31m"), fffd + "[31m");
    EXPECT_EQ(escapeXml("\xC3"), fffd);                                   // truncated
    EXPECT_EQ(escapeXml("\xC0\xBC"), fffd + fffd);                        // overlong '<'
    EXPECT_EQ(escapeXml("\xED\xA0\x80"), fffd + fffd + fffd);             // a surrogate
    EXPECT_EQ(escapeXml("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // past U+10FFFF
    EXPECT_EQ(escapeXml("\xEF\xBF\xBE"), fffd);                           // U+FFFE
    EXPECT_EQ(escapeXml("\xC2\x85"), fffd);                               // a C1 control
}

TEST(ValidUtf8, ReplacesOnlyTheBadBytes) {
    EXPECT_EQ(validUtf8("ok \xE2\x89\xA5"), "ok \xE2\x89\xA5");
    EXPECT_EQ(validUtf8("a\xFF"
                        "b"),
              "a\xEF\xBF\xBD"
              "b");
    EXPECT_EQ(validUtf8("<&>"), "<&>");
}

TEST(UrlPath, EncodesEverythingButPlainPathCharacters) {
    EXPECT_EQ(urlPath("lighting.spot/gl-llvmpipe.png"), "lighting.spot/gl-llvmpipe.png");
    EXPECT_EQ(urlPath("a b#c?.png"), "a%20b%23c%3F.png");
    EXPECT_EQ(urlPath("javascript:alert(1)"), "javascript%3Aalert%281%29");
    EXPECT_EQ(urlPath("\"><script>"), "%22%3E%3Cscript%3E");
    EXPECT_EQ(urlPath("//example.com/x.png"), ".///example.com/x.png");
}

TEST(NumberFormat, IsShortAndUsesAPoint) {
    EXPECT_EQ(formatFixed(0.49, 2), "0.49");
    EXPECT_EQ(formatFixed(7.0, 1), "7.0");
    EXPECT_EQ(formatFixed(-0.001, 2), "0.00");
    EXPECT_EQ(formatFixed(std::nan(""), 2), "nan");
    EXPECT_EQ(formatShort(2.0, 3), "2");
    EXPECT_EQ(formatShort(0.0125, 6), "0.0125");
    EXPECT_EQ(formatShort(1.0 / 3.0, 3), "0.333");
    EXPECT_EQ(formatShort(-1.5, 3), "-1.5");
}

}  // namespace
}  // namespace shadecheck
