#include "texels.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <initializer_list>
#include <span>
#include <variant>

#include "exact_unorm.h"

namespace shadecheck {
namespace {

// The size the texels of `image` must fill, or 0 when the size itself is not valid.
std::size_t expectedTexelBytes(const TexelImage& image) {
    if (image.width < 1 || image.height < 1) return 0;
    return static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
           static_cast<std::size_t>(image.channels());
}

}  // namespace

bool isUsable(const TexelImage& image) {
    const std::size_t bytes = expectedTexelBytes(image);
    return bytes > 0 && image.texels.size() == bytes;
}

namespace {

Rgba toRgba(const Vec4d& c) {
    return {c.x, c.y, c.z, c.w};
}

using Texel = std::array<std::uint8_t, 4>;

// One corner color with its integer weight in a procedural texel's blend.
struct WeightedColor {
    Rgba color;
    std::uint64_t weight = 0;
};

// The texel of the exact blend sum_k w_k c_k / d, each channel by toUnorm8Exact.
Texel exactTexel(std::initializer_list<WeightedColor> terms, std::uint64_t denominator) {
    Texel texel{};
    for (int ch = 0; ch < 4; ++ch) {
        std::array<WeightedValue, 4> channel{};
        std::size_t n = 0;
        for (const WeightedColor& t : terms) channel[n++] = {t.color[ch], t.weight};
        texel[ch] = toUnorm8Exact(std::span(channel.data(), n), denominator);
    }
    return texel;
}

void storeTexel(TexelImage& image, std::uint64_t i, std::uint64_t j, const Texel& texel) {
    const std::size_t at = (j * static_cast<std::size_t>(image.width) + i) *
                           static_cast<std::size_t>(image.channels());
    for (int ch = 0; ch < image.channels(); ++ch)
        image.texels[at + static_cast<std::size_t>(ch)] = texel[ch];
}

}  // namespace

// --- Procedural texels.

TexelImage generateTexels(const Texture& tex) {
    TexelImage image;
    image.format = tex.format;
    if (tex.width < 1 || tex.height < 1 || std::holds_alternative<FileImage>(tex.source))
        return image;
    image.width = tex.width;
    image.height = tex.height;
    image.texels.assign(expectedTexelBytes(image), 0);
    const auto w = static_cast<std::uint64_t>(image.width);
    const auto h = static_cast<std::uint64_t>(image.height);

    if (const auto* checker = std::get_if<CheckerImage>(&tex.source)) {
        // Checker: square (floor(i sx / w), floor(j sy / h)), color0 where their sum is even.
        const auto sx = static_cast<std::uint64_t>(std::max(1, checker->squaresX));
        const auto sy = static_cast<std::uint64_t>(std::max(1, checker->squaresY));
        const Texel c0 = exactTexel({{toRgba(checker->color0), 1}}, 1);
        const Texel c1 = exactTexel({{toRgba(checker->color1), 1}}, 1);
        for (std::uint64_t j = 0; j < h; ++j)
            for (std::uint64_t i = 0; i < w; ++i) {
                const bool even = ((i * sx) / w + (j * sy) / h) % 2 == 0;
                storeTexel(image, i, j, even ? c0 : c1);
            }
    } else if (const auto* gradient = std::get_if<GradientImage>(&tex.source)) {
        // Gradient: the four corners bilinear over texel centers, x = i / (w - 1) and
        // y = j / (h - 1) as exact fractions over the denominator a b (x = 0 where w = 1).
        const Rgba bl = toRgba(gradient->bottomLeft), br = toRgba(gradient->bottomRight);
        const Rgba tl = toRgba(gradient->topLeft), tr = toRgba(gradient->topRight);
        const std::uint64_t a = w > 1 ? w - 1 : 1, b = h > 1 ? h - 1 : 1;
        for (std::uint64_t j = 0; j < h; ++j)
            for (std::uint64_t i = 0; i < w; ++i) {
                const std::uint64_t x = w > 1 ? i : 0, y = h > 1 ? j : 0;
                storeTexel(image, i, j,
                           exactTexel({{bl, (a - x) * (b - y)},
                                       {br, x * (b - y)},
                                       {tl, (a - x) * y},
                                       {tr, x * y}},
                                      a * b));
            }
    }
    return image;
}

Rgba texelAt(const TexelImage& image, int i, int j) {
    if (!isUsable(image) || i < 0 || j < 0 || i >= image.width || j >= image.height)
        return {0.0, 0.0, 0.0, 1.0};
    return texelWithin(image, i, j);
}

// --- Client memory for glTexImage2D.

std::size_t paddedRowBytes(const TexelImage& image, int unpackAlignment) {
    const std::size_t a = (unpackAlignment == 2 || unpackAlignment == 4 || unpackAlignment == 8)
                              ? static_cast<std::size_t>(unpackAlignment)
                              : 1;
    // Section 3.6.4 for 1-byte components: k = a ceil(n l / a).
    const std::size_t row = static_cast<std::size_t>(std::max(image.width, 0)) *
                            static_cast<std::size_t>(image.channels());
    return (row + a - 1) / a * a;
}

std::vector<std::uint8_t> paddedRows(const TexelImage& image, int unpackAlignment) {
    if (!isUsable(image)) return {};
    const std::size_t stride = paddedRowBytes(image, unpackAlignment);
    const std::size_t row =
        static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.channels());
    std::vector<std::uint8_t> out(stride * static_cast<std::size_t>(image.height), 0xA5);
    for (std::size_t j = 0; j < static_cast<std::size_t>(image.height); ++j)
        std::memcpy(out.data() + j * stride, image.texels.data() + j * row, row);
    return out;
}

}  // namespace shadecheck
