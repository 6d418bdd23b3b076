#include "sample_report.h"

namespace shadecheck::testing {
namespace {

CaseResult result(const std::string& caseId, const std::string& backend, Status status,
                  const std::string& reason) {
    CaseResult r;
    r.caseId = caseId;
    r.casePath = "cases/" + caseId + ".toml";
    r.summary = "summary of " + caseId;
    r.backend = backend;
    r.path = backend.starts_with("gl-") ? "fixed-function" : "glsl";
    r.status = status;
    r.reason = reason;
    return r;
}

// A compared result: numbers, images and a worst pixel.
CaseResult compared(const std::string& caseId, const std::string& backend, Status status,
                    const std::string& reason, std::size_t outside, double maxError) {
    CaseResult r = result(caseId, backend, status, reason);
    r.judgement.pixels = 4096;
    r.judgement.pixelsOutsideBand = outside;
    r.judgement.maxErrorLsb = maxError;
    r.judgement.meanErrorLsb = 0.25;
    r.judgement.exact = outside == 0 && maxError <= 0.5;
    r.timeMs = 12.5;
    std::string stem = caseId + "/" + backend;
    r.referenceImage = caseId + "/reference.png";
    r.driverImage = stem + ".png";
    r.heatmapImage = stem + ".heatmap.png";
    r.maskImage = stem + ".mask.png";
    r.analyticImage = caseId + "/analytic.png";
    r.bandWidthImage = stem + ".band.png";
    r.zoomReferenceImage = stem + ".zoom-reference.png";
    r.zoomDriverImage = stem + ".zoom-driver.png";
    r.zoomHeatmapImage = stem + ".zoom-heatmap.png";
    r.errorExr = stem + ".error.exr";
    r.judgement.worst.x = 10;
    r.judgement.worst.y = 20;
    r.judgement.worst.nominal = {0.5f, 0.25f, 0.125f, 1.0f};
    r.judgement.worst.lo = {0.49f, 0.24f, 0.12f, 1.0f};
    r.judgement.worst.hi = {0.51f, 0.26f, 0.13f, 1.0f};
    r.judgement.worst.driver = {128, 64, outside > 0 ? 40 : 32, 255};
    r.judgement.worst.errorLsb = static_cast<float>(maxError);
    r.judgement.worst.cause = outside > 0 ? Cause::color : Cause::none;
    return r;
}

}  // namespace

RunReport sampleReport() {
    RunReport report;
    report.toolVersion = "0.1.0-test";
    report.heatmapScaleLsb = 4.0;
    report.bandWidthScaleLsb = 8.0;

    BackendInfo gl;
    gl.name = "gl-llvmpipe";
    gl.api = "opengl";
    gl.driver = "llvmpipe";
    gl.renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
    gl.version = "4.5 (Compatibility Profile) Mesa 22.3.6";
    gl.precision.reasons.subpixel = "Mesa llvmpipe (documented)";
    gl.precision.reasons.filteredValue = "the format's";
    BackendInfo vk;
    vk.name = "vk-lavapipe";
    vk.api = "vulkan";
    vk.driver = "lavapipe";
    vk.renderer = "llvmpipe <LLVM> & co";
    vk.version = "1.3.230";
    vk.precision.subpixelBits = 4;
    vk.precision.subtexelBits = 6;
    vk.precision.colorBits = 8;
    vk.precision.relativeError = 2e-5;
    vk.precision.provokingVertex = PrecisionProfile::ProvokingVertex::first;
    vk.precision.filteredValueBits = 0;
    vk.precision.reasons.subpixel = "VkPhysicalDeviceLimits";
    report.backends = {gl, vk};
    report.skippedBackends = {{"gl-zink", "EGL: no device with \"zink\" <here>"}};
    report.caseErrors = {Error{"unknown key 'colour'", {"cases/bad/oops.toml", 3, 7}},
                         Error{"expected a table & got a string", {"cases/bad/<b>.toml"}}};

    report.results = {
        compared("lighting.spot.cutoff", "gl-llvmpipe", Status::pass, "", 0, 0.49),
        compared("lighting.spot.cutoff", "vk-lavapipe", Status::fail, "3 pixels outside the band",
                 3, 7.25),
        result("lighting.spot.cutoff", "gl-zink", Status::skip, "EGL: no device"),
        compared(kHostileId, "gl-llvmpipe", Status::fail, kHostileReason, 1, 2.0),
        result("texture.bilinear", "gl-llvmpipe", Status::skip, "needs GL_ARB_texture_float"),
        result("texture.bilinear", "vk-lavapipe", Status::crash, "signal 11 (SIGSEGV)"),
        compared("negative.wrong-color", "gl-llvmpipe", Status::expectedFail,
                 "known: wrong on purpose", 100, 60.0),
        result("negative.wrong-color", "vk-lavapipe", Status::unexpectedPass, ""),
        result("lighting.torus", "gl-llvmpipe", Status::timeout, "no image after 10 s"),
        compared("lighting.torus", "vk-lavapipe", Status::flake, "failed, then passed", 0, 0.3),
    };

    // Interpolation artefacts of the torus: the reference's numbers, and a driver that
    // cannot draw Phong (a hostile reason, to be escaped).
    InterpolationArtefacts reference;
    reference.caseId = "lighting.torus";
    reference.source = "reference";
    reference.gouraudImage = "lighting.torus/reference-gouraud.png";
    reference.phongImage = "lighting.torus/reference-phong.png";
    reference.truthImage = "lighting.torus/analytic.png";
    reference.gouraudPhong = {12.5, 1.25, 9.0, "lighting.torus/gouraud-vs-phong.png"};
    reference.gouraudTruth = {13.5, 1.5, 10.0, "lighting.torus/gouraud-vs-truth.png"};
    reference.phongTruth = {2.0, 0.125, 1.0, "lighting.torus/phong-vs-truth.png"};
    // Against the truth, split: the silhouette (geometry) and the interior (shading).
    reference.gouraudTruthRegions =
        CoverageSplit{{40, 13.5, 4.0, 0.5}, {200, 3.25, 0.75, 0.125}, 1000};
    reference.highlightEnergyLost = 0.0425;
    InterpolationArtefacts fixedFunction;
    fixedFunction.caseId = "lighting.torus";
    fixedFunction.source = "gl-llvmpipe fixed-function";
    fixedFunction.notExpressible = std::string("Phong: skip, ") + kHostileReason;
    report.artefacts = {reference, fixedFunction};

    DriverDifference d;
    d.caseId = "lighting.spot.cutoff";
    d.a = "gl-llvmpipe fixed-function";
    d.b = kHostileId;
    d.pixelsDiffering = 17;
    d.stats = {255.0, 0.0625, 1.0, "lighting.spot.cutoff/diff.png"};
    // 17 = 12 edge pixels either may draw + 2 roundings + 3 outside b's band.
    d.withinBands = {{Cause::none, 2, 1.0}, {Cause::coverage, 12, 255.0}};
    d.pixelsOutsideBand = 3;
    d.outsideBand = {3.0, 2.5, 3.0, ""};
    d.worstX = 5;
    d.worstY = 6;
    d.worstOutside = "b";
    report.driverDifferences = {d};
    return report;
}

std::size_t occurrences(const std::string& haystack, const std::string& needle) {
    std::size_t count = 0;
    for (std::size_t at = haystack.find(needle); at != std::string::npos;
         at = haystack.find(needle, at + needle.size())) {
        ++count;
    }
    return count;
}

}  // namespace shadecheck::testing
