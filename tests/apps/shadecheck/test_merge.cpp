// Shards (--fraction N --fraction-start K) and `shadecheck merge`: real runs of real cases.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <map>
#include <set>

#include "merge.h"
#include "results_json.h"
#include "run_fixture.h"

namespace shadecheck {
namespace {

using harness_test::quadCase;
namespace fs = std::filesystem;

class ShardTest : public harness_test::RunFixture {
  protected:
    void SetUp() override {
        RunFixture::SetUp();
        // Seven cases in three folders; one wrong, one that cannot be read.
        for (const char* id : {"a/one", "a/two", "b/three", "b/four", "c", "d/e/five"})
            writeCase(std::string(id) + ".toml", quadCase(id));
        writeCase("b/wrong.toml", quadCase("wrong"));
        writeCase("b/bad.toml", "[image]\nwidth = = 4\n");
    }
    // The files below a run's images/ by their path there, with their inodes.
    static std::map<std::string, ino_t> inodes(const fs::path& run) {
        std::map<std::string, ino_t> files;
        for (const auto& e : fs::recursive_directory_iterator(run / "images")) {
            struct stat info {};
            if (e.is_regular_file() && ::stat(e.path().c_str(), &info) == 0)
                files[e.path().lexically_relative(run).string()] = info.st_ino;
        }
        return files;
    }
    // results.json without the times, which differ from run to run.
    std::string withoutTimes(const std::string& out) {
        RunReport r = results(out);
        for (CaseResult& c : r.results) c.timeMs = 0.0;
        return resultsJson(r);
    }
};

TEST_F(ShardTest, ShardsCoverEveryCaseOnceAndTheirMergeIsTheFullRun) {
    std::vector<std::string> backends = {"provoking", "reference", "no-such-backend"};
    EXPECT_EQ(run(options(backends, "full")), 2);  // the bad case file
    constexpr std::size_t kShards = 3;
    std::vector<std::string> shardDirs;
    std::multiset<std::string> rows;
    std::size_t caseErrors = 0;
    for (std::size_t k = 1; k <= kShards; ++k) {
        std::string out = "shard" + std::to_string(k);
        RunOptions o = options(backends, out);
        o.fraction = kShards;
        o.fractionStart = k;
        run(o);
        RunReport r = results(out);
        EXPECT_FALSE(r.results.empty()) << out;
        for (const CaseResult& c : r.results) rows.insert(resultKey(c));
        caseErrors += r.caseErrors.size();
        shardDirs.push_back((dir_ / out).string());
    }
    RunReport full = results("full");
    ASSERT_EQ(full.results.size(), 21u);  // 7 cases x 3 backends
    std::multiset<std::string> fullRows;
    for (const CaseResult& c : full.results) fullRows.insert(resultKey(c));
    EXPECT_EQ(rows, fullRows);  // every row exactly once
    EXPECT_EQ(caseErrors, 1u);

    // Sorted ids: a.one a.two b.bad b.four b.three b.wrong c d.e.five; shard 2 of 3 has
    // indices 1, 4, 7.
    std::set<std::string> second;
    for (const CaseResult& c : results("shard2").results) second.insert(c.caseId);
    EXPECT_EQ(second, (std::set<std::string>{"a.two", "b.three", "d.e.five"}));

    std::ostringstream out, err;
    EXPECT_EQ(mergeRuns(shardDirs, (dir_ / "merged").string(), out, err), 2) << err.str();
    EXPECT_EQ(withoutTimes("merged"), withoutTimes("full"));
    for (const char* f : {"results.json", "junit.xml", "index.html"})
        EXPECT_TRUE(fs::exists(dir_ / "merged" / f)) << f;
    for (const CaseResult& c : results("merged").results) {
        if (!c.driverImage.empty()) {
            EXPECT_TRUE(fs::exists(dir_ / "merged" / c.driverImage)) << c.driverImage;
        }
    }
    // Every shard's image is in the merged run, a copy; two names of one file in a shard
    // (equal images, image_store.h) are two names of one file there too.
    const std::map<std::string, ino_t> merged = inodes(dir_ / "merged");
    std::size_t linked = 0;
    for (const std::string& shard : shardDirs) {
        std::map<ino_t, std::string> firstName;
        for (const auto& [rel, inode] : inodes(shard)) {
            ASSERT_TRUE(merged.count(rel)) << rel;
            EXPECT_NE(merged.at(rel), inode) << rel;
            auto [first, added] = firstName.try_emplace(inode, rel);
            if (added) continue;
            ++linked;
            EXPECT_EQ(merged.at(rel), merged.at(first->second)) << rel << " " << first->second;
        }
    }
    EXPECT_GT(linked, 0u);
}

TEST_F(ShardTest, ABadFractionIsBadInput) {
    RunOptions o = options({"reference"});
    o.fraction = 2;
    o.fractionStart = 3;
    EXPECT_EQ(run(o), 2);
    EXPECT_NE(err_.str().find("--fraction-start 3 must lie in 1..2"), std::string::npos)
        << err_.str();
}

TEST(Merge, ARowInTwoShardsIsAnError) {
    RunReport a;
    CaseResult r;
    r.caseId = "c";
    r.backend = "x";
    a.results.push_back(r);
    Result<RunReport> m = mergeReports({a, a});
    ASSERT_FALSE(m.ok());
    EXPECT_NE(formatError(m.error()).find("in two shards"), std::string::npos);
}

// Issue 14, finding 9: `merge t1 s2 --out t1` replaced t1's results.json, then failed on
// t1/images with half the images missing.
TEST_F(ShardTest, AnOutputFolderThatIsAShardIsRefusedAndNothingIsWritten) {
    std::vector<std::string> shardDirs;
    for (std::size_t k = 1; k <= 2; ++k) {
        RunOptions o = options({"provoking"}, "shard" + std::to_string(k));
        o.fraction = 2;
        o.fractionStart = k;
        run(o);
        shardDirs.push_back((dir_ / ("shard" + std::to_string(k))).string());
    }
    auto read = [](const fs::path& file) {
        std::ifstream in(file, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    const std::string before = read(dir_ / "shard1" / "results.json");
    ASSERT_FALSE(before.empty());
    for (const fs::path& out : {dir_ / "shard1", dir_ / "shard2" / "merged", dir_}) {
        std::ostringstream text, err;
        EXPECT_EQ(mergeRuns(shardDirs, out.string(), text, err), 2) << out;
        EXPECT_NE(err.str().find(out.string() + ": the "), std::string::npos) << err.str();
        EXPECT_EQ(text.str(), "");
    }
    EXPECT_EQ(read(dir_ / "shard1" / "results.json"), before);
    EXPECT_FALSE(fs::exists(dir_ / "shard2" / "merged"));
}

}  // namespace
}  // namespace shadecheck
