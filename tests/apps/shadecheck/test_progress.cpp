// What a run prints: one updating line on a terminal, plain lines elsewhere, CDash's
// measurement tags for failures; and --jobs, which must not change the results.
#include <gtest/gtest.h>

#include "progress.h"
#include "results_json.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

using harness_test::quadCase;
namespace fs = std::filesystem;

CaseResult result(const std::string& caseId, Status status) {
    CaseResult r;
    r.caseId = caseId;
    r.backend = "gl-llvmpipe";
    r.path = "fixed-function";
    r.status = status;
    return r;
}

TEST(Progress, PlainLinesCountRowsNotCases) {
    std::ostringstream out;
    Progress p(out, false, 3);
    p.caseStarted("a");
    p.result(result("a", Status::pass));
    p.result(result("a", Status::skip));
    p.caseStarted("b");
    p.result(result("b", Status::fail));
    p.finish();
    EXPECT_EQ(out.str(),
              "[1/3] pass gl-llvmpipe (fixed-function) a\n"
              "[2/3] skip gl-llvmpipe (fixed-function) a\n"
              "[3/3] fail gl-llvmpipe (fixed-function) b\n");
    EXPECT_EQ(p.failures(), 1u);
}

TEST(Progress, OneUpdatingLineOnATerminal) {
    std::ostringstream out;
    Progress p(out, true, 2);
    p.caseStarted("a");
    p.result(result("a", Status::pass));
    p.caseStarted("b");
    p.result(result("b", Status::crash));
    p.finish();
    std::string s = out.str();
    // The line is redrawn in place, never ended by a newline of its own...
    EXPECT_NE(s.find("\r\033[K[0/2] 0 unexpected  a"), std::string::npos) << s;
    EXPECT_NE(s.find("\r\033[K[1/2] 0 unexpected  a"), std::string::npos) << s;
    EXPECT_NE(s.find("\r\033[K[2/2] 1 unexpected  b"), std::string::npos) << s;
    // ...a pass leaves nothing behind, the crash stays as a line of its own...
    EXPECT_EQ(s.find("pass gl-llvmpipe"), std::string::npos) << s;
    EXPECT_NE(s.find("\r\033[K[2/2] crash gl-llvmpipe (fixed-function) b\n"), std::string::npos)
        << s;
    // ...and the last thing written clears the line.
    EXPECT_TRUE(s.ends_with("\r\033[K")) << s;
}

TEST(Progress, TheUpdatingLineNeverWraps) {
    std::ostringstream out;
    Progress p(out, true, 1);
    p.caseStarted(std::string(200, 'x'));
    std::string s = out.str();
    EXPECT_LE(s.size() - std::string("\r\033[K").size(), 79u);
    EXPECT_TRUE(s.ends_with("...")) << s;
}

using RunOutput = harness_test::RunFixture;

TEST_F(RunOutput, AFailurePrintsMeasurementTagsForItsImages) {
    writeCase("bad.toml", quadCase("wrong"));
    writeCase("good.toml", quadCase("fine"));
    RunOptions o = options({"provoking"});
    o.ctestMeasurements = true;
    EXPECT_EQ(run(o), 1);
    std::string s = out_.str();
    for (const char* what : {"driver", "heatmap", "mask"}) {
        std::string file =
            what == std::string("driver") ? "provoking-cpu" : std::string("provoking-cpu-") + what;
        fs::path png = fs::absolute(dir_ / "out" / "images" / "bad" / (file + ".png"));
        std::string tag = "<DartMeasurementFile name=\"provoking cpu " + std::string(what) +
                          "\" type=\"image/png\">" + png.string() + "</DartMeasurementFile>\n";
        EXPECT_NE(s.find(tag), std::string::npos) << tag << "\n" << s;
        EXPECT_TRUE(fs::exists(png)) << png;
    }
    EXPECT_EQ(s.find("images/good"), std::string::npos) << s;  // a pass gets none
    EXPECT_EQ(run(options({"provoking"})), 1);                 // and without the option, no tags
    EXPECT_EQ(out_.str().find("DartMeasurementFile"), std::string::npos);
}

TEST_F(RunOutput, JobsDoNotChangeTheResults) {
    writeCase("a.toml", quadCase("fine"));
    writeCase("b.toml", quadCase("wrong"));
    writeCase("c/d.toml", quadCase("fine", "0.9, 0.1, 0.3"));
    writeCase("e.toml", quadCase("crash"));  // the worker restarts: a fork from a job's thread
    std::vector<std::string> backends = {"provoking", "gl-llvmpipe", "reference"};
    std::vector<std::string> documents;
    for (std::size_t jobs : {1u, 3u, 2u}) {
        RunOptions o = options(backends, "jobs" + std::to_string(jobs));
        o.jobs = jobs;
        EXPECT_EQ(run(o), 1) << err_.str();
        RunReport r = results("jobs" + std::to_string(jobs));
        // 4 cases, each on provoking, gl-llvmpipe's two paths and the reference.
        ASSERT_EQ(r.results.size(), 16u);
        EXPECT_EQ(r.results[12].status, Status::crash);  // e on provoking, in --backends order
        for (CaseResult& c : r.results) c.timeMs = 0.0;
        documents.push_back(resultsJson(r));
    }
    EXPECT_EQ(documents[0], documents[1]);
    EXPECT_EQ(documents[0], documents[2]);
}

// Issue 14, finding 16: a case id, reason or note with an escape sequence reached the
// terminal raw; only the updating line's own "\r\033[K" may.
TEST(Progress, ControlCharactersInWhatItPrintsAreEscaped) {
    for (bool updating : {false, true}) {
        std::ostringstream out;
        Progress p(out, updating, 1);
        const std::string id = "x\033[2J\x9b";
        p.caseStarted(id);
        CaseResult r = result(id, Status::fail);
        r.reason = "driver says \a\033]0;title\007";
        p.result(r);
        p.note("rerun \033[31m");
        p.finish();
        std::string s = out.str();
        std::size_t own = 0;
        for (std::size_t at = s.find("\r\033[K"); at != std::string::npos;
             at = s.find("\r\033[K", at + 1))
            ++own;
        std::size_t escapes = 0;
        for (char c : s) escapes += c == '\033';
        EXPECT_EQ(escapes, own) << s;
        EXPECT_EQ(s.find('\a'), std::string::npos) << s;
        EXPECT_EQ(s.find('\x9b'), std::string::npos) << s;
        EXPECT_NE(s.find("fail gl-llvmpipe (fixed-function) x\\x1b[2J\\x9b: driver says "
                         "\\x07\\x1b]0;title\\x07"),
                  std::string::npos)
            << s;
        EXPECT_NE(s.find("rerun \\x1b[31m\n"), std::string::npos) << s;
    }
}

}  // namespace
}  // namespace shadecheck
