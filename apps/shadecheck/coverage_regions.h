// Where a tessellated image and the analytic truth differ by geometry and where by shading:
// the silhouette, the pixels that the tessellated and the exact surface cover differently
// (or that a conformant rasterizer may cover or not), and the interior, the pixels both
// surely cover. A difference split so keeps one silhouette pixel (a max of 255) from hiding
// the interpolation artefact of the interior.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "case.h"
#include "geometry.h"
#include "run_report.h"

namespace shadecheck {

enum class Region : std::uint8_t { background, interior, silhouette };

struct CoverageRegions {
    int width = 0, height = 0;
    std::vector<Region> region;  // per pixel, row 0 the top

    std::size_t count(Region r) const;
};

// What the tessellated surface covers, per pixel: surely, surely not, or either (its
// center within the snapping distance of an outline edge).
enum class TessellatedCoverage : std::uint8_t { none, maybe, covered };

// The regions from the exact surface's coverage (analyticCoverage) and the tessellated one's:
// interior where both surely cover, background where neither does, silhouette elsewhere.
CoverageRegions coverageRegions(int width, int height, const std::vector<std::uint8_t>& exact,
                                const std::vector<TessellatedCoverage>& tessellated);

// The tessellated surface's coverage: the reference's band of the case drawn unlit in white
// on black, untextured, at the spec's minimum precision (PrecisionProfile{}); a pixel whose
// band reaches both sides of one half may be covered or not.
std::vector<TessellatedCoverage> tessellatedCoverage(const Case& c, const SceneGeometry& geometry);

// Both of the above for the case, whose geometry (buildGeometry(c)) is given.
CoverageRegions caseRegions(const Case& c, const SceneGeometry& geometry);

// Per-pixel differences in LSB (differenceLsb) summed up per region.
CoverageSplit splitByRegion(const std::vector<float>& perPixelLsb, const CoverageRegions& regions);

}  // namespace shadecheck
