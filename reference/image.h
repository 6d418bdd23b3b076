// Images as the suite stores them: RGBA, 8 bits a channel, row 0 at the top.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shadecheck {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4, row 0 is the top row

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
    std::uint8_t* pixel(int x, int y) {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
    const std::uint8_t* pixel(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
};

// Float to UNORM8 by round to nearest after clamping to [0, 1] (GL 2.1 section 2.14.9,
// Vulkan's float-to-UNORM rule): the correctly rounded value, half away from zero; NaN
// gives 0. Inline and without branches, so that a loop over an image vectorizes.
inline std::uint8_t toUnorm8(double c) {
    const double clamped = c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
    // v is in [0, 255], so the cast is floor and v - floor(v) is exact (Sterbenz), which
    // v + 0.5 would not be just below a half.
    const double v = clamped * 255.0;
    const int i = static_cast<int>(v);
    return static_cast<std::uint8_t>(i + (v - i >= 0.5 ? 1 : 0));
}

}  // namespace shadecheck
