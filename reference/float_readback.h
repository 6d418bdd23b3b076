// An image read back as float: what a driver wrote into an RGBA32F color target and a float
// depth buffer, before any conversion to 8 bits. The probes (probe.h) measure a driver's
// primitive operations on these values directly.
#pragma once

#include <cstddef>
#include <vector>

namespace shadecheck {

struct FloatReadback {
    int width = 0;
    int height = 0;
    std::vector<float> rgba;   // width * height * 4, row 0 is the top row
    std::vector<float> depth;  // window z per pixel, row 0 the top; empty: not read back

    FloatReadback() = default;
    FloatReadback(int w, int h)
        : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0.f) {}
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
    const float* pixel(int x, int y) const { return &rgba[index(x, y) * 4]; }
    float* pixel(int x, int y) { return &rgba[index(x, y) * 4]; }
};

}  // namespace shadecheck
