#include "image.h"

#include <algorithm>
#include <cmath>

namespace shadecheck {

std::uint8_t toUnorm8(double c) {
    double clamped = std::clamp(c, 0.0, 1.0);
    return static_cast<std::uint8_t>(std::lround(clamped * 255.0));
}

}  // namespace shadecheck
