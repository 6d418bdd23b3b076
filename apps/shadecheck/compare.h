// `shadecheck compare RUN_DIR_A RUN_DIR_B --out DIR`: what changed from run A (before) to
// run B (after), row by row, rows matched by resultKey (case, backend, path). The files it
// writes are reports/compare_report.h's.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "compare_report.h"
#include "run_report.h"

namespace shadecheck {

// The rows of B in B's order, then those only in A in A's order, each in one list.
Comparison compareReports(const RunReport& a, const RunReport& b);

// The subcommand: reads both results.json, writes outDir/index.html and outDir/compare.json,
// prints a summary (terminalSafe). Returns 0, 1 when there is a regression, 2 on bad input:
// an output folder that is an input or one inside the other (checked before anything is
// read or written), a results.json that cannot be read or that has a row twice.
int compareRuns(const std::string& dirA, const std::string& dirB, const std::string& outDir,
                std::ostream& out, std::ostream& err);

}  // namespace shadecheck
