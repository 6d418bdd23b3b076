// Texturing as GL 2.1 defines it for one level (no mipmaps): wrap modes (section 3.8.7), NEAREST
// and LINEAR filtering (3.8.8, 3.8.9), the texture environment (3.8.13), and the band of values a
// conformant implementation may sample given its coordinate error and its filter weight precision.
//
// Coordinates are GL's s and t: s = 0 is the left edge of texel column 0, t = 0 the bottom
// edge of texel row 0 (row 0 of TexelImage is the first row given to glTexImage2D).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "case.h"
#include "texels.h"

namespace shadecheck {

// An integer texel coordinate wrapped into [0, size - 1] (GL 2.1 section 3.8.7, in the
// integer form of Vulkan's "Wrapping Operation"): REPEAT is i mod size, CLAMP_TO_EDGE clamps,
// MIRRORED_REPEAT reflects every other period. Equal to GL's rule of wrapping the coordinate
// first, clamping it to [1/2N, 1 - 1/2N], then filtering.
int wrapTexel(TextureWrap wrap, std::int64_t i, int size);

// The filter that applies at scale factor rho (texels per pixel, the caller's approximation
// of GL 2.1 equation 3.21, e.g. max(|du/dx|, |du/dy|, |dv/dx|, |dv/dy|)): magnification when
// lambda = log2(rho) <= c (section 3.8.9). c is 0.5 only for mag LINEAR with a min filter of
// NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR; TextureFilter has no mipmap filters, so
// here c = 0: magnified when rho <= 1. A rho that is not a number counts as magnified.
TextureFilter filterAt(const Texture& tex, double rho);
// Whether the scale factor decides the filter: the min and mag filters differ. Where they
// are the same, a nominal sample needs no derivatives.
bool filterDependsOnScale(const Texture& tex);

// The filtered texel at (s, t), exactly by GL 2.1 sections 3.8.8 and 3.8.9 (equations 3.23,
// 3.24 and 3.26), RGBA in [0, 1], alpha 1 for RGB textures. Coordinates that are not finite
// sample at 0; an empty image samples as (0, 0, 0, 1).
Rgba sampleTexture(const Texture& tex, double s, double t, double rho);

// The texels the nominal sample takes at (s, t) and their weights, which sampleTexture sums
// (a trace for `shadecheck explain`): NEAREST takes one texel (equations 3.23, 3.24) with
// weight 1; LINEAR four, (i0, j0), (i1, j0), (i0, j1), (i1, j1), weighted by equation 3.26.
struct TexelTap {
    int i = 0, j = 0;  // wrapped texel indices
    double weight = 0.0;
    Rgba texel{};
};
struct TextureTaps {
    TextureFilter filter = TextureFilter::nearest;  // the one that applies at rho
    double u = 0.0, v = 0.0;         // s W and t H, whole periods of REPEAT removed first
    double alpha = 0.0, beta = 0.0;  // LINEAR: frac(u - 1/2), frac(v - 1/2)
    // At most four texels (LINEAR's), none for an empty image: kept in place, since the
    // nominal value of every textured fragment takes them.
    std::array<TexelTap, 4> slots{};
    std::size_t count = 0;
    std::span<const TexelTap> taps() const { return {slots.data(), count}; }
};
TextureTaps textureTaps(const Texture& tex, double s, double t, double rho);

// The values a conformant implementation may sample, per channel [lo, hi] (lo <= hi).
struct TexelBand {
    Rgba lo{};
    Rgba hi{};
    // The implementation may take other texels than the nominal sample does: the error box
    // crosses a texel boundary (NEAREST) or a texel-center breakpoint (LINEAR), or either
    // filter may apply.
    bool ambiguous = false;
};

// The precision of an implementation's filter (PrecisionProfile gives both, with reasons).
struct FilterPrecision {
    // LINEAR's weights alpha, beta and NEAREST's u = s W are known to 2^-weightBits
    // (subtexel bits).
    int weightBits = 8;
    // The filtered value may be returned rounded to valueBits bits per channel, to either
    // value k / (2^valueBits - 1) next to the exact one; 0: returned unrounded.
    int valueBits = 0;
};

// The band of sampleTexture when the implementation's s and t may be anywhere within
// sError and tError of the nominal ones (snapping and interpolation, the caller's bound),
// its LINEAR weights alpha, beta may be off by up to 2^-weightBits either way (within
// [0, 1]), its NEAREST coordinate u = s W likewise, and its rho anywhere in [rho, 2 rho]
// (the approximation of equation 3.21 GL 2.1 allows: max(mu, mv) <= f <= mu + mv). So where
// min and mag filters differ and lambda is near c, both filters are in the band. Last, with
// valueBits, the hull widens to the representable values next to it (a texel itself is one,
// so NEAREST's band does not move).
//   The hull is exact for small error boxes: LINEAR is bilinear in (alpha, beta) within a
// cell of four texels, so its extremes over the box lie at the corners of each cell's
// (alpha, beta) range. A box that spans many texels takes the hull of the texels it covers.
// Never NaN: a coordinate or error that is not finite lets its axis take every texel.
TexelBand sampleTextureBand(const Texture& tex, double s, double t, double sError, double tError,
                            double rho, FilterPrecision precision);

// The texture function, GL 2.1 section 3.8.13, table 3.21, for texture unit 0 (Cp = Cf):
//   MODULATE: C = Cf Ct; A = Af At (RGBA) or Af (RGB);
//   REPLACE:  C = Ct;    A = At (RGBA) or Af (RGB).
// Colors in [0, 1].
Rgba textureEnvironment(TextureEnvMode mode, TexelFormat format, const Rgba& fragment,
                        const Rgba& texel);

// The same on bands: every value is >= 0, so a product of intervals is [lo lo, hi hi].
// The result is ambiguous when either input is.
TexelBand textureEnvironment(TextureEnvMode mode, TexelFormat format, const TexelBand& fragment,
                             const TexelBand& texel);

}  // namespace shadecheck
