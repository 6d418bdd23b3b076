// The rounding rule of the suite's procedural texels (docs/cases.md, "Procedural textures"):
// a texel is an exact rational value, converted to an 8-bit UNORM byte by one rule, with no
// floating-point evaluation in between that could tip a value near a tie either way.
#pragma once

#include <cstdint>
#include <span>

namespace shadecheck {

// One term of a blend: a double (an exact dyadic rational) times an integer weight.
struct WeightedValue {
    double value = 0.0;
    std::uint64_t weight = 0;
};

// The largest weight and denominator toUnorm8Exact takes (4096^2 texels' gradient weights fit).
inline constexpr std::uint64_t kMaxExactWeight = std::uint64_t{1} << 40;

// The byte of the exact value v = (sum_k w_k x_k) / d: round(255 clamp(v, 0, 1)), a fraction of
// exactly 1/2 rounded up (so the byte b satisfies b - 1/2 <= 255 v < b + 1/2). Exact for every
// finite x; a value that is not finite counts as clamped first (NaN as 0). Weights and d above
// kMaxExactWeight are clamped to it, and d = 0 counts as 1.
std::uint8_t toUnorm8Exact(std::span<const WeightedValue> terms, std::uint64_t denominator);

}  // namespace shadecheck
