// Isolation: a backend that crashes or hangs costs one case, and the worker comes back.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline.h"
#include "results_json.h"
#include "run.h"
#include "worker.h"

namespace shadecheck {
namespace {

// Renders the reference's own image, but crashes on a case whose summary says "crash" and hangs on
// one that says "hang": a driver's worst behaviour, on demand.
class MisbehavingBackend final : public Backend {
  public:
    explicit MisbehavingBackend(bool withPath = true) {
        info_.name = "misbehaving";
        info_.api = "test";
        info_.renderer = "a backend that crashes and hangs on demand";
        if (withPath) info_.paths = {"cpu"};
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case& c,
                                                 const std::string& path) const override {
        if (c.summary == "skip") return "this backend cannot draw it";
        if (path != "cpu") return unknownPathReason(info_, path);
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string&) override {
        if (c.summary == "crash") raise(SIGSEGV);
        if (c.summary == "hang")
            for (;;) pause();
        if (c.summary == "error") return Error{"the driver said no"};
        return renderReference(c, g, info_.precision).nominalImage();  // a conformant image
    }

  private:
    BackendInfo info_;
};

Result<std::unique_ptr<Backend>> makeBackend(const std::string& name) {
    if (name == "misbehaving") return std::unique_ptr<Backend>(new MisbehavingBackend);
    if (name == "slow-start") {  // a driver whose context takes longer than a case may
        usleep(300'000);
        return std::unique_ptr<Backend>(new MisbehavingBackend);
    }
    if (name == "pathless") return std::unique_ptr<Backend>(new MisbehavingBackend(false));
    return createBackend(name);
}

PreparedCase prepared(const std::string& summary) {
    PreparedCase pc;
    pc.c.summary = summary;
    pc.c.width = 4;
    pc.c.height = 2;
    return pc;
}

TEST(Worker, CrashAndTimeoutCostOneCaseAndTheWorkerRestarts) {
    std::vector<PreparedCase> cases = {prepared("fine"), prepared("crash"), prepared("hang"),
                                       prepared("error"), prepared("skip")};
    auto w = BackendWorker::start("misbehaving", makeBackend, cases, 10.0);
    ASSERT_TRUE(w.ok()) << formatError(w.error());
    BackendWorker& worker = **w;
    EXPECT_EQ(worker.info().name, "misbehaving");

    RenderReply fine = worker.render({0, "cpu"}, 10.0);
    ASSERT_EQ(fine.kind, RenderReply::Kind::image);
    EXPECT_EQ(fine.image.width, 4);

    RenderReply crash = worker.render({1, "cpu"}, 10.0);
    EXPECT_EQ(crash.kind, RenderReply::Kind::crash);
    EXPECT_NE(crash.message.find("signal 11"), std::string::npos) << crash.message;

    RenderReply hang = worker.render({2, "cpu"}, 0.5);
    EXPECT_EQ(hang.kind, RenderReply::Kind::timeout);
    EXPECT_GE(hang.timeMs, 450.0);

    EXPECT_EQ(worker.render({3, "cpu"}, 10.0).kind, RenderReply::Kind::error);
    RenderReply skip = worker.render({4, "cpu"}, 10.0);
    EXPECT_EQ(skip.kind, RenderReply::Kind::unsupported);
    EXPECT_EQ(skip.message, "this backend cannot draw it");
    EXPECT_EQ(worker.render({0, "cpu"}, 10.0).kind,
              RenderReply::Kind::image);  // restarted after both
}

// A worker restarted after a crash has the start-up limit to start in, not the case's
// --timeout (issue 14, finding 10): one crash costs one case, even with a short --timeout.
TEST(Worker, ARestartHasTheStartUpLimitNotTheCaseTimeout) {
    std::vector<PreparedCase> cases = {prepared("fine"), prepared("crash")};
    auto w = BackendWorker::start("slow-start", makeBackend, cases, 10.0);
    ASSERT_TRUE(w.ok()) << formatError(w.error());
    // Each render may take 0.2 s; the backend takes 0.3 s to start.
    EXPECT_EQ((*w)->render({1, "cpu"}, 0.2).kind, RenderReply::Kind::crash);
    RenderReply after = (*w)->render({0, "cpu"}, 0.2);
    EXPECT_EQ(after.kind, RenderReply::Kind::image) << after.message;
    EXPECT_EQ((*w)->render({0, "cpu"}, 0.2).kind, RenderReply::Kind::image);
}

// The request carries the path to the child: the backend answers for the path it was given.
TEST(Worker, CarriesThePathInEachRequest) {
    std::vector<PreparedCase> cases = {prepared("fine")};
    auto w = BackendWorker::start("misbehaving", makeBackend, cases, 10.0);
    ASSERT_TRUE(w.ok()) << formatError(w.error());
    EXPECT_EQ((*w)->info().paths, std::vector<std::string>{"cpu"});
    EXPECT_EQ((*w)->render({0, "cpu"}, 10.0).kind, RenderReply::Kind::image);
    RenderReply other = (*w)->render({0, "no-such-path"}, 10.0);
    EXPECT_EQ(other.kind, RenderReply::Kind::unsupported);
    EXPECT_NE(other.message.find("\"no-such-path\""), std::string::npos) << other.message;
    EXPECT_EQ((*w)->render({0, "cpu"}, 10.0).kind, RenderReply::Kind::image);  // still in step
}

// A backend without a path would give no rows at all: it cannot start, and says why.
TEST(Worker, ABackendWithoutPathsDoesNotStart) {
    std::vector<PreparedCase> cases = {prepared("fine")};
    auto w = BackendWorker::start("pathless", makeBackend, cases, 10.0);
    ASSERT_FALSE(w.ok());
    EXPECT_NE(formatError(w.error()).find("lists no paths"), std::string::npos)
        << formatError(w.error());
}

TEST(Worker, ABackendThatCannotStartSaysWhy) {
    std::vector<PreparedCase> cases;
    auto w = BackendWorker::start("no-such-backend", makeBackend, cases, 10.0);
    ASSERT_FALSE(w.ok());
    EXPECT_NE(formatError(w.error()).find("unknown backend"), std::string::npos)
        << formatError(w.error());
}

TEST(Worker, ARunWithACrashingCaseStillWritesEveryResult) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "shadecheck-crash-run";
    fs::remove_all(dir);
    fs::create_directories(dir / "cases");
    for (const char* name : {"a_fine", "b_crash", "c_fine"}) {
        std::string summary = std::string(name).substr(2);
        std::ofstream(dir / "cases" / (std::string(name) + ".toml"))
            << "summary = \"" << summary
            << "\"\n[image]\nwidth = 4\nheight = 2\n[[objects]]\nshape = \"quad\"\n";
    }
    RunOptions o;
    o.casesDir = (dir / "cases").string();
    o.outDir = (dir / "out").string();
    o.backends = {"misbehaving"};
    o.makeBackend = makeBackend;
    std::ostringstream out, err;
    EXPECT_EQ(runCases(o, out, err), 1) << out.str() << err.str();
    std::ifstream in(dir / "out" / "results.json");
    std::stringstream text;
    text << in.rdbuf();
    Result<RunReport> r = parseResultsJson(text.str());
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    ASSERT_EQ(r->results.size(), 3u);
    EXPECT_EQ(r->results[0].status, Status::pass);
    EXPECT_EQ(r->results[1].status, Status::crash);
    EXPECT_NE(r->results[1].reason.find("signal 11"), std::string::npos);
    EXPECT_EQ(r->results[2].status, Status::pass) << r->results[2].reason;  // the worker came back
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
