// The run folder's image names: one folder per case id, never outside images/; each distinct
// image encoded once, its other names hard links to it.
#include "image_store.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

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

// A scratch run folder, removed at the end.
struct RunFolder {
    fs::path dir;
    explicit RunFolder(const std::string& name) : dir(fs::temp_directory_path() / name) {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~RunFolder() { fs::remove_all(dir); }
    struct stat info(const std::string& rel) const {
        struct stat s {};
        EXPECT_EQ(::stat((dir / rel).c_str(), &s), 0) << rel;
        return s;
    }
};

// A w x h image whose pixels follow `seed`.
Image pattern(int w, int h, int seed) {
    Image img(w, h);
    for (std::size_t i = 0; i < img.rgba.size(); ++i)
        img.rgba[i] = static_cast<std::uint8_t>(i * 7 + static_cast<std::size_t>(seed) * 31);
    return img;
}

TEST(ImageStore, EqualImagesAreOneFileUnderTwoNames) {
    RunFolder run("shadecheck-image-store-equal");
    std::ostringstream err;
    ImageStore store(run.dir.string(), err);
    const Image img = pattern(5, 3, 1);
    const std::string a = store.png("lighting.a", "gl-llvmpipe-glsl", img);
    const std::string b = store.png("lighting.b", "gl-softpipe-glsl", img);
    ASSERT_FALSE(a.empty()) << err.str();
    ASSERT_FALSE(b.empty()) << err.str();
    EXPECT_EQ(a, "images/lighting.a/gl-llvmpipe-glsl.png");
    EXPECT_EQ(b, "images/lighting.b/gl-softpipe-glsl.png");
    EXPECT_EQ(run.info(a).st_ino, run.info(b).st_ino);
    EXPECT_EQ(run.info(a).st_nlink, 2u);
    for (const std::string& rel : {a, b}) {
        Result<Image> back = readPng((run.dir / rel).string(), 16);
        ASSERT_TRUE(back) << formatError(back.error());
        EXPECT_EQ(back->width, 5);
        EXPECT_EQ(back->height, 3);
        EXPECT_EQ(back->rgba, img.rgba);
    }
    // No temporary file is left beside them.
    std::size_t files = 0;
    for (const auto& e : fs::recursive_directory_iterator(run.dir)) files += e.is_regular_file();
    EXPECT_EQ(files, 2u);
    EXPECT_EQ(err.str(), "");
    EXPECT_FALSE(store.failed());
}

TEST(ImageStore, ADifferentImageIsAFileOfItsOwn) {
    RunFolder run("shadecheck-image-store-different");
    std::ostringstream err;
    ImageStore store(run.dir.string(), err);
    const Image img = pattern(4, 4, 1);
    Image onePixel = img;
    onePixel.rgba[13] ^= 1;
    // The same bytes in another shape are another image.
    Image reshaped = img;
    reshaped.width = 8;
    reshaped.height = 2;
    const std::string a = store.png("c", "a", img);
    const std::string b = store.png("c", "b", onePixel);
    const std::string c = store.png("c", "c", reshaped);
    for (const std::string& rel : {a, b, c}) ASSERT_FALSE(rel.empty()) << err.str();
    EXPECT_NE(run.info(a).st_ino, run.info(b).st_ino);
    EXPECT_NE(run.info(a).st_ino, run.info(c).st_ino);
    EXPECT_EQ(run.info(a).st_nlink, 1u);
    EXPECT_EQ(run.info(b).st_nlink, 1u);
    Result<Image> back = readPng((run.dir / c).string(), 16);
    ASSERT_TRUE(back) << formatError(back.error());
    EXPECT_EQ(back->width, 8);
    EXPECT_EQ(back->rgba, img.rgba);
}

TEST(ImageStore, EqualExrFilesAreOneFileAndTheirChannelsCount) {
    RunFolder run("shadecheck-image-store-exr");
    std::ostringstream err;
    ImageStore store(run.dir.string(), err);
    const std::vector<std::string> channels = {"bandwidth", "error", "excess"};
    const std::vector<float> values = {0.f, 1.5f, 2.f, 3.f, 0.25f, 16.f};
    const std::string a = store.exr("c", "gl-llvmpipe-glsl-error", 2, 1, channels, values);
    const std::string b = store.exr("c", "gl-softpipe-glsl-error", 2, 1, channels, values);
    // The same floats under other channel names, or as another size, are other images.
    const std::string renamed = store.exr("c", "renamed", 2, 1, {"a", "b", "c"}, values);
    const std::string resized = store.exr("c", "resized", 1, 2, channels, values);
    // A PNG is never a link to an EXR, nor the other way round.
    const std::string png = store.png("c", "png", pattern(1, 1, 0));
    for (const std::string& rel : {a, b, renamed, resized, png})
        ASSERT_FALSE(rel.empty()) << err.str();
    EXPECT_EQ(run.info(a).st_ino, run.info(b).st_ino);
    EXPECT_EQ(run.info(a).st_nlink, 2u);
    EXPECT_NE(run.info(a).st_ino, run.info(renamed).st_ino);
    EXPECT_NE(run.info(a).st_ino, run.info(resized).st_ino);
    for (const std::string& rel : {a, b}) {
        Result<FloatImage> back = readExr((run.dir / rel).string());
        ASSERT_TRUE(back) << formatError(back.error());
        EXPECT_EQ(back->channels, channels);
        EXPECT_EQ(back->values, values);
    }
}

TEST(ImageStore, AFirstFileGoneIsWrittenAgainAndLinkedToFromThen) {
    // The link fails (the file it would name again was removed behind the store's back):
    // the image is encoded as without a link, and is the one the next equal image links to.
    RunFolder run("shadecheck-image-store-gone");
    std::ostringstream err;
    ImageStore store(run.dir.string(), err);
    const Image img = pattern(3, 3, 2);
    const std::string a = store.png("c", "a", img);
    ASSERT_TRUE(fs::remove(run.dir / a));
    const std::string b = store.png("c", "b", img);
    ASSERT_EQ(b, "images/c/b.png") << err.str();
    EXPECT_EQ(run.info(b).st_nlink, 1u);
    Result<Image> back = readPng((run.dir / b).string(), 16);
    ASSERT_TRUE(back) << formatError(back.error());
    EXPECT_EQ(back->rgba, img.rgba);
    const std::string c = store.png("c", "c", img);
    EXPECT_EQ(run.info(c).st_ino, run.info(b).st_ino);
    EXPECT_EQ(err.str(), "");
    EXPECT_FALSE(store.failed());
}

TEST(ImageStore, AFileWrittenOverIsNoLongerLinkedTo) {
    RunFolder run("shadecheck-image-store-over");
    std::ostringstream err;
    ImageStore store(run.dir.string(), err);
    const Image first = pattern(2, 2, 1), second = pattern(2, 2, 2);
    const std::string a = store.png("c", "a", first);
    ASSERT_EQ(store.png("c", "a", second), a);  // `a` now holds `second`
    const std::string b = store.png("c", "b", first);
    Result<Image> back = readPng((run.dir / b).string(), 16);
    ASSERT_TRUE(back) << formatError(back.error());
    EXPECT_EQ(back->rgba, first.rgba);
    EXPECT_NE(run.info(a).st_ino, run.info(b).st_ino);
    // The same name and content again: the file stays as it is, and nothing is left beside it.
    const ino_t inode = run.info(b).st_ino;
    const std::string c = store.png("c", "c", first);
    EXPECT_EQ(store.png("c", "c", first), c);
    EXPECT_EQ(run.info(c).st_ino, inode);
    EXPECT_EQ(run.info(c).st_nlink, 2u);
    EXPECT_FALSE(fs::exists(run.dir / (c + ".tmp")));
}

TEST(ImageStore, EqualImagesFromManyThreadsAreEachWhole) {
    RunFolder run("shadecheck-image-store-threads");
    std::ostringstream err;
    ImageStore store(run.dir.string(), err);
    constexpr int kThreads = 8, kImages = 24;
    std::vector<std::vector<std::string>> paths(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < kImages; ++i)
                paths[t].push_back(store.png("case-" + std::to_string(i),
                                             "thread-" + std::to_string(t),
                                             pattern(128, 128, i % 3)));
        });
    for (std::thread& th : threads) th.join();
    EXPECT_EQ(err.str(), "");
    std::set<ino_t> inodes;
    for (int t = 0; t < kThreads; ++t)
        for (int i = 0; i < kImages; ++i) {
            const std::string& rel = paths[t][i];
            Result<Image> back = readPng((run.dir / rel).string(), 128);
            ASSERT_TRUE(back) << rel;
            EXPECT_EQ(back->rgba, pattern(128, 128, i % 3).rgba) << rel;
            inodes.insert(run.info(rel).st_ino);
        }
    // Three distinct images, each written once: a thread that meets a content another is
    // writing waits for that file and links to it.
    EXPECT_EQ(inodes.size(), 3u);
}

}  // namespace
}  // namespace shadecheck
