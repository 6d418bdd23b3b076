// compare and merge refuse an output folder that is one of their inputs (issue 14,
// findings 8 and 9): the same folder however it is spelt, or one inside the other.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "output_folder.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

class OutputFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        // A folder for this process alone: ctest -j runs this suite's tests at once, each
        // in a process of its own, and one's cleanup must not meet another's files.
        dir_ =
            fs::temp_directory_path() / ("shadecheck-output-folder-" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "a" / "sub");
        fs::create_directories(dir_ / "b");
        fs::create_directory_symlink(dir_ / "a", dir_ / "link-to-a");
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string p(const std::string& rel) { return (dir_ / rel).string(); }
    bool apart(const std::string& out, const std::vector<std::string>& in) {
        return checkOutputApart(p(out),
                                [&] {
                                    std::vector<std::string> full;
                                    for (const std::string& i : in) full.push_back(p(i));
                                    return full;
                                }())
            .ok();
    }

    fs::path dir_;
};

TEST_F(OutputFolder, ASeparateFolderIsFine) {
    EXPECT_TRUE(apart("cmp", {"a", "b"}));
    EXPECT_TRUE(apart("b", {"a"}));
    EXPECT_TRUE(apart("ab", {"a"}));  // a common prefix of letters is no nesting
    EXPECT_TRUE(apart("a-new", {"a", "a"}));
}

TEST_F(OutputFolder, TheSameFolderHoweverSpeltIsRefused) {
    EXPECT_FALSE(apart("a", {"b", "a"}));
    EXPECT_FALSE(apart("a/", {"a"}));
    EXPECT_FALSE(apart("a/sub/..", {"a"}));
    EXPECT_FALSE(apart("link-to-a", {"a"}));
    EXPECT_FALSE(apart("b", {"b/."}));
}

TEST_F(OutputFolder, OneInsideTheOtherIsRefused) {
    EXPECT_FALSE(apart("a/sub", {"a"}));
    EXPECT_FALSE(apart("a/new/deeper", {"b", "a"}));  // not there yet
    EXPECT_FALSE(apart("link-to-a/new", {"a"}));
    EXPECT_FALSE(apart("", {"a"}));  // dir_ itself holds a
}

TEST_F(OutputFolder, TheErrorNamesTheOutputAndTheInput) {
    Result<void> r = checkOutputApart(p("a"), {p("b"), p("a")});
    ASSERT_FALSE(r.ok());
    std::string text = formatError(r.error());
    EXPECT_EQ(text.rfind(p("a") + ": ", 0), 0u) << text;
    EXPECT_NE(text.find("is the input folder " + p("a")), std::string::npos) << text;
    EXPECT_NE(text.find("nothing was written"), std::string::npos) << text;
}

}  // namespace
}  // namespace shadecheck
