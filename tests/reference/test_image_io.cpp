#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "case_loader.h"
#include "image_io.h"

namespace shadecheck {
namespace {

// PNG files made by hand (ISO/IEC 15948), independently of the library that reads them: each
// chunk is its length, type, data and CRC-32; the image data is `scanlines` (each row's filter
// byte, then its bytes) deflated with zlib.
struct Chunk {
    std::string type;
    std::vector<std::uint8_t> data;
};

void putBigEndian32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(static_cast<std::uint8_t>(v >> shift));
}

std::vector<std::uint8_t> pngBytes(std::uint32_t width, std::uint32_t height, int bitDepth,
                                   int colorType, int interlace,
                                   const std::vector<Chunk>& beforeData,
                                   const std::vector<std::uint8_t>& scanlines) {
    std::vector<std::uint8_t> ihdr;
    putBigEndian32(ihdr, width);
    putBigEndian32(ihdr, height);
    ihdr.insert(ihdr.end(),
                {static_cast<std::uint8_t>(bitDepth), static_cast<std::uint8_t>(colorType), 0, 0,
                 static_cast<std::uint8_t>(interlace)});
    uLongf deflatedSize = compressBound(static_cast<uLong>(scanlines.size()));
    std::vector<std::uint8_t> deflated(deflatedSize);
    EXPECT_EQ(compress(deflated.data(), &deflatedSize, scanlines.data(),
                       static_cast<uLong>(scanlines.size())),
              Z_OK);
    deflated.resize(deflatedSize);
    std::vector<Chunk> chunks = {{"IHDR", ihdr}};
    chunks.insert(chunks.end(), beforeData.begin(), beforeData.end());
    chunks.push_back({"IDAT", deflated});
    chunks.push_back({"IEND", {}});
    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    for (const Chunk& c : chunks) {
        putBigEndian32(out, static_cast<std::uint32_t>(c.data.size()));
        const std::size_t typeAt = out.size();
        out.insert(out.end(), c.type.begin(), c.type.end());
        out.insert(out.end(), c.data.begin(), c.data.end());
        putBigEndian32(out, static_cast<std::uint32_t>(crc32(
                                0, out.data() + typeAt, static_cast<uInt>(out.size() - typeAt))));
    }
    return out;
}

class HandMadePng : public ::testing::Test {
  protected:
    void TearDown() override { std::filesystem::remove(path_); }
    Result<Image> read(const std::vector<std::uint8_t>& bytes) {
        std::ofstream(path_, std::ios::binary)
            .write(reinterpret_cast<const char*>(bytes.data()),
                   static_cast<std::streamsize>(bytes.size()));
        return readPng(path_.string(), 16);
    }
    std::filesystem::path path_ =
        std::filesystem::temp_directory_path() / "shadecheck-handmade.png";
};

constexpr int grey = 0, rgb = 2, palette = 3, greyAlpha = 4;

TEST_F(HandMadePng, APaletteOfTwoBitsWithTransparencyExpandsToRgba) {
    // Four pixels of indices 0 1 2 3, packed in one byte; index 1 translucent, index 3 beyond
    // the tRNS entries, so opaque.
    Chunk plte{"PLTE", {10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120}};
    Chunk trns{"tRNS", {255, 128, 0}};
    Result<Image> img = read(pngBytes(4, 1, 2, palette, 0, {plte, trns}, {0, 0b00011011}));
    ASSERT_TRUE(img.ok()) << formatError(img.error());
    EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{10, 20, 30, 255, 40, 50, 60, 128, 70, 80, 90, 0,
                                                    100, 110, 120, 255}));
}

TEST_F(HandMadePng, SixteenBitGreyIsRoundedToTheNearestEightBitValue) {
    // v * 255 / 65535 is k + 0.5 only at v = 257 k + 128.5, never an integer: 128 -> 0.498 -> 0,
    // 129 -> 0.502 -> 1, 32896 = 128 * 257 -> 128, 65535 -> 255.
    std::vector<std::uint8_t> row = {0, 0, 128, 0, 129, 0x80, 0x80, 0xFF, 0xFF};
    Result<Image> img = read(pngBytes(4, 1, 16, grey, 0, {}, row));
    ASSERT_TRUE(img.ok()) << formatError(img.error());
    EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{0, 0, 0, 255, 1, 1, 1, 255, 128, 128, 128, 255,
                                                    255, 255, 255, 255}));
}

TEST_F(HandMadePng, GreyWithAlphaIsReplicatedAndKeepsItsAlpha) {
    Result<Image> img = read(pngBytes(2, 1, 8, greyAlpha, 0, {}, {0, 7, 9, 200, 0}));
    ASSERT_TRUE(img.ok()) << formatError(img.error());
    EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{7, 7, 7, 9, 200, 200, 200, 0}));
}

TEST_F(HandMadePng, AGammaChunkChangesNoValue) {
    // gAMA 1.0 (100000) and sRGB's 1/2.2 would both change 100 if a decoder applied them.
    Chunk linear{"gAMA", {0, 0x01, 0x86, 0xA0}};
    Result<Image> img = read(pngBytes(1, 1, 8, rgb, 0, {linear}, {0, 100, 50, 200}));
    ASSERT_TRUE(img.ok()) << formatError(img.error());
    EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{100, 50, 200, 255}));
}

TEST_F(HandMadePng, AnAdam7InterlacedImageIsDeinterlaced) {
    // 2 x 2: pass 1 holds (0, 0), pass 6 (1, 0) and pass 7 the row y = 1; passes 2 to 5 are
    // empty at this size.
    std::vector<std::uint8_t> passes = {0, 1, 2, 3, 0, 4, 5, 6, 0, 7, 8, 9, 10, 11, 12};
    Result<Image> img = read(pngBytes(2, 2, 8, rgb, 1, {}, passes));
    ASSERT_TRUE(img.ok()) << formatError(img.error());
    EXPECT_EQ(img->rgba, (std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255, 10,
                                                    11, 12, 255}));
}

TEST_F(HandMadePng, ATruncatedOrCorruptedFileIsAnErrorNamingIt) {
    std::vector<std::uint8_t> good = pngBytes(2, 1, 8, rgb, 0, {}, {0, 1, 2, 3, 4, 5, 6});
    ASSERT_TRUE(read(good).ok());
    // Cut inside IDAT: the chunk claims more bytes than the file has left.
    std::vector<std::uint8_t> truncated(good.begin(), good.end() - 20);
    Result<Image> cut = read(truncated);
    ASSERT_FALSE(cut.ok());
    EXPECT_NE(formatError(cut.error()).find(path_.string() + ": a PNG chunk at byte 33 claims"),
              std::string::npos)
        << formatError(cut.error());
    // Cut between chunks, before IEND: libpng finds the end.
    std::vector<std::uint8_t> noEnd(good.begin(), good.end() - 12);
    Result<Image> ended = read(noEnd);
    ASSERT_FALSE(ended.ok());
    EXPECT_NE(formatError(ended.error()).find(path_.string() + ": not a readable PNG"),
              std::string::npos)
        << formatError(ended.error());
    std::vector<std::uint8_t> corrupted = good;
    corrupted[good.size() - 12 - 5] ^= 0x40;  // a byte of IDAT's data: its CRC no longer holds
    EXPECT_FALSE(read(corrupted).ok());
    // Fewer rows of image data than the header's height.
    EXPECT_FALSE(read(pngBytes(2, 3, 8, rgb, 0, {}, {0, 1, 2, 3, 4, 5, 6})).ok());
}

TEST(ImageIo, PngRoundTripKeepsUnassociatedAlpha) {
    // GL takes texels as given: a translucent texel's color must come back unpremultiplied.
    Image img(3, 2);
    for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
        img.rgba[i] = 20;
        img.rgba[i + 1] = static_cast<std::uint8_t>(i);
        img.rgba[i + 2] = 200;
        img.rgba[i + 3] = 102;
    }
    std::string path =
        (std::filesystem::temp_directory_path() / "shadecheck-roundtrip.png").string();
    ASSERT_TRUE(writePng(path, img).ok());
    Result<Image> back = readPng(path, 3);
    ASSERT_TRUE(back.ok()) << formatError(back.error());
    EXPECT_EQ(back->width, 3);
    EXPECT_EQ(back->rgba, img.rgba);
    std::filesystem::remove(path);
}

TEST(ImageIo, APngWiderOrTallerThanTheLimitIsAnErrorNamingTheSizes) {
    Image img(5, 2);
    std::string path = (std::filesystem::temp_directory_path() / "shadecheck-5x2.png").string();
    ASSERT_TRUE(writePng(path, img).ok());
    EXPECT_TRUE(readPng(path, 5).ok());
    Result<Image> wide = readPng(path, 4);
    ASSERT_FALSE(wide.ok());
    EXPECT_EQ(wide.error().message, "the PNG is 5x2: its width and height must be 1 to 4");
    ASSERT_TRUE(writePng(path, Image(2, 5)).ok());
    Result<Image> tall = readPng(path, 4);
    ASSERT_FALSE(tall.ok());
    EXPECT_EQ(tall.error().message, "the PNG is 2x5: its width and height must be 1 to 4");
    std::filesystem::remove(path);
}

TEST(ImageIo, ExrRoundTripKeepsTheChannelNamesAndTheFloats) {
    // Values no 8-bit or half-float file could keep: fractions of an LSB and large ones. The
    // channels are named in OpenEXR's (sorted) order.
    std::vector<float> values = {0.0f, 0.125f, 255.0f, 1.0e-3f, 3.3333333f, 1.0e6f};
    std::string path =
        (std::filesystem::temp_directory_path() / "shadecheck-roundtrip.exr").string();
    ASSERT_TRUE(writeExr(path, 1, 2, {"bandwidth", "error", "excess"}, values).ok());
    Result<FloatImage> back = readExr(path);
    ASSERT_TRUE(back.ok()) << formatError(back.error());
    EXPECT_EQ(back->width, 1);
    EXPECT_EQ(back->height, 2);
    EXPECT_EQ(back->channels, (std::vector<std::string>{"bandwidth", "error", "excess"}));
    EXPECT_EQ(back->values, values);
    std::filesystem::remove(path);
    // A size that does not match the values is an error, and writes nothing.
    Result<void> bad = writeExr(path, 2, 2, {"error"}, values);
    EXPECT_FALSE(bad.ok());
    EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ImageIo, AFileThatCannotBePutInPlaceIsAnErrorAndLeavesNoTemporaryFile) {
    // A folder (not empty) where the file should go: the temporary file is written, and the
    // rename fails.
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "shadecheck-rename-fails";
    std::filesystem::remove_all(dir);
    for (const std::string name : {"out.png", "out.exr"}) {
        std::filesystem::create_directories(dir / name / "inside");
        const std::string path = (dir / name).string();
        Result<void> w = name == "out.png" ? writePng(path, Image(2, 2))
                                           : writeExr(path, 1, 1, {"error"}, {0.5f});
        EXPECT_FALSE(w.ok()) << name;
        EXPECT_FALSE(std::filesystem::exists(path + ".tmp")) << name;
        EXPECT_TRUE(std::filesystem::is_directory(dir / name / "inside")) << name;
    }
    std::filesystem::remove_all(dir);
}

TEST(ImageIo, MissingFileIsAnErrorNamingIt) {
    Result<Image> r = readPng("/nonexistent/shadecheck.png", 4096);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(formatError(r.error()).find("/nonexistent/shadecheck.png"), std::string::npos);
}

TEST(ImageIo, FileTexturesHaveTheirBottomRowFirst) {
    Image img(1, 2);
    img.rgba = {255, 0, 0, 255, 0, 0, 255, 255};  // top red, bottom blue
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "shadecheck-tex";
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(writePng((dir / "t.png").string(), img).ok());
    Case c;
    c.path = (dir / "case.toml").string();
    Object o;
    Texture t;
    t.source = FileImage{"t.png"};
    t.format = TexelFormat::rgb;
    o.texture = t;
    c.objects.push_back(o);
    ASSERT_TRUE(loadTextures(c).ok());
    const TexelImage& texels = c.objects[0].texture->image;
    ASSERT_EQ(texels.texels.size(), 6u);
    EXPECT_EQ(texels.texels[2], 255);  // row 0 (t = 0) is the picture's bottom: blue
    EXPECT_EQ(texels.texels[3], 255);  // row 1 is red
    std::filesystem::remove_all(dir);
}

TEST(ImageIo, LoadCaseParsesAndLoadsTexturesOrSaysWhichFileIsMissing) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "shadecheck-loadcase";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "case.toml") << "[[objects]]\nshape = \"quad\"\n[objects.texture]\n"
                                        "source = \"file\"\npath = \"missing.png\"\n";
    Result<Case> missing = loadCase((dir / "case.toml").string(), "case");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(formatError(missing.error()).find("missing.png"), std::string::npos)
        << formatError(missing.error());
    std::ofstream(dir / "checker.toml")
        << "[[objects]]\nshape = \"quad\"\n[objects.texture]\nwidth = 4\n";
    Result<Case> checker = loadCase((dir / "checker.toml").string(), "checker");
    ASSERT_TRUE(checker.ok()) << formatError(checker.error());
    EXPECT_EQ(checker->objects[0].texture->image.texels.size(), 4u * 8u * 4u);  // 4 x 8 RGBA
    std::filesystem::remove_all(dir);
}

TEST_F(HandMadePng, AChunkLongerThanTheRestOfTheFileIsRefusedBeforeLibpngAllocatesIt) {
    // A tEXt chunk whose length field claims 1.3 GB in a file of a few dozen bytes: libpng
    // allocates a chunk's length before reading it (1.4 GB, fuzz_png_reader's finding).
    std::vector<std::uint8_t> bytes =
        pngBytes(1, 1, 8, rgb, 0, {{"tEXt", {'k', 0, 'v'}}}, {0, 1, 2, 3});
    const std::size_t lengthAt = 8 + 25;  // the signature, then IHDR's 12 + 13 bytes
    ASSERT_EQ(std::string(bytes.begin() + lengthAt + 4, bytes.begin() + lengthAt + 8), "tEXt");
    bytes[lengthAt] = 0x4E;  // 0x4E530016 = 1314062358
    bytes[lengthAt + 1] = 0x53;
    bytes[lengthAt + 2] = 0x00;
    bytes[lengthAt + 3] = 0x16;
    Result<Image> img = read(bytes);
    ASSERT_FALSE(img.ok());
    EXPECT_EQ(img.error().message,
              "a PNG chunk at byte 33 claims 1314062358 bytes, more than the file has left");
}

}  // namespace
}  // namespace shadecheck
