#include "negative_cases.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <vector>

#include "markup_escape.h"

namespace shadecheck {

std::string perturbationKind(const std::string& perturbation) {
    // The key is the first word; list indices name an instance, not a kind.
    std::string key = perturbation.substr(0, perturbation.find(' '));
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= key.size()) {
        std::size_t dot = key.find('.', start);
        if (dot == std::string::npos) dot = key.size();
        parts.push_back(key.substr(start, dot - start));
        start = dot + 1;
    }
    auto isIndex = [](const std::string& s) {
        return !s.empty() && std::all_of(s.begin(), s.end(),
                                         [](unsigned char ch) { return std::isdigit(ch) != 0; });
    };
    std::string kind;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (i + 1 < parts.size() && isIndex(parts[i + 1])) {
            if (parts[i] == "lights") kind += (kind.empty() ? "" : ".") + std::string("light");
            ++i;  // objects.N. adds nothing: the material or texture says what it is
            continue;
        }
        kind += (kind.empty() ? "" : ".") + parts[i];
    }
    return kind;
}

std::string negativeCasesSection(const RunReport& report) {
    // One row per negative case: its change and each backend's status.
    struct Row {
        std::string kind, caseId, change;
        std::map<std::string, const CaseResult*> byBackend;
    };
    // A case is negative if any of its rows shows it (a skipped or crashed row has no
    // perturbation: the reference was not rendered for it).
    std::set<std::string> negative;
    for (const CaseResult& r : report.results)
        if (!r.perturbation.empty() || r.status == Status::expectedFail ||
            r.status == Status::unexpectedPass)
            negative.insert(r.caseId);
    std::map<std::string, Row> rows;
    for (const CaseResult& r : report.results) {
        if (!negative.count(r.caseId)) continue;
        Row& row = rows[r.caseId];
        row.caseId = r.caseId;
        if (!r.perturbation.empty()) {
            row.change = r.perturbation;
            row.kind = perturbationKind(r.perturbation);
        }
        row.byBackend[r.backend] = &r;
    }
    if (rows.empty()) return "";
    std::vector<const Row*> sorted;
    for (const auto& [id, row] : rows) sorted.push_back(&row);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const Row* a, const Row* b) { return a->kind < b->kind; });

    std::vector<std::string> backends;
    for (const BackendInfo& b : report.backends) backends.push_back(b.name);
    for (const SkippedBackend& s : report.skippedBackends) backends.push_back(s.name);

    std::string html =
        "<section id=\"negative-cases\"><h2>Negative cases</h2><p class=\"muted\">Each driver "
        "image is judged against a reference rendered with one parameter changed; "
        "<b>expected-fail</b> means the suite detected the change. The steps are the smallest "
        "of each kind detected on every backend (docs/cases.md).</p><table><thead><tr>"
        "<th>kind</th><th>smallest detected change</th><th>case</th>";
    for (const std::string& b : backends) html += "<th>" + escapeHtml(b) + "</th>";
    html += "</tr></thead><tbody>";
    for (const Row* row : sorted) {
        html += "<tr><th>" + escapeHtml(row->kind.empty() ? "(none)" : row->kind) + "</th><td>" +
                escapeHtml(row->change.empty() ? "(no perturbation)" : row->change) + "</td><td>" +
                escapeHtml(row->caseId) + "</td>";
        for (const std::string& b : backends) {
            auto it = row->byBackend.find(b);
            if (it == row->byBackend.end()) {
                html += "<td class=\"muted\">-</td>";
                continue;
            }
            const char* name = statusName(it->second->status);
            std::string title = it->second->reason.empty()
                                    ? ""
                                    : " title=\"" + escapeHtml(it->second->reason) + "\"";
            html += "<td" + title + "><span class=\"st st-" + name + "\">" + name + "</span></td>";
        }
        html += "</tr>";
    }
    html += "</tbody></table></section>";
    return html;
}

}  // namespace shadecheck
