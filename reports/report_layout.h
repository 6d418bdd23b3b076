// How the reports arrange a run: backends as columns, cases as rows (Skia DM's matrix of
// sources and sinks), each in the order the run produced them.
#pragma once

#include <string>
#include <vector>

#include "run_report.h"

namespace shadecheck {

// Every backend once: those that started, then the skipped ones, then any other that a
// result names.
std::vector<std::string> backendOrder(const RunReport& report);

// A column of the matrix: a backend and one of its paths ("" where a row names none, e.g. a
// backend that could not start).
struct Column {
    std::string backend;
    std::string path;

    // "backend path", or the backend alone without a path.
    std::string label() const { return path.empty() ? backend : backend + " " + path; }
};

// Every (backend, path) once, backends in backendOrder, each backend's paths in the order
// its results name them.
std::vector<Column> columnOrder(const RunReport& report);

// One case and its results, one per backend that ran it, in the order of report.results.
struct CaseRow {
    std::string caseId;
    std::string casePath;
    std::string summary;
    std::vector<const CaseResult*> results;  // point into the report

    const CaseResult* resultFor(const std::string& backend) const;
    const CaseResult* resultFor(const Column& column) const;
};

// The cases in the order of their first result.
std::vector<CaseRow> caseRows(const RunReport& report);

}  // namespace shadecheck
