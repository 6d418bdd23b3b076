#include "error_images.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sample_report.h"

namespace shadecheck {
namespace {

using shadecheck::testing::occurrences;

// Magma's ends, as matplotlib publishes them: (0.001462, 0.000466, 0.013866) and
// (0.987053, 0.991438, 0.749504) in sRGB.
constexpr Rgb8 kMagmaFirst = {0, 0, 4};
constexpr Rgb8 kMagmaLast = {252, 253, 191};

PixelJudgement judgementWithErrors(const std::vector<float>& errors) {
    PixelJudgement j;
    j.width = static_cast<int>(errors.size());
    j.height = 1;
    j.errorLsb = errors;
    j.excessLsb.assign(errors.size(), 0.f);
    j.cause.assign(errors.size(), Cause::none);
    return j;
}

Rgb8 rgbAt(const Image& image, int x, int y) {
    const std::uint8_t* p = image.pixel(x, y);
    return {p[0], p[1], p[2]};
}

TEST(Magma, EndsAndMiddleAreMatplotlibs) {
    EXPECT_EQ(magmaColor(0.0), kMagmaFirst);
    EXPECT_EQ(magmaColor(1.0), kMagmaLast);
    EXPECT_EQ(magmaColor(0.5), (Rgb8{0xb5, 0x36, 0x7a}));
    EXPECT_EQ(magmaColor(-3.0), kMagmaFirst);
    EXPECT_EQ(magmaColor(7.0), kMagmaLast);
    EXPECT_EQ(magmaColor(std::nan("")), kMagmaLast);
}

TEST(Magma, GetsLighterAlongTheScale) {
    auto luma = [](const Rgb8& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
    for (int k = 1; k <= 64; ++k) {
        EXPECT_GT(luma(magmaColor(k / 64.0)), luma(magmaColor((k - 1) / 64.0))) << k;
    }
}

TEST(ErrorHeatmap, ZeroIsMagmasFirstColorAndTheScaleOrMoreItsLast) {
    const double scale = 4.0;
    Image heatmap = errorHeatmap(judgementWithErrors({0.f, 4.f, 100.f, 2.f, NAN}), scale);
    ASSERT_EQ(heatmap.width, 5);
    ASSERT_EQ(heatmap.height, 1);
    EXPECT_EQ(rgbAt(heatmap, 0, 0), kMagmaFirst);
    EXPECT_EQ(rgbAt(heatmap, 1, 0), kMagmaLast);
    EXPECT_EQ(rgbAt(heatmap, 2, 0), kMagmaLast);  // saturates
    EXPECT_EQ(rgbAt(heatmap, 3, 0), magmaColor(0.5));
    EXPECT_EQ(rgbAt(heatmap, 4, 0), kMagmaLast);
    for (int x = 0; x < 5; ++x) EXPECT_EQ(heatmap.pixel(x, 0)[3], 255);
}

TEST(ErrorHeatmap, TheScaleIsFixedNotTheImagesOwnMaximum) {
    // The same error is the same color whatever else the image holds.
    Image small = errorHeatmap(judgementWithErrors({1.f, 1.f}), 4.0);
    Image large = errorHeatmap(judgementWithErrors({1.f, 50.f}), 4.0);
    EXPECT_EQ(rgbAt(small, 0, 0), rgbAt(large, 0, 0));
    EXPECT_EQ(rgbAt(small, 0, 0), magmaColor(0.25));
}

TEST(ErrorHeatmap, ANonPositiveScaleShowsAnyErrorAsTheLastColor) {
    Image heatmap = errorHeatmap(judgementWithErrors({0.f, 0.01f}), 0.0);
    EXPECT_EQ(rgbAt(heatmap, 0, 0), kMagmaFirst);
    EXPECT_EQ(rgbAt(heatmap, 1, 0), kMagmaLast);
}

TEST(CauseMask, InsideIsADimmedGreyDriverOutsideTheCausesColor) {
    PixelJudgement j = judgementWithErrors({0.f, 9.f, 9.f, 9.f, 9.f, 0.f});
    j.cause = {Cause::none,  Cause::coverage, Cause::color,
               Cause::depth, Cause::texture,  Cause::none};
    Image driver(6, 1);
    for (int x = 0; x < 6; ++x) {
        std::uint8_t* p = driver.pixel(x, 0);
        p[0] = p[1] = p[2] = p[3] = 255;
    }
    driver.pixel(5, 0)[0] = driver.pixel(5, 0)[1] = driver.pixel(5, 0)[2] = 0;

    Image mask = causeMask(j, driver);
    ASSERT_EQ(mask.width, 6);
    Rgb8 white = rgbAt(mask, 0, 0), black = rgbAt(mask, 5, 0);
    EXPECT_EQ(white[0], white[1]);
    EXPECT_EQ(white[1], white[2]);
    EXPECT_LT(white[0], 128);       // dimmed
    EXPECT_LT(black[0], white[0]);  // still the driver's picture
    EXPECT_EQ(rgbAt(mask, 1, 0), causeColor(Cause::coverage));
    EXPECT_EQ(rgbAt(mask, 2, 0), causeColor(Cause::color));
    EXPECT_EQ(rgbAt(mask, 3, 0), causeColor(Cause::depth));
    EXPECT_EQ(rgbAt(mask, 4, 0), causeColor(Cause::texture));
    for (int x = 0; x < 6; ++x) EXPECT_EQ(mask.pixel(x, 0)[3], 255);
}

TEST(CauseMask, EveryCauseHasItsOwnColorAndNoneIsGrey) {
    std::set<Rgb8> colors;
    for (Cause c : {Cause::coverage, Cause::color, Cause::depth, Cause::texture}) {
        Rgb8 rgb = causeColor(c);
        EXPECT_FALSE(rgb[0] == rgb[1] && rgb[1] == rgb[2]) << causeName(c) << " is grey";
        colors.insert(rgb);
    }
    EXPECT_EQ(colors.size(), 4u);
}

TEST(CauseMask, ASmallerDriverImageReadsAsBlack) {
    PixelJudgement j = judgementWithErrors({0.f, 0.f});
    Image mask = causeMask(j, Image(1, 1));
    EXPECT_EQ(rgbAt(mask, 1, 0), rgbAt(mask, 0, 0));
}

TEST(MagmaLegend, OneGradientAndASymbolPerLegendWithTickLabelsInLsb) {
    std::string defs = magmaLegendSymbols({{"legend-1", 4.0}, {"legend-2", 16.0}});
    EXPECT_EQ(occurrences(defs, "<linearGradient "), 1u);
    EXPECT_EQ(occurrences(defs, "<stop "), 9u);
    EXPECT_NE(defs.find("stop-color=\"#000004\""), std::string::npos);
    EXPECT_NE(defs.find("stop-color=\"#fcfdbf\""), std::string::npos);
    // Both bars are filled with the one gradient.
    EXPECT_NE(defs.find("<linearGradient id=\"g-magma\""), std::string::npos);
    EXPECT_EQ(occurrences(defs, "fill=\"url(#g-magma)\""), 2u);
    EXPECT_EQ(occurrences(defs, "<symbol "), 2u);
    EXPECT_EQ(occurrences(defs, "</symbol>"), 2u);
    // Each symbol has its own ticks: 0 1 2 3 >=4 and 0 4 8 12 >=16.
    std::size_t second = defs.find("<symbol id=\"g-legend-2\"");
    ASSERT_NE(second, std::string::npos);
    std::string first = defs.substr(0, second);
    ASSERT_NE(first.find("<symbol id=\"g-legend-1\""), std::string::npos);
    for (const char* tick : {">0<", ">1<", ">2<", ">3<",
                             ">\xE2\x89\xA5"
                             "4<",
                             ">LSB<"}) {
        EXPECT_NE(first.find(tick), std::string::npos) << tick;
    }
    for (const char* tick : {">4<", ">8<", ">12<",
                             ">\xE2\x89\xA5"
                             "16<"}) {
        EXPECT_NE(defs.find(tick, second), std::string::npos) << tick;
    }
}

TEST(MagmaLegend, AUseShowsItsSymbolAtTheLegendsSize) {
    std::string use = magmaLegendUse({"legend-1", 4.0});
    EXPECT_EQ(use.rfind("<svg width=\"256\" height=\"34\"", 0), 0u) << use;
    EXPECT_NE(use.find("<use href=\"#g-legend-1\"/>"), std::string::npos) << use;
    EXPECT_NE(use.find("aria-label=\"error scale, 0 to 4 LSB\""), std::string::npos) << use;
    EXPECT_EQ(use.find("<linearGradient"), std::string::npos);
    EXPECT_EQ(occurrences(use, "<svg"), 1u);
}

TEST(MagmaLegend, FractionalScalesAndHostileIdsStayWellFormed) {
    std::string defs = magmaLegendSymbols({{"\"><script>", 1.5}});
    EXPECT_NE(defs.find(">0.38<"), std::string::npos);  // 1.5 / 4, two decimals
    EXPECT_EQ(defs.find("<script"), std::string::npos);
    std::string use = magmaLegendUse({"\"><script>", 1.5});
    EXPECT_EQ(use.find("<script"), std::string::npos);
    EXPECT_NE(use.find("aria-label=\"error scale, 0 to 1.5 LSB\""), std::string::npos) << use;
    // A scale that is not positive keeps only the ends.
    std::string none = magmaLegendSymbols({{"none", 0.0}});
    EXPECT_NE(none.find(">0<"), std::string::npos);
    EXPECT_NE(none.find(">&gt;0<"), std::string::npos);
    EXPECT_EQ(occurrences(none, "<text "), 3u);  // 0, >0 and the unit
}

TEST(CauseLegend, ASwatchPerColorOfTheMaskWithItsName) {
    std::string symbol = causeLegendSymbol("causes");
    EXPECT_EQ(symbol.rfind("<symbol id=\"g-causes\"", 0), 0u) << symbol;
    EXPECT_EQ(symbol.substr(symbol.size() - 9), "</symbol>");
    EXPECT_EQ(occurrences(symbol, "<rect "), 5u);
    EXPECT_NE(symbol.find("fill=\"#3c3c3c\""), std::string::npos);  // inside the band
    EXPECT_NE(symbol.find(">inside the band<"), std::string::npos);
    // Each cause in causeMask's color, with its name.
    EXPECT_NE(symbol.find("fill=\"#f0e442\""), std::string::npos);  // coverage (240, 228, 66)
    EXPECT_NE(symbol.find("fill=\"#d55e00\""), std::string::npos);  // color (213, 94, 0)
    EXPECT_NE(symbol.find("fill=\"#56b4e9\""), std::string::npos);  // depth (86, 180, 233)
    EXPECT_NE(symbol.find("fill=\"#009e73\""), std::string::npos);  // texture (0, 158, 115)
    for (Cause c : {Cause::coverage, Cause::color, Cause::depth, Cause::texture})
        EXPECT_NE(symbol.find(std::string(">") + causeName(c) + "<"), std::string::npos)
            << causeName(c);
    std::string use = causeLegendUse("causes");
    EXPECT_NE(use.find("<use href=\"#g-causes\"/>"), std::string::npos) << use;
    EXPECT_NE(use.find("aria-label=\"cause mask: inside the band (the driver image, dimmed), "
                       "coverage, color, depth, texture\""),
              std::string::npos)
        << use;
}

TEST(BandWidth, IsTheWidestChannelsHiMinusLoInLsb) {
    BandImage band(2, 1);
    // Pixel 0: green is 4 LSB wide, the others less; pixel 1: the whole range (coverage).
    for (std::size_t c = 0; c < 4; ++c) {
        band.lo[c] = 0.5f;
        band.hi[c] = 0.5f + (c == 1 ? 4.f : 1.f) / 255.f;
        band.lo[4 + c] = 0.f;
        band.hi[4 + c] = 1.f;
    }
    std::vector<float> width = bandWidthLsb(band);
    ASSERT_EQ(width.size(), 2u);
    EXPECT_NEAR(width[0], 4.f, 1e-3f);
    EXPECT_NEAR(width[1], 255.f, 1e-3f);
    // Drawn on a fixed 16 LSB scale, the coverage pixel saturates.
    Image img = lsbHeatmap(width, 2, 1, 16.0);
    EXPECT_EQ(rgbAt(img, 0, 0), magmaColor(0.25));
    EXPECT_EQ(rgbAt(img, 1, 0), kMagmaLast);
}

TEST(DifferenceLsb, IsTheLargestChannelsAbsoluteDifferenceOrEmptyForOtherSizes) {
    Image a(2, 1), b(2, 1);
    a.pixel(0, 0)[0] = 10;
    b.pixel(0, 0)[0] = 13;
    b.pixel(0, 0)[2] = 1;
    a.pixel(1, 0)[3] = 255;
    b.pixel(1, 0)[3] = 250;
    std::vector<float> d = differenceLsb(a, b);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0], 3.f);
    EXPECT_EQ(d[1], 5.f);
    EXPECT_TRUE(differenceLsb(a, Image(1, 2)).empty());
}

TEST(MagnifyRegion, DrawsEachPixelAsABlockWithTheGridAndTheCentreOutlined) {
    Image img(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            std::uint8_t* p = img.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 30);
            p[1] = static_cast<std::uint8_t>(y * 30);
            p[3] = 255;
        }
    const int radius = 2, scale = 6;
    Image z = magnifyRegion(img, 5, 3, radius, scale);
    ASSERT_EQ(z.width, 2 * radius * scale + 1);
    ASSERT_EQ(z.height, z.width);
    // Cell (i, j) shows source pixel (5 - 2 + i, 3 - 2 + j); its inside is that pixel.
    EXPECT_EQ(rgbAt(z, 0 * scale + 3, 0 * scale + 3), (Rgb8{90, 30, 0}));
    EXPECT_EQ(rgbAt(z, 3 * scale + 3, 1 * scale + 3), (Rgb8{180, 60, 0}));
    // Grid lines between the cells.
    EXPECT_EQ(rgbAt(z, scale, 3), (Rgb8{96, 96, 96}));
    EXPECT_EQ(rgbAt(z, 3, 0), (Rgb8{96, 96, 96}));
    // The centre cell (radius, radius) is the pixel itself, outlined white then black.
    EXPECT_EQ(rgbAt(z, radius * scale + 3, radius * scale + 3), (Rgb8{150, 90, 0}));
    EXPECT_EQ(rgbAt(z, radius * scale, radius * scale + 3), (Rgb8{255, 255, 255}));
    EXPECT_EQ(rgbAt(z, radius * scale + 1, radius * scale + 3), (Rgb8{0, 0, 0}));
    // Outside the image: grey, not a wrapped or clamped pixel.
    Image edge = magnifyRegion(img, 0, 0, radius, scale);
    Rgb8 outside = rgbAt(edge, 3, 3);
    EXPECT_EQ(outside[0], outside[1]);
    EXPECT_EQ(outside[1], outside[2]);
    EXPECT_EQ(rgbAt(edge, radius * scale + 3, radius * scale + 3), (Rgb8{0, 0, 0}));
}

}  // namespace
}  // namespace shadecheck
