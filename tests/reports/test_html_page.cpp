// Every page the tool writes takes its style from reports/assets/report.css, the file as it
// is in the source tree (read here, not the embedded copy), and fetches nothing.
#include "html_page.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "compare_report.h"
#include "html_report.h"
#include "probe_report.h"
#include "sample_report.h"

namespace shadecheck {
namespace {

using testing::occurrences;

std::string styleSheet() {
    std::ifstream in(SHADECHECK_REPORT_CSS, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void expectOneStyleSheetAndNoNetwork(const std::string& page) {
    const std::string css = styleSheet();
    ASSERT_GT(css.size(), 1000u) << SHADECHECK_REPORT_CSS;
    EXPECT_EQ(occurrences(page, "<style>\n" + css + "</style>"), 1u);
    EXPECT_EQ(occurrences(page, "<style"), 1u);
    EXPECT_EQ(occurrences(page, " style=\"font"), 0u);
    EXPECT_EQ(occurrences(page, "<link"), 0u);
    EXPECT_EQ(occurrences(page, "<script"), 0u);
    // No address on the network: an SVG's xmlns names one, but nothing is fetched from it.
    EXPECT_EQ(occurrences(page, "src=\"http"), 0u);
    EXPECT_EQ(occurrences(page, "href=\"http"), 0u);
    EXPECT_EQ(occurrences(page, "url(http"), 0u);
    EXPECT_EQ(occurrences(page, "@import"), 0u);
    EXPECT_EQ(occurrences(page, "default-src 'none'"), 1u);
}

TEST(HtmlPage, FramesTheBodyWithTheStyleSheetAndAnEscapedTitle) {
    std::string page = htmlPage("a <b> title", "<p>body</p>\n");
    expectOneStyleSheetAndNoNetwork(page);
    EXPECT_EQ(occurrences(page, "<title>a &lt;b&gt; title</title>"), 1u);
    EXPECT_EQ(page.rfind("<body>\n<p>body</p>\n</body></html>\n"),
              page.size() - std::string("<body>\n<p>body</p>\n</body></html>\n").size());
    EXPECT_EQ(page.rfind("<!DOCTYPE html>\n", 0), 0u);
}

TEST(HtmlPage, TheRunTheProbeAndTheComparePagesShareIt) {
    expectOneStyleSheetAndNoNetwork(htmlReport(testing::sampleReport()));
    expectOneStyleSheetAndNoNetwork(probePageHtml(ProbeRun{}));
    expectOneStyleSheetAndNoNetwork(
        compareHtml(Comparison{}, "a", "b", "a/index.html", "b/i.html"));
}

}  // namespace
}  // namespace shadecheck
