#include <gtest/gtest.h>

#include "shade.h"

namespace shadecheck {
namespace {

TEST(Shade, ExactShadeIsItsOwnBandWithoutASecondaryColor) {
    const Shade s = exactShade({0.25, 0.5, 0.75, 1.0});
    for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(s[k].value, 0.25 * (k + 1));
        EXPECT_EQ(s[k].band.lo, s[k].value);
        EXPECT_EQ(s[k].band.hi, s[k].value);
    }
    for (int k = 4; k < kShadeChannels; ++k) EXPECT_EQ(s[k].value, 0.0);
}

TEST(Shade, ShadeFromLightingTakesTheChannelsInOrderAndABandThatHoldsTheValue) {
    VertexColor<double> n{{0.5, 0.25, 0.125}, 0.75, {0.0625, 0.5, 1.0}};
    VertexColor<Interval> b;
    b.primary = {Interval(0.4, 0.6, 0.0), Interval(0.3, 0.35, 0.0), Interval(0.1, 0.2, 0.0)};
    b.alpha = Interval(0.7, 0.8, 0.0);
    b.secondary = {Interval(0.0, 0.1, 0.0), Interval(0.5, 0.5, 0.0), Interval(0.9, 1.0, 0.0)};
    const Shade s = shadeFrom(n, b);
    const double value[kShadeChannels] = {0.5, 0.25, 0.125, 0.75, 0.0625, 0.5, 1.0};
    const double lo[kShadeChannels] = {0.4, 0.25, 0.1, 0.7, 0.0, 0.5, 0.9};  // 0.3 > 0.25
    const double hi[kShadeChannels] = {0.6, 0.35, 0.2, 0.8, 0.1, 0.5, 1.0};
    for (int k = 0; k < kShadeChannels; ++k) {
        EXPECT_EQ(s[k].value, value[k]) << k;
        EXPECT_EQ(s[k].band.lo, lo[k]) << k;
        EXPECT_EQ(s[k].band.hi, hi[k]) << k;
    }
}

TEST(Shade, InterpolationMovesTheValueAndEachEndOfTheBand) {
    Shade a, b;
    a[0] = {0.0, {0.0, 0.5}};
    b[0] = {1.0, {0.5, 1.0}};
    const Shade m = lerp(a, b, 0.25);
    EXPECT_DOUBLE_EQ(m[0].value, 0.25);
    EXPECT_DOUBLE_EQ(m[0].band.lo, 0.125);
    EXPECT_DOUBLE_EQ(m[0].band.hi, 0.625);  // not interval arithmetic: the ends, mixed
    Shade sum;
    addWeighted(sum, a, 0.75);
    addWeighted(sum, b, 0.25);
    EXPECT_DOUBLE_EQ(sum[0].value, 0.25);
    EXPECT_DOUBLE_EQ(sum[0].band.lo, 0.125);
    EXPECT_DOUBLE_EQ(sum[0].band.hi, 0.625);
}

}  // namespace
}  // namespace shadecheck
