// Judging a driver's image against the reference's band, pixel by pixel.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "band.h"
#include "image.h"
#include "result.h"

namespace shadecheck {

enum class JudgeMode {
    band,    // accept what a conformant implementation may produce
    strict,  // accept only the correctly rounded nominal value (--strict)
};

struct WorstPixel {
    int x = -1, y = -1;
    std::array<float, 4> nominal{};  // in [0, 1]
    std::array<float, 4> lo{}, hi{};
    std::array<int, 4> driver{};  // 0..255
    float errorLsb = 0.f;
    Cause cause = Cause::none;
};

// What the judge says of a whole image: what a result row keeps.
struct Judgement {
    std::size_t pixels = 0;
    std::size_t pixelsOutsideBand = 0;
    double maxErrorLsb = 0.0;  // against the nominal value, all pixels
    double meanErrorLsb = 0.0;
    // Every pixel that is not coverage-ambiguous is the correctly rounded nominal value
    // (false where there is no image to judge).
    bool exact = false;
    WorstPixel worst;  // the pixel furthest outside its band, or the largest error if none is

    bool pass() const { return pixelsOutsideBand == 0; }
};

// The judgement with the per-pixel maps it was drawn from: what the error images show.
struct PixelJudgement : Judgement {
    int width = 0, height = 0;
    std::vector<float> errorLsb;   // per pixel: max over RGBA of |driver - 255 * nominal|
    std::vector<float> excessLsb;  // per pixel: how far (LSB) the value lies beyond the band
    std::vector<Cause> cause;      // per pixel: none inside the band, else the bound broken
};

// How far (in LSB) an 8-bit driver value lies beyond the band [lo, hi] (in [0, 1]); 0
// inside. Either integer next to a value in the band is conformant (the UNORM conversion may
// round either way), so a value is outside when this is 1 or more.
inline float lsbBeyondBand(int driver, float lo, float hi) {
    float d = static_cast<float>(driver);
    float below = 255.f * lo - d, above = d - 255.f * hi;
    return below > 0.f ? below : above > 0.f ? above : 0.f;
}
inline bool withinBand(int driver, float lo, float hi) {
    return lsbBeyondBand(driver, lo, hi) < 1.f;
}

// An error when the sizes differ, or when the band holds a value that is not finite (its
// description, band.h's describe: "the reference is not finite: ...").
Result<PixelJudgement> judge(const BandImage& band, const Image& driver, JudgeMode mode);

}  // namespace shadecheck
