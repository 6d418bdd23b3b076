// Numbers as the reports print them: independent of the C locale (a decimal point, never a
// comma), and short.
#pragma once

#include <string>

namespace shadecheck {

// `value` with exactly `decimals` digits after the point; "nan", "inf" and "-inf" as such.
std::string formatFixed(double value, int decimals);

// `value` with at most `maxDecimals` digits after the point, trailing zeros dropped:
// 0.25 -> "0.25", 2.0 -> "2", 1.0 / 3 with 3 -> "0.333".
std::string formatShort(double value, int maxDecimals);

}  // namespace shadecheck
