#include "compare_report.h"

#include <nlohmann/json.hpp>

#include "html_page.h"
#include "markup_escape.h"
#include "number_format.h"

namespace shadecheck {

namespace {

nlohmann::json sideJson(const CaseResult& r) {
    nlohmann::json j;
    j["status"] = statusName(r.status);
    j["reason"] = validUtf8(r.reason);
    j["pixels_outside_band"] = r.judgement.pixelsOutsideBand;
    j["max_error_lsb"] = r.judgement.maxErrorLsb;
    j["baseline"] = validUtf8(r.baseline);
    return j;
}

std::string statusCell(const RowChange& row, bool sideA) {
    if (sideA ? !row.inA : !row.inB) return "<td class=\"muted\">absent</td><td></td><td></td>";
    const CaseResult& r = sideA ? row.a : row.b;
    std::string name = statusName(r.status);
    std::string reason = escapeHtml(r.reason);
    if (!r.baseline.empty())
        reason += "<br><span class=\"muted\">baseline " + escapeHtml(r.baseline) + "</span>";
    return "<td><span class=\"st st-" + name + "\">" + name + "</span></td><td class=\"n\">" +
           formatShort(r.judgement.maxErrorLsb, 3) + "</td><td>" + reason + "</td>";
}

}  // namespace

std::vector<ComparisonSection> comparisonSections(const Comparison& c) {
    return {{"regressions", "Regressions", c.regressions},
            {"fixes", "Fixes", c.fixes},
            {"changes", "Other changes", c.changes},
            {"added", "New rows (only in B)", c.added},
            {"removed", "Removed rows (only in A)", c.removed}};
}

std::string compareJson(const Comparison& c, const std::string& runA, const std::string& runB) {
    nlohmann::json doc;
    doc["schema"] = 1;
    doc["run_a"] = validUtf8(runA);
    doc["run_b"] = validUtf8(runB);
    nlohmann::json counts;
    for (const ComparisonSection& s : comparisonSections(c)) counts[s.key] = s.rows.size();
    counts["unchanged"] = c.unchanged;
    doc["counts"] = counts;
    for (const ComparisonSection& s : comparisonSections(c)) {
        nlohmann::json list = nlohmann::json::array();
        for (const RowChange& row : s.rows) {
            const CaseResult& any = row.inB ? row.b : row.a;
            nlohmann::json j;
            j["case"] = validUtf8(any.caseId);
            j["backend"] = validUtf8(any.backend);
            j["path"] = validUtf8(any.path);
            if (row.inA) j["a"] = sideJson(row.a);
            if (row.inB) j["b"] = sideJson(row.b);
            list.push_back(j);
        }
        doc[s.key] = list;
    }
    return doc.dump(2) + "\n";
}

std::string compareHtml(const Comparison& c, const std::string& runA, const std::string& runB,
                        const std::string& linkA, const std::string& linkB) {
    std::string h = "<h1>shadecheck compare</h1>\n";
    h += "<p>A (before): <a href=\"" + urlPath(linkA) + "\"><code>" + escapeHtml(runA) +
         "</code></a><br>B (after): <a href=\"" + urlPath(linkB) + "\"><code>" + escapeHtml(runB) +
         "</code></a></p>\n";
    bool bad = !c.regressions.empty();
    h += std::string("<p class=\"verdict ") + (bad ? "bad" : "good") + "\">" +
         (bad ? std::to_string(c.regressions.size()) + " regressions"
              : std::string(c.empty() ? "No changes" : "No regressions")) +
         "</p>\n<table><thead><tr><th>list</th><th>rows</th></tr></thead><tbody>\n";
    for (const ComparisonSection& s : comparisonSections(c))
        h += "<tr><td><a href=\"#" + std::string(s.key) + "\">" + s.title +
             "</a></td><td class=\"n\">" + std::to_string(s.rows.size()) + "</td></tr>\n";
    h += "<tr><td>Unchanged</td><td class=\"n\">" + std::to_string(c.unchanged) +
         "</td></tr>\n</tbody></table>\n";
    for (const ComparisonSection& s : comparisonSections(c)) {
        if (s.rows.empty()) continue;
        h += "<h2 id=\"" + std::string(s.key) + "\">" + s.title + "</h2>\n";
        h += "<table><thead><tr><th>case</th><th>backend</th><th>path</th><th>A</th><th>A max "
             "LSB</th><th>A reason</th><th>B</th><th>B max LSB</th><th>B reason</th></tr>"
             "</thead><tbody>\n";
        for (const RowChange& row : s.rows) {
            const CaseResult& any = row.inB ? row.b : row.a;
            h += "<tr><td><code>" + escapeHtml(any.caseId) + "</code></td><td>" +
                 escapeHtml(any.backend) + "</td><td>" + escapeHtml(any.path) + "</td>" +
                 statusCell(row, true) + statusCell(row, false) + "</tr>\n";
        }
        h += "</tbody></table>\n";
    }
    return htmlPage("shadecheck compare", h);
}

}  // namespace shadecheck
