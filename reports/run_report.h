// What a run produced, as the report writers read it: results.json (schema 1, DESIGN.md),
// junit.xml and index.html are all written from this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "backend_info.h"
#include "judge.h"
#include "probe_report.h"

namespace shadecheck {

enum class Status { pass, fail, skip, crash, timeout, expectedFail, unexpectedPass, flake };
// The schema's spelling: "pass", "expected-fail", ...
const char* statusName(Status s);
// An unexpected outcome makes the run exit 1.
bool isUnexpected(Status s);

struct CaseResult {
    std::string caseId;
    std::string casePath;
    std::string summary;
    std::string backend;
    // Which of the backend's paths drew the image: "fixed-function" or "glsl" for OpenGL
    // (a case that both can express runs on both, one row each), "glsl" for Vulkan (GLSL
    // compiled to SPIR-V), "cpu" for reference and analytic. A row is identified by
    // (case, backend, path): see resultKey.
    std::string path;
    Status status = Status::skip;
    std::string reason;
    // Where the baseline (--baseline) names this row as a known failure, a flake or a skip:
    // "FILE:LINE: the reason written above the entry"; empty otherwise.
    std::string baseline;
    // For a negative case (expect = "fail"): the change the reference was rendered with,
    // e.g. "material.shininess 32 -> 33"; empty otherwise.
    std::string perturbation;
    // What the judge said of the image (judge.h); nothing where there was no image.
    Judgement judgement;
    double timeMs = 0.0;
    // Images, relative to the run's folder; empty where there is none.
    std::string referenceImage;
    std::string driverImage;
    std::string heatmapImage;  // error against the nominal value, on a fixed LSB scale
    std::string maskImage;     // pixels outside the band, colored by cause
    // How the reference arrives at the worst pixel, stage by stage (reference/trace_text.h),
    // with the driver's value: failing rows only; empty otherwise.
    std::string worstTrace;
    // The analytic truth (the exact surfaces, ray-cast once per case in the parent).
    std::string analyticImage;
    // The band's width, hi - lo of the widest channel in LSB, on a fixed scale.
    std::string bandWidthImage;
    // The worst region magnified (nearest neighbour, with the pixel grid).
    std::string zoomReferenceImage;
    std::string zoomDriverImage;
    std::string zoomHeatmapImage;
    // The float error maps as OpenEXR: channels error, excess and band width, in LSB.
    std::string errorExr;
};

// "case backend path": what identifies a row across runs (compare, merge, baselines).
std::string resultKey(const CaseResult& r);

// A case file that could not be read: an Error located in the file (its further problems
// with it), shown by formatError as "file:line:col: message".
using CaseError = Error;

// The case file a CaseError is about ("" if it names none).
inline const std::string& caseFileOf(const CaseError& e) {
    static const std::string none;
    return e.location ? e.location->file : none;
}

// A backend that could not start on this machine: all its cases are skipped, with the reason.
struct SkippedBackend {
    std::string name;
    std::string reason;
};

// A difference summed up over one region of the image (apps/shadecheck/coverage_regions.h).
struct RegionStats {
    std::size_t pixels = 0;
    double maxLsb = 0.0;
    double meanLsb = 0.0;
    double fractionOver1Lsb = 0.0;  // of the region's pixels, those off by more than 1 LSB
};

// An image against the analytic truth, split by coverage: the silhouette (the tessellated and
// the exact surface cover the pixel differently, or either may: geometry) and the interior
// (both surely cover: shading); the pixels neither covers are counted apart.
struct CoverageSplit {
    RegionStats silhouette, interior;
    std::size_t backgroundPixels = 0;
};

// Two images of the same size compared pixel by pixel, in LSB (largest channel).
struct DifferenceStats {
    double maxLsb = 0.0;
    double meanLsb = 0.0;
    double p99Lsb = 0.0;  // the 99th percentile
    std::string image;    // heatmap on the run's fixed scale; empty if not written
};

// Gouraud (smooth) against Phong against the analytic truth, for one case with a lit mesh
// and one source: "reference", or a backend and path.
struct InterpolationArtefacts {
    std::string caseId;
    std::string source;
    // Empty where the source drew both variants; else why not (e.g. Phong on fixed function).
    std::string notExpressible;
    std::string gouraudImage, phongImage, truthImage;
    DifferenceStats gouraudPhong, gouraudTruth, phongTruth;
    // The differences from the truth split by coverage, where the run knows the regions.
    std::optional<CoverageSplit> gouraudTruthRegions, phongTruthRegions;
    // The specular highlight energy Gouraud loses: the sum over pixels of the positive part
    // of (Phong - Gouraud) luminance, relative to the sum of Phong's luminance.
    double highlightEnergyLost = 0.0;
};

// Differing pixels where both drivers are inside their bands, by what lets them differ:
// the cause that widened the wider of the two bands there (coverage: an edge either may draw;
// depth; texture; color), or none: both bands are the nominal value, and either integer next
// to it is conformant.
struct AllowedDifference {
    Cause cause = Cause::none;
    std::size_t pixels = 0;
    double maxLsb = 0.0;
};

// Two drivers' images of the same case, against each other.
struct DriverDifference {
    std::string caseId;
    std::string a, b;  // "backend path"
    std::size_t pixelsDiffering = 0;
    DifferenceStats stats;  // over every pixel, with the heatmap of |a - b|
    // The differing pixels where both are inside their bands, one entry per cause that has
    // any, in the order of Cause.
    std::vector<AllowedDifference> withinBands;
    // The differing pixels where one or both are outside their own bands: the differences a
    // band does not explain, and so the pair's largest difference that means something.
    std::size_t pixelsOutsideBand = 0;
    DifferenceStats outsideBand;  // over those pixels only (no image)
    // The largest of those: where, and which is outside: "a", "b" or "both"; x < 0 if none.
    int worstX = -1, worstY = -1;
    std::string worstOutside;
};

struct RunReport {
    std::string toolVersion;
    std::vector<BackendInfo> backends;  // those that started
    std::vector<SkippedBackend> skippedBackends;
    std::vector<CaseResult> results;
    std::vector<CaseError> caseErrors;
    double heatmapScaleLsb = 0.0;    // the heatmap's full scale
    double bandWidthScaleLsb = 0.0;  // the band width image's full scale
    std::vector<InterpolationArtefacts> artefacts;
    std::vector<DriverDifference> driverDifferences;
    // The probes of the run's backends (probe_report.h), shown in index.html and written as
    // probe.json; none in a run that --filter or --fraction narrows (a ctest entry per case).
    std::optional<ProbeRun> probes;
    // The run folder as an absolute path (junit.xml's attachments name their files by it,
    // as the Jenkins plugin asks); empty: the paths stay relative to the run folder.
    std::string runFolder;
};

}  // namespace shadecheck
