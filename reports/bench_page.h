// bench.html: the studies of `shadecheck bench`, each with what it measured, its plots
// (inline SVG, svg_plot.h), its findings and a link to its CSV file; self-contained (the
// report's style sheet inline, no script).
#pragma once

#include <string>
#include <vector>

#include "csv_table.h"
#include "svg_plot.h"

namespace shadecheck {

struct BenchStudy {
    std::string id;     // "a_tessellation": the CSV file is id + ".csv"
    std::string title;  // "a. Tessellation: time against error"
    std::string what;   // what was measured, and how (plain text)
    CsvTable table;
    std::vector<Plot> plots;
    std::vector<std::string> findings;  // fitted orders, ratios, notes (plain text)
};

// `machine` names where and how it was measured (plain text).
std::string benchPage(const std::vector<BenchStudy>& studies, const std::string& machine);

}  // namespace shadecheck
