// `shadecheck compare RUN_DIR_A RUN_DIR_B --out DIR`: what changed from run A (before) to
// run B (after), row by row, rows matched by resultKey (case, backend, path).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "run_report.h"

namespace shadecheck {

// One row in both runs, or in one of them (the other is then absent).
struct RowChange {
    std::string key;
    bool inA = false, inB = false;
    CaseResult a, b;
};

struct Comparison {
    std::vector<RowChange> regressions;  // expected in A (pass, skip, ...), unexpected in B
    std::vector<RowChange> fixes;        // unexpected in A, expected in B
    std::vector<RowChange> changes;      // otherwise a different status, reason or error
    std::vector<RowChange> added;        // in B only
    std::vector<RowChange> removed;      // in A only
    std::size_t unchanged = 0;

    bool empty() const {
        return regressions.empty() && fixes.empty() && changes.empty() && added.empty() &&
               removed.empty();
    }
};

// The rows of B in B's order, then those only in A in A's order, each in one list.
Comparison compareReports(const RunReport& a, const RunReport& b);

// compare.json: {schema, run_a, run_b, counts{...}, regressions[], fixes[], changes[],
// added[], removed[]}, each row {case, backend, path, a{status, reason, pixels_outside_band,
// max_error_lsb, baseline}, b{...}} with a or b left out where the row is absent.
std::string compareJson(const Comparison& c, const std::string& runA, const std::string& runB);

// index.html: the same lists as a page, self-contained, every string escaped; linkA and
// linkB lead to each run's own index.html (relative to the page).
std::string compareHtml(const Comparison& c, const std::string& runA, const std::string& runB,
                        const std::string& linkA, const std::string& linkB);

// The subcommand: reads both results.json, writes outDir/index.html and outDir/compare.json,
// prints a summary. Returns 0, 1 when there is a regression, 2 on bad input.
int compareRuns(const std::string& dirA, const std::string& dirB, const std::string& outDir,
                std::ostream& out, std::ostream& err);

}  // namespace shadecheck
