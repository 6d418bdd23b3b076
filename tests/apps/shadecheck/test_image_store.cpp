// The run folder's image names: one folder per case id, never outside images/.
#include "image_store.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "image_io.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

TEST(FileName, APortableNameStaysAsItIs) {
    EXPECT_EQ(fileName("lighting.spot_cutoff_30"), "lighting.spot_cutoff_30");
    EXPECT_EQ(fileName("gl-llvmpipe-fixed-function-heatmap"), "gl-llvmpipe-fixed-function-heatmap");
}

TEST(FileName, NamesThatOnceCollidedGetFoldersOfTheirOwn) {
    // "x y", "x+y" and "x_y" all made "x_y" before; each is now its own name.
    std::set<std::string> names = {fileName("x y"), fileName("x+y"), fileName("x_y")};
    EXPECT_EQ(names.size(), 3u);
    EXPECT_EQ(fileName("x_y"), "x_y");
    for (const std::string& n : names) {
        EXPECT_EQ(n.rfind("x_y", 0), 0u) << n;  // still readable
        EXPECT_EQ(n.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789._-"), std::string::npos)
            << n;
    }
    // The same name gives the same file name in every run.
    EXPECT_EQ(fileName("x y"), fileName("x y"));
}

TEST(FileName, NoNameLeavesTheFolderItIsIn) {
    for (const char* hostile : {"..", ".", "...", "", "-rf", "../x", "a/b", ".hidden"}) {
        const std::string n = fileName(hostile);
        EXPECT_FALSE(n.empty()) << hostile;
        EXPECT_NE(n.front(), '.') << hostile;
        EXPECT_NE(n.front(), '-') << hostile;
        EXPECT_EQ(n.find('/'), std::string::npos) << hostile;
    }
}

TEST(ImageStore, ACaseIdOfDotsWritesBelowImages) {
    fs::path dir = fs::temp_directory_path() / "shadecheck-image-store";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ostringstream err;
    ImageStore store(dir.string(), err);
    Image img(2, 2);
    const std::string rel = store.png("..", "reference", img);
    ASSERT_FALSE(rel.empty()) << err.str();
    EXPECT_EQ(rel.rfind("images/", 0), 0u) << rel;
    const fs::path written = fs::weakly_canonical(dir / rel);
    EXPECT_EQ(written.parent_path().parent_path(), fs::weakly_canonical(dir / "images")) << written;
    EXPECT_TRUE(fs::exists(written));
    EXPECT_FALSE(fs::exists(dir / "reference.png"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
