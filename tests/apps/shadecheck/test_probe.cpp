// The probes through the harness, driver-free: the worker carries a float image, the
// reference's own filtering agrees with the probes' exact filter, a crash is a row.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "pipeline.h"
#include "probe.h"
#include "run.h"
#include "worker.h"

namespace shadecheck {
namespace {

// The reference's float image, but a crash on the subpixel probe and a float image of the
// wrong size on the depth probes.
class FloatBackend final : public Backend {
  public:
    FloatBackend() {
        info_.name = "float-test";
        info_.api = "test";
        info_.paths = {"cpu"};
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case& c, const std::string&) const override {
        if (c.id == "probe.lighting.pixel") return "no per-pixel lighting here";
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string&) override {
        return renderReference(c, g, info_.precision).nominalImage();
    }
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry& g,
                                      const std::string&) override {
        if (c.id == "probe.subpixel.edges") raise(SIGSEGV);
        BandImage band = renderReference(c, g, info_.precision);
        FloatReadback image(band.width, band.height);
        image.rgba = band.nominal;
        image.depth.assign(band.size(), 0.5f);
        return image;
    }

  private:
    BackendInfo info_;
};

// The reference, behind threads as a driver starts them: each writes over a MB of its stack.
// In a forked child glibc gives these threads the stacks the parent's other threads had.
class ThreadedBackend final : public Backend {
  public:
    ThreadedBackend() : reference_(std::move(*createBackend("reference"))) {
        info_ = reference_->describe();
        info_.name = "threaded-test";
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t)
            threads.emplace_back([] {
                volatile unsigned char scratch[1 << 20];
                for (std::size_t i = 0; i < sizeof scratch; ++i) scratch[i] = 0xab;
            });
        for (std::thread& t : threads) t.join();
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case& c,
                                                 const std::string& path) const override {
        return reference_->unsupportedReason(c, path);
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string& path) override {
        return reference_->render(c, g, path);
    }
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry& g,
                                      const std::string& path) override {
        return reference_->renderFloat(c, g, path);
    }

  private:
    std::unique_ptr<Backend> reference_;
    BackendInfo info_;
};

Result<std::unique_ptr<Backend>> makeBackend(const std::string& name) {
    if (name == "float-test") return std::unique_ptr<Backend>(new FloatBackend);
    if (name == "threaded-test") return std::unique_ptr<Backend>(new ThreadedBackend);
    return createBackend(name);
}

TEST(ProbeWorker, CarriesTheFloatImageAndItsDepth) {
    PreparedCase pc;
    pc.c.width = 5;
    pc.c.height = 3;
    pc.c.background = {0.25, 0.5, 0.75, 1.0};
    std::vector<PreparedCase> cases = {pc};
    auto w = BackendWorker::start("float-test", makeBackend, cases, 10.0);
    ASSERT_TRUE(w.ok()) << formatError(w.error());
    RenderReply reply = (*w)->renderFloat({0, "cpu"}, 10.0);
    ASSERT_EQ(reply.kind, RenderReply::Kind::image) << reply.message;
    ASSERT_EQ(reply.floatImage.width, 5);
    ASSERT_EQ(reply.floatImage.height, 3);
    ASSERT_EQ(reply.floatImage.depth.size(), 15u);
    EXPECT_EQ(reply.floatImage.depth[7], 0.5f);
    EXPECT_EQ(reply.floatImage.pixel(4, 2)[0], 0.25f);
    EXPECT_EQ(reply.floatImage.pixel(4, 2)[2], 0.75f);
    EXPECT_EQ((*w)->render({0, "cpu"}, 10.0).kind, RenderReply::Kind::image);  // still in step
}

// The reference filters by texture.cpp; the probes' exact filter is written independently
// (probe_measure.cpp): they agree to float precision on every filter probe.
TEST(ProbeRun, TheReferenceFiltersAsTheProbesExactFilterDoes) {
    ProbeRun run = runProbes({"reference"}, 30.0);
    ASSERT_EQ(run.backends.size(), 1u);
    int filters = 0;
    for (const ProbeRow& r : run.rows) {
        if (r.kind != "filter-linear" && r.kind != "filter-nearest") continue;
        ++filters;
        ASSERT_EQ(r.status, "measured") << r.probe << ": " << r.message;
        EXPECT_LT(r.figure.maxError, 1e-3) << r.probe;
        EXPECT_EQ(r.figure.outsideBand, 0) << r.probe;
        EXPECT_TRUE(r.figure.covered) << r.probe;
    }
    EXPECT_EQ(filters, 7);
    // The reference keeps no depth image: its depth probes say so.
    for (const ProbeRow& r : run.rows)
        if (r.kind == "depth") {
            EXPECT_EQ(r.status, "error");
            EXPECT_NE(r.message.find("no depth"), std::string::npos) << r.message;
        }
}

TEST(ProbeRun, BackendsProbedAtOnceKeepTheirOrder) {
    // Two backends in workers at the same time: the rows and backends come out in the order
    // given, the same as one after the other, and a backend that cannot start is skipped.
    const std::vector<std::string> names = {"no-such-backend", "reference", "float-test"};
    const ProbeRun together = runProbes(names, 30.0, makeBackend, nullptr, 3);
    const ProbeRun inTurn = runProbes(names, 30.0, makeBackend, nullptr, 1);
    ASSERT_EQ(together.backends.size(), 2u);
    EXPECT_EQ(together.backends[0].name, "reference");
    EXPECT_EQ(together.backends[1].name, "float-test");
    ASSERT_EQ(together.skipped.size(), 1u);
    EXPECT_EQ(together.skipped[0].first, "no-such-backend");
    ASSERT_EQ(together.rows.size(), inTurn.rows.size());
    for (std::size_t i = 0; i < together.rows.size(); ++i) {
        EXPECT_EQ(together.rows[i].backend, inTurn.rows[i].backend) << i;
        EXPECT_EQ(together.rows[i].probe, inTurn.rows[i].probe) << i;
        EXPECT_EQ(together.rows[i].status, inTurn.rows[i].status) << i;
    }
    EXPECT_EQ(together.rows.front().backend, "reference");
    EXPECT_EQ(together.rows.back().backend, "float-test");
}

TEST(ProbeRun, ProbesRunFromAThreadOfTheirOwnReadTheirCasesInTheChild) {
    // As a run draws them: runProbes on a thread that is not main's, its workers forked from
    // threads of its own, and drivers that start threads in the child. Each worker reads the
    // probes' cases as the parent had them: every row as from the main thread.
    const std::vector<std::string> names = {"threaded-test", "reference"};
    const ProbeRun fromMain = runProbes(names, 30.0, makeBackend, nullptr, 2);
    ProbeRun fromThread;
    std::thread([&] { fromThread = runProbes(names, 30.0, makeBackend, nullptr, 2); }).join();
    ASSERT_EQ(fromThread.rows.size(), fromMain.rows.size());
    ASSERT_GT(fromThread.rows.size(), 20u);
    for (std::size_t i = 0; i < fromThread.rows.size(); ++i) {
        EXPECT_EQ(fromThread.rows[i].status, fromMain.rows[i].status)
            << fromThread.rows[i].backend << " " << fromThread.rows[i].probe << ": "
            << fromThread.rows[i].message;
        EXPECT_NE(fromThread.rows[i].status, "crash") << fromThread.rows[i].probe;
    }
}

TEST(ProbeRun, ACrashIsARowAndTheOtherProbesStillRun) {
    ProbeRun run = runProbes({"float-test", "no-such-backend"}, 30.0, makeBackend);
    ASSERT_EQ(run.skipped.size(), 1u);
    EXPECT_EQ(run.skipped[0].first, "no-such-backend");
    std::map<std::string, ProbeRow> byProbe;
    for (const ProbeRow& r : run.rows) byProbe[r.probe] = r;
    EXPECT_EQ(byProbe["subpixel.edges"].status, "crash");
    EXPECT_NE(byProbe["subpixel.edges"].message.find("signal 11"), std::string::npos);
    EXPECT_EQ(byProbe["lighting.pixel"].status, "skip");
    EXPECT_EQ(byProbe["lighting.pixel"].message, "no per-pixel lighting here");
    // After the crash the worker came back: the probes after it are measured.
    EXPECT_EQ(byProbe["depth.constant"].status, "measured");
    EXPECT_EQ(byProbe["lighting.vertex"].status, "measured");
    EXPECT_TRUE(byProbe["lighting.vertex"].figure.covered);
    // A window z of 0.5 everywhere is not the tilted plane's.
    EXPECT_FALSE(byProbe["depth.plane"].figure.covered);
    EXPECT_FALSE(probesCovered(run));
}

TEST(ProbeCommand, PrintsControlCharactersEscaped) {
    // A backend name with an escape sequence (ESC [ 2 J clears a terminal) is printed as
    // \x1b, in its skip line, like every other line of the command (issue 14, finding 16).
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "shadecheck-probe-escaped";
    fs::remove_all(dir);
    std::ostringstream out, err;
    probeCommand({"no-such\x1b[2J"}, dir.string(), 30.0, out, err);
    EXPECT_EQ(out.str().find('\x1b'), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("no-such\\x1b[2J: skipped"), std::string::npos) << out.str();
    fs::remove_all(dir);
}

TEST(ProbeCommand, WritesProbeJsonAndHtmlAndExitsOneWhenAFigureIsNotCovered) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "shadecheck-probe-command";
    fs::remove_all(dir);
    std::ostringstream out, err;
    // The reference's depth probes are errors (no depth image): exit 1, files written.
    EXPECT_EQ(probeCommand({"reference"}, dir.string(), 30.0, out, err), 1) << err.str();
    std::ifstream in(dir / "probe.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["schema"], 1);
    EXPECT_EQ(j["backends"][0]["name"], "reference");
    EXPECT_EQ(j["backends"][0]["precision"]["provoking_vertex"], "last");
    EXPECT_EQ(j["backends"][0]["precision"]["filtered_value_bits"], 8);
    EXPECT_EQ(j["allowances"]["float_readback_slack"], kFloatReadbackSlack);
    bool sawLinear = false;
    for (const auto& row : j["probes"])
        if (row["probe"] == "filter.linear.aligned") {
            sawLinear = true;
            EXPECT_EQ(row["status"], "measured");
            EXPECT_EQ(row["unit"], "LSB");
            EXPECT_EQ(row["covered"], true);
        }
    EXPECT_TRUE(sawLinear);
    std::ifstream html(dir / "probe.html");
    std::stringstream page;
    page << html.rdbuf();
    EXPECT_NE(page.str().find("Measured precision beside advertised precision"), std::string::npos);
    EXPECT_NE(page.str().find("filter.linear.aligned"), std::string::npos);
    EXPECT_NE(out.str().find("reference cpu filter.linear.aligned: max 0"), std::string::npos)
        << out.str();
    fs::remove_all(dir);
}

// A whole run shows the probes in index.html and writes probe.json; a run narrowed by
// --filter (a ctest entry per case) does not spend the time.
TEST(ProbeRun, AWholeRunShowsTheProbesAndAFilteredOneDoesNot) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "shadecheck-probe-run";
    fs::remove_all(dir);
    fs::create_directories(dir / "cases");
    std::ofstream(dir / "cases" / "quad.toml")
        << "summary = \"a quad\"\n[image]\nwidth = 4\nheight = 4\n[[objects]]\nshape = \"quad\"\n";
    for (const std::string filter : {"", "^quad$"}) {
        RunOptions o;
        o.casesDir = (dir / "cases").string();
        o.outDir = (dir / (filter.empty() ? "whole" : "filtered")).string();
        o.backends = {"float-test"};
        o.filter = filter;
        o.makeBackend = makeBackend;
        std::ostringstream out, err;
        EXPECT_EQ(runCases(o, out, err), 0) << out.str() << err.str();
        std::ifstream in(fs::path(o.outDir) / "index.html");
        std::stringstream page;
        page << in.rdbuf();
        const bool shown = page.str().find("<section id=\"probes\">") != std::string::npos;
        EXPECT_EQ(shown, filter.empty()) << filter;
        EXPECT_EQ(fs::exists(fs::path(o.outDir) / "probe.json"), filter.empty()) << filter;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
