// bench's arithmetic (bench_stats.h) against answers worked out by hand.
#include "bench_stats.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadecheck {
namespace {

TEST(BenchMedian, TheMiddleValueOrTheMeanOfTheMiddleTwo) {
    EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
    EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
    EXPECT_EQ(median({}), 0.0);
}

TEST(ParetoFront, KeepsThePointsNoOtherIsFasterAndLessWrongThan) {
    // (10, 5) and (20, 1) are on the front; (15, 6) is beaten by (10, 5), (30, 1) by (20, 1)
    // (as wrong, slower), (5, 9) is the fastest and so on it too.
    const std::vector<TimeError> points = {{10, 5}, {15, 6}, {20, 1}, {30, 1}, {5, 9}};
    EXPECT_EQ(paretoFront(points), (std::vector<std::size_t>{4, 0, 2}));
}

TEST(ParetoFront, OfEqualPointsTheFirstAndOfNoneNothing) {
    EXPECT_EQ(paretoFront({{1, 1}, {1, 1}}), (std::vector<std::size_t>{0}));
    EXPECT_TRUE(paretoFront({}).empty());
}

TEST(ConvergenceOrder, IsTheExponentOfAnExactPowerLaw) {
    // error = 300 N^-2 at N = 4 .. 512: slope -2 exactly (to rounding).
    std::vector<double> n, e;
    for (double k = 4; k <= 512; k *= 2) {
        n.push_back(k);
        e.push_back(300.0 / (k * k));
    }
    ASSERT_TRUE(convergenceOrder(n, e));
    EXPECT_NEAR(*convergenceOrder(n, e), -2.0, 1e-12);
    // error = 7 N^0.5: +0.5.
    EXPECT_NEAR(*convergenceOrder({1, 4, 9}, {7, 14, 21}), 0.5, 1e-12);
}

TEST(ConvergenceOrder, LeavesOutZerosAndNeedsTwoSegmentCounts) {
    // The zero error is left out of the logarithm; the other two give -1.
    EXPECT_NEAR(*convergenceOrder({2, 4, 8}, {0.0, 4.0, 2.0}), -1.0, 1e-12);
    EXPECT_FALSE(convergenceOrder({2}, {1.0}));
    EXPECT_FALSE(convergenceOrder({4, 4}, {1.0, 2.0}));
    EXPECT_FALSE(convergenceOrder({2, 4}, {0.0, 1.0}));
}

}  // namespace
}  // namespace shadecheck
