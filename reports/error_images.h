// The report's images of a judgement: the error heatmap on a fixed LSB scale, the cause mask
// (dEQP's ErrorMask, with the broken bound in color), and the heatmap's legend.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "band.h"
#include "image.h"
#include "judge.h"

namespace shadecheck {

using Rgb8 = std::array<std::uint8_t, 3>;

// Magma (matplotlib's perceptually uniform colormap by van der Walt and Smith) at t in
// [0, 1], in sRGB: nine stops at t = k / 8, interpolated linearly. Black-purple (0, 0, 4)
// at 0, pale yellow (252, 253, 191) at 1; t outside [0, 1] is clamped and NaN is 1.
Rgb8 magmaColor(double t);

// Per pixel, errorLsb (|driver - 255 * nominal|, the largest channel) through magma on the
// fixed scale [0, scaleLsb]: the same error is the same color in every case and run. Errors
// at or above the scale saturate to the last color; with a scale that is not positive,
// every nonzero error does. Opaque, judgement.width x judgement.height.
Image errorHeatmap(const PixelJudgement& judgement, double scaleLsb);

// Any per-pixel quantity in LSB (perPixelLsb[y * width + x]) through magma on the fixed
// scale [0, scaleLsb], as errorHeatmap does; missing entries read as 0.
Image lsbHeatmap(const std::vector<float>& perPixelLsb, int width, int height, double scaleLsb);

// The band's width: per pixel the widest channel's 255 * (hi - lo) in LSB (drawn with
// lsbHeatmap on a fixed scale, where a coverage-ambiguous pixel, whose band may span 0..255,
// saturates).
std::vector<float> bandWidthLsb(const BandImage& band);

// Per pixel, the largest channel's |a - b| in LSB (8-bit values). Sizes must match; where
// they do not, the result is empty.
std::vector<float> differenceLsb(const Image& a, const Image& b);

// A (2 * radius) x (2 * radius) region centred on (cx, cy), each pixel drawn as a
// `scale` x `scale` block (nearest neighbour) with one-pixel grey grid lines between pixels
// and the centre pixel outlined in white and black; pixels outside the image are a mid grey
// checker. The size is 2 * radius * scale + 1 on each side.
Image magnifyRegion(const Image& image, int cx, int cy, int radius, int scale);

// The color that marks a pixel outside its band, by the bound it broke (Okabe and Ito's
// palette, told apart with every common color vision deficiency):
//   coverage  yellow       (240, 228,  66)
//   color     vermillion   (213,  94,   0)
//   depth     sky blue     ( 86, 180, 233)
//   texture   bluish green (  0, 158, 115)
// none (inside the band) has no color of its own and gives black; an unknown value white.
Rgb8 causeColor(Cause cause);

// Pixels inside the band: the driver's pixel as a dimmed grey (luma mapped to [24, 100]),
// so that the scene stays recognizable; pixels outside it: causeColor. Opaque,
// judgement.width x judgement.height; where the driver image is smaller, its missing
// pixels read as black.
Image causeMask(const PixelJudgement& judgement, const Image& driver);

// The report's legends as SVG symbols, drawn once on a page and shown wherever they are
// needed by a use of their id (issue 13: each row of a report repeated its own legends, each
// magma bar with its own gradient). The symbols go in the <defs> of one SVG on the page; they
// refer to nothing outside it.
struct MagmaLegend {
    std::string id;
    double scaleLsb = 0.0;
};
// Magma's gradient (id "g-magma") and per legend a <symbol>: a horizontal bar of the gradient
// over [0, scaleLsb] with five tick labels in LSB, the last one "≥" (only 0 and ">0" for a
// scale that is not positive).
std::string magmaLegendSymbols(const std::vector<MagmaLegend>& legends);
// The cause mask's key as a <symbol>: a swatch of causeMask's grey for a pixel inside the
// band, and causeColor of each cause with the cause's name.
std::string causeLegendSymbol(std::string_view id);

// A legend where it stands: an inline <svg> of the legend's size that uses its symbol,
// labelled for assistive technology (the magma legend with its scale, the cause legend with
// its colors' names).
std::string magmaLegendUse(const MagmaLegend& legend);
std::string causeLegendUse(std::string_view id);

}  // namespace shadecheck
