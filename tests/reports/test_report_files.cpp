// The files of a folder: which ones each writer leaves, read back, and errors that name
// their file as their location.
#include "report_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sample_report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

class ReportFiles : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("shadecheck-report-files-" + std::to_string(getpid()) + "-" + info->name());
        fs::remove_all(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::set<std::string> files(const fs::path& dir) const {
        std::set<std::string> names;
        for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename());
        return names;
    }
    std::string read(const fs::path& file) const {
        std::ifstream in(file, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    fs::path dir_;
};

TEST_F(ReportFiles, ARunIsWrittenIntoANewFolderAndReadBack) {
    RunReport report = testing::sampleReport();
    report.probes.reset();
    ASSERT_TRUE(writeRunFiles((dir_ / "run").string(), report).ok());
    EXPECT_EQ(files(dir_ / "run"),
              (std::set<std::string>{"index.html", "junit.xml", "results.json"}));
    Result<RunReport> back = readRunFolder((dir_ / "run").string());
    ASSERT_TRUE(back.ok()) << formatError(back.error());
    ASSERT_EQ(back->results.size(), report.results.size());
    for (std::size_t i = 0; i < report.results.size(); ++i)
        EXPECT_EQ(resultKey(back->results[i]), resultKey(report.results[i]));
}

TEST_F(ReportFiles, ARunWithProbesAddsProbeJson) {
    RunReport report = testing::sampleReport();
    report.probes = ProbeRun{};
    ASSERT_TRUE(writeRunFiles(dir_.string(), report).ok());
    EXPECT_EQ(files(dir_),
              (std::set<std::string>{"index.html", "junit.xml", "probe.json", "results.json"}));
}

TEST_F(ReportFiles, AFolderWithoutResultsIsAnErrorAtItsResultsJson) {
    fs::create_directories(dir_);
    Result<RunReport> r = readRunFolder(dir_.string());
    ASSERT_FALSE(r.ok());
    ASSERT_TRUE(r.error().location);
    EXPECT_EQ(r.error().location->file, (dir_ / "results.json").string());
    std::ofstream(dir_ / "results.json") << "{not json";
    r = readRunFolder(dir_.string());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(formatError(r.error()), (dir_ / "results.json").string() + ": not valid JSON");
}

TEST_F(ReportFiles, ProbesAndCompareWriteTheirPages) {
    ASSERT_TRUE(writeProbeFiles((dir_ / "probes").string(), ProbeRun{}).ok());
    EXPECT_EQ(files(dir_ / "probes"), (std::set<std::string>{"probe.html", "probe.json"}));
    ASSERT_TRUE(writeCompareFiles((dir_ / "cmp").string(), Comparison{}, (dir_ / "a").string(),
                                  (dir_ / "b").string())
                    .ok());
    EXPECT_EQ(files(dir_ / "cmp"), (std::set<std::string>{"compare.json", "index.html"}));
    std::string page = read(dir_ / "cmp" / "index.html");
    EXPECT_NE(page.find("href=\"../a/index.html\""), std::string::npos) << page;
    EXPECT_NE(page.find("href=\"../b/index.html\""), std::string::npos) << page;
}

TEST_F(ReportFiles, AFolderThatCannotBeCreatedIsAnErrorThere) {
    fs::create_directories(dir_);
    std::ofstream(dir_ / "file") << "x";
    Result<void> w = writeProbeFiles((dir_ / "file" / "sub").string(), ProbeRun{});
    ASSERT_FALSE(w.ok());
    ASSERT_TRUE(w.error().location);
    EXPECT_EQ(w.error().location->file, (dir_ / "file" / "sub").string());
}

}  // namespace
}  // namespace shadecheck
