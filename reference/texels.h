// The texel array of a texture (GL 2.1 section 3.8.1): the texels of a procedural source,
// a texel's value, and the rows as a client passes them to glTexImage2D.
//
// Row 0 of TexelImage is the first row given to glTexImage2D (GL's t = 0 edge).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "case.h"

namespace shadecheck {

using Rgba = std::array<double, 4>;

// The texels of a procedural source (CheckerImage, GradientImage), tex.width x tex.height, in
// tex.format (RGB drops alpha). Each channel is an exact rational value (a color component is
// a double, an exact dyadic rational) converted by toUnorm8Exact (exact_unorm.h): the byte
// nearest 255 clamp(v, 0, 1), a tie rounded up, decided exactly. A FileImage has no texels to
// generate (loadTextures in image_io.h reads it): the result is empty, as it is for a size
// below 1x1.
//   checker:  texel (i, j) is color0 when floor(i sx / w) + floor(j sy / h) is even;
//   gradient: bilinear in the exact fractions x = i / (w - 1), y = j / (h - 1) (0 where the
//             size is 1): ((w-1-i)(h-1-j) bl + i (h-1-j) br + (w-1-i) j tl + i j tr) /
//             ((w-1)(h-1)).
TexelImage generateTexels(const Texture& tex);

// Texel (i, j), 0 <= i < width, 0 <= j < height, as byte / 255 (GL 2.1 table 2.9); an RGB
// texture's alpha is 1 (table 3.20). Outside the image, or an image whose texels do not
// match its size: (0, 0, 0, 1).
Rgba texelAt(const TexelImage& image, int i, int j);

// k / 255 for every 8-bit value, as the division gives it (IEEE division is correctly
// rounded, at compile time as at run time): a texel is read four times per bilinear tap.
inline constexpr std::array<double, 256> kUnormValues = [] {
    std::array<double, 256> v{};
    for (int k = 0; k < 256; ++k) v[static_cast<std::size_t>(k)] = k / 255.0;
    return v;
}();

// texelAt for an image known to be usable (isUsable) and (i, j) known to lie in it, as the
// filters' wrapped indices do: without the checks, inline.
inline Rgba texelWithin(const TexelImage& image, int i, int j) {
    const std::size_t at = (static_cast<std::size_t>(j) * static_cast<std::size_t>(image.width) +
                            static_cast<std::size_t>(i)) *
                           static_cast<std::size_t>(image.channels());
    // Whole, not channel by channel: a value stored in parts and read whole waits for the
    // parts (store forwarding), which was half of a bilinear sample's time.
    const std::uint8_t* t = &image.texels[at];
    const double alpha = image.channels() == 4 ? kUnormValues[t[3]] : 1.0;
    return {kUnormValues[t[0]], kUnormValues[t[1]], kUnormValues[t[2]], alpha};
}

// Whether the image has a size of at least 1x1 and exactly the texels that size takes.
bool isUsable(const TexelImage& image);

// The rows of `image` as a client passes them to glTexImage2D under GL_UNPACK_ALIGNMENT =
// unpackAlignment (GL 2.1 section 3.6.4): each row starts at a multiple of the alignment, so
// a row of w * channels bytes is followed by padding up to a * ceil(w * channels / a) bytes.
// The padding bytes are 0xA5, so that a driver reading them as texels shows. An alignment
// that is not 1, 2, 4 or 8 is taken as 1 (GL itself rejects it with INVALID_VALUE).
std::vector<std::uint8_t> paddedRows(const TexelImage& image, int unpackAlignment);

// Bytes from the start of one row to the next in paddedRows (the same rule).
std::size_t paddedRowBytes(const TexelImage& image, int unpackAlignment);

}  // namespace shadecheck
