#include "plan.h"

#include <algorithm>

namespace shadecheck {

PrecisionProfile bandKey(PrecisionProfile p) {
    p.reasons = {};
    return p;
}

bool hasAnalyticTruth(const Case& c) {
    for (const Object& o : c.objects)
        if (o.texture || o.normalMap) return false;
    return true;
}

CasePlan planCase(std::size_t caseIndex, const Case& c, const std::vector<BackendSlot>& backends,
                  const Baseline& baseline) {
    CasePlan plan;
    plan.caseIndex = caseIndex;
    if (hasInterpolationVariants(c)) plan.variants = {Variant::gouraud, Variant::phong};
    plan.analyticTruth = hasAnalyticTruth(c);
    plan.driverPairs = c.expect == Expectation::pass;
    for (std::size_t b = 0; b < backends.size(); ++b) {
        const BackendSlot& slot = backends[b];
        if (!slot.info) {
            plan.rows.push_back(
                {b, "", "the backend could not start: " + slot.startFailure, "", 0});
            continue;
        }
        for (const std::string& path : slot.info->paths) {
            PlannedRow row{b, path, "", "", 0};
            CaseResult key;  // what the baseline matches: "case backend path"
            key.caseId = c.id;
            key.backend = slot.name;
            key.path = path;
            if (const BaselineEntry* skip = baseline.skip(key)) {
                row.skipReason = "skipped by the baseline";
                row.baseline = skip->citation();
            } else {
                const PrecisionProfile k = bandKey(slot.info->precision);
                auto it = std::find(plan.bands.begin(), plan.bands.end(), k);
                row.band = static_cast<std::size_t>(it - plan.bands.begin());
                if (it == plan.bands.end()) plan.bands.push_back(k);
            }
            // The views of a row the baseline skips are not drawn either.
            if (row.skipReason.empty())
                for (Variant v : plan.variants) plan.views.push_back({b, path, v});
            plan.rows.push_back(std::move(row));
        }
    }
    return plan;
}

std::size_t rowCount(const std::vector<CasePlan>& plans) {
    std::size_t n = 0;
    for (const CasePlan& p : plans) n += p.rows.size();
    return n;
}

}  // namespace shadecheck
