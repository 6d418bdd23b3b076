#include "artefacts.h"

#include <algorithm>
#include <cmath>

#include "error_images.h"

namespace shadecheck {
namespace {

double luma(const std::uint8_t* p) {
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// A source ("backend path") as part of an image's name: "backend_path".
std::string inName(std::string source) {
    std::replace(source.begin(), source.end(), ' ', '_');
    return source;
}

// a against b: the statistics (and their split by `regions` where given), and their
// difference map where there is one.
DifferenceStats compare(ImageStore& store, double heatmapLsb, const std::string& caseId,
                        const std::string& name, const Image& a, const Image& b,
                        const CoverageRegions* regions = nullptr,
                        std::optional<CoverageSplit>* split = nullptr) {
    std::vector<float> d = differenceLsb(a, b);
    DifferenceStats s = differenceStats(d);
    if (regions && split && !d.empty() && regions->region.size() == d.size())
        *split = splitByRegion(d, *regions);
    if (!d.empty()) s.image = store.png(caseId, name, lsbHeatmap(d, a.width, a.height, heatmapLsb));
    return s;
}

}  // namespace

DifferenceStats differenceStats(const std::vector<float>& perPixelLsb) {
    DifferenceStats s;
    if (perPixelLsb.empty()) return s;
    // One pass for the largest and the sum (exact for differences of 8-bit values, which are
    // whole numbers), and a selection, not a sort, for the percentile.
    double sum = 0.0;
    float largest = perPixelLsb.front();
    for (float v : perPixelLsb) {
        sum += v;
        largest = std::max(largest, v);
    }
    s.maxLsb = largest;
    s.meanLsb = sum / static_cast<double>(perPixelLsb.size());
    // The smallest value that at least 99% of the pixels do not exceed.
    const auto rank =
        static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(perPixelLsb.size())));
    std::vector<float> values = perPixelLsb;
    const auto at =
        values.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(rank, 1) - 1);
    std::nth_element(values.begin(), at, values.end());
    s.p99Lsb = *at;
    return s;
}

double highlightEnergyLost(const Image& gouraud, const Image& phong) {
    if (gouraud.width != phong.width || gouraud.height != phong.height) return 0.0;
    double lost = 0.0, total = 0.0;
    for (int y = 0; y < phong.height; ++y)
        for (int x = 0; x < phong.width; ++x) {
            double p = luma(phong.pixel(x, y)), g = luma(gouraud.pixel(x, y));
            lost += std::max(0.0, p - g);
            total += p;
        }
    return total > 0.0 ? lost / total : 0.0;
}

InterpolationArtefacts interpolationArtefacts(ImageStore& store, double heatmapLsb,
                                              const std::string& caseId,
                                              const SourceVariants& drawn, const Image* truth,
                                              const std::string& truthPath,
                                              const CoverageRegions* regions) {
    InterpolationArtefacts a;
    a.caseId = caseId;
    a.source = drawn.source;
    a.gouraudImage = drawn.gouraud.imagePath;
    a.phongImage = drawn.phong.imagePath;
    if (!drawn.gouraud.image)
        a.notExpressible = "Gouraud: " + drawn.gouraud.failure;
    else if (!drawn.phong.image)
        a.notExpressible = "Phong: " + drawn.phong.failure;
    if (!drawn.gouraud.image || !drawn.phong.image) return a;
    const Image& g = *drawn.gouraud.image;
    const Image& p = *drawn.phong.image;
    const std::string name =
        drawn.source == "reference" ? "reference" : "artefacts-" + inName(drawn.source);
    a.gouraudPhong = compare(store, heatmapLsb, caseId, name + "-gouraud-vs-phong", g, p);
    if (truth) {
        a.truthImage = truthPath;
        a.gouraudTruth = compare(store, heatmapLsb, caseId, name + "-gouraud-vs-truth", g, *truth,
                                 regions, &a.gouraudTruthRegions);
        a.phongTruth = compare(store, heatmapLsb, caseId, name + "-phong-vs-truth", p, *truth,
                               regions, &a.phongTruthRegions);
    }
    a.highlightEnergyLost = highlightEnergyLost(g, p);
    return a;
}

std::vector<DriverDifference> driverDifferences(ImageStore& store, double heatmapLsb,
                                                const std::string& caseId,
                                                const std::vector<JudgedImage>& images) {
    std::vector<DriverDifference> differences;
    for (std::size_t a = 0; a < images.size(); ++a)
        for (std::size_t b = a + 1; b < images.size(); ++b) {
            DriverDifference d = compareDrivers(caseId, images[a], images[b]);
            // An image only where they differ: identical pairs are most of them.
            if (d.pixelsDiffering > 0) {
                const Image& ia = images[a].image;
                d.stats.image = store.png(caseId, "diff-" + inName(d.a) + "-vs-" + inName(d.b),
                                          lsbHeatmap(differenceLsb(ia, images[b].image), ia.width,
                                                     ia.height, heatmapLsb));
            }
            differences.push_back(std::move(d));
        }
    return differences;
}

}  // namespace shadecheck
