#include "driver_pairs.h"

#include <algorithm>
#include <array>

#include "artefacts.h"
#include "error_images.h"
#include "judge.h"

namespace shadecheck {
namespace {

constexpr std::array<Cause, 5> kCauses = {Cause::none, Cause::color, Cause::coverage, Cause::depth,
                                          Cause::texture};

// Why two in-band values at pixel p may differ: the cause of the wider band there.
Cause allowedCause(const JudgedImage& a, const JudgedImage& b, std::size_t p) {
    return b.bandWidth[p] > a.bandWidth[p] ? b.widest[p] : a.widest[p];
}

}  // namespace

JudgedImage judgedImage(std::string source, const BandImage& band, const Image& driver) {
    JudgedImage j;
    j.source = std::move(source);
    j.image = driver;
    if (band.width != driver.width || band.height != driver.height) return j;
    j.inBand.assign(band.size(), 1);
    j.bandWidth.assign(band.size(), 0.f);
    j.widest = band.widest;
    for (std::size_t p = 0; p < band.size(); ++p)
        for (std::size_t ch = 0; ch < 4; ++ch) {
            const std::size_t i = p * 4 + ch;
            j.bandWidth[p] = std::max(j.bandWidth[p], band.hi[i] - band.lo[i]);
            if (!withinBand(driver.rgba[i], band.lo[i], band.hi[i])) j.inBand[p] = 0;
        }
    return j;
}

DriverDifference compareDrivers(const std::string& caseId, const JudgedImage& a,
                                const JudgedImage& b) {
    DriverDifference d;
    d.caseId = caseId;
    d.a = a.source;
    d.b = b.source;
    const std::vector<float> lsb = differenceLsb(a.image, b.image);
    d.stats = differenceStats(lsb);
    const std::size_t pixels = lsb.size();
    const bool judged = a.inBand.size() == pixels && b.inBand.size() == pixels;
    std::array<AllowedDifference, kCauses.size()> allowed{};
    std::vector<float> outside;
    float worst = -1.f;
    for (std::size_t p = 0; p < pixels; ++p) {
        if (lsb[p] <= 0.f) continue;
        ++d.pixelsDiffering;
        const bool aIn = judged && a.inBand[p], bIn = judged && b.inBand[p];
        if (aIn && bIn) {
            AllowedDifference& w = allowed[static_cast<std::size_t>(allowedCause(a, b, p))];
            ++w.pixels;
            w.maxLsb = std::max(w.maxLsb, static_cast<double>(lsb[p]));
            continue;
        }
        outside.push_back(lsb[p]);
        if (lsb[p] > worst) {
            worst = lsb[p];
            d.worstX = static_cast<int>(p % static_cast<std::size_t>(a.image.width));
            d.worstY = static_cast<int>(p / static_cast<std::size_t>(a.image.width));
            d.worstOutside = !aIn && !bIn ? "both" : !aIn ? "a" : "b";
        }
    }
    for (Cause c : kCauses) {
        AllowedDifference w = allowed[static_cast<std::size_t>(c)];
        w.cause = c;
        if (w.pixels > 0) d.withinBands.push_back(w);
    }
    d.pixelsOutsideBand = outside.size();
    d.outsideBand = differenceStats(outside);
    return d;
}

}  // namespace shadecheck
