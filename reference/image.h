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
// Vulkan's float-to-UNORM rule): the correctly rounded value.
std::uint8_t toUnorm8(double c);

}  // namespace shadecheck
