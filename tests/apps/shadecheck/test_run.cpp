// `shadecheck run` end to end: real case files, the real llvmpipe worker, real outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend.h"
#include "case_loader.h"
#include "case_parser.h"
#include "results_json.h"
#include "run.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

const char* kGoodCase = R"(summary = "an unlit quad filling the view"
[image]
width = 16
height = 16
[[objects]]
shape = "quad"
color = [0.25, 0.5, 0.75]
)";

class RunTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadecheck-run-" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "cases" / "bad");
    }
    void TearDown() override { fs::remove_all(dir_); }

    void write(const std::string& rel, const std::string& text) {
        std::ofstream(dir_ / "cases" / rel) << text;
    }
    int run(std::vector<std::string> backends = {"gl-llvmpipe"}) {
        RunOptions o;
        o.casesDir = (dir_ / "cases").string();
        o.outDir = (dir_ / "out").string();
        o.backends = std::move(backends);
        return runCases(o, out_, err_);
    }
    RunReport results() {
        std::ifstream in(dir_ / "out" / "results.json");
        std::stringstream s;
        s << in.rdbuf();
        Result<RunReport> r = parseResultsJson(s.str());
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : formatError(r.error()));
        return r.ok() ? *r : RunReport{};
    }

    fs::path dir_;
    std::ostringstream out_, err_;
};

TEST_F(RunTest, AGoodCasePassesAndTheThreeFilesAreWritten) {
    write("quad.toml", kGoodCase);
    EXPECT_EQ(run(), 0) << out_.str() << err_.str();
    for (const char* f : {"results.json", "junit.xml", "index.html"})
        EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
    RunReport r = results();
    ASSERT_EQ(r.results.size(), 2u);  // one row per path of gl-llvmpipe
    const std::vector<std::string> paths = {"fixed-function", "glsl"};
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(r.results[i].caseId, "quad");
        EXPECT_EQ(r.results[i].backend, "gl-llvmpipe");
        EXPECT_EQ(r.results[i].path, paths[i]);
        EXPECT_EQ(r.results[i].status, Status::pass) << paths[i];
        EXPECT_EQ(r.results[i].judgement.pixels, 256u);
        EXPECT_TRUE(r.results[i].judgement.exact);
        EXPECT_TRUE(fs::exists(dir_ / "out" / r.results[i].driverImage));
        EXPECT_TRUE(fs::exists(dir_ / "out" / r.results[i].heatmapImage));
    }
    EXPECT_NE(r.results[0].driverImage, r.results[1].driverImage);  // one image per path
    ASSERT_EQ(r.backends.size(), 1u);
    EXPECT_EQ(r.backends[0].paths, paths);
    EXPECT_NE(r.backends[0].renderer.find("llvmpipe"), std::string::npos);
    EXPECT_NE(out_.str().find("report: "), std::string::npos);
}

TEST_F(RunTest, BadCaseFilesAreNamedAndTheGoodOnesStillRun) {
    write("quad.toml", kGoodCase);
    write("bad/syntax.toml", "[image]\nwidth = = 4\n");
    write("bad/unknown.toml", "[[objects]]\nshape = \"quad\"\nshininess = 3\n");
    write("bad/shininess.toml",
          "[render]\nlighting = true\n[[objects]]\nshape = \"quad\"\n[objects.material]\nshininess "
          "= -2\n");
    EXPECT_EQ(run(), 2);  // bad input
    std::string e = err_.str();
    EXPECT_NE(e.find("bad/syntax.toml:2:9: TOML syntax error"), std::string::npos) << e;
    EXPECT_NE(e.find("bad/unknown.toml:3:1: unknown key 'objects[0].shininess'"), std::string::npos)
        << e;
    EXPECT_NE(
        e.find("bad/shininess.toml:6:13: 'objects[0].material.shininess' = -2 is out of range"),
        std::string::npos)
        << e;
    RunReport r = results();
    EXPECT_EQ(r.caseErrors.size(), 3u);
    ASSERT_EQ(r.results.size(), 2u);  // fixed function and GLSL
    EXPECT_EQ(r.results[0].status, Status::pass);
    EXPECT_EQ(r.results[1].status, Status::pass);
}

TEST_F(RunTest, ABackendThatCannotStartIsSkippedWithItsReason) {
    write("quad.toml", kGoodCase);
    EXPECT_EQ(run({"no-such-backend", "reference"}), 0) << out_.str() << err_.str();
    RunReport r = results();
    ASSERT_EQ(r.skippedBackends.size(), 1u);
    EXPECT_NE(r.skippedBackends[0].reason.find("unknown backend"), std::string::npos);
    ASSERT_EQ(r.results.size(), 2u);
    int skips = 0;
    for (const CaseResult& c : r.results) skips += c.status == Status::skip;
    EXPECT_EQ(skips, 1);
}

TEST_F(RunTest, ANegativeCaseThatPassesIsAnUnexpectedPass) {
    // A negative case: the scene is fine, but the case says the driver must not match it;
    // a conformant driver then gives an unexpected pass, which fails the run.
    write("quad.toml", "expect = \"fail\"\n" + std::string(kGoodCase));
    EXPECT_EQ(run(), 1);
    EXPECT_EQ(results().results.at(0).status, Status::unexpectedPass);
}

TEST(EveryCase, RendersOnTheReferenceAndTheAnalyticBackends) {
    Result<std::vector<CaseFile>> files = findCaseFiles(SHADECHECK_SOURCE_CASES);
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    ASSERT_GT(files->size(), 30u);
    for (const char* name : {"reference", "analytic"}) {
        Result<std::unique_ptr<Backend>> backend = createBackend(name);
        ASSERT_TRUE(backend.ok()) << formatError(backend.error());
        for (const CaseFile& f : *files) {
            Result<Case> c = loadCase(f.path, f.id);
            ASSERT_TRUE(c.ok()) << formatError(c.error());
            Result<Image> img = (*backend)->render(*c, buildGeometry(*c));
            ASSERT_TRUE(img.ok()) << name << " " << f.id << ": " << formatError(img.error());
            EXPECT_EQ(img->width, c->width) << f.id;
            EXPECT_EQ(img->height, c->height) << f.id;
        }
    }
}

}  // namespace
}  // namespace shadecheck
