#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "case_loader.h"
#include "image_io.h"

namespace shadecheck {
namespace {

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

}  // namespace
}  // namespace shadecheck
