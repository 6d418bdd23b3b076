#include "exact_unorm.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace shadecheck {
namespace {

// Every finite double is m 2^e with an integer m < 2^53 and e >= -1126 (frexp's exponent is at
// least -1073), so m 2^(e + kOffset) is an integer for all of them.
constexpr int kOffset = 1126;

// An unsigned integer wide enough for 510 sum_k w_k |x_k| 2^kOffset: a 53-bit mantissa, an
// exponent up to 971 + kOffset, 510 w below 2^49, a few terms: under 2^2210.
class WideUnsigned {
  public:
    // Adds a b 2^shift (shift >= 0), one 32-bit partial product at a time.
    void addProduct(std::uint64_t a, std::uint64_t b, int shift) {
        const std::uint64_t a0 = a & 0xffffffffu, a1 = a >> 32;
        const std::uint64_t b0 = b & 0xffffffffu, b1 = b >> 32;
        addShifted(a0 * b0, shift);
        addShifted(a0 * b1, shift + 32);
        addShifted(a1 * b0, shift + 32);
        addShifted(a1 * b1, shift + 64);
    }

    friend bool operator<(const WideUnsigned& x, const WideUnsigned& y) {
        for (std::size_t i = kLimbs; i-- > 0;)
            if (x.limbs_[i] != y.limbs_[i]) return x.limbs_[i] < y.limbs_[i];
        return false;
    }

  private:
    static constexpr std::size_t kLimbs = 36;  // 2304 bits

    void addShifted(std::uint64_t v, int shift) {
        const auto limb = static_cast<std::size_t>(shift / 64);
        const int bit = shift % 64;
        addAt(limb, v << bit);
        if (bit > 0) addAt(limb + 1, v >> (64 - bit));
    }
    void addAt(std::size_t i, std::uint64_t v) {
        for (; v != 0 && i < kLimbs; ++i) {
            limbs_[i] += v;
            v = limbs_[i] < v ? 1 : 0;  // the carry
        }
    }

    std::array<std::uint64_t, kLimbs> limbs_{};
};

// 510 sum_k w_k x_k, times 2^kOffset, as the difference of its positive and negative terms.
struct ScaledSum {
    WideUnsigned positive;
    WideUnsigned negative;

    // Whether 510 sum >= c d (c >= 1): positive >= negative + c d 2^kOffset.
    bool atLeast(std::uint64_t c, std::uint64_t d) const {
        WideUnsigned right = negative;
        right.addProduct(c, d, kOffset);
        return !(positive < right);
    }
};

double finiteOrClamped(double x) {
    if (std::isnan(x)) return 0.0;
    if (std::isinf(x)) return x > 0.0 ? 1.0 : 0.0;
    return x;
}

}  // namespace

std::uint8_t toUnorm8Exact(std::span<const WeightedValue> terms, std::uint64_t denominator) {
    const std::uint64_t d = std::clamp<std::uint64_t>(denominator, 1, kMaxExactWeight);
    ScaledSum sum;
    double approximate = 0.0;  // only to start the search near the answer
    for (const WeightedValue& term : terms) {
        const std::uint64_t w = std::min(term.weight, kMaxExactWeight);
        const double x = finiteOrClamped(term.value);
        if (x == 0.0 || w == 0) continue;
        approximate += x * static_cast<double>(w);
        int exponent = 0;
        const double fraction = std::frexp(std::abs(x), &exponent);  // |x| = fraction 2^exponent
        const auto mantissa = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
        (x > 0.0 ? sum.positive : sum.negative)
            .addProduct(mantissa, 510 * w, exponent - 53 + kOffset);
    }
    const double scaled = approximate / static_cast<double>(d) * 255.0;
    std::uint64_t b =
        std::isnan(scaled) ? 0 : static_cast<std::uint64_t>(std::clamp(scaled, 0.0, 255.0) + 0.5);
    // b is the byte when (2b - 1) d <= 510 sum (b > 0) and 510 sum < (2b + 1) d (b < 255).
    while (b > 0 && !sum.atLeast(2 * b - 1, d)) --b;
    while (b < 255 && sum.atLeast(2 * b + 1, d)) ++b;
    return static_cast<std::uint8_t>(b);
}

}  // namespace shadecheck
