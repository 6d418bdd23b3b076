// The report beyond the conformance rows, for one case: the interpolation artefacts of a lit
// mesh (each source's Gouraud image against its Phong image and against the analytic truth)
// and each driver's image against every other driver's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coverage_regions.h"
#include "driver_pairs.h"
#include "image.h"
#include "image_store.h"
#include "run_report.h"

namespace shadecheck {

// Largest, mean and 99th percentile of per-pixel differences in LSB (image left empty).
DifferenceStats differenceStats(const std::vector<float>& perPixelLsb);

// The positive part of (phong - gouraud) Rec. 709 luma (of the 8-bit values as stored),
// summed over the pixels, relative to the sum of phong's luma; 0 where phong is black.
double highlightEnergyLost(const Image& gouraud, const Image& phong);

// One source's drawing of a variant: its image (and where it was written), or why there is
// none ("skip, <reason>", "crash, <reason>").
struct VariantDrawing {
    std::optional<Image> image;
    std::string imagePath;  // relative to the run folder
    std::string failure;
};

// What one source ("reference", or "backend path") drew of a case's two variants.
struct SourceVariants {
    std::string source;
    VariantDrawing gouraud, phong;
};

// The artefacts of one source; `truth` (with its path) where the case has an analytic truth.
// Its difference maps are written to `store` on the heatmap scale. With `regions`
// (caseRegions of the case), each difference from the truth is also split into silhouette and
// interior.
InterpolationArtefacts interpolationArtefacts(ImageStore& store, double heatmapLsb,
                                              const std::string& caseId,
                                              const SourceVariants& drawn, const Image* truth,
                                              const std::string& truthPath,
                                              const CoverageRegions* regions = nullptr);

// Every pair of the case's judged driver images (in the given order, a before b), with a
// difference map where they differ.
std::vector<DriverDifference> driverDifferences(ImageStore& store, double heatmapLsb,
                                                const std::string& caseId,
                                                const std::vector<JudgedImage>& images);

}  // namespace shadecheck
