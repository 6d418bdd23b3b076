// The images of one judged conformance row beside the driver's image: its error heatmap
// and cause mask, the band's width, the float error maps (OpenEXR) and the worst region
// magnified.
#pragma once

#include "band.h"
#include "image.h"
#include "image_store.h"
#include "judge.h"
#include "run_report.h"

namespace shadecheck {

// The fixed scales of the images, in LSB: the heatmaps saturate at heatmapLsb, the band's
// width at bandWidthLsb.
struct ImageScales {
    double heatmapLsb = 16.0;
    // Most bands are under 2 LSB wide; a coverage-ambiguous one spans 0..255 and saturates.
    double bandWidthLsb = 4.0;
};

// The name a row's images start with: "backend" or "backend-path".
std::string rowImageBase(const std::string& backend, const std::string& path);

// Writes the row's images and sets their paths in `r` (r.caseId, backend, path and status
// set): a passing row gets its heatmap only, and a row with no pixel outside its band (a
// pass, or an unexpected pass) no cause mask. The driver's image itself (r.driverImage) is
// the caller's: a run writes it before the band is ready (case_run.cpp).
void writeRowImages(ImageStore& store, const ImageScales& scales, const BandImage& band,
                    const Image& driver, const PixelJudgement& j, CaseResult& r);

}  // namespace shadecheck
