#include "atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class AtomicFile : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        folder_ = fs::temp_directory_path() /
                  ("shadecheck-atomic-" + std::to_string(getpid()) + "-" + info->name());
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    static std::string read(const fs::path& path) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream contents;
        contents << in.rdbuf();
        return contents.str();
    }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(folder_)) names.push_back(e.path().filename());
        return names;
    }

    fs::path folder_;
};

TEST_F(AtomicFile, CreatesTheFileAndNothingElse) {
    fs::path path = folder_ / "results.json";
    Result<void> written = writeFileAtomically(path.string(), "{\"schema\": 1}\n");
    ASSERT_TRUE(written.ok()) << written.error().message;
    EXPECT_EQ(read(path), "{\"schema\": 1}\n");
    EXPECT_EQ(entries(), std::vector<std::string>{"results.json"});
}

TEST_F(AtomicFile, ReplacesTheOldContentWhole) {
    fs::path path = folder_ / "index.html";
    ASSERT_TRUE(writeFileAtomically(path.string(), std::string(10000, 'o')).ok());
    ASSERT_TRUE(writeFileAtomically(path.string(), "new").ok());
    EXPECT_EQ(read(path), "new");
    ASSERT_TRUE(writeFileAtomically(path.string(), "").ok());
    EXPECT_EQ(read(path), "");
    EXPECT_EQ(entries(), std::vector<std::string>{"index.html"});
}

TEST_F(AtomicFile, WritesBinaryContentUnchanged) {
    fs::path path = folder_ / "bytes";
    std::string bytes;
    for (int i = 0; i < 512; ++i) bytes += static_cast<char>(i % 256);
    ASSERT_TRUE(writeFileAtomically(path.string(), bytes).ok());
    EXPECT_EQ(read(path), bytes);
}

TEST_F(AtomicFile, AMissingFolderIsAnErrorAndCreatesNothing) {
    fs::path missing = folder_ / "no" / "such" / "folder";
    Result<void> written = writeFileAtomically((missing / "junit.xml").string(), "x");
    ASSERT_FALSE(written.ok());
    ASSERT_TRUE(written.error().location);
    EXPECT_EQ(written.error().location->file, (missing / "junit.xml").string());
    EXPECT_EQ(written.error().message.find("junit.xml"), std::string::npos);  // not twice
    EXPECT_FALSE(fs::exists(folder_ / "no"));
    EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFile, AFailedRenameKeepsTheOldAndLeavesNoTemporaryFile) {
    // A non-empty folder cannot be replaced by a file: the rename fails.
    fs::path path = folder_ / "report";
    fs::create_directories(path / "inside");
    Result<void> written = writeFileAtomically(path.string(), "x");
    ASSERT_FALSE(written.ok());
    EXPECT_TRUE(fs::is_directory(path / "inside"));
    EXPECT_EQ(entries(), std::vector<std::string>{"report"});
}

TEST_F(AtomicFile, ANameWithoutAFileIsAnError) {
    EXPECT_FALSE(writeFileAtomically((folder_.string() + "/"), "x").ok());
    EXPECT_TRUE(entries().empty());
}

TEST_F(AtomicFile, AReaderSeesTheOldContentOrTheNewNeverAMix) {
    // A writer alternates two large contents while a reader reads: with a plain truncate
    // and write, the reader would see an empty or a half-written file.
    fs::path path = folder_ / "results.json";
    const std::size_t size = 1 << 18;
    const std::string a(size, 'a'), b(size, 'b');
    ASSERT_TRUE(writeFileAtomically(path.string(), a).ok());

    std::atomic<bool> done{false};
    std::atomic<int> failures{0};
    std::thread writer([&] {
        for (int i = 0; i < 40; ++i) {
            if (!writeFileAtomically(path.string(), i % 2 ? a : b).ok()) ++failures;
        }
        done = true;
    });
    int reads = 0, torn = 0;
    while (!done || reads == 0) {
        std::string seen = read(path);
        ++reads;
        if (seen != a && seen != b) ++torn;
    }
    writer.join();
    EXPECT_EQ(failures, 0);
    EXPECT_EQ(torn, 0) << "of " << reads << " reads";
    EXPECT_EQ(entries(), std::vector<std::string>{"results.json"});
}

TEST_F(AtomicFile, ConcurrentWritersEachLeaveAWholeFile) {
    fs::path path = folder_ / "index.html";
    std::vector<std::thread> writers;
    std::atomic<int> failures{0};
    for (char c : std::string("wxyz")) {
        writers.emplace_back([&, c] {
            for (int i = 0; i < 10; ++i) {
                if (!writeFileAtomically(path.string(), std::string(4096, c)).ok()) ++failures;
            }
        });
    }
    for (std::thread& t : writers) t.join();
    EXPECT_EQ(failures, 0);
    std::string last = read(path);
    ASSERT_EQ(last.size(), 4096u);
    EXPECT_EQ(last, std::string(4096, last[0]));
    EXPECT_EQ(entries(), std::vector<std::string>{"index.html"});
}

}  // namespace
}  // namespace shadecheck
