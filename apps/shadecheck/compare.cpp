#include "compare.h"

#include <filesystem>
#include <map>
#include <ostream>
#include <set>

#include "number_format.h"
#include "output_folder.h"
#include "report_files.h"
#include "staged_folder.h"
#include "stop_signals.h"
#include "terminal_text.h"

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

// A run writes each row (case, backend, path) once: a results.json with one twice is not a
// run's, and matching it row by row would count the copy as a change or as unchanged.
Result<void> rowsUnique(const RunReport& report, const std::string& dir) {
    std::set<std::string> keys;
    for (const CaseResult& r : report.results)
        if (!keys.insert(resultKey(r)).second)
            return Error{"the row '" + resultKey(r) + "' is in it twice",
                         {(fs::path(dir) / "results.json").string()}};
    return {};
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

int compareRuns(const std::string& dirA, const std::string& dirB, const std::string& outDir,
                std::ostream& out, std::ostream& err) {
    if (Result<void> apart = checkOutputApart(outDir, {dirA, dirB}); !apart) {
        err << formatError(apart.error()) << "\n";
        return 2;
    }
    Result<RunReport> a = readRunFolder(dirA);
    Result<RunReport> b = readRunFolder(dirB);
    for (const Result<RunReport>* r : {&a, &b})
        if (!*r) {
            err << formatError(r->error()) << "\n";
            return 2;
        }
    for (Result<void> unique : {rowsUnique(*a, dirA), rowsUnique(*b, dirB)})
        if (!unique) {
            err << formatError(unique.error()) << "\n";
            return 2;
        }
    Comparison c = compareReports(*a, *b);
    // Written into a temporary folder beside --out (so its links to A and B are the same)
    // that replaces --out when complete.
    StopActions stop;
    SignalStop signals(stop);
    Result<std::unique_ptr<StagedFolder>> folder =
        StagedFolder::create(outDir, "compare.json", stop);
    Result<void> written = folder ? (*folder)->write([&](const std::string& staging) {
        return writeCompareFiles(staging, c, dirA, dirB);
    })
                                  : Result<void>(folder.error());
    if (written) written = (*folder)->commit();
    if (!written) {
        err << formatError(written.error()) << "\n";
        return 2;
    }
    for (const ComparisonSection& s : comparisonSections(c))
        for (const RowChange& row : s.rows)
            out << s.key << ": " << terminalSafe(row.key) << ": "
                << (row.inA ? statusName(row.a.status) : "absent") << " -> "
                << (row.inB ? statusName(row.b.status) : "absent") << "\n";
    out << "compare: " << c.regressions.size() << " regressions, " << c.fixes.size() << " fixes, "
        << c.changes.size() << " other changes, " << c.added.size() << " new, " << c.removed.size()
        << " removed, " << c.unchanged << " unchanged\nreport: "
        << terminalSafe(fs::absolute(fs::path(outDir) / "index.html").string()) << "\n";
    return c.regressions.empty() ? 0 : 1;
}

}  // namespace shadecheck
