#include "number_format.h"

#include <charconv>
#include <cmath>

namespace shadecheck {

std::string formatFixed(double value, int decimals) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    // The longest double in fixed notation has 309 integer digits.
    char buffer[400];
    auto [end, error] =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    if (error != std::errc()) return "?";
    std::string text(buffer, end);
    if (text == "-0" || text.find_first_not_of("-0.") == std::string::npos) {
        if (text[0] == '-') text.erase(0, 1);  // no "-0.00"
    }
    return text;
}

std::string formatShort(double value, int maxDecimals) {
    std::string text = formatFixed(value, maxDecimals);
    if (text.find('.') == std::string::npos) return text;
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
    return text;
}

}  // namespace shadecheck
