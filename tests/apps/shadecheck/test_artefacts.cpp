// The report's extras: the numbers of the interpolation artefacts, which cases get
// variants, and a real run (reference and llvmpipe) that draws them but never reports them.
#include "artefacts.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "case_parser.h"
#include "results_json.h"
#include "run.h"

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

Case parsed(const std::string& text) {
    Result<Case> c = parseCaseText(text, "inline.toml", "inline");
    EXPECT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
    return c.ok() ? *c : Case{};
}

const char* kLitSphere = R"(summary = "a lit sphere"
[image]
width = 32
height = 32
[camera]
projection = "perspective"
fovy = 35
near = 1
far = 10
eye = [0, 0, 4]
center = [0, 0, 0]
[render]
lighting = true
depth_test = true
[[lights]]
space = "world"
position = [1, 1, 1, 0]
specular = [1, 1, 1, 1]
[[objects]]
shape = "sphere"
radius = 1
[objects.material]
specular = [1, 1, 1, 1]
shininess = 40
)";

TEST(InterpolationVariants, OnlyForPositiveCasesWithALitMesh) {
    EXPECT_TRUE(hasInterpolationVariants(parsed(kLitSphere)));
    Case unlit = parsed(kLitSphere);
    unlit.render.lighting = false;
    EXPECT_FALSE(hasInterpolationVariants(unlit));
    Case negative = parsed(kLitSphere);
    negative.expect = Expectation::fail;
    EXPECT_FALSE(hasInterpolationVariants(negative));
    Case quad = parsed(kLitSphere);
    quad.objects[0].shape = Quad{};
    EXPECT_FALSE(hasInterpolationVariants(quad));
    // A textured mesh has variants, but no analytic truth (the ray caster applies none).
    Case textured = parsed(kLitSphere);
    textured.objects[0].texture = Texture{};
    EXPECT_TRUE(hasInterpolationVariants(textured));
    EXPECT_FALSE(hasAnalyticTruth(textured));
    EXPECT_TRUE(hasAnalyticTruth(parsed(kLitSphere)));
    EXPECT_TRUE(isVariantId("lit.sphere~gouraud"));
    EXPECT_TRUE(isVariantId("lit.sphere~phong"));
    EXPECT_FALSE(isVariantId("lit.sphere"));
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
    std::ofstream(dir / "cases" / "lit" / "sphere.toml") << kLitSphere;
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
    EXPECT_TRUE(
        fs::exists(dir / "out" / "images" / "lit.sphere" / "reference-gouraud-vs-phong.png"));
    EXPECT_NE(html.find("Driver against driver"), std::string::npos);
    // Every row passes, so every pixel where two of them differ is one both bands allow.
    ASSERT_FALSE(r->driverDifferences.empty());
    for (const DriverDifference& d : r->driverDifferences) {
        std::size_t within = 0;
        for (const AllowedDifference& w : d.withinBands) within += w.pixels;
        EXPECT_EQ(within, d.pixelsDiffering) << d.a << " vs " << d.b;
        EXPECT_EQ(d.pixelsOutsideBand, 0u) << d.a << " vs " << d.b;
    }
    // Every row has its band width image, magnified worst region and EXR.
    for (const CaseResult& c : r->results) {
        std::string base = c.backend + "-" + c.path;
        for (const std::string& f :
             {base + "-band.png", base + "-zoom-driver.png", base + "-error.exr"})
            EXPECT_TRUE(fs::exists(dir / "out" / "images" / "lit.sphere" / f)) << f;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
