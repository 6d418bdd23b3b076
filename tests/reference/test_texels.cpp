// The texel array (texels.h): the procedural texels (checker, gradient) with the suite's one
// rounding rule (docs/cases.md), each channel the exact rational value rounded to the nearest
// byte of 255 v, a tie up (the expected bytes worked out by hand here, with the exact value of
// each double); a texel's value; the rows as a client passes them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>

#include "texels.h"

namespace shadecheck {
namespace {

// Texel i of a 5-wide, 2-square checker: floor(2 i / 5) = 0, 0, 0, 1, 1.
TEST(GenerateTexels, Checker) {
    Texture tex;
    tex.width = 5;
    tex.height = 4;
    tex.format = TexelFormat::rgb;
    tex.source = CheckerImage{2, 2, {0.0, 0.25, 0.5, 1.0}, {1.0, 0.75, 0.0, 0.5}};
    const TexelImage image = generateTexels(tex);
    ASSERT_EQ(image.width, 5);
    ASSERT_EQ(image.height, 4);
    ASSERT_EQ(image.format, TexelFormat::rgb);
    ASSERT_EQ(image.texels.size(), 5u * 4u * 3u);
    // 255 * 0.25 = 63.75 -> 64; 255 * 0.5 = 127.5, a tie, up -> 128; 255 * 0.75 = 191.25 -> 191.
    const std::array<std::uint8_t, 3> c0 = {0, 64, 128};
    const std::array<std::uint8_t, 3> c1 = {255, 191, 0};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 5; ++i) {
            const bool even = ((i >= 3 ? 1 : 0) + (j >= 2 ? 1 : 0)) % 2 == 0;
            const auto& c = even ? c0 : c1;
            for (int ch = 0; ch < 3; ++ch)
                EXPECT_EQ(image.texels[(j * 5 + i) * 3 + ch], c[ch]) << i << ", " << j;
        }

    tex.format = TexelFormat::rgba;
    const TexelImage rgba = generateTexels(tex);
    ASSERT_EQ(rgba.texels.size(), 5u * 4u * 4u);
    EXPECT_EQ(rgba.texels[3], 255);                    // texel (0, 0): color0's alpha 1
    EXPECT_EQ(rgba.texels[(0 * 5 + 3) * 4 + 3], 128);  // texel (3, 0): color1's 0.5, a tie
}

// Gradient: x = i / (w - 1), y = j / (h - 1), the corners blended bilinearly, exactly.
TEST(GenerateTexels, Gradient) {
    Texture tex;
    tex.width = 3;
    tex.height = 2;
    tex.format = TexelFormat::rgba;
    GradientImage g;
    g.bottomLeft = {0.0, 0.0, 0.0, 1.0};
    g.bottomRight = {1.0, 0.0, 0.0, 1.0};
    g.topLeft = {0.0, 1.0, 0.0, 1.0};
    g.topRight = {1.0, 1.0, 0.6, 0.2};
    tex.source = g;
    const TexelImage image = generateTexels(tex);
    ASSERT_EQ(image.texels.size(), 3u * 2u * 4u);
    auto at = [&](int i, int j, int ch) { return image.texels[(j * 3 + i) * 4 + ch]; };
    EXPECT_EQ(at(0, 0, 0), 0);
    EXPECT_EQ(at(1, 0, 0), 128);  // 255 / 2 = 127.5, a tie: up
    EXPECT_EQ(at(2, 0, 0), 255);
    EXPECT_EQ(at(0, 1, 1), 255);
    // The double 0.6 is 0.59999999999999997780 (below 3/5), so 255 * 0.6 / 2 lies 2.8e-15 below
    // the tie 76.5: 76. A double evaluation of the blend rounds it to 76.5 and then to 77.
    EXPECT_EQ(at(1, 1, 2), 76);
    // 0.2 is 0.20000000000000001110: (1 + 0.2) / 2 * 255 = 153 + 1.4e-15 -> 153.
    EXPECT_EQ(at(1, 1, 3), 153);
    EXPECT_EQ(at(2, 1, 3), 51);  // 255 * 0.2 = 51 + 2.8e-15

    // A size of 1 uses weight 0: the bottom-left corner.
    tex.width = 1;
    tex.height = 1;
    tex.format = TexelFormat::rgb;
    const TexelImage single = generateTexels(tex);
    ASSERT_EQ(single.texels.size(), 3u);
    EXPECT_EQ(single.texels[0], 0);
}

// Thirds: a 4-wide gradient from 0 to 1 is 255 i / 3 = 0, 85, 170, 255, exact integers that a
// double evaluation of i / 3 (not a dyadic number) only approximates.
TEST(GenerateTexels, GradientWeightsAreExactFractions) {
    Texture tex;
    tex.width = 4;
    tex.height = 7;
    tex.format = TexelFormat::rgb;
    GradientImage g;
    g.bottomLeft = g.topLeft = {0.0, 0.0, 0.0, 1.0};
    g.bottomRight = g.topRight = {1.0, 1.0, 1.0, 1.0};
    tex.source = g;
    const TexelImage image = generateTexels(tex);
    ASSERT_EQ(image.texels.size(), 4u * 7u * 3u);
    const int expected[4] = {0, 85, 170, 255};
    for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 4; ++i)
            for (int ch = 0; ch < 3; ++ch)
                EXPECT_EQ(image.texels[(j * 4 + i) * 3 + ch], expected[i]) << i << ", " << j;
}

// Four equal corners give that corner in every texel: no blend noise. 0.5 is exactly the tie
// 127.5 (up: 128); the double 0.9 is 0.90000000000000002220, above the tie 229.5: 230.
TEST(GenerateTexels, EqualCornersGiveOneTexel) {
    Texture tex;
    tex.width = 8;
    tex.height = 8;
    tex.format = TexelFormat::rgba;
    GradientImage g;
    g.bottomLeft = g.bottomRight = g.topLeft = g.topRight = {0.5, 0.5, 0.9, 1.0};
    tex.source = g;
    const TexelImage image = generateTexels(tex);
    ASSERT_EQ(image.texels.size(), 8u * 8u * 4u);
    for (std::size_t k = 0; k < 64; ++k) {
        EXPECT_EQ(image.texels[4 * k + 0], 128) << k;
        EXPECT_EQ(image.texels[4 * k + 1], 128) << k;
        EXPECT_EQ(image.texels[4 * k + 2], 230) << k;
        EXPECT_EQ(image.texels[4 * k + 3], 255) << k;
    }
}

// Colors outside [0, 1] are clamped after the blend: a corner of 2 and one of -1 give
// (2 + (-1)) / 2 = 0.5 midway, and the corners themselves 255 and 0.
TEST(GenerateTexels, TheBlendIsClampedNotTheCorners) {
    Texture tex;
    tex.width = 3;
    tex.height = 1;
    tex.format = TexelFormat::rgb;
    GradientImage g;
    g.bottomLeft = g.topLeft = {2.0, 2.0, 2.0, 1.0};
    g.bottomRight = g.topRight = {-1.0, -1.0, -1.0, 1.0};
    tex.source = g;
    const TexelImage image = generateTexels(tex);
    ASSERT_EQ(image.texels.size(), 9u);
    EXPECT_EQ(image.texels[0], 255);
    EXPECT_EQ(image.texels[3], 128);  // 0.5 * 255 = 127.5, up
    EXPECT_EQ(image.texels[6], 0);
}

// --- A texel's value and the client memory (GL 2.1 section 3.6.4).

// 2x2 RGB: row 0 (10, 20, 30) (200, 100, 0), row 1 (0, 255, 50) (90, 60, 240).
const TexelImage kRgb{2, 2, TexelFormat::rgb, {10, 20, 30, 200, 100, 0, 0, 255, 50, 90, 60, 240}};

TEST(TexelAt, ByteOver255WithTheAlphaOfAnRgbTextureOne) {
    const Rgba t = texelAt(kRgb, 1, 1);
    EXPECT_DOUBLE_EQ(t[0], 90.0 / 255);
    EXPECT_DOUBLE_EQ(t[1], 60.0 / 255);
    EXPECT_DOUBLE_EQ(t[2], 240.0 / 255);
    EXPECT_DOUBLE_EQ(t[3], 1.0);
    EXPECT_EQ(texelAt(kRgb, 2, 0), (Rgba{0.0, 0.0, 0.0, 1.0}));  // outside
    TexelImage short_ = kRgb;
    short_.texels.pop_back();  // texels that do not fill the size
    EXPECT_FALSE(isUsable(short_));
    EXPECT_EQ(texelAt(short_, 0, 0), (Rgba{0.0, 0.0, 0.0, 1.0}));
    EXPECT_TRUE(isUsable(kRgb));
}

TEST(TexelAt, EveryByteIsExactlyItsQuotientBy255) {
    // One RGBA texel per byte value in its red channel, the divisor kept from the compiler.
    TexelImage all{256, 1, TexelFormat::rgba, std::vector<std::uint8_t>(256 * 4, 0)};
    for (int k = 0; k < 256; ++k)
        all.texels[static_cast<std::size_t>(k) * 4] = static_cast<std::uint8_t>(k);
    volatile double divisor = 255.0;
    for (int k = 0; k < 256; ++k) EXPECT_EQ(texelAt(all, k, 0)[0], k / divisor) << k;
}

TEST(PaddedRows, RowsStartAtMultiplesOfTheAlignment) {
    const std::vector<std::uint8_t> four = paddedRows(kRgb, 4);
    ASSERT_EQ(four.size(), 16u);  // 6 bytes of texels + 2 of padding, two rows
    EXPECT_EQ(paddedRowBytes(kRgb, 4), 8u);
    const std::vector<std::uint8_t> row0 = {10, 20, 30, 200, 100, 0};
    const std::vector<std::uint8_t> row1 = {0, 255, 50, 90, 60, 240};
    EXPECT_TRUE(std::equal(row0.begin(), row0.end(), four.begin()));
    EXPECT_TRUE(std::equal(row1.begin(), row1.end(), four.begin() + 8));
    EXPECT_EQ(four[6], 0xA5);  // the padding shows if read as texels

    const std::vector<std::uint8_t> one = paddedRows(kRgb, 1);
    ASSERT_EQ(one.size(), 12u);
    EXPECT_EQ(paddedRowBytes(kRgb, 1), 6u);
    EXPECT_TRUE(std::equal(row1.begin(), row1.end(), one.begin() + 6));

    EXPECT_EQ(paddedRowBytes(kRgb, 2), 6u);
    EXPECT_EQ(paddedRowBytes(kRgb, 8), 8u);
    const TexelImage wide{3, 1, TexelFormat::rgba, std::vector<std::uint8_t>(12, 7)};
    EXPECT_EQ(paddedRowBytes(wide, 8), 16u);  // 12 -> 16
    EXPECT_EQ(paddedRowBytes(wide, 4), 12u);
    EXPECT_EQ(paddedRows(wide, 8).size(), 16u);
}

}  // namespace
}  // namespace shadecheck
