// The band of a filtered sample when the implementation may return it at the texture format's
// precision (FilterPrecision::valueBits, PrecisionProfile::filteredValueBits): the hull widens
// to the representable values k / 255 next to it. Expected values are worked out here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "texture.h"

namespace shadecheck {
namespace {

// A w x h RGBA texture with the given bytes, LINEAR, REPEAT.
Texture texture(int w, int h, const std::vector<std::uint8_t>& bytes) {
    Texture tex;
    tex.width = tex.image.width = w;
    tex.height = tex.image.height = h;
    tex.format = tex.image.format = TexelFormat::rgba;
    tex.image.texels = bytes;
    return tex;
}

// Texel column i of a 2 x 1 texture lies at s = (i + 1/2) / 2; s = 0.5 is midway, alpha 1/2.
// Red 100 and 101: the exact blend is 100.5 / 255, the weights within 2^-8 give
// [100.5 - 1/256, 100.5 + 1/256] / 255, and 8-bit rounding either way gives [100, 101] / 255.
TEST(FilteredValueBand, WidensToTheRepresentableNeighbours) {
    const Texture tex = texture(2, 1, {100, 0, 0, 255, 101, 0, 0, 255});
    const TexelBand exact = sampleTextureBand(tex, 0.5, 0.5, 0.0, 0.0, 0.5, {8, 0});
    EXPECT_NEAR(exact.lo[0] * 255, 100.5 - 1.0 / 256, 1e-9);
    EXPECT_NEAR(exact.hi[0] * 255, 100.5 + 1.0 / 256, 1e-9);
    const TexelBand rounded = sampleTextureBand(tex, 0.5, 0.5, 0.0, 0.0, 0.5, {8, 8});
    EXPECT_DOUBLE_EQ(rounded.lo[0] * 255, 100.0);
    EXPECT_DOUBLE_EQ(rounded.hi[0] * 255, 101.0);
    // Channels that are equal texels (green 0, alpha 255) stay exact.
    EXPECT_EQ(rounded.lo[1], 0.0);
    EXPECT_EQ(rounded.hi[1], 0.0);
    EXPECT_EQ(rounded.lo[3], 1.0);
    EXPECT_EQ(rounded.hi[3], 1.0);
    EXPECT_EQ(rounded.ambiguous, exact.ambiguous);  // no other texels are taken
}

// Four equal texels: any weights give the texel, which is representable, so the band is that
// texel alone (shading.normal_map_constant_linear's map).
TEST(FilteredValueBand, EqualTexelsStayExact) {
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < 16; ++k) bytes.insert(bytes.end(), {128, 128, 230, 255});
    const Texture tex = texture(4, 4, bytes);
    std::mt19937 random(3);
    std::uniform_real_distribution<double> coord(-5.0, 5.0), error(0.0, 0.01);
    for (int k = 0; k < 1000; ++k) {
        const TexelBand band = sampleTextureBand(tex, coord(random), coord(random), error(random),
                                                 error(random), 0.5, {8, 8});
        const double expected[4] = {128, 128, 230, 255};
        for (int ch = 0; ch < 4; ++ch) {
            ASSERT_DOUBLE_EQ(band.lo[ch] * 255, expected[ch]);
            ASSERT_DOUBLE_EQ(band.hi[ch] * 255, expected[ch]);
        }
    }
}

// NEAREST returns a texel, already representable: its band does not move.
TEST(FilteredValueBand, NearestIsUnchanged) {
    Texture tex =
        texture(2, 2, {10, 20, 30, 255, 200, 100, 0, 255, 0, 255, 50, 255, 90, 60, 240, 255});
    tex.minFilter = tex.magFilter = TextureFilter::nearest;
    std::mt19937 random(5);
    std::uniform_real_distribution<double> coord(-2.0, 2.0), error(0.0, 0.3);
    for (int k = 0; k < 1000; ++k) {
        const double s = coord(random), t = coord(random), e = error(random);
        const TexelBand a = sampleTextureBand(tex, s, t, e, e, 0.5, {8, 0});
        const TexelBand b = sampleTextureBand(tex, s, t, e, e, 0.5, {8, 8});
        for (int ch = 0; ch < 4; ++ch) {
            ASSERT_EQ(a.lo[ch], b.lo[ch]);
            ASSERT_EQ(a.hi[ch], b.hi[ch]);
        }
    }
}

// A filter that rounds its result to 8 bits (down, to nearest or up; llvmpipe's AoS path
// rounds) lies inside the band with valueBits 8, and not always inside the band without it;
// the widening is less than one step either side.
TEST(FilteredValueBand, HoldsAFilterThatRoundsToEightBits) {
    std::mt19937 random(17);
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<std::uint8_t> bytes(8 * 8 * 4);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(random));
    const Texture tex = texture(8, 8, bytes);
    std::uniform_real_distribution<double> coord(0.0, 1.0);
    int outsideUnrounded = 0;
    for (int k = 0; k < 5000; ++k) {
        const double s = coord(random), t = coord(random);
        // The exact blend of equation 3.26, by hand.
        const double x = s * 8 - 0.5, y = t * 8 - 0.5;
        const double fx = std::floor(x), fy = std::floor(y), a = x - fx, b = y - fy;
        auto texel = [&](double i, double j, int ch) {
            const int ii = (static_cast<int>(i) + 8) % 8, jj = (static_cast<int>(j) + 8) % 8;
            return bytes[static_cast<std::size_t>((jj * 8 + ii) * 4 + ch)] / 255.0;
        };
        const TexelBand exact = sampleTextureBand(tex, s, t, 0.0, 0.0, 0.5, {8, 0});
        const TexelBand rounded = sampleTextureBand(tex, s, t, 0.0, 0.0, 0.5, {8, 8});
        for (int ch = 0; ch < 4; ++ch) {
            const double v =
                (1 - a) * (1 - b) * texel(fx, fy, ch) + a * (1 - b) * texel(fx + 1, fy, ch) +
                (1 - a) * b * texel(fx, fy + 1, ch) + a * b * texel(fx + 1, fy + 1, ch);
            for (double q : {std::floor(v * 255), std::round(v * 255), std::ceil(v * 255)}) {
                ASSERT_GE(q / 255, rounded.lo[ch] - 1e-12) << s << ", " << t << " channel " << ch;
                ASSERT_LE(q / 255, rounded.hi[ch] + 1e-12) << s << ", " << t << " channel " << ch;
                if (q / 255 < exact.lo[ch] - 1e-12 || q / 255 > exact.hi[ch] + 1e-12)
                    ++outsideUnrounded;
            }
            ASSERT_LT((exact.lo[ch] - rounded.lo[ch]) * 255, 1.0);
            ASSERT_LT((rounded.hi[ch] - exact.hi[ch]) * 255, 1.0);
            ASSERT_GE(exact.lo[ch], rounded.lo[ch]);
            ASSERT_LE(exact.hi[ch], rounded.hi[ch]);
        }
    }
    EXPECT_GT(outsideUnrounded, 1000);
}

}  // namespace
}  // namespace shadecheck
