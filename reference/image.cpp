#include "image.h"

namespace shadecheck {

std::uint8_t toUnorm8(double c) {
    // NaN gives 0, as the clamp and lround it replaces did.
    if (!(c > 0.0)) return 0;
    if (c >= 1.0) return 255;
    // Round half away from zero without libm's lround (a call per channel, a tenth of a
    // nominal image's time): v is in [0, 255], so the cast is floor and v - floor(v) is
    // exact (Sterbenz), which v + 0.5 would not be just below a half.
    const double v = c * 255.0;
    const auto i = static_cast<int>(v);
    return static_cast<std::uint8_t>(v - i >= 0.5 ? i + 1 : i);
}

}  // namespace shadecheck
