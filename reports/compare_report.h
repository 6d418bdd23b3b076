// What `shadecheck compare` writes: the rows that changed from run A (before) to run B
// (after), as compare.json and as a page. The apps match the rows (apps/shadecheck/compare.h);
// this file holds the result and writes it.
#pragma once

#include <string>
#include <vector>

#include "run_report.h"

namespace shadecheck {

// One row in both runs, or in one of them (the other is then absent).
struct RowChange {
    std::string key;  // resultKey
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

// The lists, in the order they are printed and shown.
struct ComparisonSection {
    const char* key;    // in compare.json and the page's anchors
    const char* title;  // on the page
    const std::vector<RowChange>& rows;
};
std::vector<ComparisonSection> comparisonSections(const Comparison& c);

// compare.json: {schema, run_a, run_b, counts{...}, regressions[], fixes[], changes[],
// added[], removed[]}, each row {case, backend, path, a{status, reason, pixels_outside_band,
// max_error_lsb, baseline}, b{...}} with a or b left out where the row is absent.
std::string compareJson(const Comparison& c, const std::string& runA, const std::string& runB);

// The same lists as a page (html_page.h), every string escaped; linkA and linkB lead to each
// run's own index.html (relative to the page).
std::string compareHtml(const Comparison& c, const std::string& runA, const std::string& runB,
                        const std::string& linkA, const std::string& linkB);

}  // namespace shadecheck
