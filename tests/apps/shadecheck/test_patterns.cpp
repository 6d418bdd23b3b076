// The patterns of --filter and of a baseline's flake and skip lines: RE2's syntax, matched in
// time linear in the text. `(a|aa)+$x` never matches, and a backtracking matcher tries every
// way of splitting a run of n letters into a's and aa's (Fibonacci(n) of them) before it gives
// up; on 200 letters that is minutes, which this file's ctest TIMEOUT (30 s) catches.
#include <gtest/gtest.h>

#include "baseline.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

using harness_test::quadCase;
namespace fs = std::filesystem;

const std::string kLongId(200, 'a');
constexpr const char* kExponentialForBacktracking = "(a|aa)+$x";

CaseResult row(const std::string& caseId, const std::string& backend, const std::string& path) {
    CaseResult r;
    r.caseId = caseId;
    r.backend = backend;
    r.path = path;
    r.status = Status::fail;
    return r;
}

TEST(BaselinePattern, ASkipLineThatBacktrackingWouldTakeMinutesOnIsDecidedAtOnce) {
    Result<Baseline> b = Baseline::parse(
        std::string("# never\nskip ") + kExponentialForBacktracking + "\n# aa\nskip ^a{200} p\n",
        "b.txt");
    ASSERT_TRUE(b.ok()) << formatError(b.error());
    const BaselineEntry* skip = b->skip(row(kLongId, "p", "cpu"));
    ASSERT_NE(skip, nullptr);  // not the first entry, which cannot match: the second
    EXPECT_EQ(skip->line, 4);
    EXPECT_EQ(b->skip(row(kLongId + "b", "p", "cpu")), nullptr);
}

TEST(BaselinePattern, SyntaxOnlyABacktrackingMatcherHasIsBadInputAtItsPlace) {
    auto error = [](const std::string& pattern) {
        Result<Baseline> b = Baseline::parse("# why\nflake  " + pattern + "\n", "b.txt");
        return b.ok() ? std::string("parsed") : formatError(b.error());
    };
    // A backreference and a lookahead: ECMAScript has them, RE2 does not.
    EXPECT_EQ(error("(a)\\1"),
              "b.txt:2:8: bad regular expression '(a)\\1': invalid escape sequence: \\1");
    EXPECT_EQ(error("a(?=b)"),
              "b.txt:2:8: bad regular expression 'a(?=b)': invalid perl operator: (?=");
}

using FilterRun = harness_test::RunFixture;

TEST_F(FilterRun, AFilterThatBacktrackingWouldTakeMinutesOnIsDecidedAtOnce) {
    writeCase(kLongId + ".toml", quadCase("fine"));
    RunOptions o = options({"provoking"});
    o.filter = kExponentialForBacktracking;
    EXPECT_EQ(run(o), 0) << out_.str() << err_.str();
    EXPECT_TRUE(results().results.empty());
    EXPECT_NE(out_.str().find("results: none"), std::string::npos) << out_.str();
}

TEST_F(FilterRun, AFilterSelectsTheCasesItFindsInTheirIds) {
    writeCase(kLongId + ".toml", quadCase("fine"));
    writeCase("lighting/spot.toml", quadCase("fine"));
    writeCase("lighting/spotless.toml", quadCase("fine"));
    writeCase("texture/spot.toml", quadCase("fine"));
    auto selected = [&](const std::string& filter) {
        RunOptions o = options({"provoking"});
        o.filter = filter;
        EXPECT_EQ(run(o), 0) << out_.str() << err_.str();
        std::string ids;
        for (const CaseResult& r : results().results) ids += (ids.empty() ? "" : " ") + r.caseId;
        return ids;
    };
    EXPECT_EQ(selected("^a+$"), kLongId);
    EXPECT_EQ(selected("spot"), "lighting.spot lighting.spotless texture.spot");  // searched
    EXPECT_EQ(selected("^lighting\\.spot$"), "lighting.spot");
    EXPECT_EQ(selected("^(lighting|texture)\\.spot$"), "lighting.spot texture.spot");
    EXPECT_EQ(selected("less|^a{200}$"), kLongId + " lighting.spotless");
}

TEST_F(FilterRun, AFilterRe2RejectsIsBadInputWithItsError) {
    writeCase("a.toml", quadCase("fine"));
    RunOptions o = options({"provoking"});
    o.filter = "(a)\\1";
    EXPECT_EQ(run(o), 2);
    EXPECT_EQ(err_.str(), "--filter '(a)\\1': invalid escape sequence: \\1\n");
    EXPECT_FALSE(fs::exists(dir_ / "out" / "results.json"));
}

}  // namespace
}  // namespace shadecheck
