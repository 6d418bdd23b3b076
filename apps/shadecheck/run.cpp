#include "run.h"

#include <re2/re2.h>

#include <algorithm>
#include <filesystem>
#include <future>
#include <map>
#include <optional>
#include <ostream>

#include "baseline.h"
#include "case_loader.h"
#include "case_parser.h"
#include "case_run.h"
#include "image_store.h"
#include "output_folder.h"
#include "parallel.h"
#include "plan.h"
#include "probe.h"
#include "progress.h"
#include "report_files.h"
#include "run_report.h"
#include "staged_folder.h"
#include "stop_signals.h"
#include "terminal_text.h"
#include "worker.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

constexpr double kStartTimeoutSeconds = 60.0;

// The shard's numbers (checked here too: the library is no CLI) and --baseline FILE.
Result<Baseline> loadBaseline(const RunOptions& o) {
    if (o.fraction < 1 || o.fractionStart < 1 || o.fractionStart > o.fraction)
        return Error{"--fraction-start " + std::to_string(o.fractionStart) + " must lie in 1.." +
                     std::to_string(o.fraction) + " (--fraction)"};
    if (o.baselineFile.empty()) return Baseline{};
    return Baseline::load(o.baselineFile);
}

// The cases --filter and --fraction select, parsed and their textures loaded (each case's
// geometry is built when it runs, and freed after, so memory does not grow with the
// catalogue); a file that cannot be read goes to `caseErrors` (by path) and the others
// load. An error only for a folder that cannot be listed or a bad --filter.
Result<std::vector<PreparedCase>> loadCases(const RunOptions& o, std::ostream& err,
                                            std::vector<CaseError>& caseErrors) {
    Result<std::vector<CaseFile>> files = findCaseFiles(o.casesDir);
    if (!files) return files.error();
    const RE2 filter(o.filter, RE2::Quiet);  // RE2: linear in the id, whatever the pattern
    if (!filter.ok()) return Error{"--filter '" + o.filter + "': " + filter.error()};
    std::vector<PreparedCase> cases;
    std::size_t selected = 0;  // the cases --filter kept so far, for --fraction
    for (const CaseFile& f : *files) {
        if (!RE2::PartialMatch(f.id, filter)) continue;
        if (selected++ % o.fraction != o.fractionStart - 1) continue;
        Result<Case> c = loadCase(f.path, f.id, {o.casesDir, o.allowTexturesOutsideCases});
        if (!c) {
            err << formatError(c.error()) << "\n";
            caseErrors.push_back(c.error());
            continue;
        }
        cases.push_back({std::move(*c), {}});  // the geometry is built when the case runs
    }
    // By path, as `merge` orders them too.
    std::stable_sort(
        caseErrors.begin(), caseErrors.end(),
        [](const CaseError& a, const CaseError& b) { return caseFileOf(a) < caseFileOf(b); });
    return cases;
}

// The backends of a run: a slot per --backends name, in that order, with its worker where
// it started.
struct Backends {
    std::vector<BackendSlot> slots;
    std::vector<std::unique_ptr<BackendWorker>> workers;  // by slot; null where it did not start
};

// Starts the workers, up to --jobs at once (a context can take a tenth of a second or
// more). None when no case is selected: a backend no case needs is never started.
Backends startBackends(const RunOptions& o, const std::vector<PreparedCase>& cases,
                       StopActions& stop, std::ostream& out) {
    Backends b;
    if (cases.empty()) return b;
    const std::size_t n = o.backends.size();
    std::vector<std::optional<Result<std::unique_ptr<BackendWorker>>>> started(n);
    out.flush();  // a forked child must not inherit unwritten output
    forEachParallel(n, o.jobs, [&](std::size_t k) {
        started[k] =
            BackendWorker::start(o.backends[k], o.makeBackend, cases, kStartTimeoutSeconds, &stop);
    });
    b.workers.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        BackendSlot slot{o.backends[k], std::nullopt, ""};
        Result<std::unique_ptr<BackendWorker>>& w = *started[k];
        if (w) {
            slot.info = (*w)->info();
            out << "backend " << terminalSafe(slot.name) << ": "
                << terminalSafe(slot.info->renderer) << ", " << terminalSafe(slot.info->version)
                << "\n";
            b.workers[k] = std::move(*w);
        } else {
            slot.startFailure = formatError(w.error());
            out << "skip " << terminalSafe(slot.name) << ": " << terminalSafe(slot.startFailure)
                << "\n";
        }
        b.slots.push_back(std::move(slot));
    }
    return b;
}

// <DartMeasurementFile> tags: ctest passes them to CDash, which shows the images of a
// failing test.
void printMeasurements(const CaseResult& r, const std::string& outDir, Progress& progress) {
    std::string row = r.backend + (r.path.empty() ? "" : " " + r.path);
    for (const auto& [what, rel] :
         {std::pair<const char*, const std::string&>{"driver", r.driverImage},
          {"heatmap", r.heatmapImage},
          {"mask", r.maskImage}}) {
        if (rel.empty()) continue;
        progress.note("<DartMeasurementFile name=\"" + row + " " + what + "\" type=\"image/png\">" +
                      fs::absolute(fs::path(outDir) / rel).string() + "</DartMeasurementFile>");
    }
}

// The summary line, the report's path, and the exit code.
int summarize(const RunReport& report, const std::string& outDir, std::ostream& out) {
    std::map<Status, std::size_t> counts;
    bool unexpected = false;
    for (const CaseResult& r : report.results) {
        ++counts[r.status];
        unexpected = unexpected || isUnexpected(r.status);
    }
    std::string line;
    for (const auto& [status, n] : counts)
        line += (line.empty() ? "" : ", ") + std::to_string(n) + " " + statusName(status);
    out << "results: " << (line.empty() ? "none" : line);
    if (!report.caseErrors.empty()) out << "; " << report.caseErrors.size() << " bad case files";
    out << "\nreport: " << fs::absolute(fs::path(outDir) / "index.html").string() << "\n";
    if (!report.caseErrors.empty()) return 2;
    return unexpected ? 1 : 0;
}

}  // namespace

int runCases(const RunOptions& o, std::ostream& out, std::ostream& err) {
    // Before any thread starts: SIGINT and SIGTERM stop the workers and remove the
    // temporary folder (stop_signals.h).
    StopActions stop;
    SignalStop signals(stop);
    RunReport report;
    report.toolVersion = SHADECHECK_VERSION;
    const ImageScales scales;
    report.heatmapScaleLsb = scales.heatmapLsb;
    report.bandWidthScaleLsb = scales.bandWidthLsb;

    Result<Baseline> baseline = loadBaseline(o);
    if (!baseline) {
        err << formatError(baseline.error()) << "\n";
        return 2;
    }
    Result<std::vector<PreparedCase>> cases = loadCases(o, err, report.caseErrors);
    if (!cases) {
        err << formatError(cases.error()) << "\n";
        return 2;
    }
    // The cache apart from --out: the run replaces its folder whole when it is complete, and
    // would take a cache inside it along.
    if (!o.cacheDir.empty() && !checkOutputApart(o.outDir, {o.cacheDir})) {
        err << "--cache " << o.cacheDir << " and --out " << o.outDir
            << " overlap: a run replaces its folder whole when it is done; keep the cache "
               "apart (nothing was written)\n";
        return 2;
    }
    // Written into a temporary folder that replaces --out when the run is complete.
    Result<std::unique_ptr<StagedFolder>> folder =
        StagedFolder::create(o.outDir, "results.json", stop);
    if (!folder) {
        err << formatError(folder.error()) << "\n";
        return 2;
    }
    std::error_code ec;
    fs::path absolute = fs::absolute(o.outDir, ec);
    if (!ec) report.runFolder = absolute.lexically_normal().generic_string();

    // The probes, when the run is whole: small, one worker per backend, drawn beside the
    // cases (a worker's start and its drivers' compiles overlap the cases' reference work).
    std::future<ProbeRun> probes;
    if (o.probes && o.filter.empty() && o.fraction == 1)
        probes = std::async(std::launch::async, [&] {
            return runProbes(o.backends, o.timeoutSeconds, o.makeBackend, &stop, o.jobs);
        });
    Backends backends = startBackends(o, *cases, stop, out);
    for (const BackendSlot& s : backends.slots) {
        if (s.info)
            report.backends.push_back(*s.info);
        else
            report.skippedBackends.push_back({s.name, s.startFailure});
    }
    std::vector<CasePlan> plans;
    for (std::size_t i = 0; i < cases->size(); ++i)
        plans.push_back(planCase(i, (*cases)[i].c, backends.slots, *baseline));

    ImageStore images((*folder)->path(), err, &(*folder)->writing());
    ReferenceCache cache(o.cacheDir, err);
    const CaseRunContext context{*cases, backends.slots, backends.workers, *baseline, images,
                                 cache,  scales,         o.timeoutSeconds, o.strict,  o.jobs};
    Progress progress(out, o.progressLine, rowCount(plans));
    for (const CasePlan& plan : plans) {
        progress.caseStarted((*cases)[plan.caseIndex].c.id);
        out.flush();  // a worker that restarts forks: its child must not inherit output
        PreparedCase& pc = (*cases)[plan.caseIndex];
        pc.geometry = buildGeometry(pc.c);
        CaseOutcome outcome = runCase(plan, context);
        pc.geometry = {};
        for (CaseResult& r : outcome.rows) {
            progress.result(r);
            if (o.ctestMeasurements && isUnexpected(r.status))
                printMeasurements(r, o.outDir, progress);
            report.results.push_back(std::move(r));
        }
        for (const std::string& line : outcome.reruns) progress.note(line);
        for (InterpolationArtefacts& a : outcome.artefacts)
            report.artefacts.push_back(std::move(a));
        for (DriverDifference& d : outcome.differences)
            report.driverDifferences.push_back(std::move(d));
        if (images.failed()) break;  // a full disk: the run cannot be whole
    }
    progress.finish();
    if (images.failed()) {
        err << "the run stopped: an image could not be written; " << o.outDir << " is as it was\n";
        return 2;
    }
    if (cache.on()) out << cache.summary() << "\n";
    backends = {};  // the workers stop
    if (probes.valid()) report.probes = probes.get();
    Result<void> written =
        (*folder)->write([&](const std::string& dir) { return writeRunFiles(dir, report); });
    if (written) written = (*folder)->commit();
    if (!written) {
        err << formatError(written.error()) << "\n";
        return 2;
    }
    return summarize(report, o.outDir, out);
}

}  // namespace shadecheck
