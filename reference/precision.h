// What precision an implementation advertises, and so what band judges it (DESIGN.md).
#pragma once

#include <string>

namespace shadecheck {

struct PrecisionProfile {
    int subpixelBits = 8;  // vertex positions snapped to 1 / 2^bits of a pixel
    int subtexelBits = 8;  // texture filter weights
    int colorBits = 8;     // the framebuffer's bits per channel
    // Relative error of each floating-point operation of the vertex pipeline: GL 2.1
    // section 2.1.1 asks "about 1 part in 10^5".
    double relativeError = 1e-5;
    // Which vertex of a triangle gives a flat-shaded triangle its color: GL's last
    // (GL 2.1 section 2.14.7), Vulkan's first unless the last is requested.
    enum class ProvokingVertex { last, first };
    ProvokingVertex provokingVertex = ProvokingVertex::last;
    std::string reason;  // where these numbers come from

    // Every field: a map keyed by the profile, or a codec's round trip, cannot miss one.
    bool operator==(const PrecisionProfile&) const = default;
};

}  // namespace shadecheck
