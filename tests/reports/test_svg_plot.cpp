// bench's plots (svg_plot.h): the scales map the domain onto the range, linearly or in
// log10, the ticks are round, and the SVG draws each point once, escaped.
#include "svg_plot.h"

#include <gtest/gtest.h>

namespace shadecheck {
namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(SvgScale, LinearMapsTheEndsAndTheMiddle) {
    Scale s{10.0, 20.0, 100.0, 300.0, false};
    EXPECT_DOUBLE_EQ(s(10.0), 100.0);
    EXPECT_DOUBLE_EQ(s(20.0), 300.0);
    EXPECT_DOUBLE_EQ(s(15.0), 200.0);
    // A range that runs down (an SVG y axis).
    Scale y{0.0, 4.0, 350.0, 30.0, false};
    EXPECT_DOUBLE_EQ(y(1.0), 270.0);
}

TEST(SvgScale, LogMapsEachDecadeToAnEqualLength) {
    Scale s{1.0, 1000.0, 0.0, 300.0, true};
    EXPECT_DOUBLE_EQ(s(1.0), 0.0);
    EXPECT_NEAR(s(10.0), 100.0, 1e-9);
    EXPECT_NEAR(s(100.0), 200.0, 1e-9);
    EXPECT_NEAR(s(1000.0), 300.0, 1e-9);
}

TEST(SvgTicks, RoundStepsOnALinearScalePowersOfTenOnALogOne) {
    EXPECT_EQ(ticks(Scale{0.0, 10.0, 0.0, 1.0, false}),
              (std::vector<double>{0.0, 2.0, 4.0, 6.0, 8.0, 10.0}));
    EXPECT_EQ(ticks(Scale{0.5, 2000.0, 0.0, 1.0, true}),
              (std::vector<double>{1.0, 10.0, 100.0, 1000.0}));
    // Under three powers of ten: 1, 2 and 5 times them.
    EXPECT_EQ(ticks(Scale{1.5, 60.0, 0.0, 1.0, true}),
              (std::vector<double>{2.0, 5.0, 10.0, 20.0, 50.0}));
}

TEST(SvgPlot, DrawsEveryPointOnceAndLeavesNonPositiveOnesOffALogAxis) {
    Plot p{"time <against> error", "ms", "LSB", true, true, {}, {}, "front"};
    p.series.push_back({"gl-llvmpipe & co", {{1.0, 2.0}, {10.0, 0.5}, {100.0, 0.0}}, true});
    p.series.push_back({"reference", {{2.0, 1.0}}, false});
    p.marked = {{1.0, 2.0}};
    std::string svg = svgPlot(p);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    // 3 drawable points + 2 legend dots, + 1 ring and its legend ring.
    EXPECT_EQ(occurrences(svg, "<circle"), 7u);
    EXPECT_EQ(occurrences(svg, "class=\"marked\""), 1u);
    EXPECT_NE(svg.find("time &lt;against&gt; error"), std::string::npos);
    EXPECT_NE(svg.find("gl-llvmpipe &amp; co"), std::string::npos);
    EXPECT_NE(svg.find("1 point(s) at 0 left out"), std::string::npos);
    EXPECT_EQ(svg.find("<script"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
