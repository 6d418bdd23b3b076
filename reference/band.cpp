#include "band.h"

#include <cmath>
#include <utility>

#include "parallel.h"

namespace shadecheck {

const char* causeName(Cause c) {
    switch (c) {
        case Cause::none:
            return "none";
        case Cause::color:
            return "color";
        case Cause::coverage:
            return "coverage";
        case Cause::depth:
            return "depth";
        case Cause::texture:
            return "texture";
    }
    return "none";
}

Image BandImage::nominalImage() const {
    Image image(width, height);
    // Split over the cores: at 1024 x 1024 this was a tenth of the nominal image's time, on
    // one thread.
    parallelFor(nominal.size(), 1 << 18, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) image.rgba[i] = toUnorm8(nominal[i]);
    });
    return image;
}

namespace {

// Whether every value is a finite number: one pass the compiler can vectorize, the common
// case of a judge, which asks for every row.
bool allFinite(const std::vector<float>& values) {
    bool finite = true;
    for (float v : values) finite &= std::isfinite(v);
    return finite;
}

}  // namespace

std::optional<NonFiniteValue> firstNonFinite(const BandImage& b) {
    if (allFinite(b.nominal) && allFinite(b.lo) && allFinite(b.hi)) return std::nullopt;
    for (std::size_t i = 0; i < b.size() * 4; ++i)
        for (const auto& [plane, values] :
             {std::pair{"nominal", &b.nominal}, std::pair{"lo", &b.lo}, std::pair{"hi", &b.hi}}) {
            const float v = (*values)[i];
            if (std::isfinite(v)) continue;
            const std::size_t pixel = i / 4;
            return NonFiniteValue{static_cast<int>(pixel % b.width),
                                  static_cast<int>(pixel / b.width), static_cast<int>(i % 4), plane,
                                  v};
        }
    return std::nullopt;
}

std::string describe(const NonFiniteValue& v) {
    const char* channel[] = {"R", "G", "B", "A"};
    const std::string value = std::isnan(v.value) ? "nan" : v.value > 0.f ? "inf" : "-inf";
    return std::string(kNonFiniteReference) + v.plane + " of channel " + channel[v.channel] +
           " at pixel (" + std::to_string(v.x) + ", " + std::to_string(v.y) + ") is " + value;
}

void flipRows(BandImage& b) {
    for (int y = 0; y < b.height / 2; ++y)
        for (int x = 0; x < b.width; ++x) {
            std::size_t p = b.index(x, y), q = b.index(x, b.height - 1 - y);
            for (int k = 0; k < 4; ++k) {
                std::swap(b.nominal[p * 4 + k], b.nominal[q * 4 + k]);
                std::swap(b.lo[p * 4 + k], b.lo[q * 4 + k]);
                std::swap(b.hi[p * 4 + k], b.hi[q * 4 + k]);
            }
            std::swap(b.widest[p], b.widest[q]);
            std::swap(b.coverageAmbiguous[p], b.coverageAmbiguous[q]);
        }
}

}  // namespace shadecheck
