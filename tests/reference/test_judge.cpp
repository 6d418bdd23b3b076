#include <gtest/gtest.h>

#include <limits>

#include "judge.h"

namespace shadecheck {
namespace {

// A 2x1 band: pixel 0 nominal 100.4 LSB in [99.9, 100.9]; pixel 1 coverage-ambiguous.
BandImage twoPixels() {
    BandImage b(2, 1);
    for (int ch = 0; ch < 4; ++ch) {
        b.nominal[ch] = 100.4f / 255.f;
        b.lo[ch] = 99.9f / 255.f;
        b.hi[ch] = 100.9f / 255.f;
        b.nominal[4 + ch] = 0.f;
        b.lo[4 + ch] = 0.f;
        b.hi[4 + ch] = 1.f;
    }
    b.widest = {Cause::color, Cause::coverage};
    b.coverageAmbiguous = {0, 1};
    return b;
}

Image driverImage(int p0, int p1) {
    Image img(2, 1);
    for (int ch = 0; ch < 4; ++ch) {
        img.rgba[ch] = static_cast<std::uint8_t>(p0);
        img.rgba[4 + ch] = static_cast<std::uint8_t>(p1);
    }
    return img;
}

TEST(Judge, NeighbouringIntegersOfTheBandPass) {
    for (int v : {99, 100, 101}) {
        PixelJudgement j = *judge(twoPixels(), driverImage(v, 200), JudgeMode::band);
        EXPECT_TRUE(j.pass()) << v;
    }
}

TEST(Judge, OneLsbBeyondTheBandFailsWithTheCause) {
    PixelJudgement low = *judge(twoPixels(), driverImage(98, 0), JudgeMode::band);
    EXPECT_EQ(low.pixelsOutsideBand, 1u);
    EXPECT_EQ(low.cause[0], Cause::color);
    EXPECT_EQ(low.worst.x, 0);
    EXPECT_NEAR(low.excessLsb[0], 1.9f, 1e-3);
    PixelJudgement high = *judge(twoPixels(), driverImage(102, 0), JudgeMode::band);
    EXPECT_EQ(high.pixelsOutsideBand, 1u);
}

TEST(Judge, ExactMeansCorrectlyRoundedOutsideAmbiguousPixels) {
    PixelJudgement j = *judge(twoPixels(), driverImage(100, 77), JudgeMode::band);
    EXPECT_TRUE(j.exact);
    EXPECT_NEAR(j.maxErrorLsb, 77.0, 1e-4);
    PixelJudgement off = *judge(twoPixels(), driverImage(101, 0), JudgeMode::band);
    EXPECT_TRUE(off.pass());
    EXPECT_FALSE(off.exact);
}

TEST(Judge, StrictAcceptsOnlyTheRoundedNominalValue) {
    EXPECT_TRUE(judge(twoPixels(), driverImage(100, 0), JudgeMode::strict)->pass());
    PixelJudgement j = *judge(twoPixels(), driverImage(101, 0), JudgeMode::strict);
    EXPECT_EQ(j.pixelsOutsideBand, 1u);
    EXPECT_FALSE(judge(twoPixels(), driverImage(100, 1), JudgeMode::strict)->pass());
}

TEST(Judge, SizeMismatchIsAnError) {
    EXPECT_FALSE(judge(twoPixels(), Image(3, 1), JudgeMode::band).ok());
}

// A NaN in the band would make every comparison false and so pass any driver value: the
// judge gives no verdict, and names the value instead.
TEST(Judge, ANonFiniteBandIsAnErrorNamingThePixel) {
    BandImage band = twoPixels();
    band.lo[4 + 1] = std::numeric_limits<float>::quiet_NaN();
    Result<PixelJudgement> j = judge(band, driverImage(100, 0), JudgeMode::band);
    ASSERT_FALSE(j.ok());
    EXPECT_EQ(j.error().message,
              "the reference is not finite: lo of channel G at pixel (1, 0) is nan");
}

}  // namespace
}  // namespace shadecheck
