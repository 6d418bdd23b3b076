#include "coverage_regions.h"

#include <algorithm>

#include "analytic.h"
#include "pipeline.h"

namespace shadecheck {

std::size_t CoverageRegions::count(Region r) const {
    return static_cast<std::size_t>(std::count(region.begin(), region.end(), r));
}

CoverageRegions coverageRegions(int width, int height, const std::vector<std::uint8_t>& exact,
                                const std::vector<TessellatedCoverage>& tessellated) {
    CoverageRegions out{width, height, {}};
    out.region.resize(std::min(exact.size(), tessellated.size()), Region::silhouette);
    for (std::size_t p = 0; p < out.region.size(); ++p) {
        if (exact[p] && tessellated[p] == TessellatedCoverage::covered)
            out.region[p] = Region::interior;
        else if (!exact[p] && tessellated[p] == TessellatedCoverage::none)
            out.region[p] = Region::background;
    }
    return out;
}

std::vector<TessellatedCoverage> tessellatedCoverage(const Case& c, const SceneGeometry& geometry) {
    // Unlit white objects on a black background: the red channel's band is 1 where the
    // surface surely covers the pixel, 0 where it surely does not, and spans both otherwise.
    // Flat, so that each triangle's one color is evaluated once: the shade model changes no
    // coverage and no depth.
    Case coverage = c;
    coverage.background = {0.0, 0.0, 0.0, 0.0};
    coverage.render.lighting = false;
    coverage.render.shadeModel = ShadeModel::flat;
    coverage.perturbations.clear();
    for (Object& o : coverage.objects) {
        o.color = {1.0, 1.0, 1.0, 1.0};
        o.texture.reset();
        o.normalMap.reset();
    }
    // The case's geometry in white: an object's color is only its vertices' color.
    SceneGeometry white = geometry;
    for (Vertex& v : white.vertices) std::fill(std::begin(v.color), std::end(v.color), 1.0f);
    BandImage band = renderReference(coverage, white, PrecisionProfile{});
    std::vector<TessellatedCoverage> out(band.size(), TessellatedCoverage::maybe);
    for (std::size_t p = 0; p < band.size(); ++p) {
        if (band.lo[p * 4] > 0.5f)
            out[p] = TessellatedCoverage::covered;
        else if (band.hi[p * 4] < 0.5f)
            out[p] = TessellatedCoverage::none;
    }
    return out;
}

CoverageRegions caseRegions(const Case& c, const SceneGeometry& geometry) {
    return coverageRegions(c.width, c.height, analyticCoverage(c),
                           tessellatedCoverage(c, geometry));
}

CoverageSplit splitByRegion(const std::vector<float>& perPixelLsb, const CoverageRegions& regions) {
    CoverageSplit split;
    std::size_t over[2] = {0, 0};
    double sum[2] = {0.0, 0.0};
    const std::size_t n = std::min(perPixelLsb.size(), regions.region.size());
    for (std::size_t p = 0; p < n; ++p) {
        if (regions.region[p] == Region::background) {
            ++split.backgroundPixels;
            continue;
        }
        const int k = regions.region[p] == Region::interior ? 0 : 1;
        RegionStats& s = k == 0 ? split.interior : split.silhouette;
        const double d = perPixelLsb[p];
        ++s.pixels;
        s.maxLsb = std::max(s.maxLsb, d);
        sum[k] += d;
        over[k] += d > 1.0;
    }
    for (int k = 0; k < 2; ++k) {
        RegionStats& s = k == 0 ? split.interior : split.silhouette;
        if (s.pixels == 0) continue;
        s.meanLsb = sum[k] / static_cast<double>(s.pixels);
        s.fractionOver1Lsb = static_cast<double>(over[k]) / static_cast<double>(s.pixels);
    }
    return split;
}

}  // namespace shadecheck
