// The report beyond the conformance rows: the analytic truth of every case, each driver's
// image against every other driver's, the band's width, the magnified worst region and the
// float error maps of every row, and the interpolation artefacts of lit meshes (Gouraud
// against Phong against the analytic truth, for the reference and for every driver).
//
// The drivers draw the Gouraud and Phong variants through their workers like any case: the
// variants are appended to the prepared cases before the workers fork, so the worker
// protocol does not change, and their rows are taken out of the results before the report
// is written (they are never conformance rows).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "band.h"
#include "driver_pairs.h"
#include "image.h"
#include "judge.h"
#include "run_report.h"
#include "worker.h"

namespace shadecheck {

// Largest, mean and 99th percentile of per-pixel differences in LSB (image left empty).
DifferenceStats differenceStats(const std::vector<float>& perPixelLsb);

// The positive part of (phong - gouraud) Rec. 709 luma (of the 8-bit values as stored),
// summed over the pixels, relative to the sum of phong's luma; 0 where phong is black.
double highlightEnergyLost(const Image& gouraud, const Image& phong);

// Whether the Gouraud/Phong comparison means something for the case: lighting on, a lit
// tessellated surface (torus, sphere or plane grid), no normal map (which Gouraud cannot
// express) and a positive case (a negative case's reference is perturbed on purpose).
bool hasInterpolationVariants(const Case& c);

// Whether the analytic renderer draws the case as the drivers must: it lights the exact
// surfaces but applies no texture and no normal map (reference/analytic.h), so a case with
// either has no analytic truth.
bool hasAnalyticTruth(const Case& c);

// The id of a case's variant: "<id>~gouraud" or "<id>~phong" ('~' never occurs in a case id
// made from a file path, so the two cannot collide).
bool isVariantId(const std::string& id);

class ReportExtras {
  public:
    ReportExtras(std::string outDir, std::ostream& err, double heatmapScaleLsb,
                 double bandWidthScaleLsb);

    // Appends the Gouraud (shade model smooth) and Phong variants of every case that
    // hasInterpolationVariants; call after loading the cases, before the workers fork.
    void addVariants(std::vector<PreparedCase>& cases);

    // For a judged row (from judgeImage): writes its band width image, its magnified worst
    // region and its float error maps (EXR channels bandwidth, error, excess), and keeps the
    // driver's image for the comparisons.
    void judged(const BandImage& band, const Image& driver, const Judgement& j, CaseResult& r);

    // At the end of a case: the analytic truth for its rows and the driver differences (none
    // for a negative case: its band is perturbed on purpose).
    void afterCase(const PreparedCase& pc, std::vector<CaseResult>& results);

    // Before the report is written: takes the variant rows out of report.results, fills
    // report.artefacts and report.driverDifferences, and sets report.runFolder.
    void finish(RunReport& report);

  private:
    std::string writePng(const std::string& caseId, const std::string& name, const Image& img);
    std::string writeExr(const std::string& caseId, const std::string& name, int width, int height,
                         const std::vector<float>& values);
    DifferenceStats compare(const std::string& caseId, const std::string& name, const Image& a,
                            const Image& b);
    void addArtefacts(RunReport& report, const std::string& caseId,
                      const std::vector<CaseResult>& variantRows);

    std::string outDir_;
    std::ostream& err_;
    double heatmapScaleLsb_;
    double bandWidthScaleLsb_;
    std::vector<std::string> variantBases_;   // the cases with variants, in order
    std::map<std::string, Image> truth_;      // case id -> analytic image (those cases)
    std::map<std::string, Image> reference_;  // variant id -> the reference's image
    // case id -> the judged driver images: this case's, or every variant's until finish.
    std::map<std::string, std::vector<JudgedImage>> drivers_;
    std::vector<DriverDifference> differences_;
};

}  // namespace shadecheck
