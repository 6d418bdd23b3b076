// The report's extras: the numbers of the interpolation artefacts, and a real run
// (reference and llvmpipe) that draws the variants but reports only the cases.
#include "artefacts.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "results_json.h"
#include "run.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

TEST(DifferenceStats, MaxMeanAndThe99thPercentile) {
    std::vector<float> d;
    for (int i = 99; i >= 0; --i) d.push_back(static_cast<float>(i));  // any order
    DifferenceStats s = differenceStats(d);
    EXPECT_EQ(s.maxLsb, 99.0);
    EXPECT_DOUBLE_EQ(s.meanLsb, 49.5);
    EXPECT_EQ(s.p99Lsb, 98.0);  // 99 of the 100 values are at most 98
    // One outlier among many equal values does not move the percentile.
    std::vector<float> flat(1000, 2.f);
    flat[17] = 200.f;
    EXPECT_EQ(differenceStats(flat).p99Lsb, 2.0);
    EXPECT_EQ(differenceStats(flat).maxLsb, 200.0);
    EXPECT_EQ(differenceStats({}).maxLsb, 0.0);
}

Image grey(int w, int h, std::uint8_t v) {
    Image img(w, h);
    for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = i % 4 == 3 ? 255 : v;
    return img;
}

TEST(HighlightEnergy, IsThePositivePartOfPhongMinusGouraudRelativeToPhong) {
    Image phong = grey(4, 1, 100), gouraud = grey(4, 1, 100);
    // A highlight Phong has and Gouraud misses: +100 on one pixel of 4 at 100 (+ that 100).
    for (std::size_t c = 0; c < 3; ++c) phong.rgba[c] = 200;
    // Gouraud brighter elsewhere does not pay the loss back: only the positive part counts.
    for (std::size_t c = 0; c < 3; ++c) gouraud.rgba[4 + c] = 150;
    EXPECT_NEAR(highlightEnergyLost(gouraud, phong), 100.0 / 500.0, 1e-9);
    EXPECT_EQ(highlightEnergyLost(phong, phong), 0.0);
    EXPECT_EQ(highlightEnergyLost(grey(4, 1, 10), grey(4, 1, 0)), 0.0);  // black Phong
}

TEST(Artefacts, GivenTheRegionsEachDifferenceFromTheTruthIsSplitIntoSilhouetteAndInterior) {
    // Four pixels: interior, interior, silhouette, background. Gouraud is 4 and 1 LSB off in
    // the interior and 255 off on the silhouette; Phong matches the truth in the interior.
    fs::path dir = fs::temp_directory_path() / "shadecheck-artefacts-regions";
    fs::remove_all(dir);
    std::ostringstream err;
    ImageStore store(dir.string(), err);
    Image truth = grey(4, 1, 100), gouraud = grey(4, 1, 100), phong = grey(4, 1, 100);
    for (int c = 0; c < 3; ++c) {
        gouraud.rgba[c] = 104;
        gouraud.rgba[4 + c] = 99;
        gouraud.rgba[8 + c] = phong.rgba[8 + c] = 0;
        truth.rgba[8 + c] = 255;
    }
    CoverageRegions regions{
        4, 1, {Region::interior, Region::interior, Region::silhouette, Region::background}};
    SourceVariants drawn{"reference", {gouraud, "g.png", ""}, {phong, "p.png", ""}};
    InterpolationArtefacts a =
        interpolationArtefacts(store, 16.0, "c", drawn, &truth, "t.png", &regions);
    ASSERT_TRUE(a.gouraudTruthRegions);
    ASSERT_TRUE(a.phongTruthRegions);
    EXPECT_EQ(a.gouraudTruth.maxLsb, 255.0);  // the whole image's max is the silhouette's
    EXPECT_EQ(a.gouraudTruthRegions->interior.pixels, 2u);
    EXPECT_EQ(a.gouraudTruthRegions->interior.maxLsb, 4.0);
    EXPECT_EQ(a.gouraudTruthRegions->interior.meanLsb, 2.5);
    EXPECT_EQ(a.gouraudTruthRegions->interior.fractionOver1Lsb, 0.5);  // 4 is, 1 is not
    EXPECT_EQ(a.gouraudTruthRegions->silhouette.maxLsb, 255.0);
    EXPECT_EQ(a.gouraudTruthRegions->backgroundPixels, 1u);
    EXPECT_EQ(a.phongTruthRegions->interior.maxLsb, 0.0);
    // Without regions nothing is split.
    EXPECT_FALSE(
        interpolationArtefacts(store, 16.0, "c", drawn, &truth, "t.png").gouraudTruthRegions);
    fs::remove_all(dir);
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Artefacts, ARunDrawsTheVariantsButReportsOnlyTheCases) {
    fs::path dir = fs::temp_directory_path() / "shadecheck-artefacts-run";
    fs::remove_all(dir);
    fs::create_directories(dir / "cases" / "lit");
    std::ofstream(dir / "cases" / "lit" / "sphere.toml") << harness_test::kLitSphere;
    RunOptions o;
    o.casesDir = (dir / "cases").string();
    o.outDir = (dir / "out").string();
    o.backends = {"reference", "gl-llvmpipe"};
    std::ostringstream out, err;
    EXPECT_EQ(runCases(o, out, err), 0) << out.str() << err.str();

    // The conformance rows: the case on the reference and on both of GL's paths, no variant.
    Result<RunReport> r = parseResultsJson(readFile(dir / "out" / "results.json"));
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r->results.size(), 3u);
    for (const CaseResult& c : r->results) EXPECT_EQ(c.caseId, "lit.sphere");
    std::string junit = readFile(dir / "out" / "junit.xml");
    EXPECT_EQ(junit.find("~gouraud"), std::string::npos);
    EXPECT_EQ(junit.find("~phong"), std::string::npos);

    // The page: the truth, the artefacts of the reference and of both backends, GL's Phong
    // not expressible on fixed function, and the two drivers against each other.
    std::string html = readFile(dir / "out" / "index.html");
    EXPECT_NE(html.find("src=\"images/lit.sphere/analytic.png\""), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "out" / "images" / "lit.sphere" / "analytic.png"));
    EXPECT_NE(html.find("Interpolation artefacts"), std::string::npos);
    EXPECT_NE(html.find("<tr><th>reference</th>"), std::string::npos);
    EXPECT_NE(html.find("<tr><th>reference cpu</th>"), std::string::npos);
    std::size_t gl = html.find("<tr><th>gl-llvmpipe fixed-function</th>");
    ASSERT_NE(gl, std::string::npos);
    EXPECT_NE(html.substr(gl, 600).find("not expressible: Phong: skip"), std::string::npos)
        << html.substr(gl, 600);
    // GLSL draws Phong: its artefacts have numbers, and they are in results.json too.
    std::size_t glsl = html.find("<tr><th>gl-llvmpipe glsl</th>");
    ASSERT_NE(glsl, std::string::npos);
    EXPECT_EQ(html.substr(glsl, html.find("</tr>", glsl) - glsl).find("not expressible"),
              std::string::npos);
    EXPECT_EQ(r->artefacts.size(), 4u);  // reference, reference cpu, and GL's two paths
    for (const char* f : {"reference-gouraud-vs-phong.png", "reference-gouraud.png",
                          "gl-llvmpipe-glsl-gouraud.png", "gl-llvmpipe-glsl-phong.png"})
        EXPECT_TRUE(fs::exists(dir / "out" / "images" / "lit.sphere" / f)) << f;
    // The variants are fields of the requests, never case ids: no folder of their own.
    for (const fs::directory_entry& e : fs::directory_iterator(dir / "out" / "images"))
        EXPECT_EQ(e.path().filename().string().find('~'), std::string::npos) << e.path();
    EXPECT_NE(html.find("Driver against driver"), std::string::npos);
    // Every row passes, so every pixel where two of them differ is one both bands allow.
    ASSERT_FALSE(r->driverDifferences.empty());
    for (const DriverDifference& d : r->driverDifferences) {
        std::size_t within = 0;
        for (const AllowedDifference& w : d.withinBands) within += w.pixels;
        EXPECT_EQ(within, d.pixelsDiffering) << d.a << " vs " << d.b;
        EXPECT_EQ(d.pixelsOutsideBand, 0u) << d.a << " vs " << d.b;
    }
    // Every row passes: its images are the driver's and the heatmap, and no mask, since no
    // pixel is outside its band (test_row_images.cpp has a failing row's).
    for (const CaseResult& c : r->results) {
        std::string base = c.backend + "-" + c.path;
        EXPECT_TRUE(fs::exists(dir / "out" / "images" / "lit.sphere" / (base + "-heatmap.png")));
        EXPECT_FALSE(fs::exists(dir / "out" / "images" / "lit.sphere" / (base + "-mask.png")));
        EXPECT_FALSE(fs::exists(dir / "out" / "images" / "lit.sphere" / (base + "-band.png")));
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
