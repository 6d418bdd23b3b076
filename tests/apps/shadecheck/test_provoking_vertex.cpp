// The profile a backend advertises reaches the judge whole, through the worker's child
// process (issue 11, finding 4): a backend that flat-shades with the first vertex, and says so,
// is judged against a first-vertex reference.
#include <gtest/gtest.h>

#include "case_loader.h"
#include "run_fixture.h"

namespace shadecheck::harness_test {
namespace {

using ProvokingVertex = PrecisionProfile::ProvokingVertex;

// A flat-shaded coarse torus: every triangle's color comes from one vertex, so the first and
// the last vertex give different images.
const char* kFlatTorus = R"(summary = "flat-shaded torus"
[image]
width = 32
height = 32
[camera]
projection = "perspective"
fovy = 40
near = 1
far = 20
eye = [0, 3, 4]
center = [0, 0, 0]
[render]
lighting = true
depth_test = true
shade_model = "flat"
[[lights]]
space = "world"
position = [2, 3, 2, 1]
[[objects]]
shape = "torus"
R1 = 1
R2 = 0.4
N1 = 24
N2 = 12
)";

// Advertises Vulkan's first provoking vertex and draws the reference's image with the vertex
// `draws`: honest when that is the first, wrong when it is the last.
class FirstVertexBackend final : public Backend {
  public:
    FirstVertexBackend(std::string name, ProvokingVertex draws) : draws_(draws) {
        info_.name = std::move(name);
        info_.api = "test";
        info_.paths = {"cpu"};
        info_.precision.provokingVertex = ProvokingVertex::first;
        info_.precision.reasons.provokingVertex = "a test backend without VK_EXT_provoking_vertex";
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&, const std::string&) const override {
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string&) override {
        PrecisionProfile p = info_.precision;
        p.provokingVertex = draws_;
        return renderReference(c, g, p).nominalImage();
    }

  private:
    BackendInfo info_;
    ProvokingVertex draws_;
};

class ProvokingVertexTest : public RunFixture {};

TEST_F(ProvokingVertexTest, ABackendThatSaysFirstVertexIsJudgedByTheFirstVertex) {
    writeCase("flat.toml", kFlatTorus);
    // The test means something only if the two vertices give different images.
    Result<Case> c = loadCase((dir_ / "cases" / "flat.toml").string(), "flat");
    ASSERT_TRUE(c.ok()) << formatError(c.error());
    SceneGeometry g = buildGeometry(*c);
    PrecisionProfile first, last;
    first.provokingVertex = ProvokingVertex::first;
    Image firstImage = renderReference(*c, g, first).nominalImage();
    Image lastImage = renderReference(*c, g, last).nominalImage();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < firstImage.rgba.size(); i += 4)
        differing += firstImage.rgba[i] != lastImage.rgba[i] ? 1 : 0;
    ASSERT_GT(differing, 50u);

    RunOptions o = options({"first-honest", "first-draws-last"});
    o.makeBackend = [](const std::string& name) -> Result<std::unique_ptr<Backend>> {
        ProvokingVertex draws =
            name == "first-honest" ? ProvokingVertex::first : ProvokingVertex::last;
        return std::unique_ptr<Backend>(new FirstVertexBackend(name, draws));
    };
    EXPECT_EQ(run(o), 1) << out_.str() << err_.str();
    RunReport r = results();
    ASSERT_EQ(r.backends.size(), 2u);
    for (const BackendInfo& b : r.backends)
        EXPECT_EQ(b.precision.provokingVertex, ProvokingVertex::first) << b.name;
    const CaseResult* honest = row(r, "flat", "first-honest");
    const CaseResult* wrong = row(r, "flat", "first-draws-last");
    ASSERT_TRUE(honest && wrong);
    EXPECT_EQ(honest->status, Status::pass) << honest->reason;
    EXPECT_TRUE(honest->judgement.exact);
    EXPECT_EQ(wrong->status, Status::fail);
    EXPECT_GT(wrong->judgement.pixelsOutsideBand, 50u);
}

}  // namespace
}  // namespace shadecheck::harness_test
