#include "worst_pixel_box.h"

#include <gtest/gtest.h>

#include <string>

#include "results_json.h"
#include "sample_report.h"

namespace shadecheck {
namespace {

WorstPixel worstPixel() {
    WorstPixel w;
    w.x = 3;
    w.y = 1;
    w.nominal = {0.5f, 0.25f, 1.f, 1.f};
    w.lo = w.nominal;
    w.hi = w.nominal;
    w.driver = {200, 64, 255, 255};
    w.errorLsb = 72.5f;
    w.cause = Cause::color;
    return w;
}

TEST(WorstPixelBox, CarriesTheTraceCollapsedAndEscaped) {
    const std::string trace = "Pixel (3, 1) of <script>alert(1)</script> & \"more\"\n  stage";
    std::string html = worstPixelBox(worstPixel(), trace);
    EXPECT_NE(html.find("<details class=\"trace\"><summary>"), std::string::npos);
    EXPECT_NE(html.find("<pre>Pixel (3, 1) of &lt;script&gt;alert(1)&lt;/script&gt; &amp; "
                        "&quot;more&quot;"),
              std::string::npos)
        << html;
    EXPECT_EQ(html.find("<script>"), std::string::npos);
    EXPECT_NE(html.find("<td class=\"out\">200</td>"), std::string::npos);  // R is outside
}

TEST(WorstPixelBox, NoTraceNoBlockAndNoPixelNoBox) {
    EXPECT_EQ(worstPixelBox(worstPixel(), "").find("<details"), std::string::npos);
    EXPECT_EQ(worstPixelBox(WorstPixel{}, "a trace"), "");
}

TEST(WorstPixelBox, TheTraceSurvivesResultsJson) {
    RunReport report = testing::sampleReport();
    ASSERT_FALSE(report.results.empty());
    report.results[0].judgement.worst = worstPixel();
    report.results[0].worstTrace = "Pixel (3, 1)\n  c_pri";
    Result<RunReport> back = parseResultsJson(resultsJson(report));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->results[0].worstTrace, "Pixel (3, 1)\n  c_pri");
    for (std::size_t i = 1; i < back->results.size(); ++i)
        EXPECT_EQ(back->results[i].worstTrace, report.results[i].worstTrace);
}

}  // namespace
}  // namespace shadecheck
