// What precision an implementation advertises, and so what band judges it (DESIGN.md).
#pragma once

#include <string>

namespace shadecheck {

struct PrecisionProfile {
    int subpixelBits = 8;  // vertex positions snapped to 1 / 2^bits of a pixel
    int subtexelBits = 8;  // texture filter weights
    // A filtered texture sample may be returned at the texture format's precision: rounded,
    // per channel, to either of the two values k / (2^bits - 1) next to the exact weighted
    // average. 8 for RGB8 and RGBA8, the suite's only formats; 0: returned unrounded.
    int filteredValueBits = 8;
    int colorBits = 8;  // the framebuffer's bits per channel
    // Relative error of each floating-point operation of the vertex pipeline: GL 2.1
    // section 2.1.1 asks "about 1 part in 10^5".
    double relativeError = 1e-5;
    // Which vertex of a triangle gives a flat-shaded triangle its color: GL's last
    // (GL 2.1 section 2.14.7), Vulkan's first unless the last is requested.
    enum class ProvokingVertex { last, first };
    ProvokingVertex provokingVertex = ProvokingVertex::last;

    // Where each number comes from: the query that gave it, or the specification text that
    // allows it. One reason per number.
    struct Reasons {
        std::string subpixel;
        std::string subtexel;
        std::string filteredValue;
        std::string color;
        std::string relativeError;
        std::string provokingVertex;

        bool operator==(const Reasons&) const = default;
    };
    Reasons reasons;

    // Every field: a map keyed by the profile, or a codec's round trip, cannot miss one.
    bool operator==(const PrecisionProfile&) const = default;
};

// Every number with its reason, one clause each: "subpixel bits 8: ...; subtexel bits 8: ...;
// ..." (results.json's precision_reason, the report). A number without a reason is left out.
std::string precisionReason(const PrecisionProfile& p);

// The reasons the reference and analytic backends give: their images are nominal values, and
// the numbers are those every other backend starts from.
PrecisionProfile::Reasons nominalReasons();

// The reasons that are the same for every driver, citing the specifications: the filtered
// value's precision and the relative error.
std::string filteredValueReason(int bits);
std::string relativeErrorReason();

}  // namespace shadecheck
