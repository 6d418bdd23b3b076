#include "html_report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <set>
#include <string>

#include "negative_cases.h"
#include "sample_report.h"

namespace shadecheck {
namespace {

using namespace shadecheck::testing;

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::set<std::string> captures(const std::string& html, const std::string& pattern) {
    std::set<std::string> found;
    std::regex re(pattern);
    for (std::sregex_iterator it(html.begin(), html.end(), re), end; it != end; ++it) {
        found.insert((*it)[1]);
    }
    return found;
}

TEST(HtmlReport, EscapesEveryStringFromACaseOrADriver) {
    std::string html = htmlReport(sampleReport());
    EXPECT_EQ(html.find(kHostileId), std::string::npos);
    EXPECT_EQ(lower(html).find("<script"), std::string::npos);
    EXPECT_EQ(html.find(kHostileReason), std::string::npos);
    EXPECT_GE(occurrences(html, "&lt;script&gt;alert(1)&lt;/script&gt;"), 2u);  // matrix, section
    EXPECT_GE(occurrences(html, "&amp;&quot;&#39;"), 2u);  // matrix tooltip, row
    EXPECT_NE(html.find("llvmpipe &lt;LLVM&gt; &amp; co"), std::string::npos);
    EXPECT_NE(html.find("EGL: no device with &quot;zink&quot; &lt;here&gt;"), std::string::npos);
    EXPECT_EQ(html.find("<b>.toml"), std::string::npos);
    EXPECT_NE(html.find("cases/bad/&lt;b&gt;.toml: expected a table &amp; got a string"),
              std::string::npos);
}

TEST(HtmlReport, IsSelfContained) {
    std::string html = lower(htmlReport(sampleReport()));
    EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    EXPECT_EQ(html.find("@import"), std::string::npos);
    EXPECT_EQ(html.find("@font-face"), std::string::npos);
    // The only URL with a scheme is the SVG namespace, which is a name, not a fetch.
    std::string withoutNamespace =
        std::regex_replace(html, std::regex("xmlns=\"http://www.w3.org/2000/svg\""), "");
    EXPECT_EQ(withoutNamespace.find("http:"), std::string::npos);
    EXPECT_EQ(withoutNamespace.find("https:"), std::string::npos);
    EXPECT_NE(html.find("content-security-policy"), std::string::npos);
}

TEST(HtmlReport, EveryLinkInThePageHasItsTarget) {
    std::string html = htmlReport(sampleReport());
    std::set<std::string> ids = captures(html, R"re( id="([^"]*)")re");
    std::set<std::string> links = captures(html, R"re(href="#([^"]*)")re");
    EXPECT_GE(links.size(), 10u + 5u + 5u);  // results, cases, navigation
    for (const std::string& link : links) EXPECT_TRUE(ids.count(link)) << link;
    // Plain ids give stable anchors.
    EXPECT_TRUE(ids.count("case-lighting.spot.cutoff"));
    EXPECT_TRUE(ids.count("case-lighting.spot.cutoff/vk-lavapipe/glsl"));
}

TEST(HtmlReport, ShowsTheImagesEnlargedAndPixelated) {
    RunReport report = sampleReport();
    report.results[1].driverImage = "lighting.spot.cutoff/vk lavapipe#1.png";
    std::string html = htmlReport(report);
    EXPECT_NE(html.find("image-rendering: pixelated"), std::string::npos);
    EXPECT_NE(html.find("src=\"lighting.spot.cutoff/reference.png\""), std::string::npos);
    EXPECT_NE(html.find("src=\"lighting.spot.cutoff/vk%20lavapipe%231.png\""), std::string::npos);
    EXPECT_NE(html.find("src=\"lighting.spot.cutoff/vk-lavapipe.heatmap.png\""), std::string::npos);
    EXPECT_NE(html.find("src=\"lighting.spot.cutoff/vk-lavapipe.mask.png\""), std::string::npos);
    // Five compared results, six images each (reference, driver, analytic truth, heatmap,
    // mask, band width), each a link to the full image, and the two of the blink toggle.
    EXPECT_EQ(occurrences(html, "<img loading=\"lazy\" class=\"px\""), 5u * 6u);
    EXPECT_EQ(occurrences(html, "<img loading=\"lazy\" class=\"px flip-"), 5u * 2u);
    // Every image loads lazily: a long report shows its first rows at once.
    EXPECT_EQ(occurrences(html, "<img "), occurrences(html, "<img loading=\"lazy\" "));
    EXPECT_NE(html.find("src=\"lighting.spot.cutoff/analytic.png\""), std::string::npos);
    EXPECT_NE(html.find("src=\"lighting.spot.cutoff/vk-lavapipe.band.png\""), std::string::npos);
    // The magnified worst region, three images per compared result, and the EXR link.
    EXPECT_EQ(occurrences(html, "<img loading=\"lazy\" class=\"zoom\""), 5u * 3u);
    EXPECT_NE(html.find("href=\"lighting.spot.cutoff/vk-lavapipe.error.exr\""), std::string::npos);
    // A legend per heatmap, cause mask and band width image and three in "how to read", each
    // a use of one of the page's three legends, drawn once with the page's one gradient in
    // one SVG (issue 13).
    EXPECT_EQ(occurrences(html, "<use href=\"#g-legend-heatmap\"/>"), 5u + 1u);
    EXPECT_EQ(occurrences(html, "<use href=\"#g-legend-causes\"/>"), 5u + 1u);
    EXPECT_EQ(occurrences(html, "<use href=\"#g-legend-band\"/>"), 5u + 1u);
    EXPECT_EQ(occurrences(html, "<symbol "), 3u);
    EXPECT_EQ(occurrences(html, "<linearGradient "), 1u);
    EXPECT_EQ(occurrences(html, "<svg "), 5u * 3u + 3u + 1u);
    std::set<std::string> ids = captures(html, R"re( id="([^"]*)")re");
    for (const std::string& used : captures(html, R"re(<use href="#([^"]*)")re"))
        EXPECT_TRUE(ids.count(used)) << used;
}

TEST(HtmlReport, ShowsSummaryMatrixBackendsAndCaseErrors) {
    std::string html = htmlReport(sampleReport());
    EXPECT_NE(html.find("id=\"summary\""), std::string::npos);
    EXPECT_NE(html.find("id=\"matrix\""), std::string::npos);
    EXPECT_NE(html.find("id=\"case-errors\""), std::string::npos);
    EXPECT_LT(html.find("id=\"case-errors\""), html.find("id=\"summary\""));  // prominent
    EXPECT_NE(html.find("cases/bad/oops.toml:3:7: unknown key &#39;colour&#39;"),
              std::string::npos);
    EXPECT_NE(html.find("4.5 (Compatibility Profile) Mesa 22.3.6"), std::string::npos);
    EXPECT_NE(html.find("subpixel bits 8: Mesa llvmpipe (documented); filtered value bits 8: "
                        "the format&#39;s"),
              std::string::npos);
    EXPECT_NE(html.find("VkPhysicalDeviceLimits"), std::string::npos);
    EXPECT_NE(html.find("7 unexpected"), std::string::npos);  // 5 results + 2 case files
    EXPECT_NE(html.find("summary of lighting.torus"), std::string::npos);
    for (const char* status : {"pass", "fail", "skip", "crash", "timeout", "expected-fail",
                               "unexpected-pass", "flake"}) {
        EXPECT_NE(html.find(std::string("class=\"st st-") + status + "\""), std::string::npos)
            << status;
    }
}

TEST(HtmlReport, ShowsTheNumbersAndTheWorstPixel) {
    std::string html = htmlReport(sampleReport());
    EXPECT_NE(html.find("<table class=\"stats\"><thead><tr><th>pixels</th>"), std::string::npos);
    EXPECT_NE(html.find("<td>4096</td>"), std::string::npos);
    EXPECT_NE(html.find("7.25 LSB"), std::string::npos);
    EXPECT_NE(html.find("12.5 ms"), std::string::npos);
    EXPECT_NE(html.find("worst pixel (10, 20)"), std::string::npos);
    EXPECT_NE(html.find("127.50"), std::string::npos);  // nominal 0.5, in 8-bit units
    EXPECT_NE(html.find("124.95 &ndash; 130.05"), std::string::npos);      // its band
    EXPECT_NE(html.find("<td class=\"out\">40</td>"), std::string::npos);  // outside the band
}

TEST(HtmlReport, AKnownFailureShowsItsBaselineReasonInItsRowAndInTheMatrix) {
    RunReport report = sampleReport();
    std::string without = htmlReport(report);
    EXPECT_EQ(without.find("in the baseline"), std::string::npos);
    CaseResult& known =
        *std::find_if(report.results.begin(), report.results.end(),
                      [](const CaseResult& r) { return r.status == Status::expectedFail; });
    known.baseline = "baseline.txt:7: the sampler <rounds> texels";
    std::string html = htmlReport(report);
    EXPECT_NE(
        html.find("known, in the baseline: baseline.txt:7: the sampler &lt;rounds&gt; texels"),
        std::string::npos);
    EXPECT_NE(html.find("<small class=\"known\">known</small>"), std::string::npos);
}

TEST(HtmlReport, ANegativeCaseShowsThePerturbedReferenceAndTheNegativeSection) {
    RunReport report = sampleReport();
    EXPECT_EQ(htmlReport(report).find("reference drawn with"), std::string::npos);
    CaseResult& negative =
        *std::find_if(report.results.begin(), report.results.end(),
                      [](const CaseResult& r) { return r.status == Status::expectedFail; });
    negative.perturbation = "objects.0.material.shininess 32 -> 33";
    std::string html = htmlReport(report);
    EXPECT_NE(html.find("reference drawn with objects.0.material.shininess 32 -&gt; 33"),
              std::string::npos);
    EXPECT_NE(html.find(negativeCasesSection(report)), std::string::npos);
    EXPECT_FALSE(negativeCasesSection(report).empty());
}

TEST(HtmlReport, AnEmptyRunIsAPage) {
    std::string html = htmlReport(RunReport{});
    EXPECT_NE(html.find("Nothing unexpected."), std::string::npos);
    EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(HtmlReport, TheBlinkToggleIsACheckboxWithItsOwnLabelAndNoScript) {
    std::string html = htmlReport(sampleReport());
    std::set<std::string> boxes = captures(html, R"re(<input type="checkbox" id="([^"]*)")re");
    std::set<std::string> labels = captures(html, R"re(<label for="([^"]*)")re");
    EXPECT_EQ(boxes.size(), 5u);
    EXPECT_EQ(boxes, labels);
    EXPECT_NE(html.find("input:checked ~ .stack img.flip-driver { visibility: visible; }"),
              std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST(HtmlReport, EachRowShowsItsPathAndTheMatrixHasAColumnPerBackendAndPath) {
    RunReport report = sampleReport();
    // The same backend on a second path: a column and a row of its own.
    CaseResult glsl = report.results[0];
    glsl.path = "glsl";
    glsl.status = Status::fail;
    report.results.push_back(glsl);
    std::string html = htmlReport(report);
    EXPECT_NE(html.find("<th>gl-llvmpipe<br><span class=\"path\">fixed-function</span></th>"),
              std::string::npos);
    EXPECT_NE(html.find("<th>gl-llvmpipe<br><span class=\"path\">glsl</span></th>"),
              std::string::npos);
    std::set<std::string> ids = captures(html, R"re( id="([^"]*)")re");
    EXPECT_TRUE(ids.count("case-lighting.spot.cutoff/gl-llvmpipe/fixed-function"));
    EXPECT_TRUE(ids.count("case-lighting.spot.cutoff/gl-llvmpipe/glsl"));
}

TEST(HtmlReport, CountsExactConformantAndFailingPerDriver) {
    std::string html = htmlReport(sampleReport());
    std::size_t at = html.find("<table id=\"driver-counts\">");
    ASSERT_NE(at, std::string::npos);
    std::string table = html.substr(at, html.find("</table>", at) - at);
    // gl-llvmpipe fixed-function: one exact pass (0.49 LSB), the hostile case's failure and
    // the timeout fail; the skip and the expected fail are neither.
    EXPECT_NE(table.find("<tr><th>gl-llvmpipe</th><td class=\"path\">fixed-function</td>"
                         "<td class=\"n\">1</td><td class=\"n zero\">0</td><td class=\"n\">2</td>"
                         "<td class=\"n\">2</td></tr>"),
              std::string::npos)
        << table;
    // vk-lavapipe glsl: the failure, the crash and the unexpected pass fail; the flake is other.
    EXPECT_NE(table.find("<tr><th>vk-lavapipe</th><td class=\"path\">glsl</td>"
                         "<td class=\"n zero\">0</td><td class=\"n zero\">0</td>"
                         "<td class=\"n\">3</td><td class=\"n\">1</td></tr>"),
              std::string::npos)
        << table;
}

TEST(HtmlReport, SumsUpEachPairOfDriversAndLinksTheCaseWhereTheyDifferMost) {
    RunReport report = sampleReport();
    DriverDifference same = report.driverDifferences[0];
    same.caseId = "lighting.torus";
    same.pixelsDiffering = 0;
    same.stats = {};
    same.withinBands.clear();
    same.pixelsOutsideBand = 0;
    same.outsideBand = {};
    same.worstX = same.worstY = -1;
    // An edge both may draw either way: 255 LSB apart, and no finding.
    DriverDifference edge = same;
    edge.caseId = "shading.torus_flat";
    edge.pixelsDiffering = 40;
    edge.stats.maxLsb = 255.0;
    edge.withinBands = {{Cause::coverage, 40, 255.0}};
    DriverDifference worse = report.driverDifferences[0];
    worse.caseId = "texture.bilinear";
    worse.outsideBand.maxLsb = 9.5;
    worse.worstOutside = "both";
    report.driverDifferences = {report.driverDifferences[0], same, edge, worse};
    std::string html = htmlReport(report);
    std::size_t at = html.find("<table id=\"driver-pairs\">");
    ASSERT_NE(at, std::string::npos);
    std::string table = html.substr(at, html.find("</table>", at) - at);
    // The largest difference is the one outside a band (9.5), not the edge's 255.
    EXPECT_NE(table.find("<tr><td>gl-llvmpipe fixed-function</td><td>&lt;script&gt;alert(1)&lt;/"
                         "script&gt;</td><td class=\"n\">4</td><td class=\"n\">1</td><td>rounding "
                         "4 (&le; 1.00 LSB), coverage 64 (&le; 255.00 LSB)</td><td "
                         "class=\"n\">6</td><td class=\"n\">9.50 LSB</td><td><a "
                         "href=\"#case-texture.bilinear\">texture.bilinear</a> (5, 6), both "
                         "outside</td></tr>"),
              std::string::npos)
        << table;
    // Where every difference is allowed, there is no largest one to name.
    report.driverDifferences = {same, edge};
    html = htmlReport(report);
    at = html.find("<table id=\"driver-pairs\">");
    table = html.substr(at, html.find("</table>", at) - at);
    EXPECT_NE(table.find("<td>coverage 40 (&le; 255.00 LSB)</td><td class=\"n zero\">0</td><td "
                         "class=\"n\">&ndash;</td><td></td></tr>"),
              std::string::npos)
        << table;
}

TEST(HtmlReport, ShowsArtefactsAndDriverDifferencesWithTheirNumbersEscaped) {
    std::string html = htmlReport(sampleReport());
    std::size_t torus = html.find("id=\"case-lighting.torus\"");
    ASSERT_NE(torus, std::string::npos);
    std::string section = html.substr(torus, html.find("</section>", torus) - torus);
    EXPECT_NE(section.find("Interpolation artefacts"), std::string::npos);
    EXPECT_NE(section.find("<td class=\"n\">12.50</td><td class=\"n\">1.25</td><td "
                           "class=\"n\">9.00</td>"),
              std::string::npos);
    EXPECT_NE(section.find("src=\"lighting.torus/gouraud-vs-phong.png\""), std::string::npos);
    EXPECT_NE(section.find("4.25%"), std::string::npos);
    // Gouraud against the truth: interior max, mean, pixels, then the silhouette's.
    EXPECT_NE(section.find("<td class=\"n\">3.25</td><td class=\"n\">0.75</td><td "
                           "class=\"n\">200</td><td class=\"n\">13.50</td><td "
                           "class=\"n\">4.00</td><td class=\"n\">40</td>"),
              std::string::npos)
        << section;
    EXPECT_EQ(section.find("no analytic truth"), std::string::npos);
    // Without a truth image, its columns say why instead of showing zeros.
    RunReport withoutTruth = sampleReport();
    withoutTruth.artefacts[0].truthImage.clear();
    EXPECT_NE(htmlReport(withoutTruth).find("no analytic truth"), std::string::npos);
    EXPECT_NE(section.find("not expressible: Phong: skip, &amp;&quot;&#39;"), std::string::npos)
        << section;

    std::size_t spot = html.find("id=\"case-lighting.spot.cutoff\"");
    std::string spotSection = html.substr(spot, html.find("</section>", spot) - spot);
    EXPECT_NE(spotSection.find("Driver against driver"), std::string::npos);
    EXPECT_NE(spotSection.find("<td>&lt;script&gt;alert(1)&lt;/script&gt;</td><td "
                               "class=\"n\">17</td><td>rounding 2 (&le; 1.00 LSB), coverage 12 "
                               "(&le; 255.00 LSB)</td><td class=\"n\">3</td><td "
                               "class=\"n\">3.00</td><td class=\"n\">2.50</td><td "
                               "class=\"n\">3.00</td><td>(5, 6), b outside</td>"),
              std::string::npos)
        << spotSection;
    EXPECT_EQ(html.find(kHostileId), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
