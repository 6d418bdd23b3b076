// What the harness tests share: a folder of real case files, `shadecheck run` on them with
// real or provoking backends, and the results.json it wrote.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline.h"
#include "results_json.h"
#include "run.h"

namespace shadecheck::harness_test {

namespace fs = std::filesystem;

// Draws the reference's own (conformant) image, except where the case's summary asks for
// trouble: "wrong" inverts every pixel, "crash" crashes every time; "flaky" crashes on its first
// render only (a file next to the cases remembers that it has), as a driver's race would.
class ProvokingBackend final : public Backend {
  public:
    explicit ProvokingBackend(fs::path flakeMarker) : marker_(std::move(flakeMarker)) {
        info_.name = "provoking";
        info_.api = "test";
        info_.renderer = "a backend that fails on demand";
        info_.paths = {"cpu"};
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&, const std::string&) const override {
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string&) override {
        if (c.summary == "crash") raise(SIGSEGV);
        if (c.summary == "flaky" && !fs::exists(marker_)) {
            std::ofstream(marker_) << "crashed once\n";
            raise(SIGSEGV);
        }
        Image img = renderReference(c, g, info_.precision).nominalImage();
        if (c.summary == "wrong")
            for (std::uint8_t& v : img.rgba) v = static_cast<std::uint8_t>(255 - v);
        return img;
    }

  private:
    BackendInfo info_;
    fs::path marker_;
};

// A small lit-free case: a quad filling a 8x8 image.
inline std::string quadCase(const std::string& summary,
                            const std::string& color = "0.25, 0.5, 0.75") {
    return "summary = \"" + summary +
           "\"\n[image]\nwidth = 8\nheight = 8\n[[objects]]\nshape = " + "\"quad\"\ncolor = [" +
           color + "]\n";
}

// A lit, tessellated sphere: a case with Gouraud and Phong variants and an analytic truth.
inline constexpr const char* kLitSphere = R"(summary = "a lit sphere"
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

class RunFixture : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadecheck-" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "cases");
    }
    void TearDown() override { fs::remove_all(dir_); }

    void writeCase(const std::string& rel, const std::string& text) {
        fs::create_directories((dir_ / "cases" / rel).parent_path());
        std::ofstream(dir_ / "cases" / rel) << text;
    }
    void writeFile(const std::string& rel, const std::string& text) {
        std::ofstream(dir_ / rel) << text;
    }
    // The options of a run of the folder's cases into dir_/out (or dir_/`out`).
    RunOptions options(std::vector<std::string> backends, const std::string& out = "out") {
        RunOptions o;
        o.casesDir = (dir_ / "cases").string();
        o.outDir = (dir_ / out).string();
        o.backends = std::move(backends);
        fs::path marker = dir_ / "flake-marker";
        o.makeBackend = [marker](const std::string& name) -> Result<std::unique_ptr<Backend>> {
            if (name == "provoking") return std::unique_ptr<Backend>(new ProvokingBackend(marker));
            return createBackend(name);
        };
        return o;
    }
    int run(const RunOptions& o) {
        out_.str("");
        err_.str("");
        return runCases(o, out_, err_);
    }
    RunReport results(const std::string& out = "out") {
        std::ifstream in(dir_ / out / "results.json");
        std::stringstream s;
        s << in.rdbuf();
        Result<RunReport> r = parseResultsJson(s.str());
        EXPECT_TRUE(r.ok()) << (r.ok() ? "" : formatError(r.error()));
        return r.ok() ? *r : RunReport{};
    }
    const CaseResult* row(const RunReport& r, const std::string& caseId,
                          const std::string& backend) {
        for (const CaseResult& c : r.results)
            if (c.caseId == caseId && c.backend == backend) return &c;
        ADD_FAILURE() << "no row " << caseId << " " << backend;
        return nullptr;
    }

    fs::path dir_;
    std::ostringstream out_, err_;
};

}  // namespace shadecheck::harness_test
