// Driver against driver, told apart by what each one's band allows (issue 11, deliverable
// 11): two conformant drivers may draw an edge pixel either way, so a difference means
// something only where one of them is outside its band.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "band.h"
#include "image.h"
#include "run_report.h"

namespace shadecheck {

// One driver's image of a case with what the pair comparison needs from its judgement.
struct JudgedImage {
    std::string source;  // "backend path"
    Image image;
    // Per pixel: 1 where every channel is within the driver's own band (judge.h's
    // withinBand, whatever the judge's mode), the band's width (widest channel, hi - lo, in
    // [0, 1]), and the cause that widened it most (BandImage::widest).
    std::vector<std::uint8_t> inBand;
    std::vector<float> bandWidth;
    std::vector<Cause> widest;
};

JudgedImage judgedImage(std::string source, const BandImage& band, const Image& driver);

// a against b: every differing pixel, those both bands allow (by cause) and those one band
// does not, with the largest of these. The heatmap (stats.image) is left to the caller.
DriverDifference compareDrivers(const std::string& caseId, const JudgedImage& a,
                                const JudgedImage& b);

}  // namespace shadecheck
