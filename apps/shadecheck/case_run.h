// One case carried out by its plan (plan.h): the reference's bands, the variants' reference
// images and the analytic truth computed as the plan asks, at the same time as the drivers
// draw; each row render -> judge -> (a rerun of an unexplained failure) -> one finished
// CaseResult; then the views: the interpolation artefacts and the driver pairs.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "baseline.h"
#include "image_store.h"
#include "plan.h"
#include "reference_cache.h"
#include "row_images.h"
#include "run_report.h"
#include "worker.h"

namespace shadecheck {

// What every case of a run shares.
struct CaseRunContext {
    const std::vector<PreparedCase>& cases;
    const std::vector<BackendSlot>& backends;
    // By BackendSlot index; null for a backend that did not start.
    const std::vector<std::unique_ptr<BackendWorker>>& workers;
    const Baseline& baseline;
    ImageStore& images;
    ReferenceCache& cache;  // the reference's products, from the disk where unchanged
    ImageScales scales;
    double timeoutSeconds = 60.0;  // per render
    bool strict = false;           // --strict: only the correctly rounded value passes
    std::size_t jobs = 1;          // backends drawing at the same time
};

struct CaseOutcome {
    std::vector<CaseResult> rows;  // in the plan's order, each final
    // A line per rerun: "rerun <row> -> <status>".
    std::vector<std::string> reruns;
    std::vector<InterpolationArtefacts> artefacts;
    std::vector<DriverDifference> differences;
};

CaseOutcome runCase(const CasePlan& plan, const CaseRunContext& context);

}  // namespace shadecheck
