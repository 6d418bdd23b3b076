// toUnorm8Exact against integer arithmetic written here: for dyadic values m / 2^e with
// integer weights, 255 v = 255 sum(m w) / (2^e d) is a ratio of integers that fit 64 bits, and
// its rounding (a tie up) is floor((510 N + D) / (2 D)) with N = sum(m w), D = 2^e d.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "exact_unorm.h"

namespace shadecheck {
namespace {

TEST(ToUnorm8Exact, AgreesWithIntegerArithmeticOnDyadicBlends) {
    std::mt19937_64 random(2024);
    std::uniform_int_distribution<std::uint64_t> weight(0, 1000), denominator(1, 1000);
    std::uniform_int_distribution<int> count(1, 4);
    int ties = 0;
    for (int k = 0; k < 200000; ++k) {
        // Values m / 2^e in [-1/2, 2]: with e = 4 exact ties are frequent, with e = 20 rare.
        const int e = k % 2 == 0 ? 4 : 20;
        std::uniform_int_distribution<std::int64_t> mantissa(-(std::int64_t{1} << (e - 1)),
                                                             std::int64_t{1} << (e + 1));
        std::vector<WeightedValue> terms;
        std::int64_t n = 0;
        const int termCount = count(random);
        for (int t = 0; t < termCount; ++t) {
            const std::int64_t m = mantissa(random);
            const std::uint64_t w = weight(random);
            terms.push_back({std::ldexp(static_cast<double>(m), -e), w});
            n += m * static_cast<std::int64_t>(w);
        }
        const std::uint64_t d = denominator(random);
        const std::int64_t big = static_cast<std::int64_t>(d) << e;
        // Clamp to [0, 1] first: n <= 0 gives 0, n >= big gives 255.
        std::int64_t expected = 0;
        if (n >= big)
            expected = 255;
        else if (n > 0)
            expected = (510 * n + big) / (2 * big);
        if (n > 0 && n < big && (510 * n + big) % (2 * big) == 0) ++ties;
        ASSERT_EQ(toUnorm8Exact(terms, d), expected) << "N = " << n << ", d = " << d;
    }
    EXPECT_GT(ties, 10);  // the draw reached exact ties (33), which round up
}

// A tie moved by the smallest amounts: 0.5 is 127.5 (up, 128); 1e-300 or the smallest
// denormal less is 127, 1e-300 more is 128; the largest double below 0.5 is 127.
TEST(ToUnorm8Exact, DecidesTiesAtAnyDistance) {
    const WeightedValue half{0.5, 1};
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{half}, 1), 128);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{half, {-1e-300, 1}}, 1), 127);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{half, {1e-300, 1}}, 1), 128);
    const double denormal = std::numeric_limits<double>::denorm_min();
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{half, {-denormal, 1}}, 1), 127);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{std::nextafter(0.5, 0.0), 1}}, 1), 127);
}

TEST(ToUnorm8Exact, ClampsAndTakesNonFiniteValuesAsClamped) {
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{1.5, 1}}, 1), 255);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{-0.2, 1}}, 1), 0);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{1e308, 1000}}, 1), 255);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{inf, 1}}, 1), 255);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{-inf, 1}}, 1), 0);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{std::nan(""), 1}}, 1), 0);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{}, 1), 0);
    EXPECT_EQ(toUnorm8Exact(std::vector<WeightedValue>{{1.0, 1}}, 0), 255);  // d = 0 is 1
}

}  // namespace
}  // namespace shadecheck
