// terminalSafe: control characters from case ids, file names, keys and driver strings never
// reach the terminal raw; printable text, UTF-8 letters included, is kept.
#include <gtest/gtest.h>

#include <sstream>

#include "terminal_text.h"

namespace shadecheck {
namespace {

TEST(TerminalSafe, PrintableTextIsKept) {
    EXPECT_EQ(terminalSafe("lighting.spot_cutoff_45 [baseline why]"),
              "lighting.spot_cutoff_45 [baseline why]");
    EXPECT_EQ(terminalSafe("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"),
              "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");  // é, €, an emoji
    EXPECT_EQ(terminalSafe(""), "");
}

TEST(TerminalSafe, EveryC0ControlAndDelIsEscaped) {
    // The key "\u001b[2J" that cleared the terminal (issue 14, finding 16).
    EXPECT_EQ(terminalSafe("\x1b[2J"), "\\x1b[2J");
    EXPECT_EQ(terminalSafe("a\nb\rc\td\x7f"), "a\\x0ab\\x0dc\\x09d\\x7f");
    EXPECT_EQ(terminalSafe(std::string_view("x\0y", 3)), "x\\x00y");
    for (int c = 0; c < 0x20; ++c) {
        std::string s = terminalSafe(std::string(1, static_cast<char>(c)));
        EXPECT_EQ(s.size(), 4u) << c;
        EXPECT_EQ(s.substr(0, 2), "\\x") << c;
        EXPECT_EQ(std::stoi(s.substr(2), nullptr, 16), c);
    }
}

TEST(TerminalSafe, C1ControlsAndBytesThatAreNotUtf8AreEscaped) {
    // U+009B (CSI) and U+0085 in UTF-8; U+00A0, the first character after C1, is kept.
    EXPECT_EQ(terminalSafe("\xc2\x9b"
                           "2J"),
              "\\xc2\\x9b2J");
    EXPECT_EQ(terminalSafe("\xc2\x85"), "\\xc2\\x85");
    EXPECT_EQ(terminalSafe("\xc2\xa0"), "\xc2\xa0");
    // A lone CSI byte, a truncated sequence, an overlong ESC (C0 80 9B) and a surrogate.
    EXPECT_EQ(terminalSafe("\x9b"
                           "2J"),
              "\\x9b2J");
    EXPECT_EQ(terminalSafe("\xe2\x82"), "\\xe2\\x82");
    EXPECT_EQ(terminalSafe("\xc0\x9b"), "\\xc0\\x9b");
    EXPECT_EQ(terminalSafe("\xed\xa0\x80"), "\\xed\\xa0\\x80");
}

TEST(TerminalSafe, TheStreamBufferEscapesEachLineAndKeepsTheLineFeeds) {
    std::ostringstream target;
    {
        TerminalSafeBuffer buffer(*target.rdbuf());
        std::ostream err(&buffer);
        err << "cases/\x1b[2J.toml:1:1: bad key\n"
            << "second " << 42 << "\n"
            << "tail\x07";
    }  // the partial last line goes out when the buffer goes
    EXPECT_EQ(target.str(), "cases/\\x1b[2J.toml:1:1: bad key\nsecond 42\ntail\\x07");
}

}  // namespace
}  // namespace shadecheck
