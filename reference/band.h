// The reference's output: for every pixel and channel the nominal value and the band of
// values a conformant implementation may produce (DESIGN.md, "the band").
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "image.h"

namespace shadecheck {

// Why a pixel's band is as wide as it is, and so which bound a value outside it broke.
enum class Cause : std::uint8_t {
    none = 0,
    color = 1,     // the lighting or interpolation of a covered pixel
    coverage = 2,  // the pixel center is within snapping distance of an edge
    depth = 3,     // two surfaces at nearly the same depth
    texture = 4,   // texel selection or filter weights
};
const char* causeName(Cause c);

struct BandImage {
    int width = 0;
    int height = 0;
    // Per pixel, RGBA, in [0, 1]; row 0 is the top row.
    std::vector<float> nominal;  // the exact value, unrounded
    std::vector<float> lo;       // the band's lower bound
    std::vector<float> hi;       // the band's upper bound
    std::vector<Cause> widest;   // per pixel: what widened its band most (none: nominal only)
    std::vector<std::uint8_t> coverageAmbiguous;  // per pixel: 1 if either side may cover it

    BandImage() = default;
    BandImage(int w, int h)
        : width(w),
          height(h),
          nominal(size() * 4, 0.f),
          lo(size() * 4, 0.f),
          hi(size() * 4, 0.f),
          widest(size(), Cause::none),
          coverageAmbiguous(size(), 0) {}
    std::size_t size() const { return static_cast<std::size_t>(width) * height; }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }

    // The correctly rounded nominal image.
    Image nominalImage() const;
};

// A value of the band that is not a finite number: the reference must never yield one (a NaN
// bound would let every driver value pass, or none).
struct NonFiniteValue {
    int x = 0, y = 0;               // the pixel, row 0 at the top
    int channel = 0;                // 0..3: R, G, B, A
    const char* plane = "nominal";  // "nominal", "lo" or "hi"
    float value = 0.f;
};
// The first such value, in row order (nominal, lo, hi of each channel); none if all are finite.
std::optional<NonFiniteValue> firstNonFinite(const BandImage& b);
// "the reference is not finite: lo of channel G at pixel (3, 4) is nan".
std::string describe(const NonFiniteValue& v);
// The start of every description: how a row's reason names a non-finite reference.
inline constexpr const char* kNonFiniteReference = "the reference is not finite: ";

// The band image upside down: what a viewport of the other y direction draws.
void flipRows(BandImage& b);

}  // namespace shadecheck
