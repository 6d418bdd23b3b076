#include "compare.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>

#include "atomic_file.h"
#include "markup_escape.h"
#include "number_format.h"
#include "run_folder.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

// Two rows that say the same: status, reason and error (to a thousandth of an LSB, the
// precision the reports print).
bool sameOutcome(const CaseResult& a, const CaseResult& b) {
    return a.status == b.status && a.reason == b.reason &&
           a.judgement.pixelsOutsideBand == b.judgement.pixelsOutsideBand &&
           formatFixed(a.judgement.maxErrorLsb, 3) == formatFixed(b.judgement.maxErrorLsb, 3);
}

nlohmann::json sideJson(const CaseResult& r) {
    nlohmann::json j;
    j["status"] = statusName(r.status);
    j["reason"] = validUtf8(r.reason);
    j["pixels_outside_band"] = r.judgement.pixelsOutsideBand;
    j["max_error_lsb"] = r.judgement.maxErrorLsb;
    j["baseline"] = validUtf8(r.baseline);
    return j;
}

// The lists, in the order they are printed and shown.
struct Section {
    const char* key;    // in compare.json
    const char* title;  // in index.html
    const std::vector<RowChange>& rows;
};

std::vector<Section> sections(const Comparison& c) {
    return {{"regressions", "Regressions", c.regressions},
            {"fixes", "Fixes", c.fixes},
            {"changes", "Other changes", c.changes},
            {"added", "New rows (only in B)", c.added},
            {"removed", "Removed rows (only in A)", c.removed}};
}

constexpr const char* kStyle = R"css(
:root { --fg: #1d1f24; --muted: #5d616b; --line: #d8dae0; --panel: #f6f7f9; }
body { font: 14px/1.45 system-ui, sans-serif; color: var(--fg); margin: 0 auto;
       max-width: 1500px; padding: 0 24px 64px; }
h1 { margin: 20px 0 4px; } h2 { margin: 32px 0 8px; }
a { color: #1f5fbf; }
code { font-family: ui-monospace, monospace; font-size: 13px; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { border: 1px solid var(--line); padding: 3px 8px; text-align: left; vertical-align: top; }
thead th { background: var(--panel); }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
.muted { color: var(--muted); }
.verdict { font-size: 16px; font-weight: 600; }
.verdict.bad { color: #b3261e; } .verdict.good { color: #1e7b34; }
.st { display: inline-block; padding: 0 6px; border-radius: 3px; font-weight: 600;
      font-size: 12px; white-space: nowrap; background: #e6e7eb; }
.st-pass { background: #d4f3d9; color: #125a20; }
.st-fail, .st-crash, .st-timeout, .st-unexpected-pass { background: #fbd9d5; color: #8c1d14; }
.st-expected-fail, .st-flake { background: #fdf0c9; color: #6b4d00; }
)css";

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

Comparison compareReports(const RunReport& a, const RunReport& b) {
    Comparison c;
    std::map<std::string, const CaseResult*> inA, inB;
    for (const CaseResult& r : a.results) inA.emplace(resultKey(r), &r);
    for (const CaseResult& r : b.results) inB.emplace(resultKey(r), &r);
    for (const CaseResult& rb : b.results) {
        RowChange row{resultKey(rb), false, true, {}, rb};
        auto it = inA.find(row.key);
        if (it == inA.end()) {
            c.added.push_back(row);
            continue;
        }
        row.inA = true;
        row.a = *it->second;
        bool badA = isUnexpected(row.a.status), badB = isUnexpected(rb.status);
        if (!badA && badB)
            c.regressions.push_back(row);
        else if (badA && !badB)
            c.fixes.push_back(row);
        else if (!sameOutcome(row.a, rb))
            c.changes.push_back(row);
        else
            ++c.unchanged;
    }
    for (const CaseResult& ra : a.results)
        if (!inB.contains(resultKey(ra))) c.removed.push_back({resultKey(ra), true, false, ra, {}});
    return c;
}

std::string compareJson(const Comparison& c, const std::string& runA, const std::string& runB) {
    nlohmann::json doc;
    doc["schema"] = 1;
    doc["run_a"] = validUtf8(runA);
    doc["run_b"] = validUtf8(runB);
    nlohmann::json counts;
    for (const Section& s : sections(c)) counts[s.key] = s.rows.size();
    counts["unchanged"] = c.unchanged;
    doc["counts"] = counts;
    for (const Section& s : sections(c)) {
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
    std::string h =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src "
        "'unsafe-inline'; img-src 'self'\">\n<title>shadecheck compare</title>\n<style>" +
        std::string(kStyle) + "</style></head><body>\n<h1>shadecheck compare</h1>\n";
    h += "<p>A (before): <a href=\"" + urlPath(linkA) + "\"><code>" + escapeHtml(runA) +
         "</code></a><br>B (after): <a href=\"" + urlPath(linkB) + "\"><code>" + escapeHtml(runB) +
         "</code></a></p>\n";
    bool bad = !c.regressions.empty();
    h += std::string("<p class=\"verdict ") + (bad ? "bad" : "good") + "\">" +
         (bad ? std::to_string(c.regressions.size()) + " regressions"
              : std::string(c.empty() ? "No changes" : "No regressions")) +
         "</p>\n<table><thead><tr><th>list</th><th>rows</th></tr></thead><tbody>\n";
    for (const Section& s : sections(c))
        h += "<tr><td><a href=\"#" + std::string(s.key) + "\">" + s.title +
             "</a></td><td class=\"n\">" + std::to_string(s.rows.size()) + "</td></tr>\n";
    h += "<tr><td>Unchanged</td><td class=\"n\">" + std::to_string(c.unchanged) +
         "</td></tr>\n</tbody></table>\n";
    for (const Section& s : sections(c)) {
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
    return h + "</body></html>\n";
}

int compareRuns(const std::string& dirA, const std::string& dirB, const std::string& outDir,
                std::ostream& out, std::ostream& err) {
    Result<RunReport> a = readRunFolder(dirA);
    Result<RunReport> b = readRunFolder(dirB);
    for (const Result<RunReport>* r : {&a, &b})
        if (!*r) {
            err << formatError(r->error()) << "\n";
            return 2;
        }
    Comparison c = compareReports(*a, *b);
    std::error_code ec;
    fs::create_directories(outDir, ec);
    if (ec) {
        err << outDir << ": " << ec.message() << "\n";
        return 2;
    }
    auto link = [&](const std::string& dir) {
        return fs::relative(fs::absolute(fs::path(dir) / "index.html"), fs::absolute(outDir))
            .generic_string();
    };
    for (const auto& [name, text] :
         {std::pair<const char*, std::string>{"compare.json", compareJson(c, dirA, dirB)},
          {"index.html", compareHtml(c, dirA, dirB, link(dirA), link(dirB))}}) {
        Result<void> w = writeFileAtomically((fs::path(outDir) / name).string(), text);
        if (!w) {
            err << formatError(w.error()) << "\n";
            return 2;
        }
    }
    for (const Section& s : sections(c))
        for (const RowChange& row : s.rows)
            out << s.key << ": " << row.key << ": "
                << (row.inA ? statusName(row.a.status) : "absent") << " -> "
                << (row.inB ? statusName(row.b.status) : "absent") << "\n";
    out << "compare: " << c.regressions.size() << " regressions, " << c.fixes.size() << " fixes, "
        << c.changes.size() << " other changes, " << c.added.size() << " new, " << c.removed.size()
        << " removed, " << c.unchanged
        << " unchanged\nreport: " << fs::absolute(fs::path(outDir) / "index.html").string() << "\n";
    return c.regressions.empty() ? 0 : 1;
}

}  // namespace shadecheck
