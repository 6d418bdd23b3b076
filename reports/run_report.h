// What a run produced, as the report writers read it: results.json (schema 1, DESIGN.md),
// junit.xml and index.html are all written from this.
#pragma once

#include <string>
#include <vector>

#include "backend.h"
#include "judge.h"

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
    std::size_t pixels = 0;
    std::size_t pixelsOutsideBand = 0;
    double maxErrorLsb = 0.0;
    double meanErrorLsb = 0.0;
    bool exact = false;
    double timeMs = 0.0;
    // Images, relative to the run's folder; empty where there is none.
    std::string referenceImage;
    std::string driverImage;
    std::string heatmapImage;  // error against the nominal value, on a fixed LSB scale
    std::string maskImage;     // pixels outside the band, colored by cause
    WorstPixel worst;
};

// "case backend path": what identifies a row across runs (compare, merge, baselines).
std::string resultKey(const CaseResult& r);

// A case file that could not be read: "file:line:col: message".
struct CaseError {
    std::string path;
    std::string message;
};

// A backend that could not start on this machine: all its cases are skipped, with the reason.
struct SkippedBackend {
    std::string name;
    std::string reason;
};

struct RunReport {
    std::string toolVersion;
    std::vector<BackendInfo> backends;  // those that started
    std::vector<SkippedBackend> skippedBackends;
    std::vector<CaseResult> results;
    std::vector<CaseError> caseErrors;
    double heatmapScaleLsb = 0.0;  // the heatmap's full scale
};

}  // namespace shadecheck
