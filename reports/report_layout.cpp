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

std::vector<Column> columnOrder(const RunReport& report) {
    std::vector<Column> columns;
    for (const std::string& backend : backendOrder(report)) {
        std::size_t first = columns.size();
        for (const CaseResult& r : report.results) {
            if (r.backend != backend) continue;
            bool known =
                std::any_of(columns.begin() + static_cast<std::ptrdiff_t>(first), columns.end(),
                            [&](const Column& c) { return c.path == r.path; });
            if (!known) columns.push_back({backend, r.path});
        }
        if (columns.size() == first) columns.push_back({backend, ""});
    }
    return columns;
}

const CaseResult* CaseRow::resultFor(const Column& column) const {
    for (const CaseResult* r : results) {
        if (r->backend == column.backend && r->path == column.path) return r;
    }
    return nullptr;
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
