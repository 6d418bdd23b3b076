#include <gtest/gtest.h>

#include "interval.h"

namespace shadecheck {
namespace {

bool holds(const Interval& i, double v) {
    return i.lo <= v && v <= i.hi;
}

TEST(Interval, ArithmeticEnclosesEveryResult) {
    Interval a{1.0, 2.0, 0.0}, b{-3.0, 0.5, 0.0};
    for (double x : {1.0, 1.5, 2.0})
        for (double y : {-3.0, -1.0, 0.5}) {
            EXPECT_TRUE(holds(a + b, x + y));
            EXPECT_TRUE(holds(a - b, x - y));
            EXPECT_TRUE(holds(a * b, x * y));
        }
    Interval q = a / Interval{2.0, 4.0, 0.0};
    EXPECT_DOUBLE_EQ(q.lo, 0.25);
    EXPECT_DOUBLE_EQ(q.hi, 1.0);
}

TEST(Interval, EachOperationAddsItsRoundingAllowance) {
    Interval a = Interval::rounded(1.0, 1e-5);
    EXPECT_DOUBLE_EQ(a.lo, 1.0 - 1e-5);
    Interval s = a + a;  // [2 - 2e-5, 2 + 2e-5], then widened by 1e-5 of its magnitude
    EXPECT_NEAR(s.lo, (2.0 - 2e-5) * (1.0 - 1e-5), 1e-15);
    EXPECT_NEAR(s.hi, (2.0 + 2e-5) * (1.0 + 1e-5), 1e-15);
}

TEST(Interval, AResultBelowFloatsNormalRangeMayBeFlushedToZero) {
    // 1e-20 squared is 1e-40, below float32's smallest normal number 2^-126 (1.2e-38): a
    // float implementation may give 0 (or a denormal), so the band holds 0 as well.
    const Interval tiny = Interval::rounded(1e-20, 1e-5);
    const Interval square = tiny * tiny;
    EXPECT_LE(square.lo, 0.0);
    EXPECT_GE(square.hi, 1e-40 + 0x1p-126);
    // An exact 0 stays exact, as in float arithmetic; so does a normal-range product.
    const Interval zero = Interval(0.0, 0.0, 1e-5) * Interval::rounded(0.5, 1e-5);
    EXPECT_EQ(zero.lo, 0.0);
    EXPECT_EQ(zero.hi, 0.0);
    const Interval normal = Interval::rounded(1e-10, 1e-5) * Interval::rounded(1e-10, 1e-5);
    EXPECT_GT(normal.lo, 0.99e-20);
    EXPECT_LT(normal.hi, 1.01e-20);
}

TEST(Interval, PowFollowsGLsZeroToTheZero) {
    EXPECT_DOUBLE_EQ(pow(Interval(0.0), 0.0).lo, 1.0);
    EXPECT_DOUBLE_EQ(pow(Interval(0.0), 3.0).hi, 0.0);
    Interval p = pow(Interval{0.25, 0.5, 0.0}, 2.0);
    EXPECT_DOUBLE_EQ(p.lo, 0.0625);
    EXPECT_DOUBLE_EQ(p.hi, 0.25);
}

TEST(Interval, ABranchThatMayGoEitherWayTakesBoth) {
    Interval straddling{-0.1, 0.1, 0.0};
    Interval r = selectIfGreater(straddling, 0.0, Interval(5.0), Interval(1.0));
    EXPECT_DOUBLE_EQ(r.lo, 1.0);
    EXPECT_DOUBLE_EQ(r.hi, 5.0);
    EXPECT_DOUBLE_EQ(selectIfGreater(Interval{0.1, 0.2, 0.0}, 0.0, Interval(5.0), Interval(1.0)).lo,
                     5.0);
}

TEST(Interval, DivisionByAnIntervalHoldingZeroIsUnbounded) {
    Interval r = Interval(1.0) / Interval{-1.0, 1.0, 0.0};
    EXPECT_LT(r.lo, -1e300);
    EXPECT_GT(r.hi, 1e300);
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

TEST(Interval, AnUnspecifiedValueContaminatesEvenAProductWithZero) {
    Interval r = Interval::anything() * Interval(0.0);
    EXPECT_FALSE(r.bounded());
    Interval c = clamp(r + Interval(0.5), 0.0, 1.0);
    EXPECT_DOUBLE_EQ(c.lo, 0.0);
    EXPECT_DOUBLE_EQ(c.hi, 1.0);
    EXPECT_FALSE(std::isnan(c.lo) || std::isnan(c.hi));
}

}  // namespace
}  // namespace shadecheck
