// toUnorm8 (image.h) against libm's lround of the clamped value times 255: every value near
// each rounding boundary (k + 1/2) / 255, on both sides, and outside [0, 1].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "image.h"

namespace shadecheck {
namespace {

int lroundUnorm(double c) {
    return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

TEST(ToUnorm8, MatchesLroundAroundEveryHalf) {
    int checked = 0;
    for (int k = 0; k < 255; ++k) {
        const double boundary = (k + 0.5) / 255.0;
        double below = boundary, above = boundary;
        for (int step = 0; step < 64; ++step) {
            for (double c : {below, above}) {
                ASSERT_EQ(toUnorm8(c), lroundUnorm(c)) << "c = " << c;
                ++checked;
            }
            below = std::nextafter(below, 0.0);
            above = std::nextafter(above, 1.0);
        }
        // The two sides of the boundary differ by one step of 255 c.
        EXPECT_EQ(toUnorm8(boundary - 1e-9), k);
        EXPECT_EQ(toUnorm8(boundary + 1e-9), k + 1);
    }
    EXPECT_EQ(checked, 255 * 128);
}

TEST(ToUnorm8, MatchesLroundOnAFineSweep) {
    for (int i = 0; i <= 1 << 20; ++i) {
        const double c = static_cast<double>(i) / (1 << 20);
        ASSERT_EQ(toUnorm8(c), lroundUnorm(c)) << "c = " << c;
    }
}

TEST(ToUnorm8, ClampsAndTakesNanToZero) {
    EXPECT_EQ(toUnorm8(0.0), 0);
    EXPECT_EQ(toUnorm8(-0.0), 0);
    EXPECT_EQ(toUnorm8(-1e300), 0);
    EXPECT_EQ(toUnorm8(1.0), 255);
    EXPECT_EQ(toUnorm8(std::nextafter(1.0, 0.0)), 255);
    EXPECT_EQ(toUnorm8(1e300), 255);
    EXPECT_EQ(toUnorm8(std::numeric_limits<double>::infinity()), 255);
    EXPECT_EQ(toUnorm8(-std::numeric_limits<double>::infinity()), 0);
    EXPECT_EQ(toUnorm8(std::numeric_limits<double>::quiet_NaN()), 0);
    EXPECT_EQ(toUnorm8(std::numeric_limits<double>::denorm_min()), 0);
}

}  // namespace
}  // namespace shadecheck
