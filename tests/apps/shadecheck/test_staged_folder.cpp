// An output folder whole or untouched (staged_folder.h): replaced as a whole when complete,
// untouched otherwise, never one that is not the tool's, and no temporary folder left over.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "compare.h"
#include "merge.h"
#include "results_json.h"
#include "staged_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

class StagedFolderTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadecheck-staged-" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "out" / "images");
        write("out/results.json", "old");
        write("out/images/old.png", "old image");
    }
    void TearDown() override { fs::remove_all(dir_); }
    void write(const std::string& rel, const std::string& text) {
        std::ofstream(dir_ / rel) << text;
    }
    std::string read(const std::string& rel) {
        std::ifstream in(dir_ / rel);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    // The names in dir_ other than "out", sorted.
    std::vector<std::string> besideOut() {
        std::vector<std::string> names;
        for (const fs::directory_entry& e : fs::directory_iterator(dir_))
            if (e.path().filename() != "out") names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    std::string out() { return (dir_ / "out").string(); }

    fs::path dir_;
    StopActions stop_;
};

TEST_F(StagedFolderTest, CommitReplacesTheFolderAsAWhole) {
    auto f = StagedFolder::create(out(), "results.json", stop_);
    ASSERT_TRUE(f.ok()) << formatError(f.error());
    ASSERT_TRUE((*f)->write([](const std::string& staging) -> Result<void> {
        std::ofstream(fs::path(staging) / "results.json") << "new";
        return {};
    }));
    EXPECT_EQ(read("out/results.json"), "old");  // not before the commit
    ASSERT_TRUE((*f)->commit());
    EXPECT_EQ(read("out/results.json"), "new");
    EXPECT_FALSE(fs::exists(dir_ / "out" / "images" / "old.png"));  // no stale image
    f->reset();
    EXPECT_EQ(besideOut(), std::vector<std::string>{});
}

TEST_F(StagedFolderTest, WithoutACommitTheFolderIsUntouchedAndNothingIsLeft) {
    {
        auto f = StagedFolder::create(out(), "results.json", stop_);
        ASSERT_TRUE(f.ok()) << formatError(f.error());
        EXPECT_EQ(fs::path((*f)->path()).parent_path(), dir_);  // beside it: one rename
        std::ofstream(fs::path((*f)->path()) / "results.json") << "half";
    }
    EXPECT_EQ(read("out/results.json"), "old");
    EXPECT_EQ(read("out/images/old.png"), "old image");
    EXPECT_EQ(besideOut(), std::vector<std::string>{});
}

TEST_F(StagedFolderTest, AFolderThatIsNotTheToolsIsNeverReplaced) {
    fs::create_directories(dir_ / "home");
    write("home/notes.txt", "mine");
    auto f = StagedFolder::create((dir_ / "home").string(), "results.json", stop_);
    ASSERT_FALSE(f.ok());
    EXPECT_NE(formatError(f.error()).find("without results.json"), std::string::npos)
        << formatError(f.error());
    EXPECT_EQ(read("home/notes.txt"), "mine");
    // A run folder is not a comparison's either, nor is a file a folder.
    EXPECT_FALSE(StagedFolder::create(out(), "compare.json", stop_).ok());
    EXPECT_FALSE(StagedFolder::create((dir_ / "home" / "notes.txt").string(), "x", stop_).ok());
    EXPECT_EQ(besideOut(), std::vector<std::string>{"home"});
}

TEST_F(StagedFolderTest, TheTemporaryFoldersOfDeadProcessesAreRemoved) {
    pid_t dead = fork();
    if (dead == 0) _exit(0);
    waitpid(dead, nullptr, 0);
    const std::string stale = stagingName(out(), dead, 1), live = stagingName(out(), getppid(), 2);
    EXPECT_EQ(stagingOwner(out(), stale), dead);
    EXPECT_EQ(stagingOwner(out(), "results.json"), 0);
    fs::create_directories(dir_ / stale / "images");
    fs::create_directories(dir_ / live);
    auto f = StagedFolder::create(out(), "results.json", stop_);
    ASSERT_TRUE(f.ok()) << formatError(f.error());
    EXPECT_FALSE(fs::exists(dir_ / stale));
    EXPECT_TRUE(fs::exists(dir_ / live));  // another command, still writing
}

// compare's --out onto a run folder (no compare.json in it) is refused, the run untouched.
TEST_F(StagedFolderTest, CompareDoesNotReplaceARunFolder) {
    for (const char* run : {"a", "b"}) {
        fs::create_directories(dir_ / run);
        write(std::string(run) + "/results.json", resultsJson(RunReport{}));
    }
    std::ostringstream out, err;
    EXPECT_EQ(compareRuns((dir_ / "a").string(), (dir_ / "b").string(), this->out(), out, err), 2);
    EXPECT_NE(err.str().find("without compare.json"), std::string::npos) << err.str();
    EXPECT_EQ(read("out/results.json"), "old");
    EXPECT_EQ(read("out/images/old.png"), "old image");
}

// merge's --out onto an earlier merge: replaced as a whole, so no image of it stays.
TEST_F(StagedFolderTest, MergeReplacesItsFolderAsAWhole) {
    for (const char* shard : {"s1", "s2"}) {
        fs::create_directories(dir_ / shard);
        write(std::string(shard) + "/results.json", resultsJson(RunReport{}));
    }
    std::ostringstream out, err;
    EXPECT_EQ(mergeRuns({(dir_ / "s1").string(), (dir_ / "s2").string()}, this->out(), out, err), 0)
        << err.str();
    EXPECT_FALSE(fs::exists(dir_ / "out" / "images" / "old.png"));
    EXPECT_TRUE(fs::exists(dir_ / "out" / "junit.xml"));
    EXPECT_EQ(besideOut(), (std::vector<std::string>{"s1", "s2"}));
}

}  // namespace
}  // namespace shadecheck
