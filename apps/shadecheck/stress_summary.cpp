#include "stress_summary.h"

#include <algorithm>
#include <map>
#include <ostream>

#include "band.h"
#include "terminal_text.h"

namespace shadecheck {

namespace {

bool isDivergence(Status s) {
    return s != Status::pass && s != Status::skip;
}

// Adds one to `name`'s count, keeping the first-seen order.
void count(std::vector<std::pair<std::string, std::size_t>>& counts, const std::string& name) {
    auto it =
        std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == name; });
    if (it == counts.end())
        counts.push_back({name, 1});
    else
        ++it->second;
}

void skipped(std::vector<StressSummary::Skip>& skips, const std::string& reason,
             const std::string& source) {
    auto it = std::find_if(skips.begin(), skips.end(),
                           [&](const StressSummary::Skip& s) { return s.reason == reason; });
    if (it == skips.end()) {
        skips.emplace_back();
        it = skips.end() - 1;
        it->reason = reason;
    }
    ++it->count;
    if (std::find(it->rows.begin(), it->rows.end(), source) == it->rows.end())
        it->rows.push_back(source);
}

std::string counted(const std::vector<std::pair<std::string, std::size_t>>& counts) {
    std::string s;
    for (const auto& [name, n] : counts)
        s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + name;
    return s.empty() ? "none" : s;
}

}  // namespace

std::string divergenceCause(const CaseResult& r) {
    if (r.status == Status::fail || r.status == Status::expectedFail)
        return r.judgement.pixelsOutsideBand > 0 ? causeName(r.judgement.worst.cause) : "error";
    return statusName(r.status);
}

StressSummary summarizeStress(const RunReport& report, const std::vector<StressScene>& scenes) {
    std::map<std::string, StressFamily> familyOf;
    for (const StressScene& s : scenes) familyOf[s.id] = s.family;
    StressSummary out;
    for (const CaseResult& r : report.results) {
        auto it =
            std::find_if(out.backends.begin(), out.backends.end(),
                         [&](const StressSummary::Backend& b) { return b.name == r.backend; });
        if (it == out.backends.end()) {
            out.backends.emplace_back();
            out.backends.back().name = r.backend;
            it = out.backends.end() - 1;
        }
        ++it->rows;
        if (r.status == Status::pass) ++it->passes;
        if (r.status == Status::skip) {
            ++it->skips;
            skipped(out.skips, r.reason, r.backend + " " + r.path);
        }
        if (isDivergence(r.status)) {
            ++it->divergences;
            count(it->byCause, divergenceCause(r));
            auto f = familyOf.find(r.caseId);
            count(out.divergencesByFamily, f == familyOf.end() ? "unknown" : familyName(f->second));
        }
        if (r.reason.rfind(kNonFiniteReference, 0) == 0)
            out.nonFinite.push_back(r.caseId + " " + r.backend + " " + r.path + ": " + r.reason);
    }
    for (const SkippedBackend& b : report.skippedBackends)
        skipped(out.skips, "not started: " + b.reason, b.name);
    return out;
}

void printStressSummary(const StressSummary& s, std::size_t scenes, std::ostream& out) {
    out << "stress: " << scenes << " scenes\n";
    for (const StressSummary::Backend& b : s.backends)
        out << "  " << terminalSafe(b.name) << ": " << b.rows << " rows, " << b.passes << " pass, "
            << b.skips << " skip, " << b.divergences << " diverge (" << counted(b.byCause) << ")\n";
    out << "  divergences by family: " << counted(s.divergencesByFamily) << "\n";
    for (const StressSummary::Skip& k : s.skips) {
        std::string rows;
        for (const std::string& r : k.rows) rows += (rows.empty() ? "" : ", ") + r;
        out << "  skipped " << k.count << " (" << terminalSafe(rows)
            << "): " << terminalSafe(k.reason) << "\n";
    }
    for (const std::string& line : s.nonFinite)
        out << "  NOT FINITE: " << terminalSafe(line) << "\n";
}

}  // namespace shadecheck
