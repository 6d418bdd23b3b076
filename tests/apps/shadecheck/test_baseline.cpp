// Baselines: the file's format and its errors, and what a run makes of its entries.
#include <gtest/gtest.h>

#include "baseline.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

using harness_test::quadCase;
namespace fs = std::filesystem;

CaseResult row(const std::string& caseId, const std::string& backend, const std::string& path,
               Status status) {
    CaseResult r;
    r.caseId = caseId;
    r.backend = backend;
    r.path = path;
    r.status = status;
    return r;
}

TEST(BaselineFile, EntriesCarryTheReasonAboveThemAndTheirLine) {
    Result<Baseline> b = Baseline::parse(
        "# lavapipe rounds the filtered texel\n# to 8 bits.\nfail shading.a vk-lavapipe glsl\n"
        "fail shading.b vk-lavapipe\n\n# a race in zink\nflake ^lighting\\.[^ ]* gl-zink\n"
        "# not on softpipe\nskip gl-softpipe\n",
        "base.txt");
    ASSERT_TRUE(b.ok()) << formatError(b.error());
    ASSERT_EQ(b->entries().size(), 4u);
    EXPECT_EQ(b->entries()[0].citation(),
              "base.txt:3: lavapipe rounds the filtered texel to 8 bits.");
    EXPECT_EQ(b->entries()[1].reason, b->entries()[0].reason);  // the next line shares it
    EXPECT_EQ(b->entries()[2].citation(), "base.txt:7: a race in zink");

    EXPECT_NE(b->knownFailure(row("shading.a", "vk-lavapipe", "glsl", Status::fail)), nullptr);
    EXPECT_EQ(b->knownFailure(row("shading.a", "vk-lavapipe", "fixed-function", Status::fail)),
              nullptr);  // the entry names its path
    EXPECT_NE(b->knownFailure(row("shading.b", "vk-lavapipe", "glsl", Status::fail)), nullptr);
    EXPECT_EQ(b->knownFailure(row("shading.a", "gl-llvmpipe", "glsl", Status::fail)), nullptr);
    EXPECT_NE(b->flake(row("lighting.spot", "gl-zink", "glsl", Status::fail)), nullptr);
    EXPECT_EQ(b->flake(row("x.lighting.spot", "gl-zink", "glsl", Status::fail)), nullptr);
    EXPECT_NE(b->skip(row("any", "gl-softpipe", "glsl", Status::fail)), nullptr);
    EXPECT_EQ(b->skip(row("any", "gl-llvmpipe", "glsl", Status::fail)), nullptr);
}

TEST(BaselineFile, MalformedLinesSayFileLineAndColumn) {
    auto error = [](const std::string& text) {
        Result<Baseline> b = Baseline::parse(text, "b.txt");
        return b.ok() ? std::string("parsed") : formatError(b.error());
    };
    EXPECT_EQ(error("fail a gl-llvmpipe\n"),
              "b.txt:1:1: the entry has no reason: write it in a comment line above");
    EXPECT_EQ(error("# why\nfail a gl-llvmpipe\n\nfail b gl-llvmpipe\n"),
              "b.txt:4:1: the entry has no reason: write it in a comment line above");
    EXPECT_EQ(error("# why\n  pass a gl-llvmpipe\n").substr(0, 32),
              "b.txt:2:3: unknown entry 'pass' ");
    EXPECT_EQ(error("# why\nfail a\n"),
              "b.txt:2:1: a fail entry is 'fail CASE BACKEND [PATH]', not 1 words");
    EXPECT_EQ(error("# why\nskip   a(b\n").substr(0, 39),
              "b.txt:2:8: bad regular expression 'a(b'");
    EXPECT_EQ(error("# why\nflake\n"), "b.txt:2:1: a flake entry needs a regular expression");
    EXPECT_EQ(error("# why\nfail a x\n# again\nfail a x\n"),
              "b.txt:4:6: the same failure is listed on line 2");
}

TEST(BaselineFile, AFileThatCannotBeReadIsAnError) {
    Result<Baseline> b = Baseline::load("/nonexistent/baseline.txt");
    ASSERT_FALSE(b.ok());
    EXPECT_NE(formatError(b.error()).find("/nonexistent/baseline.txt"), std::string::npos);
}

TEST(BaselineFile, AppliedToARow) {
    Result<Baseline> b = Baseline::parse("# known\nfail k x\n# flaky\nflake ^f x\n", "b");
    ASSERT_TRUE(b.ok()) << formatError(b.error());
    CaseResult known = row("k", "x", "cpu", Status::crash);
    EXPECT_FALSE(applyBaseline(*b, known));
    EXPECT_EQ(known.status, Status::expectedFail);
    EXPECT_EQ(known.baseline, "b:2: known");
    CaseResult fixed = row("k", "x", "cpu", Status::pass);
    EXPECT_FALSE(applyBaseline(*b, fixed));
    EXPECT_EQ(fixed.status, Status::unexpectedPass);
    EXPECT_EQ(fixed.baseline, "b:2: known");
    CaseResult flaky = row("f", "x", "cpu", Status::timeout);
    EXPECT_FALSE(applyBaseline(*b, flaky));
    EXPECT_EQ(flaky.status, Status::flake);
    CaseResult other = row("o", "x", "cpu", Status::fail);
    EXPECT_TRUE(applyBaseline(*b, other));  // to be rerun
    EXPECT_EQ(other.status, Status::fail);
    EXPECT_TRUE(other.baseline.empty());
    CaseResult pass = row("o", "x", "cpu", Status::pass);
    EXPECT_FALSE(applyBaseline(*b, pass));
    EXPECT_EQ(pass.status, Status::pass);
}

using BaselineRun = harness_test::RunFixture;

TEST_F(BaselineRun, AKnownFailureDoesNotCountAndShowsAsKnown) {
    writeCase("good.toml", quadCase("fine"));
    writeCase("bad.toml", quadCase("wrong"));
    RunOptions o = options({"provoking"});
    EXPECT_EQ(run(o), 1) << out_.str() << err_.str();  // without the baseline: a failure
    EXPECT_EQ(row(results(), "bad", "provoking")->status, Status::fail);

    writeFile("baseline.txt",
              "# the provoking backend inverts this case's image\nfail bad provoking\n");
    o.baselineFile = (dir_ / "baseline.txt").string();
    EXPECT_EQ(run(o), 0) << out_.str() << err_.str();
    RunReport r = results();
    const CaseResult* bad = row(r, "bad", "provoking");
    ASSERT_NE(bad, nullptr);
    EXPECT_EQ(bad->status, Status::expectedFail);
    EXPECT_EQ(bad->judgement.pixelsOutsideBand, 64u);  // still judged, still shown with its numbers
    EXPECT_EQ(row(r, "good", "provoking")->status, Status::pass);
    std::string citation = o.baselineFile + ":2: the provoking backend inverts this case's image";
    EXPECT_NE(out_.str().find("expected-fail provoking (cpu) bad: 64 of 64 pixels"),
              std::string::npos)
        << out_.str();
    EXPECT_NE(out_.str().find(citation), std::string::npos) << out_.str();
}

TEST_F(BaselineRun, AKnownFailureThatPassesIsAnUnexpectedPass) {
    writeCase("good.toml", quadCase("fine"));
    writeFile("baseline.txt", "# once broken\nfail good provoking\n");
    RunOptions o = options({"provoking"});
    o.baselineFile = (dir_ / "baseline.txt").string();
    EXPECT_EQ(run(o), 1) << out_.str() << err_.str();
    EXPECT_EQ(row(results(), "good", "provoking")->status, Status::unexpectedPass);
}

TEST_F(BaselineRun, ASkipEntrySkipsWithItsReason) {
    writeCase("good.toml", quadCase("fine"));
    writeCase("bad.toml", quadCase("wrong"));
    writeFile("baseline.txt", "# never on this backend\nskip ^bad provoking\n");
    RunOptions o = options({"provoking"});
    o.baselineFile = (dir_ / "baseline.txt").string();
    EXPECT_EQ(run(o), 0) << out_.str() << err_.str();
    RunReport r = results();
    const CaseResult* bad = row(r, "bad", "provoking");
    ASSERT_NE(bad, nullptr);
    EXPECT_EQ(bad->status, Status::skip);
    EXPECT_EQ(bad->reason, "skipped by the baseline");
    EXPECT_TRUE(bad->driverImage.empty());  // not rendered at all
    EXPECT_EQ(row(r, "good", "provoking")->status, Status::pass);
}

TEST_F(BaselineRun, AFailureThatPassesOnTheRerunIsAFlake) {
    writeCase("a.toml", quadCase("flaky"));
    writeCase("b.toml", quadCase("wrong"));
    RunOptions o = options({"provoking"});
    EXPECT_EQ(run(o), 1) << out_.str() << err_.str();  // b fails twice
    RunReport r = results();
    const CaseResult* a = row(r, "a", "provoking");
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(a->status, Status::flake);
    EXPECT_NE(a->reason.find("failed, then passed on a rerun: "), std::string::npos) << a->reason;
    EXPECT_NE(a->reason.find("signal 11"), std::string::npos) << a->reason;
    EXPECT_EQ(row(r, "b", "provoking")->status, Status::fail);
    EXPECT_NE(out_.str().find("rerun pass provoking (cpu) a -> flake"), std::string::npos)
        << out_.str();
    EXPECT_NE(out_.str().find("rerun fail provoking (cpu) b"), std::string::npos) << out_.str();
    // The first failure's images stay; the rerun's have their own names.
    EXPECT_TRUE(fs::exists(dir_ / "out" / "images" / "b" / "provoking-cpu.png"));
    EXPECT_TRUE(fs::exists(dir_ / "out" / "images" / "b" / "provoking-cpu-rerun.png"));
}

TEST_F(BaselineRun, AMalformedBaselineIsBadInput) {
    writeCase("good.toml", quadCase("fine"));
    writeFile("baseline.txt", "# why\nfail good\n");
    RunOptions o = options({"provoking"});
    o.baselineFile = (dir_ / "baseline.txt").string();
    EXPECT_EQ(run(o), 2);
    EXPECT_NE(err_.str().find("baseline.txt:2:1: a fail entry is"), std::string::npos)
        << err_.str();
    EXPECT_FALSE(fs::exists(dir_ / "out" / "results.json"));
}

// Issue 14, finding 14: `--baseline DIR` was read as an empty baseline.
TEST(BaselineFile, AFolderOrADeviceIsNoBaseline) {
    fs::path dir = fs::temp_directory_path();
    for (const std::string& path : {dir.string(), std::string("/dev/null")}) {
        Result<Baseline> b = Baseline::load(path);
        ASSERT_FALSE(b.ok()) << path;
        EXPECT_EQ(formatError(b.error()), path + ": the baseline is not a regular file");
    }
}

TEST_F(BaselineRun, AFolderAsTheBaselineIsBadInput) {
    writeCase("good.toml", quadCase("fine"));
    RunOptions o = options({"provoking"});
    o.baselineFile = (dir_ / "cases").string();
    EXPECT_EQ(run(o), 2);
    EXPECT_NE(err_.str().find("cases: the baseline is not a regular file"), std::string::npos)
        << err_.str();
    EXPECT_FALSE(fs::exists(dir_ / "out" / "results.json"));
}

}  // namespace
}  // namespace shadecheck
