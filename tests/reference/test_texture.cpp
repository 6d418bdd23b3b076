// Known-answer tests of texturing (GL 2.1 sections 3.8.7-3.8.9 and 3.8.13): every expected
// value is worked out here from the spec's formulas, not taken from texture.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "texture.h"

namespace shadecheck {
namespace {

using Texel = std::array<int, 4>;  // bytes; alpha 255 for RGB

// A texture over the given texel bytes, row 0 first (t = 0), RGB when every alpha is 255.
Texture makeTexture(int width, int height, const std::vector<Texel>& texels,
                    TexelFormat format = TexelFormat::rgb) {
    Texture tex;
    tex.width = width;
    tex.height = height;
    tex.format = format;
    tex.image.width = width;
    tex.image.height = height;
    tex.image.format = format;
    for (const Texel& t : texels)
        for (int ch = 0; ch < (format == TexelFormat::rgb ? 3 : 4); ++ch)
            tex.image.texels.push_back(static_cast<std::uint8_t>(t[ch]));
    return tex;
}

Rgba unit(const Texel& t) {
    return {t[0] / 255.0, t[1] / 255.0, t[2] / 255.0, t[3] / 255.0};
}

// Four distinct texels: (i, j) = (0, 0), (1, 0), (0, 1), (1, 1).
const Texel kT00{10, 20, 30, 255}, kT10{200, 100, 0, 255}, kT01{0, 255, 50, 255},
    kT11{90, 60, 240, 255};

Texture twoByTwo(TextureFilter filter, TextureWrap wrap) {
    Texture tex = makeTexture(2, 2, {kT00, kT10, kT01, kT11});
    tex.minFilter = tex.magFilter = filter;
    tex.wrapS = tex.wrapT = wrap;
    return tex;
}

// Equation 3.26 with the test's own weights.
Rgba blend(double a, double b) {
    const Rgba t00 = unit(kT00), t10 = unit(kT10), t01 = unit(kT01), t11 = unit(kT11);
    Rgba out{};
    for (int ch = 0; ch < 4; ++ch)
        out[ch] = (1 - a) * (1 - b) * t00[ch] + a * (1 - b) * t10[ch] + (1 - a) * b * t01[ch] +
                  a * b * t11[ch];
    return out;
}

::testing::AssertionResult near(const Rgba& actual, const Rgba& expected,
                                double tolerance = 1e-12) {
    for (int ch = 0; ch < 4; ++ch)
        if (!(std::abs(actual[ch] - expected[ch]) <= tolerance))
            return ::testing::AssertionFailure()
                   << "channel " << ch << ": " << actual[ch] << ", expected " << expected[ch];
    return ::testing::AssertionSuccess();
}

bool contains(const TexelBand& band, const Rgba& v, double slack = 1e-12) {
    for (int ch = 0; ch < 4; ++ch)
        if (!(band.lo[ch] - slack <= v[ch] && v[ch] <= band.hi[ch] + slack)) return false;
    return true;
}

double width(const TexelBand& band) {
    double w = 0.0;
    for (int ch = 0; ch < 4; ++ch) w = std::max(w, band.hi[ch] - band.lo[ch]);
    return w;
}

// --- Sampling.

// NEAREST: i = floor(s W). Texel centers are s = (i + 1/2) / 2; s = 0.5 is the boundary
// between columns 0 and 1, and floor(1) = 1 takes column 1.
TEST(SampleTexture, NearestOnTwoByTwo) {
    const Texture tex = twoByTwo(TextureFilter::nearest, TextureWrap::repeat);
    EXPECT_TRUE(near(sampleTexture(tex, 0.25, 0.25, 0.5), unit(kT00)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.75, 0.25, 0.5), unit(kT10)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.25, 0.75, 0.5), unit(kT01)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.75, 0.75, 0.5), unit(kT11)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.25, 0.5), unit(kT10)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.5, 0.5), unit(kT11)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.49, 0.01, 0.5), unit(kT00)));
}

// LINEAR: at a texel center alpha = frac(u - 1/2) = 0, the texel itself; halfway between two
// centers (s = 0.5: u = 1, alpha = 1/2) their mean; at (0.5, 0.5) the mean of all four.
TEST(SampleTexture, LinearOnTwoByTwo) {
    const Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::clampToEdge);
    EXPECT_TRUE(near(sampleTexture(tex, 0.25, 0.25, 0.5), unit(kT00)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.75, 0.75, 0.5), unit(kT11)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.25, 0.5), blend(0.5, 0.0)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.25, 0.5, 0.5), blend(0.0, 0.5)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.5, 0.5), blend(0.5, 0.5)));
    const Rgba mean = {(10 + 200 + 0 + 90) / 4.0 / 255, (20 + 100 + 255 + 60) / 4.0 / 255,
                       (30 + 0 + 50 + 240) / 4.0 / 255, 1.0};
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.5, 0.5), mean));
}

// An 8x8 image magnifying the 2x2 texture (orthographic, s = (x + 1/2) / 8): u = (x + 1/2) / 4,
// so alpha = u - 1/2, clamped to [0, 1] by CLAMP_TO_EDGE.
TEST(SampleTexture, BilinearTableOfAnEightByEightMagnification) {
    const Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::clampToEdge);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            const double s = (x + 0.5) / 8, t = (y + 0.5) / 8;
            const double a = std::clamp((x + 0.5) / 4 - 0.5, 0.0, 1.0);
            const double b = std::clamp((y + 0.5) / 4 - 0.5, 0.0, 1.0);
            EXPECT_TRUE(near(sampleTexture(tex, s, t, 0.25), blend(a, b))) << x << ", " << y;
        }
}

// REPEAT with LINEAR wraps the pair at the edge: s = 0 is u = 0, i0 = -1 -> 1, i1 = 0, alpha 1/2.
TEST(SampleTexture, RepeatBlendsAcrossTheEdge) {
    const Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::repeat);
    EXPECT_TRUE(near(sampleTexture(tex, 0.0, 0.25, 0.5), blend(0.5, 0.0)));
    EXPECT_TRUE(near(sampleTexture(tex, 1.0, 0.25, 0.5), blend(0.5, 0.0)));
}

// Only the fractional part counts: s = 10^4 + 0.25 samples as s = 0.25 (both exact in double).
TEST(SampleTexture, RepeatFarFromZero) {
    for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::linear}) {
        const Texture tex = twoByTwo(filter, TextureWrap::repeat);
        for (double s : {0.25, 0.3, 0.5, 0.71}) {
            const Rgba expected = sampleTexture(tex, s, 0.4, 0.5);
            EXPECT_TRUE(near(sampleTexture(tex, 1e4 + s, 0.4, 0.5), expected, 1e-9)) << s;
            EXPECT_TRUE(near(sampleTexture(tex, -1e4 + s, 0.4, 0.5), expected, 1e-9)) << s;
            EXPECT_TRUE(near(sampleTexture(tex, s, 1e4 + 0.4, 0.5), expected, 1e-9)) << s;
        }
        EXPECT_TRUE(near(sampleTexture(tex, 1e4 + 0.25, 0.25, 0.5), unit(kT00)));
    }
}

// u is fmod(s, period) * width, bit for bit (the sign of a zero too), for REPEAT (period 1)
// and MIRRORED_REPEAT (period 2), at every magnitude up to beyond 2^53.
TEST(TextureTaps, UIsTheRemainderOfWholePeriodsTimesTheWidth) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<double> values = {0.0,          -0.0,          0.5,    -0.5,         1.0,
                                  -1.0,         2.0,           -3.0,   0x1p52 - 0.5, 0x1p52,
                                  0x1p53 + 2.0, -0x1p53 - 1.0, 1e-300, -5e-324};
    for (int i = 0; i < 20000; ++i) values.push_back(unit(rng) * std::pow(10.0, i % 19 - 3));
    for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::mirroredRepeat}) {
        const Texture tex = twoByTwo(TextureFilter::nearest, wrap);
        const double period = wrap == TextureWrap::repeat ? 1.0 : 2.0;
        for (double s : values) {
            const double u = textureTaps(tex, s, 0.5, 0.5).u;
            const double expected = std::fmod(s, period) * 2;
            EXPECT_TRUE(u == expected && std::signbit(u) == std::signbit(expected))
                << "s = " << s << ": u = " << u << ", fmod gives " << expected;
        }
    }
}

// CLAMP_TO_EDGE: far outside [0, 1] the edge texels, never the other side.
TEST(SampleTexture, ClampToEdgeGivesTheEdgeTexels) {
    for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::linear}) {
        const Texture tex = twoByTwo(filter, TextureWrap::clampToEdge);
        EXPECT_TRUE(near(sampleTexture(tex, -3.0, 0.25, 0.5), unit(kT00)));
        EXPECT_TRUE(near(sampleTexture(tex, 7.0, 0.25, 0.5), unit(kT10)));
        EXPECT_TRUE(near(sampleTexture(tex, -3.0, 7.0, 0.5), unit(kT01)));
        EXPECT_TRUE(near(sampleTexture(tex, 7.0, -3.0, 0.5), unit(kT10)));
        EXPECT_TRUE(near(sampleTexture(tex, 1.0, 1.0, 0.5), unit(kT11)));  // s = 1: W - 1
    }
}

// MIRRORED_REPEAT (GL 2.1 section 3.8.7): mirror(f) = frac(f) where floor(f) is even, else
// 1 - frac(f), then clamped to [1/2N, 1 - 1/2N]. On a 4x1 texture, NEAREST:
//   s = 1.1 -> 0.9, u = 3.6 -> 3;  s = 1.3 -> 0.7, u = 2.8 -> 2;  s = -0.1 -> 0.1 -> 0;
//   s = -0.4 -> 0.4, u = 1.6 -> 1; s = 2.3 -> 0.3 -> 1;  s = -1.3 (floor -2) -> 0.7 -> 2.
// LINEAR: s = 1.0625 -> 0.9375, u = 3.75, clamped at 3.5: texel 3; s = 1.25 -> 0.75, u = 3:
// alpha = 1/2 between texels 2 and 3; s = 10001.25 (floor odd) mirrors as 1.25 does.
TEST(SampleTexture, MirroredRepeatAtKnownPoints) {
    const std::vector<Texel> row = {
        {0, 0, 0, 255}, {40, 0, 0, 255}, {80, 0, 0, 255}, {120, 0, 0, 255}};
    Texture tex = makeTexture(4, 1, row);
    tex.wrapS = tex.wrapT = TextureWrap::mirroredRepeat;
    tex.minFilter = tex.magFilter = TextureFilter::nearest;
    const std::vector<std::pair<double, int>> nearest = {{1.1, 3}, {1.3, 2},  {-0.1, 0}, {-0.4, 1},
                                                         {2.3, 1}, {-1.3, 2}, {0.6, 2},  {1.9, 0}};
    for (const auto& [s, i] : nearest)
        EXPECT_TRUE(near(sampleTexture(tex, s, 0.5, 0.5), unit(row[i]))) << s;

    tex.minFilter = tex.magFilter = TextureFilter::linear;
    EXPECT_TRUE(near(sampleTexture(tex, 1.0625, 0.5, 0.5), unit(row[3])));
    EXPECT_TRUE(near(sampleTexture(tex, 1.0, 0.5, 0.5), unit(row[3])));
    EXPECT_TRUE(near(sampleTexture(tex, -0.0625, 0.5, 0.5), unit(row[0])));
    const Rgba half = {100 / 255.0, 0.0, 0.0, 1.0};
    EXPECT_TRUE(near(sampleTexture(tex, 1.25, 0.5, 0.5), half));
    EXPECT_TRUE(near(sampleTexture(tex, 10001.25, 0.5, 0.5), half, 1e-9));
    EXPECT_TRUE(near(sampleTexture(tex, -0.75, 0.5, 0.5), half));  // mirror(-0.75) = 0.75
}

TEST(WrapTexel, IntegerRules) {
    EXPECT_EQ(wrapTexel(TextureWrap::repeat, -1, 4), 3);
    EXPECT_EQ(wrapTexel(TextureWrap::repeat, -8, 4), 0);
    EXPECT_EQ(wrapTexel(TextureWrap::repeat, 9, 4), 1);
    EXPECT_EQ(wrapTexel(TextureWrap::clampToEdge, -5, 4), 0);
    EXPECT_EQ(wrapTexel(TextureWrap::clampToEdge, 5, 4), 3);
    // Mirrored: ... 1 0 | 0 1 2 3 | 3 2 1 0 | 0 1 ...
    const int mirrored[] = {1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
    for (int k = 0; k < 12; ++k)
        EXPECT_EQ(wrapTexel(TextureWrap::mirroredRepeat, k - 2, 4), mirrored[k]);
    EXPECT_EQ(wrapTexel(TextureWrap::repeat, 123456789, 1), 0);
}

// lambda = log2(rho) <= 0 magnifies (c = 0: no mipmap filters here).
TEST(SampleTexture, ScaleFactorChoosesTheFilter) {
    Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::repeat);
    tex.minFilter = TextureFilter::nearest;
    EXPECT_EQ(filterAt(tex, 0.5), TextureFilter::linear);
    EXPECT_EQ(filterAt(tex, 1.0), TextureFilter::linear);
    EXPECT_EQ(filterAt(tex, 1.01), TextureFilter::nearest);
    EXPECT_EQ(filterAt(tex, 0.0), TextureFilter::linear);
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.25, 4.0), unit(kT10)));
    EXPECT_TRUE(near(sampleTexture(tex, 0.5, 0.25, 0.25), blend(0.5, 0.0)));
}

// A sample needs its scale factor exactly where some scale magnifies and another minifies
// with different filters.
TEST(SampleTexture, DependsOnScaleExactlyWhereTheFiltersDiffer) {
    for (TextureFilter min : {TextureFilter::nearest, TextureFilter::linear})
        for (TextureFilter mag : {TextureFilter::nearest, TextureFilter::linear}) {
            Texture tex = twoByTwo(mag, TextureWrap::repeat);
            tex.minFilter = min;
            const bool differs = filterAt(tex, 0.5) != filterAt(tex, 2.0);
            EXPECT_EQ(filterDependsOnScale(tex), differs);
            EXPECT_EQ(differs, min != mag);
        }
}

// --- The band.

TEST(SampleTextureBand, ContainsTheNominalValue) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coord(-3.0, 3.0), error(0.0, 0.05);
    for (TextureWrap wrap :
         {TextureWrap::repeat, TextureWrap::clampToEdge, TextureWrap::mirroredRepeat})
        for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::linear}) {
            const Texture tex = twoByTwo(filter, wrap);
            for (int k = 0; k < 500; ++k) {
                const double s = coord(random), t = coord(random);
                const TexelBand band =
                    sampleTextureBand(tex, s, t, error(random), error(random), 0.5, {8, 0});
                EXPECT_TRUE(contains(band, sampleTexture(tex, s, t, 0.5))) << s << ", " << t;
            }
        }
}

// Any coordinate in the error box, with weights quantized to 8 bits by truncation or by
// rounding (as a fixed-point sampler does: u - 1/2 to 1/256 of a texel), lies in the band.
TEST(SampleTextureBand, HoldsPerturbedAndQuantizedSamples) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> coord(-2.0, 2.0), unitRandom(-1.0, 1.0);
    const double sError = 0.01, tError = 0.02;
    for (TextureWrap wrap : {TextureWrap::repeat, TextureWrap::clampToEdge}) {
        const Texture tex = twoByTwo(TextureFilter::linear, wrap);
        for (int k = 0; k < 2000; ++k) {
            const double s = coord(random), t = coord(random);
            const TexelBand band = sampleTextureBand(tex, s, t, sError, tError, 0.5, {8, 0});
            const double sd = s + sError * unitRandom(random), td = t + tError * unitRandom(random);
            ASSERT_TRUE(contains(band, sampleTexture(tex, sd, td, 0.5)));
            // Quantize x = u - 1/2 to 8 fraction bits, both ways, and blend by hand.
            for (bool roundUp : {false, true}) {
                auto quantize = [&](double coordinate, double& weight) {
                    const double x = coordinate * 2.0 - 0.5;
                    const double xq = (roundUp ? std::ceil(x * 256) : std::floor(x * 256)) / 256;
                    const double i0 = std::floor(xq);
                    weight = xq - i0;
                    return static_cast<std::int64_t>(i0);
                };
                double a = 0.0, b = 0.0;
                const std::int64_t i0 = quantize(sd, a), j0 = quantize(td, b);
                const int ia = wrapTexel(wrap, i0, 2), ib = wrapTexel(wrap, i0 + 1, 2);
                const int ja = wrapTexel(wrap, j0, 2), jb = wrapTexel(wrap, j0 + 1, 2);
                Rgba v{};
                for (int ch = 0; ch < 4; ++ch)
                    v[ch] = (1 - a) * (1 - b) * texelAt(tex.image, ia, ja)[ch] +
                            a * (1 - b) * texelAt(tex.image, ib, ja)[ch] +
                            (1 - a) * b * texelAt(tex.image, ia, jb)[ch] +
                            a * b * texelAt(tex.image, ib, jb)[ch];
                ASSERT_TRUE(contains(band, v)) << s << ", " << t;
            }
        }
    }
}

// The band of the blend over alpha in [a - q, a + q] and beta in [b - q, b + q], each kept
// within [0, 1]: bilinear, so the hull of the four corners.
TexelBand quantizedBlend(double a, double b, double q) {
    TexelBand band;
    bool first = true;
    for (double alpha : {std::max(0.0, a - q), std::min(1.0, a + q)})
        for (double beta : {std::max(0.0, b - q), std::min(1.0, b + q)}) {
            const Rgba v = blend(alpha, beta);
            for (int ch = 0; ch < 4; ++ch) {
                band.lo[ch] = first ? v[ch] : std::min(band.lo[ch], v[ch]);
                band.hi[ch] = first ? v[ch] : std::max(band.hi[ch], v[ch]);
            }
            first = false;
        }
    return band;
}

// Fewer weight bits, a wider band: at alpha = 0.3, beta = 0 (on a breakpoint of t, but with
// no coordinate error) the band is the blend with alpha within 2^-bits of 0.3 and beta in
// [0, 2^-bits].
TEST(SampleTextureBand, WidensAsSubtexelBitsFall) {
    const Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::clampToEdge);
    const double s = (0.5 + 0.3) / 2, t = 0.25;  // u - 1/2 = 0.3, v - 1/2 = 0
    const TexelBand fine = sampleTextureBand(tex, s, t, 0.0, 0.0, 0.5, {8, 0});
    const TexelBand coarse = sampleTextureBand(tex, s, t, 0.0, 0.0, 0.5, {4, 0});
    EXPECT_FALSE(fine.ambiguous);
    EXPECT_FALSE(coarse.ambiguous);
    EXPECT_TRUE(contains(fine, blend(0.3, 0.0)));
    EXPECT_GT(width(coarse), width(fine));
    const TexelBand fineExpected = quantizedBlend(0.3, 0.0, 1.0 / 256);
    const TexelBand coarseExpected = quantizedBlend(0.3, 0.0, 1.0 / 16);
    EXPECT_TRUE(near(fine.lo, fineExpected.lo));
    EXPECT_TRUE(near(fine.hi, fineExpected.hi));
    EXPECT_TRUE(near(coarse.lo, coarseExpected.lo));
    EXPECT_TRUE(near(coarse.hi, coarseExpected.hi));
    for (int ch = 0; ch < 4; ++ch) {
        EXPECT_LE(coarse.lo[ch], fine.lo[ch]);
        EXPECT_GE(coarse.hi[ch], fine.hi[ch]);
    }
}

// NEAREST within the error of a texel boundary (u = 1 +- 0.004 against an error of 0.005
// texels) may take either texel: ambiguous, both in the hull. Far from it, one texel exactly.
TEST(SampleTextureBand, NearestNearABoundaryIsAmbiguous) {
    const Texture tex = twoByTwo(TextureFilter::nearest, TextureWrap::repeat);
    const TexelBand edge = sampleTextureBand(tex, 0.498, 0.25, 0.0025, 0.0, 0.5, {8, 0});
    EXPECT_TRUE(edge.ambiguous);
    EXPECT_TRUE(contains(edge, unit(kT00), 0.0));
    EXPECT_TRUE(contains(edge, unit(kT10), 0.0));
    EXPECT_FALSE(contains(edge, unit(kT01), 0.0));  // row 1 is beyond t's error

    const TexelBand center = sampleTextureBand(tex, 0.25, 0.25, 0.0025, 0.0025, 0.5, {8, 0});
    EXPECT_FALSE(center.ambiguous);
    EXPECT_TRUE(near(center.lo, unit(kT00)));
    EXPECT_TRUE(near(center.hi, unit(kT00)));
}

// LINEAR across a texel-center breakpoint is ambiguous; at a center with no error it is not,
// and the band is the texel give or take the weight quantization toward its neighbours.
TEST(SampleTextureBand, LinearBreakpoints) {
    const Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::repeat);
    EXPECT_TRUE(sampleTextureBand(tex, 0.25, 0.3, 0.01, 0.0, 0.5, {8, 0}).ambiguous);
    const TexelBand center = sampleTextureBand(tex, 0.25, 0.25, 0.0, 0.0, 0.5, {8, 0});
    EXPECT_FALSE(center.ambiguous);
    EXPECT_TRUE(contains(center, unit(kT00), 0.0));
    EXPECT_LE(width(center), 255.0 / 256 / 255 * 2 + 1e-12);
}

// An error box over many texels, or coordinates that are not numbers: the hull of all
// texels, never NaN.
TEST(SampleTextureBand, HugeOrInvalidInputsGiveTheHullOfAllTexels) {
    const Rgba lo = {0.0, 20 / 255.0, 0.0, 1.0}, hi = {200 / 255.0, 1.0, 240 / 255.0, 1.0};
    for (TextureWrap wrap :
         {TextureWrap::repeat, TextureWrap::clampToEdge, TextureWrap::mirroredRepeat})
        for (TextureFilter filter : {TextureFilter::nearest, TextureFilter::linear}) {
            const Texture tex = twoByTwo(filter, wrap);
            const double nan = std::nan("");
            const double inf = std::numeric_limits<double>::infinity();
            for (const TexelBand& band :
                 {sampleTextureBand(tex, 0.3, 0.3, 50.0, 50.0, 0.5, {8, 0}),
                  sampleTextureBand(tex, 0.3, 0.3, 1e300, 1e300, 0.5, {8, 0}),
                  sampleTextureBand(tex, nan, inf, 0.0, 0.0, 0.5, {8, 0}),
                  sampleTextureBand(tex, 0.3, 0.3, inf, nan, 0.5, {8, 0}),
                  sampleTextureBand(tex, 0.3, 0.3, nan, nan, nan, {8, 0})}) {
                EXPECT_TRUE(band.ambiguous);
                EXPECT_TRUE(near(band.lo, lo));
                EXPECT_TRUE(near(band.hi, hi));
            }
            // One axis unknown: every texel along it, the other axis as given.
            const TexelBand row = sampleTextureBand(tex, nan, 0.1, 0.0, 0.0, 0.5, {8, 0});
            EXPECT_TRUE(row.ambiguous);
            EXPECT_TRUE(contains(row, unit(kT00), 0.0));
            EXPECT_TRUE(contains(row, unit(kT10), 0.0));
            if (filter == TextureFilter::nearest) {
                EXPECT_FALSE(contains(row, unit(kT01), 0.0));  // row 0 only: v = 0.2
            }
            for (double s : {1e4 + 0.3, -1e4 - 0.7, 1e300})
                for (double e : {0.0, 1e-3}) {
                    const TexelBand band = sampleTextureBand(tex, s, s, e, e, 0.5, {8, 0});
                    for (int ch = 0; ch < 4; ++ch) {
                        EXPECT_FALSE(std::isnan(band.lo[ch]));
                        EXPECT_LE(band.lo[ch], band.hi[ch]);
                    }
                    EXPECT_TRUE(contains(band, sampleTexture(tex, s, s, 0.5)));
                }
        }
}

// Where min and mag filters differ, a rho within a factor 2 of lambda = 0 may select either
// (implementations may use any f in [max(mu, mv), mu + mv]).
TEST(SampleTextureBand, EitherFilterNearTheSwitchOver) {
    Texture tex = twoByTwo(TextureFilter::linear, TextureWrap::repeat);
    tex.minFilter = TextureFilter::nearest;
    const double s = 0.5, t = 0.25;  // LINEAR: mean of T00, T10; NEAREST: T10
    const TexelBand both = sampleTextureBand(tex, s, t, 0.0, 0.0, 0.75, {8, 0});
    EXPECT_TRUE(both.ambiguous);
    EXPECT_TRUE(contains(both, blend(0.5, 0.0)));
    EXPECT_TRUE(contains(both, unit(kT10)));
    const TexelBand magnified = sampleTextureBand(tex, 0.25, 0.25, 0.0, 0.0, 0.25, {8, 0});
    EXPECT_FALSE(magnified.ambiguous);
    const TexelBand minified = sampleTextureBand(tex, 0.25, 0.25, 0.0, 0.0, 4.0, {8, 0});
    EXPECT_FALSE(minified.ambiguous);
    EXPECT_TRUE(near(minified.lo, unit(kT00)));
    EXPECT_TRUE(near(minified.hi, unit(kT00)));
}

// --- Texture environment, table 3.21.

TEST(TextureEnvironment, ModulateAndReplace) {
    const Rgba f = {0.5, 0.25, 1.0, 0.8}, t = {0.6, 0.4, 0.2, 0.5};
    EXPECT_TRUE(near(textureEnvironment(TextureEnvMode::modulate, TexelFormat::rgba, f, t),
                     {0.3, 0.1, 0.2, 0.4}));
    EXPECT_TRUE(near(textureEnvironment(TextureEnvMode::modulate, TexelFormat::rgb, f, t),
                     {0.3, 0.1, 0.2, 0.8}));
    EXPECT_TRUE(near(textureEnvironment(TextureEnvMode::replace, TexelFormat::rgba, f, t), t));
    EXPECT_TRUE(near(textureEnvironment(TextureEnvMode::replace, TexelFormat::rgb, f, t),
                     {0.6, 0.4, 0.2, 0.8}));
}

TEST(TextureEnvironment, OnBands) {
    TexelBand f, t;
    f.lo = {0.4, 0.5, 0.0, 0.9};
    f.hi = {0.6, 0.5, 0.1, 1.0};
    t.lo = {0.5, 0.2, 1.0, 0.25};
    t.hi = {1.0, 0.4, 1.0, 0.5};
    t.ambiguous = true;
    const TexelBand m = textureEnvironment(TextureEnvMode::modulate, TexelFormat::rgba, f, t);
    EXPECT_TRUE(near(m.lo, {0.2, 0.1, 0.0, 0.225}));
    EXPECT_TRUE(near(m.hi, {0.6, 0.2, 0.1, 0.5}));
    EXPECT_TRUE(m.ambiguous);
    const TexelBand r = textureEnvironment(TextureEnvMode::replace, TexelFormat::rgb, f, t);
    EXPECT_TRUE(near(r.lo, {0.5, 0.2, 1.0, 0.9}));
    EXPECT_TRUE(near(r.hi, {1.0, 0.4, 1.0, 1.0}));
}

// --- Procedural texels (the values and the client memory: test_texels.cpp).

TEST(GenerateTexels, FileSourcesAndEmptySizesGiveNoTexels) {
    Texture tex;
    tex.source = FileImage{"x.png"};
    EXPECT_TRUE(generateTexels(tex).texels.empty());
    tex.source = CheckerImage{};
    tex.width = 0;
    EXPECT_TRUE(generateTexels(tex).texels.empty());
    Texture empty;
    EXPECT_TRUE(near(sampleTexture(empty, 0.5, 0.5, 1.0), {0.0, 0.0, 0.0, 1.0}));
    const TexelBand band = sampleTextureBand(empty, 0.5, 0.5, 0.1, 0.1, 1.0, {8, 0});
    EXPECT_TRUE(near(band.lo, {0.0, 0.0, 0.0, 1.0}));
}

}  // namespace
}  // namespace shadecheck
