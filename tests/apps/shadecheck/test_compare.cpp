// `shadecheck compare`: two real runs of real cases, one against itself and one against a
// run in which a case changed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "compare.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

using harness_test::quadCase;
namespace fs = std::filesystem;

class CompareTest : public harness_test::RunFixture {
  protected:
    int compare(const std::string& a, const std::string& b) {
        out_.str("");
        err_.str("");
        return compareRuns((dir_ / a).string(), (dir_ / b).string(), (dir_ / "cmp").string(), out_,
                           err_);
    }
    nlohmann::json compareJsonFile() {
        std::ifstream in(dir_ / "cmp" / "compare.json");
        return nlohmann::json::parse(in);
    }
};

TEST_F(CompareTest, ARunAgainstItselfShowsNoChanges) {
    writeCase("a.toml", quadCase("fine"));
    writeCase("b.toml", quadCase("wrong"));
    EXPECT_EQ(run(options({"provoking", "reference"}, "run1")), 1) << err_.str();
    EXPECT_EQ(compare("run1", "run1"), 0) << out_.str() << err_.str();
    nlohmann::json j = compareJsonFile();
    for (const char* list : {"regressions", "fixes", "changes", "added", "removed"}) {
        EXPECT_EQ(j["counts"][list], 0) << list;
        EXPECT_TRUE(j[list].empty()) << list;
    }
    EXPECT_EQ(j["counts"]["unchanged"], 4);
    EXPECT_NE(out_.str().find("0 regressions"), std::string::npos) << out_.str();
    std::ifstream html(dir_ / "cmp" / "index.html");
    std::stringstream page;
    page << html.rdbuf();
    EXPECT_NE(page.str().find("No changes"), std::string::npos);
}

TEST_F(CompareTest, AChangedCaseIsARegressionAndTheReverseAFix) {
    writeCase("a.toml", quadCase("fine"));
    writeCase("gone.toml", quadCase("fine"));
    EXPECT_EQ(run(options({"provoking"}, "before")), 0) << out_.str() << err_.str();
    writeCase("a.toml", quadCase("wrong"));  // the driver now gets it wrong
    fs::remove(dir_ / "cases" / "gone.toml");
    writeCase("new.toml", quadCase("fine <&>"));
    EXPECT_EQ(run(options({"provoking"}, "after")), 1);

    EXPECT_EQ(compare("before", "after"), 1) << out_.str() << err_.str();
    nlohmann::json j = compareJsonFile();
    ASSERT_EQ(j["regressions"].size(), 1u) << j.dump(2);
    EXPECT_EQ(j["regressions"][0]["case"], "a");
    EXPECT_EQ(j["regressions"][0]["a"]["status"], "pass");
    EXPECT_EQ(j["regressions"][0]["b"]["status"], "fail");
    EXPECT_EQ(j["regressions"][0]["b"]["pixels_outside_band"], 64);
    ASSERT_EQ(j["added"].size(), 1u);
    EXPECT_EQ(j["added"][0]["case"], "new");
    EXPECT_FALSE(j["added"][0].contains("a"));
    ASSERT_EQ(j["removed"].size(), 1u);
    EXPECT_EQ(j["removed"][0]["case"], "gone");
    EXPECT_NE(out_.str().find("regressions: a provoking cpu: pass -> fail"), std::string::npos)
        << out_.str();

    EXPECT_EQ(compare("after", "before"), 0);  // the other way round: a fix, no regression
    j = compareJsonFile();
    EXPECT_EQ(j["counts"]["fixes"], 1);
    EXPECT_EQ(j["counts"]["regressions"], 0);
}

TEST_F(CompareTest, AFailureWithADifferentErrorIsAChange) {
    RunReport a, b;
    CaseResult r;
    r.caseId = "c";
    r.backend = "x";
    r.status = Status::fail;
    r.reason = "3 of 64 pixels outside the band";
    r.judgement.pixelsOutsideBand = 3;
    a.results.push_back(r);
    r.reason = "<script> 5 of 64 pixels outside the band";
    r.judgement.pixelsOutsideBand = 5;
    b.results.push_back(r);
    Comparison c = compareReports(a, b);
    ASSERT_EQ(c.changes.size(), 1u);
    EXPECT_TRUE(c.regressions.empty());
    EXPECT_EQ(c.changes[0].a.judgement.pixelsOutsideBand, 3u);
    EXPECT_EQ(c.changes[0].b.judgement.pixelsOutsideBand, 5u);
    EXPECT_EQ(compareReports(a, a).changes.size(), 0u);
}

TEST_F(CompareTest, AFolderWithoutResultsIsBadInput) {
    fs::create_directories(dir_ / "empty");
    EXPECT_EQ(compare("empty", "empty"), 2);
    EXPECT_NE(err_.str().find((dir_ / "empty" / "results.json").string() + ": cannot open"),
              std::string::npos)
        << err_.str();
}

// Issue 14, finding 8: `compare A A --out A` replaced A's index.html with the compare page.
TEST_F(CompareTest, AnOutputFolderThatIsAnInputIsRefusedAndNothingIsWritten) {
    writeCase("a.toml", quadCase("fine"));
    EXPECT_EQ(run(options({"reference"}, "run1")), 0) << err_.str();
    auto read = [](const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    const std::string index = read(dir_ / "run1" / "index.html");
    ASSERT_NE(index.find("<html"), std::string::npos);
    for (const fs::path& out : {dir_ / "run1", dir_ / "run1" / ".", dir_ / "run1" / "cmp"}) {
        out_.str("");
        err_.str("");
        EXPECT_EQ(compareRuns((dir_ / "run1").string(), (dir_ / "run1").string(), out.string(),
                              out_, err_),
                  2)
            << out;
        EXPECT_NE(err_.str().find("the output folder is"), std::string::npos) << err_.str();
        EXPECT_EQ(out_.str(), "") << out;
    }
    EXPECT_EQ(read(dir_ / "run1" / "index.html"), index);
    EXPECT_FALSE(fs::exists(dir_ / "run1" / "compare.json"));
    EXPECT_FALSE(fs::exists(dir_ / "run1" / "cmp"));
}

// Issue 14, finding 14: a results.json with a row twice was counted (284 "unchanged" of 279).
TEST_F(CompareTest, ARowTwiceInAResultsFileIsBadInputNamingIt) {
    writeCase("a.toml", quadCase("fine"));
    writeCase("b.toml", quadCase("fine"));
    EXPECT_EQ(run(options({"reference"}, "run1")), 0) << err_.str();
    fs::create_directories(dir_ / "doubled");
    nlohmann::json j;
    {
        std::ifstream in(dir_ / "run1" / "results.json");
        j = nlohmann::json::parse(in);
    }
    ASSERT_EQ(j["results"].size(), 2u);
    j["results"].push_back(j["results"][1]);
    std::ofstream(dir_ / "doubled" / "results.json") << j.dump(2);
    for (auto [a, b] : {std::pair{"doubled", "run1"}, std::pair{"run1", "doubled"}}) {
        EXPECT_EQ(compare(a, b), 2) << out_.str();
        EXPECT_NE(err_.str().find((dir_ / "doubled" / "results.json").string() +
                                  ": the row 'b reference cpu' is in it twice"),
                  std::string::npos)
            << err_.str();
        EXPECT_FALSE(fs::exists(dir_ / "cmp" / "compare.json"));
    }
}

// Issue 14, finding 16: what compare prints quotes case ids from the results.
TEST(CompareOutput, ControlCharactersInRowsArePrintedEscaped) {
    RunReport a, b;
    CaseResult r;
    r.caseId = std::string("x\x1b") + "[2J";
    r.backend = "gl-llvmpipe";
    r.status = Status::pass;
    a.results.push_back(r);
    r.status = Status::fail;
    b.results.push_back(r);
    fs::path dir = fs::temp_directory_path() / "shadecheck-compare-escapes";
    fs::remove_all(dir);
    fs::create_directories(dir / "a");
    fs::create_directories(dir / "b");
    std::ofstream(dir / "a" / "results.json") << resultsJson(a);
    std::ofstream(dir / "b" / "results.json") << resultsJson(b);
    std::ostringstream out, err;
    EXPECT_EQ(
        compareRuns((dir / "a").string(), (dir / "b").string(), (dir / "cmp").string(), out, err),
        1)
        << err.str();
    fs::remove_all(dir);
    EXPECT_EQ(out.str().find('\x1b'), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("regressions: x\\x1b[2J gl-llvmpipe : pass -> fail"),
              std::string::npos)
        << out.str();
}

}  // namespace
}  // namespace shadecheck
