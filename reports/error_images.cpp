#include "error_images.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "number_format.h"

namespace shadecheck {
namespace {

// Magma at t = 0, 1/8, ..., 1 (sRGB, 8 bits), from matplotlib's published table.
constexpr std::array<Rgb8, 9> kMagmaStops = {{
    {0x00, 0x00, 0x04},
    {0x1c, 0x10, 0x44},
    {0x4f, 0x12, 0x7b},
    {0x81, 0x25, 0x81},
    {0xb5, 0x36, 0x7a},
    {0xe5, 0x50, 0x64},
    {0xfb, 0x87, 0x61},
    {0xfe, 0xc2, 0x87},
    {0xfc, 0xfd, 0xbf},
}};

void setPixel(Image& image, int x, int y, const Rgb8& rgb) {
    std::uint8_t* p = image.pixel(x, y);
    p[0] = rgb[0];
    p[1] = rgb[1];
    p[2] = rgb[2];
    p[3] = 255;
}

std::string hexColor(const Rgb8& rgb) {
    constexpr char kHex[] = "0123456789abcdef";
    std::string text = "#";
    for (std::uint8_t c : rgb) {
        text += kHex[c >> 4];
        text += kHex[c & 0x0F];
    }
    return text;
}

// An XML name that url(#...) can refer to: letters, digits, '-' and '_'.
std::string svgId(std::string_view id) {
    std::string out = "g-";
    for (char c : id) {
        bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                     c == '-' || c == '_';
        out += plain ? c : '_';
    }
    return out;
}

}  // namespace

Rgb8 magmaColor(double t) {
    if (std::isnan(t)) t = 1.0;
    t = std::clamp(t, 0.0, 1.0);
    // Linear interpolation between the two stops around t.
    constexpr int kSegments = static_cast<int>(kMagmaStops.size()) - 1;
    double s = t * kSegments;
    int k = std::min(static_cast<int>(s), kSegments - 1);
    double f = s - k;
    const Rgb8& a = kMagmaStops[static_cast<std::size_t>(k)];
    const Rgb8& b = kMagmaStops[static_cast<std::size_t>(k) + 1];
    Rgb8 rgb{};
    for (std::size_t c = 0; c < 3; ++c) {
        rgb[c] = static_cast<std::uint8_t>(std::lround(a[c] + (b[c] - a[c]) * f));
    }
    return rgb;
}

Image errorHeatmap(const PixelJudgement& judgement, double scaleLsb) {
    return lsbHeatmap(judgement.errorLsb, judgement.width, judgement.height, scaleLsb);
}

Image lsbHeatmap(const std::vector<float>& perPixelLsb, int width, int height, double scaleLsb) {
    Image image(width, height);
    // Most pixels repeat their neighbour's error (0 most of all): its color is kept.
    double last = 0.0;
    Rgb8 color = magmaColor(0.0);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x);
            double error = i < perPixelLsb.size() ? perPixelLsb[i] : 0.0;
            if (!(error == last)) {
                last = error;
                // On the fixed scale; NaN (no comparison possible) saturates.
                color = magmaColor(scaleLsb > 0.0 ? error / scaleLsb
                                                  : (error > 0.0 || std::isnan(error) ? 1.0 : 0.0));
            }
            setPixel(image, x, y, color);
        }
    }
    return image;
}

std::vector<float> bandWidthLsb(const BandImage& band) {
    std::vector<float> width(band.size(), 0.f);
    for (std::size_t i = 0; i < band.size(); ++i)
        for (std::size_t c = 0; c < 4; ++c)
            width[i] = std::max(width[i], 255.f * (band.hi[i * 4 + c] - band.lo[i * 4 + c]));
    return width;
}

std::vector<float> differenceLsb(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.rgba.size() != b.rgba.size()) return {};
    std::vector<float> d(a.rgba.size() / 4, 0.f);
    for (std::size_t i = 0; i < d.size(); ++i)
        for (std::size_t c = 0; c < 4; ++c)
            d[i] = std::max(d[i], std::abs(static_cast<float>(a.rgba[i * 4 + c]) -
                                           static_cast<float>(b.rgba[i * 4 + c])));
    return d;
}

Image magnifyRegion(const Image& image, int cx, int cy, int radius, int scale) {
    const int cells = 2 * radius, side = cells * scale + 1;
    Image out(side, side);
    const Rgb8 grid{96, 96, 96};
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            // Source pixel (sx, sy); the centre pixel is cell (radius, radius).
            int sx = cx - radius + i, sy = cy - radius + j;
            bool inside = sx >= 0 && sy >= 0 && sx < image.width && sy < image.height;
            Rgb8 rgb{128, 128, 128};
            if (inside) {
                const std::uint8_t* p = image.pixel(sx, sy);
                rgb = {p[0], p[1], p[2]};
            } else if ((i + j) % 2 == 0) {
                rgb = {160, 160, 160};
            }
            for (int y = 0; y <= scale; ++y)
                for (int x = 0; x <= scale; ++x) {
                    bool line = x == 0 || y == 0 || x == scale || y == scale;
                    setPixel(out, i * scale + x, j * scale + y, line ? grid : rgb);
                }
        }
    }
    // The centre pixel: a black outline inside a white one, visible on any color.
    int x0 = radius * scale, y0 = radius * scale;
    for (int k = 0; k <= scale; ++k) {
        for (int d = 0; d < 2; ++d) {
            Rgb8 rgb = d == 0 ? Rgb8{255, 255, 255} : Rgb8{0, 0, 0};
            int lo = d, hi = scale - d;
            if (k < lo || k > hi) continue;
            setPixel(out, x0 + k, y0 + lo, rgb);
            setPixel(out, x0 + k, y0 + hi, rgb);
            setPixel(out, x0 + lo, y0 + k, rgb);
            setPixel(out, x0 + hi, y0 + k, rgb);
        }
    }
    return out;
}

Rgb8 causeColor(Cause cause) {
    switch (cause) {
        case Cause::none:
            return {0, 0, 0};
        case Cause::coverage:
            return {240, 228, 66};
        case Cause::color:
            return {213, 94, 0};
        case Cause::depth:
            return {86, 180, 233};
        case Cause::texture:
            return {0, 158, 115};
    }
    return {255, 255, 255};
}

Image causeMask(const PixelJudgement& judgement, const Image& driver) {
    Image image(judgement.width, judgement.height);
    for (int y = 0; y < judgement.height; ++y) {
        for (int x = 0; x < judgement.width; ++x) {
            std::size_t i = static_cast<std::size_t>(y) * judgement.width + x;
            Cause cause = i < judgement.cause.size() ? judgement.cause[i] : Cause::none;
            if (cause != Cause::none) {
                setPixel(image, x, y, causeColor(cause));
                continue;
            }
            // Inside the band: Rec. 709 luma of the driver's pixel, dimmed to [24, 100] so
            // that every cause color stands out against it.
            double luma = 0.0;
            if (x < driver.width && y < driver.height &&
                driver.rgba.size() >= static_cast<std::size_t>(driver.width) * driver.height * 4) {
                const std::uint8_t* p = driver.pixel(x, y);
                luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            }
            auto grey = static_cast<std::uint8_t>(std::lround(24.0 + luma * (76.0 / 255.0)));
            setPixel(image, x, y, {grey, grey, grey});
        }
    }
    return image;
}

namespace {

// Layout, in SVG user units (pixels), 256 wide like the enlarged images: the bar, ticks
// under it, labels under those, the unit after the last.
constexpr int kLegendLeft = 10, kLegendBarWidth = 208, kLegendWidth = 256, kLegendHeight = 34;
constexpr const char* kMagmaGradientId = "g-magma";

bool positiveScale(double scaleLsb) {
    return scaleLsb > 0.0 && std::isfinite(scaleLsb);
}

// One legend's bar, ticks and labels, its bar filled with the page's magma gradient.
std::string legendBody(double scaleLsb) {
    constexpr int kTicks = 4;
    const bool positive = positiveScale(scaleLsb);
    std::string svg = "<rect x=\"" + std::to_string(kLegendLeft) + "\" y=\"2\" width=\"" +
                      std::to_string(kLegendBarWidth) + "\" height=\"14\" fill=\"url(#" +
                      kMagmaGradientId + ")\" stroke=\"#888\" stroke-width=\"0.5\"/>";
    // Five ticks at 0, 1/4, ..., 1 of the scale (only the ends when there is no scale);
    // the last saturates, so it reads "≥".
    std::string ticks, labels;
    for (int k = 0; k <= kTicks; ++k) {
        if (!positive && k > 0 && k < kTicks) continue;
        std::string x = std::to_string(kLegendLeft + kLegendBarWidth * k / kTicks);
        std::string label = positive ? formatShort(scaleLsb * k / kTicks, 2) : "0";
        if (k == kTicks) label = positive ? "\xE2\x89\xA5" + label : "&gt;0";
        ticks += "M" + x + " 16v4";
        labels += "<text x=\"" + x + "\" y=\"30\">" + label + "</text>";
    }
    svg += "<path d=\"" + ticks + "\" stroke=\"currentColor\"/>";
    return svg +
           "<g font-family=\"sans-serif\" font-size=\"10\" fill=\"currentColor\" "
           "text-anchor=\"middle\">" +
           labels + "<text x=\"" + std::to_string(kLegendLeft + kLegendBarWidth + 14) +
           "\" y=\"30\" text-anchor=\"start\">LSB</text></g>";
}

}  // namespace

std::string magmaLegendSymbols(const std::vector<MagmaLegend>& legends) {
    std::string svg = "<linearGradient id=\"" + std::string(kMagmaGradientId) + "\">";
    for (std::size_t k = 0; k < kMagmaStops.size(); ++k) {
        double offset = static_cast<double>(k) / static_cast<double>(kMagmaStops.size() - 1);
        svg += "<stop offset=\"" + formatShort(offset, 4) + "\" stop-color=\"" +
               hexColor(kMagmaStops[k]) + "\"/>";
    }
    svg += "</linearGradient>";
    const std::string viewBox =
        "0 0 " + std::to_string(kLegendWidth) + " " + std::to_string(kLegendHeight);
    for (const MagmaLegend& legend : legends)
        svg += "<symbol id=\"" + svgId(legend.id) + "\" viewBox=\"" + viewBox + "\">" +
               legendBody(legend.scaleLsb) + "</symbol>";
    return svg;
}

std::string magmaLegendUse(const MagmaLegend& legend) {
    const bool positive = positiveScale(legend.scaleLsb);
    return "<svg width=\"" + std::to_string(kLegendWidth) + "\" height=\"" +
           std::to_string(kLegendHeight) + "\" role=\"img\" aria-label=\"error scale, 0 to " +
           (positive ? formatShort(legend.scaleLsb, 3) : "0") +
           " LSB\" class=\"legend\"><use href=\"#" + svgId(legend.id) + "\"/></svg>";
}

namespace {

// The cause legend's layout, 256 wide, in lines of 14: the grey's text over two (a line of
// it is wider than 256 in some sans-serif fonts), then the causes two to a line, each a
// 10 x 10 swatch and its name.
constexpr int kCauseLegendHeight = 56, kCauseLine = 14, kCauseColumn = 128, kCauseText = 15;
constexpr Rgb8 kInsideBandSwatch = {0x3c, 0x3c, 0x3c};  // causeMask's grey, mid-way
constexpr Cause kCauses[] = {Cause::coverage, Cause::color, Cause::depth, Cause::texture};

std::string swatch(int x, int line, const Rgb8& rgb) {
    return "<rect x=\"" + std::to_string(x) + ".5\" y=\"" + std::to_string(line * kCauseLine + 2) +
           ".5\" width=\"10\" height=\"10\" fill=\"" + hexColor(rgb) + "\"/>";
}

std::string label(int x, int line, std::string_view text) {
    return "<text x=\"" + std::to_string(x + kCauseText) + "\" y=\"" +
           std::to_string(line * kCauseLine + 11) + "\">" + std::string(text) + "</text>";
}

}  // namespace

std::string causeLegendSymbol(std::string_view id) {
    std::string svg = "<symbol id=\"" + svgId(id) + "\" viewBox=\"0 0 " +
                      std::to_string(kLegendWidth) + " " + std::to_string(kCauseLegendHeight) +
                      "\"><g stroke=\"#888\">" + swatch(0, 0, kInsideBandSwatch);
    std::string labels = label(0, 0, "inside the band") + label(0, 1, "(the driver image, dimmed)");
    for (std::size_t k = 0; k < std::size(kCauses); ++k) {
        const int x = static_cast<int>(k % 2) * kCauseColumn, line = 2 + static_cast<int>(k / 2);
        svg += swatch(x, line, causeColor(kCauses[k]));
        labels += label(x, line, causeName(kCauses[k]));
    }
    return svg + "</g><g font-family=\"sans-serif\" font-size=\"11\" fill=\"currentColor\">" +
           labels + "</g></symbol>";
}

std::string causeLegendUse(std::string_view id) {
    std::string names;
    for (Cause c : kCauses) names += std::string(", ") + causeName(c);
    return "<svg width=\"" + std::to_string(kLegendWidth) + "\" height=\"" +
           std::to_string(kCauseLegendHeight) +
           "\" role=\"img\" aria-label=\"cause mask: inside the band (the driver image, dimmed)" +
           names + "\" class=\"legend\"><use href=\"#" + svgId(id) + "\"/></svg>";
}

}  // namespace shadecheck
