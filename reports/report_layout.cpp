#include "report_layout.h"

#include <algorithm>
#include <unordered_map>

namespace shadecheck {

std::vector<std::string> backendOrder(const RunReport& report) {
    std::vector<std::string> names;
    auto add = [&](const std::string& name) {
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    };
    for (const BackendInfo& b : report.backends) add(b.name);
    for (const SkippedBackend& s : report.skippedBackends) add(s.name);
    for (const CaseResult& r : report.results) add(r.backend);
    return names;
}

const CaseResult* CaseRow::resultFor(const std::string& backend) const {
    for (const CaseResult* r : results) {
        if (r->backend == backend) return r;
    }
    return nullptr;
}

std::vector<CaseRow> caseRows(const RunReport& report) {
    std::vector<CaseRow> rows;
    std::unordered_map<std::string, std::size_t> rowOf;
    for (const CaseResult& r : report.results) {
        auto [it, inserted] = rowOf.try_emplace(r.caseId, rows.size());
        if (inserted) rows.push_back({r.caseId, r.casePath, r.summary, {}});
        CaseRow& row = rows[it->second];
        // A result may know what an earlier one of the same case did not.
        if (row.casePath.empty()) row.casePath = r.casePath;
        if (row.summary.empty()) row.summary = r.summary;
        row.results.push_back(&r);
    }
    return rows;
}

}  // namespace shadecheck
