// What `shadecheck stress` prints at the end: the run's rows counted per backend, per cause
// of divergence, per skip reason and per scene family, and the rows whose reference is not
// finite.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "run_report.h"
#include "stress_scenes.h"

namespace shadecheck {

// The summary of a stress run's results: rows, passes, divergences per backend and per
// cause, skips per reason, and the rows whose reference is not finite.
struct StressSummary {
    struct Backend {
        std::string name;
        std::size_t rows = 0, passes = 0, skips = 0, divergences = 0;
        std::vector<std::pair<std::string, std::size_t>> byCause;  // "coverage", "crash", ...
    };
    std::vector<Backend> backends;  // in the order of the rows
    struct Skip {
        std::string reason;
        std::vector<std::string> rows;  // "backend path" that skipped for it, in first-seen order
        std::size_t count = 0;
    };
    std::vector<Skip> skips;  // by reason; a backend that did not start: "not started: why"
    std::vector<std::pair<std::string, std::size_t>> divergencesByFamily;
    std::vector<std::string> nonFinite;  // "scene backend path: the reason"
};
// What a divergence's cause is called: the band's cause of the worst pixel for an image
// outside the band ("color", "coverage", "depth", "texture"), else the status ("crash",
// "timeout", "flake", "unexpected-pass") or "error" (no image to judge).
std::string divergenceCause(const CaseResult& r);
StressSummary summarizeStress(const RunReport& report, const std::vector<StressScene>& scenes);
void printStressSummary(const StressSummary& s, std::size_t scenes, std::ostream& out);

}  // namespace shadecheck
