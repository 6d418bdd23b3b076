// A case's plan: its rows, the bands they need and the variants its views draw; and a run
// with a backend that records every request, which sees each (case, backend, path, variant)
// drawn once, a view of the case's own shading not drawn at all, and each row settled once.
#include "plan.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "case_parser.h"
#include "image_io.h"
#include "pipeline.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using harness_test::kLitSphere;
using harness_test::quadCase;

Case parsed(const std::string& text) {
    Result<Case> c = parseCaseText(text, "inline.toml", "inline");
    EXPECT_TRUE(c.ok()) << (c.ok() ? "" : formatError(c.error()));
    return c.ok() ? *c : Case{};
}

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
}

TEST(InterpolationVariants, AVariantChangesOnlyTheShadeModel) {
    Case c = parsed(kLitSphere);
    c.render.shadeModel = ShadeModel::flat;
    EXPECT_EQ(caseForVariant(c, Variant::asWritten).render.shadeModel, ShadeModel::flat);
    EXPECT_EQ(caseForVariant(c, Variant::gouraud).render.shadeModel, ShadeModel::smooth);
    Case phong = caseForVariant(c, Variant::phong);
    EXPECT_EQ(phong.render.shadeModel, ShadeModel::phong);
    EXPECT_EQ(phong.id, c.id);  // the variant is no id
}

TEST(InterpolationVariants, OnlyTheCasesOwnShadingDrawsItAsWritten) {
    Case c = parsed(kLitSphere);  // smooth
    EXPECT_TRUE(drawsAsWritten(c, Variant::asWritten));
    EXPECT_TRUE(drawsAsWritten(c, Variant::gouraud));
    EXPECT_FALSE(drawsAsWritten(c, Variant::phong));
    c.render.shadeModel = ShadeModel::flat;
    EXPECT_FALSE(drawsAsWritten(c, Variant::gouraud));
    EXPECT_FALSE(drawsAsWritten(c, Variant::phong));
}

BackendSlot slot(const std::string& name, std::vector<std::string> paths, int subpixelBits,
                 const std::string& reason = "") {
    BackendInfo info;
    info.name = name;
    info.paths = std::move(paths);
    info.precision.subpixelBits = subpixelBits;
    info.precision.reasons.subpixel = reason;
    return {name, info, ""};
}

TEST(Plan, ARowPerBackendAndPathABandPerProfileAndTheViews) {
    Case c = parsed(kLitSphere);
    // Two backends whose profiles differ only in their reasons share a band; a third with
    // another subpixel precision has its own; one that did not start has a row, no band.
    std::vector<BackendSlot> slots = {slot("a", {"fixed-function", "glsl"}, 8, "one reason"),
                                      slot("b", {"glsl"}, 8, "another reason"),
                                      slot("c", {"cpu"}, 4),
                                      {"d", std::nullopt, "no device"}};
    CasePlan p = planCase(7, c, slots, Baseline{});
    EXPECT_EQ(p.caseIndex, 7u);
    ASSERT_EQ(p.rows.size(), 5u);
    EXPECT_EQ(p.rows[0].path, "fixed-function");
    EXPECT_EQ(p.rows[1].path, "glsl");
    ASSERT_EQ(p.bands.size(), 2u);
    EXPECT_EQ(p.rows[0].band, 0u);
    EXPECT_EQ(p.rows[1].band, 0u);
    EXPECT_EQ(p.rows[2].band, 0u);
    EXPECT_EQ(p.rows[3].band, 1u);
    EXPECT_EQ(p.bands[1].subpixelBits, 4);
    EXPECT_EQ(p.rows[4].backend, 3u);
    EXPECT_EQ(p.rows[4].skipReason, "the backend could not start: no device");
    // Gouraud and Phong on each of the four drawn paths, in row order.
    EXPECT_EQ(p.variants, (std::vector<Variant>{Variant::gouraud, Variant::phong}));
    ASSERT_EQ(p.views.size(), 8u);
    EXPECT_EQ(p.views[0].variant, Variant::gouraud);
    EXPECT_EQ(p.views[1].variant, Variant::phong);
    EXPECT_EQ(p.views[7].path, "cpu");
    EXPECT_TRUE(p.analyticTruth);
    EXPECT_TRUE(p.driverPairs);
    EXPECT_EQ(rowCount({p, p}), 10u);
}

TEST(Plan, TheBaselineSkipsARowBeforeItIsDrawn) {
    Result<Baseline> b = Baseline::parse("# too slow here\nskip inline a glsl\n", "base.txt");
    ASSERT_TRUE(b.ok()) << formatError(b.error());
    CasePlan p = planCase(0, parsed(kLitSphere), {slot("a", {"fixed-function", "glsl"}, 8)}, *b);
    ASSERT_EQ(p.rows.size(), 2u);
    EXPECT_TRUE(p.rows[0].skipReason.empty());
    EXPECT_EQ(p.rows[1].skipReason, "skipped by the baseline");
    EXPECT_EQ(p.rows[1].baseline, "base.txt:2: too slow here");
    // Neither the skipped row nor its views are drawn.
    ASSERT_EQ(p.views.size(), 2u);
    for (const PlannedView& v : p.views) EXPECT_EQ(v.path, "fixed-function");
}

TEST(Plan, ANegativeOrUnlitCaseHasNoViews) {
    Case c = parsed(quadCase("flat quad"));
    CasePlan p = planCase(0, c, {slot("a", {"cpu"}, 8)}, Baseline{});
    EXPECT_TRUE(p.variants.empty());
    EXPECT_TRUE(p.views.empty());
    c.expect = Expectation::fail;
    EXPECT_FALSE(planCase(0, c, {slot("a", {"cpu"}, 8)}, Baseline{}).driverPairs);
}

// Appends "case path shade-model" to a file for every render (the worker is a child
// process: a file is what it can tell the test through), and draws the reference's image.
class RecordingBackend final : public Backend {
  public:
    explicit RecordingBackend(fs::path log) : log_(std::move(log)) {
        info_.name = "recorder";
        info_.api = "test";
        info_.paths = {"one", "two"};
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&, const std::string&) const override {
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string& path) override {
        const char* model = c.render.shadeModel == ShadeModel::flat     ? "flat"
                            : c.render.shadeModel == ShadeModel::smooth ? "smooth"
                                                                        : "phong";
        std::ofstream(log_, std::ios::app) << c.id << " " << path << " " << model << "\n";
        return renderReference(c, g, info_.precision).nominalImage();
    }

  private:
    BackendInfo info_;
    fs::path log_;
};

using PlannedRun = harness_test::RunFixture;

TEST_F(PlannedRun, EachRequestIsDrawnOnceAndEachRowSettledOnce) {
    // As written flat, so that the Gouraud (smooth) and Phong variants differ from it.
    std::string flatSphere = kLitSphere;
    flatSphere.replace(flatSphere.find("[render]\n"), 9, "[render]\nshade_model = \"flat\"\n");
    writeCase("lit/sphere.toml", flatSphere);
    writeCase("quad.toml", quadCase("a quad"));
    const fs::path log = dir_ / "requests.log";
    RunOptions o = options({"recorder"});
    o.makeBackend = [log](const std::string&) -> Result<std::unique_ptr<Backend>> {
        return std::unique_ptr<Backend>(new RecordingBackend(log));
    };
    o.jobs = 2;
    ASSERT_EQ(run(o), 0) << out_.str() << err_.str();

    std::map<std::string, int> drawn;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) ++drawn[line];
    const std::map<std::string, int> expected = {
        {"lit.sphere one flat", 1},   {"lit.sphere two flat", 1},  {"lit.sphere one smooth", 1},
        {"lit.sphere two smooth", 1}, {"lit.sphere one phong", 1}, {"lit.sphere two phong", 1},
        {"quad one smooth", 1},       {"quad two smooth", 1}};
    EXPECT_EQ(drawn, expected);

    // Four rows, each once in results.json and once in the progress output.
    RunReport r = results();
    std::set<std::string> keys;
    for (const CaseResult& c : r.results) {
        EXPECT_TRUE(keys.insert(resultKey(c)).second) << resultKey(c);
        EXPECT_EQ(c.caseId.find('~'), std::string::npos) << c.caseId;
        EXPECT_EQ(c.status, Status::pass) << resultKey(c);
    }
    EXPECT_EQ(keys.size(), 4u);
    for (const std::string& key : keys) {
        const std::string id = key.substr(0, key.find(' '));
        const std::string path = key.substr(key.rfind(' ') + 1);
        const std::string line = "pass recorder (" + path + ") " + id + "\n";
        std::size_t first = out_.str().find(line);
        ASSERT_NE(first, std::string::npos) << line << out_.str();
        EXPECT_EQ(out_.str().find(line, first + 1), std::string::npos) << line;
    }
    EXPECT_NE(out_.str().find("[4/4] "), std::string::npos) << out_.str();  // rows, not cases
    // The artefacts of the sphere: the reference's and each path's.
    EXPECT_EQ(r.artefacts.size(), 3u);
}

TEST_F(PlannedRun, AViewOfTheCasesOwnShadingIsTheRowsImageNotASecondDrawing) {
    writeCase("lit/sphere.toml", kLitSphere);  // smooth: its Gouraud view is the case itself
    const fs::path log = dir_ / "requests.log";
    RunOptions o = options({"recorder"});
    o.makeBackend = [log](const std::string&) -> Result<std::unique_ptr<Backend>> {
        return std::unique_ptr<Backend>(new RecordingBackend(log));
    };
    ASSERT_EQ(run(o), 0) << out_.str() << err_.str();

    std::map<std::string, int> drawn;
    std::ifstream in(log);
    for (std::string line; std::getline(in, line);) ++drawn[line];
    const std::map<std::string, int> expected = {{"lit.sphere one smooth", 1},
                                                 {"lit.sphere two smooth", 1},
                                                 {"lit.sphere one phong", 1},
                                                 {"lit.sphere two phong", 1}};
    EXPECT_EQ(drawn, expected);
    // Each path's Gouraud view is its row's image, under the view's own name.
    const RunReport r = results();
    ASSERT_EQ(r.artefacts.size(), 3u);  // the reference's and each path's
    for (const char* path : {"one", "two"}) {
        const fs::path images = dir_ / "out" / "images" / "lit.sphere";
        const std::string base = std::string("recorder-") + path;
        Result<Image> row = readPng((images / (base + ".png")).string(), 64);
        Result<Image> gouraud = readPng((images / (base + "-gouraud.png")).string(), 64);
        ASSERT_TRUE(row && gouraud) << path;
        EXPECT_EQ(row->rgba, gouraud->rgba) << path;
    }
    for (const InterpolationArtefacts& a : r.artefacts) {
        EXPECT_TRUE(a.notExpressible.empty()) << a.source;
        EXPECT_FALSE(a.gouraudImage.empty() || a.phongImage.empty()) << a.source;
    }
}

TEST_F(PlannedRun, NoSelectedCaseStartsNoBackend) {
    writeCase("quad.toml", quadCase("a quad"));
    const fs::path log = dir_ / "started.log";
    RunOptions o = options({"recorder"});
    o.filter = "no-such-case";
    o.makeBackend = [log](const std::string&) -> Result<std::unique_ptr<Backend>> {
        std::ofstream(log) << "started\n";
        return std::unique_ptr<Backend>(new RecordingBackend(log));
    };
    EXPECT_EQ(run(o), 0) << out_.str() << err_.str();
    EXPECT_FALSE(fs::exists(log));
    EXPECT_TRUE(results().results.empty());
}

}  // namespace
}  // namespace shadecheck
