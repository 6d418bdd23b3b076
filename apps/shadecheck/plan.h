// A case's plan, computed once before anything renders: its rows (one per backend and path,
// each judged by one of the case's bands or skipped with its reason), the precision
// profiles that need a band, the variants the artefact views draw, and whether the case has
// an analytic truth and driver pairs. The run then carries each row render -> judge -> one
// finished CaseResult, and nothing is patched after it is recorded.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "backend_info.h"
#include "baseline.h"
#include "case.h"
#include "variant.h"

namespace shadecheck {

// A backend named on --backends: started (its description) or not (the reason).
struct BackendSlot {
    std::string name;
    std::optional<BackendInfo> info;  // none: it could not start
    std::string startFailure;
};

struct PlannedRow {
    std::size_t backend = 0;  // index into the run's BackendSlots
    std::string path;         // one of the backend's paths; "" for one that did not start
    // A row that is not drawn: the backend could not start, or the baseline skips it (then
    // `baseline` cites the entry). Empty for a row that is drawn.
    std::string skipReason;
    std::string baseline;
    std::size_t band = 0;  // the CasePlan::bands entry that judges it, for a row drawn
};

// A view the report draws beside the rows: `variant` on one backend's path.
struct PlannedView {
    std::size_t backend = 0;
    std::string path;
    Variant variant = Variant::gouraud;
};

struct CasePlan {
    std::size_t caseIndex = 0;
    std::vector<PlannedRow> rows;  // in --backends order, then the backend's paths
    // The profiles the drawn rows are judged by, one per bandKey, in first-use order.
    std::vector<PrecisionProfile> bands;
    std::vector<Variant> variants;   // gouraud and phong, or none
    std::vector<PlannedView> views;  // every started backend's paths, for each variant
    bool analyticTruth = false;      // hasAnalyticTruth
    bool driverPairs = false;        // a positive case: its drivers are compared pairwise
};

// What decides whether two backends share a band: the whole profile but for its reasons
// (text only).
PrecisionProfile bandKey(PrecisionProfile p);

// Whether the analytic renderer draws the case as the drivers must: it lights the exact
// surfaces but applies no texture and no normal map (reference/analytic.h), so a case with
// either has no analytic truth.
bool hasAnalyticTruth(const Case& c);

CasePlan planCase(std::size_t caseIndex, const Case& c, const std::vector<BackendSlot>& backends,
                  const Baseline& baseline);

// The number of rows the plans give: what the progress line counts.
std::size_t rowCount(const std::vector<CasePlan>& plans);

}  // namespace shadecheck
