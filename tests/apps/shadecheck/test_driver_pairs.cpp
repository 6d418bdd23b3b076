// Driver against driver: differences both bands allow, by cause, apart from those one band
// does not; first on hand-made bands, then through the real harness.
#include "driver_pairs.h"

#include <gtest/gtest.h>

#include "run_fixture.h"

namespace shadecheck {
namespace {

// One grey channel value per pixel (RGB equal, alpha 255).
Image greys(std::initializer_list<int> values) {
    Image img(static_cast<int>(values.size()), 1);
    int x = 0;
    for (int v : values) {
        for (int ch = 0; ch < 3; ++ch)
            img.rgba[static_cast<std::size_t>(x * 4 + ch)] = static_cast<std::uint8_t>(v);
        img.rgba[static_cast<std::size_t>(x * 4 + 3)] = 255;
        ++x;
    }
    return img;
}

// A band over the same pixels: RGB in [lo, hi], alpha exactly 1, and its widest cause.
struct PixelBand {
    float lo, hi;
    Cause cause;
};
BandImage bandOf(std::initializer_list<PixelBand> pixels) {
    BandImage band(static_cast<int>(pixels.size()), 1);
    std::size_t p = 0;
    for (const PixelBand& b : pixels) {
        for (std::size_t ch = 0; ch < 4; ++ch) {
            band.lo[p * 4 + ch] = ch == 3 ? 1.f : b.lo;
            band.hi[p * 4 + ch] = ch == 3 ? 1.f : b.hi;
            band.nominal[p * 4 + ch] = ch == 3 ? 1.f : 0.5f * (b.lo + b.hi);
        }
        band.widest[p] = b.cause;
        band.coverageAmbiguous[p] = b.cause == Cause::coverage ? 1 : 0;
        ++p;
    }
    return band;
}

TEST(DriverPairs, SeparateWhatBothBandsAllowByCauseFromWhatOneDoesNot) {
    // Pixels: 0 identical; 1 an edge either may draw; 2 the nominal 127.5, rounded either
    // way; 3 b 9 LSB off a narrow band; 4 b's band wider (color) than a's and both inside.
    const BandImage bandA = bandOf({{0.2f, 0.2f, Cause::none},
                                    {0.f, 1.f, Cause::coverage},
                                    {0.5f, 0.5f, Cause::none},
                                    {0.2f, 0.2f, Cause::color},
                                    {0.5f, 0.5f, Cause::none}});
    BandImage bandB = bandA;
    for (std::size_t ch = 0; ch < 3; ++ch) {
        bandB.lo[4 * 4 + ch] = 0.4f;
        bandB.hi[4 * 4 + ch] = 0.6f;
    }
    bandB.widest[4] = Cause::color;
    const JudgedImage a = judgedImage("a path", bandA, greys({51, 0, 127, 51, 128}));
    const JudgedImage b = judgedImage("b path", bandB, greys({51, 255, 128, 60, 110}));
    const DriverDifference d = compareDrivers("c", a, b);
    EXPECT_EQ(d.caseId, "c");
    EXPECT_EQ(d.a, "a path");
    EXPECT_EQ(d.b, "b path");
    EXPECT_EQ(d.pixelsDiffering, 4u);
    EXPECT_EQ(d.stats.maxLsb, 255.0);  // every pixel: the edge is the largest
    ASSERT_EQ(d.withinBands.size(), 3u);
    EXPECT_EQ(d.withinBands[0].cause, Cause::none);
    EXPECT_EQ(d.withinBands[0].pixels, 1u);
    EXPECT_EQ(d.withinBands[0].maxLsb, 1.0);
    EXPECT_EQ(d.withinBands[1].cause, Cause::color);
    EXPECT_EQ(d.withinBands[1].maxLsb, 18.0);
    EXPECT_EQ(d.withinBands[2].cause, Cause::coverage);
    EXPECT_EQ(d.withinBands[2].maxLsb, 255.0);
    // The difference that means something: 9 LSB at pixel 3, where b is outside.
    EXPECT_EQ(d.pixelsOutsideBand, 1u);
    EXPECT_EQ(d.outsideBand.maxLsb, 9.0);
    EXPECT_EQ(d.worstX, 3);
    EXPECT_EQ(d.worstY, 0);
    EXPECT_EQ(d.worstOutside, "b");
    // Seen from b's side, the same pixel is a's partner's fault.
    EXPECT_EQ(compareDrivers("c", b, a).worstOutside, "a");
}

TEST(DriverPairs, BothOutsideAndIdenticalImages) {
    const BandImage band = bandOf({{0.2f, 0.2f, Cause::color}, {0.2f, 0.2f, Cause::color}});
    const JudgedImage a = judgedImage("a", band, greys({51, 80}));
    const JudgedImage b = judgedImage("b", band, greys({51, 90}));
    const DriverDifference d = compareDrivers("c", a, b);
    EXPECT_EQ(d.pixelsDiffering, 1u);
    EXPECT_TRUE(d.withinBands.empty());
    EXPECT_EQ(d.worstOutside, "both");
    EXPECT_EQ(d.worstX, 1);
    const DriverDifference same = compareDrivers("c", a, a);
    EXPECT_EQ(same.pixelsDiffering, 0u);
    EXPECT_EQ(same.pixelsOutsideBand, 0u);
    EXPECT_EQ(same.worstX, -1);  // a pixel outside both bands but drawn alike is no difference
}

}  // namespace

namespace harness_test {
namespace {

class DriverPairsRun : public RunFixture {};

// The reference against a driver that inverts every pixel: every difference is the driver's
// (b) alone; two drivers that draw the reference's image do not differ.
TEST_F(DriverPairsRun, ResultsJsonSaysWhichDriverIsOutside) {
    writeCase("wrong.toml", quadCase("wrong"));
    EXPECT_EQ(run(options({"reference", "provoking"})), 1) << out_.str() << err_.str();
    RunReport r = results();
    ASSERT_EQ(r.driverDifferences.size(), 1u);
    const DriverDifference& d = r.driverDifferences[0];
    EXPECT_EQ(d.a, "reference cpu");
    EXPECT_EQ(d.b, "provoking cpu");
    EXPECT_EQ(d.pixelsDiffering, 64u);
    EXPECT_EQ(d.pixelsOutsideBand, 64u);
    EXPECT_TRUE(d.withinBands.empty());
    EXPECT_EQ(d.worstOutside, "b");
    EXPECT_GT(d.outsideBand.maxLsb, 100.0);
}

// A negative case's band is perturbed on purpose: it cannot judge a pair, so it has none.
TEST_F(DriverPairsRun, ANegativeCaseHasNoPairs) {
    writeCase("negative.toml", "expect = \"fail\"\n" + quadCase("wrong"));
    EXPECT_EQ(run(options({"reference", "provoking"})), 1) << out_.str() << err_.str();
    EXPECT_TRUE(results().driverDifferences.empty());
}

}  // namespace
}  // namespace harness_test
}  // namespace shadecheck
