// The procedural texels of the catalogue are exact test data (docs/cases.md): no texel lies
// on or near a rounding tie of 255 v, where the double evaluation of a blend could tip it
// either way, and shading.normal_map_constant_linear's map is one texel, as its case says.
// The values are computed here in long double from the case files' own numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <variant>
#include <vector>

#include "case_parser.h"
#include "texture.h"

namespace shadecheck {
namespace {

const std::string kCases = std::string(SHADECHECK_SOURCE_DIR) + "/cases";

// 255 times the texel's exact value, per channel, before rounding (clamped to [0, 255]).
std::array<long double, 4> scaledTexel(const Texture& tex, int i, int j) {
    std::array<long double, 4> out{};
    auto clamped = [](long double v) { return std::min(255.0L, std::max(0.0L, 255.0L * v)); };
    if (const auto* checker = std::get_if<CheckerImage>(&tex.source)) {
        const bool even =
            (i * checker->squaresX / tex.width + j * checker->squaresY / tex.height) % 2 == 0;
        const Vec4d& color = even ? checker->color0 : checker->color1;
        out = {clamped(color.x), clamped(color.y), clamped(color.z), clamped(color.w)};
    } else if (const auto* g = std::get_if<GradientImage>(&tex.source)) {
        const long double x = tex.width > 1 ? static_cast<long double>(i) / (tex.width - 1) : 0;
        const long double y = tex.height > 1 ? static_cast<long double>(j) / (tex.height - 1) : 0;
        auto blend = [&](double bl, double br, double tl, double tr) {
            return clamped((1 - x) * (1 - y) * bl + x * (1 - y) * br + (1 - x) * y * tl +
                           x * y * tr);
        };
        const Vec4d &a = g->bottomLeft, &b = g->bottomRight, &c = g->topLeft, &d = g->topRight;
        out = {blend(a.x, b.x, c.x, d.x), blend(a.y, b.y, c.y, d.y), blend(a.z, b.z, c.z, d.z),
               blend(a.w, b.w, c.w, d.w)};
    }
    return out;
}

// How close a value comes to a tie k + 1/2, in LSB. Catalogue data keeps a distance of at least
// kTieDistance: far beyond the double rounding of a blend (~1e-13 LSB), and of decimal numbers
// such as 0.9, whose double lies 6e-15 LSB above the tie 229.5.
constexpr long double kTieDistance = 1e-6L;

long double tieDistance(long double v) {
    return std::abs(v - std::floor(v) - 0.5L);
}

TEST(CatalogueTexels, NoProceduralTexelIsNearARoundingTie) {
    Result<std::vector<CaseFile>> files = findCaseFiles(kCases);
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    int textures = 0;
    std::vector<std::string> ties;
    for (const CaseFile& f : *files) {
        Result<Case> c = parseCaseFile(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        for (std::size_t o = 0; o < c->objects.size(); ++o)
            for (const auto* tex : {&c->objects[o].texture, &c->objects[o].normalMap}) {
                if (!*tex || std::holds_alternative<FileImage>((*tex)->source)) continue;
                ++textures;
                const int channels = (*tex)->format == TexelFormat::rgb ? 3 : 4;
                for (int j = 0; j < (*tex)->height; ++j)
                    for (int i = 0; i < (*tex)->width; ++i) {
                        const auto v = scaledTexel(**tex, i, j);
                        for (int ch = 0; ch < channels; ++ch)
                            if (!(tieDistance(v[ch]) > kTieDistance))
                                ties.push_back(f.id + " object " + std::to_string(o) + " texel (" +
                                               std::to_string(i) + ", " + std::to_string(j) +
                                               ") channel " + std::to_string(ch) + ": 255 v = " +
                                               std::to_string(static_cast<double>(v[ch])));
                    }
            }
    }
    EXPECT_GE(textures, 20);
    EXPECT_TRUE(ties.empty()) << ties.size() << " texels on or near a tie, the first: "
                              << (ties.empty() ? "" : ties.front())
                              << ", the last: " << (ties.empty() ? "" : ties.back());
    for (const std::string& t : ties) std::cout << t << "\n";
}

// Every texel of the map, generated from the case file as parsed, is (128, 128, 230, 255).
TEST(CatalogueTexels, NormalMapConstantLinearIsOneTexel) {
    Result<Case> c = parseCaseFile(kCases + "/shading/normal_map_constant_linear.toml",
                                   "shading.normal_map_constant_linear");
    ASSERT_TRUE(c.ok()) << formatError(c.error());
    ASSERT_EQ(c->objects.size(), 1u);
    ASSERT_TRUE(c->objects[0].normalMap);
    const TexelImage map = generateTexels(*c->objects[0].normalMap);
    ASSERT_EQ(map.channels(), 4);
    ASSERT_EQ(map.texels.size(), 8u * 8u * 4u);
    for (std::size_t k = 0; k < 64; ++k) {
        EXPECT_EQ(map.texels[4 * k + 0], 128) << "texel " << k;
        EXPECT_EQ(map.texels[4 * k + 1], 128) << "texel " << k;
        EXPECT_EQ(map.texels[4 * k + 2], 230) << "texel " << k;
        EXPECT_EQ(map.texels[4 * k + 3], 255) << "texel " << k;
    }
}

}  // namespace
}  // namespace shadecheck
