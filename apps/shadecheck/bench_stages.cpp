// Study e: a default run over the catalogue, stage by stage. Not `run` itself (whose stages
// overlap on threads and in worker processes): the same work done one stage after the other
// in the bench, so each stage can be timed alone.
#include <chrono>
#include <filesystem>

#include "bench_stats.h"
#include "bench_studies.h"
#include "case_loader.h"
#include "case_parser.h"
#include "judge.h"
#include "pipeline.h"
#include "plan.h"
#include "report_files.h"
#include "worker.h"

namespace shadecheck {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

BenchStudy runStages(const BenchSettings& s) {
    BenchStudy st;
    st.id = "e_stages";
    st.title = "e. A default run, stage by stage";
    st.table.header = {"stage", "time_ms", "items", "what"};
    auto row = [&](const char* stage, double ms, std::size_t items, const std::string& what) {
        st.table.rows.push_back({stage, csvNumber(ms), std::to_string(items), what});
    };

    // parse: every case file (a quick bench takes every eighth).
    Result<std::vector<CaseFile>> files = findCaseFiles(s.casesDir);
    std::vector<PreparedCase> cases;
    std::size_t errors = 0;
    auto start = Clock::now();
    if (files) {
        for (std::size_t i = 0; i < files->size(); ++i) {
            if (s.quick && i % 8 != 0) continue;
            const CaseFile& f = (*files)[i];
            Result<Case> c = loadCase(f.path, f.id, {s.casesDir, false});
            if (c)
                cases.push_back({std::move(*c), SceneGeometry{}});
            else
                ++errors;
        }
    }
    row("parse", msSince(start), cases.size(), "loadCase: the TOML parsed, textures read");
    if (errors > 0) st.findings.push_back(std::to_string(errors) + " case files could not be read");

    start = Clock::now();
    for (PreparedCase& pc : cases) pc.geometry = buildGeometry(pc.c);
    row("geometry", msSince(start), cases.size(), "buildGeometry: the float32 vertex lists");

    // The drivers started once to learn their paths and profiles (not timed: start-up).
    std::vector<BackendSlot> backendSlots;
    for (const std::string& d : s.drivers) {
        DriverRun info =
            measureDriver(d, {}, (std::filesystem::path(s.outDir) / (".scratch-" + d)).string(),
                          s.timeoutSeconds);
        backendSlots.push_back({d, info.info, info.startFailure});
    }
    std::vector<CasePlan> plans;
    for (std::size_t i = 0; i < cases.size(); ++i)
        plans.push_back(planCase(i, cases[i].c, backendSlots, Baseline{}));

    // reference: the bands each case's plan asks for.
    std::vector<std::vector<BandImage>> bands(cases.size());
    std::size_t bandCount = 0;
    start = Clock::now();
    for (std::size_t i = 0; i < cases.size(); ++i)
        for (const PrecisionProfile& p : plans[i].bands) {
            bands[i].push_back(renderPerturbedReference(cases[i].c, cases[i].geometry, p));
            ++bandCount;
        }
    row("reference", msSince(start), bandCount,
        "renderPerturbedReference per profile of each plan: nominal and band");

    // drivers: each row drawn once, cold (no untimed render first), as the run draws it.
    struct Drawn {
        std::size_t caseIndex, row;
        Image image;
    };
    std::vector<Drawn> drawn;
    double driverMs = 0.0;
    for (std::size_t b = 0; b < backendSlots.size(); ++b) {
        if (!backendSlots[b].info) {
            st.findings.push_back(backendSlots[b].name +
                                  " skipped: " + backendSlots[b].startFailure);
            continue;
        }
        BenchSettings one = s;
        one.drivers = {backendSlots[b].name};
        DriverJobs jobs;
        std::vector<std::pair<std::size_t, std::size_t>> rowOf;  // (case, row) by job
        for (std::size_t i = 0; i < cases.size(); ++i)
            for (std::size_t r = 0; r < plans[i].rows.size(); ++r) {
                const PlannedRow& pr = plans[i].rows[r];
                if (pr.backend != b || !pr.skipReason.empty()) continue;
                jobs.add(cases[i].c, pr.path, 1, true, false);
                rowOf.push_back({i, r});
            }
        jobs.run(one);
        for (std::size_t j = 0; j < rowOf.size(); ++j) {
            JobResult& r = jobs.runs[0].results[j];
            if (!r.drawn || !r.image) continue;
            driverMs += median(r.timesMs);
            drawn.push_back({rowOf[j].first, rowOf[j].second, std::move(*r.image)});
        }
    }
    row("drivers", driverMs, drawn.size(),
        "render() of every row the plans draw, summed (each driver in its own process)");

    // judge: every drawn image against its band.
    std::vector<CaseResult> results;
    start = Clock::now();
    for (const Drawn& d : drawn) {
        const PlannedRow& pr = plans[d.caseIndex].rows[d.row];
        Result<PixelJudgement> j = judge(bands[d.caseIndex][pr.band], d.image, JudgeMode::band);
        CaseResult r;
        r.caseId = cases[d.caseIndex].c.id;
        r.casePath = cases[d.caseIndex].c.path;
        r.backend = backendSlots[pr.backend].name;
        r.path = pr.path;
        if (j) {
            r.judgement = *j;
            r.status = j->pass() ? Status::pass : Status::fail;
        } else {
            r.status = Status::fail;
            r.reason = j.error().message;
        }
        results.push_back(std::move(r));
    }
    row("judge", msSince(start), results.size(), "judge: each image against its band");

    // report: results.json, junit.xml and index.html of those rows (no images).
    RunReport report;
    report.toolVersion = "bench";
    for (const BackendSlot& b : backendSlots)
        if (b.info) report.backends.push_back(*b.info);
    report.results = std::move(results);
    start = Clock::now();
    Result<void> written =
        writeRunFiles((std::filesystem::path(s.outDir) / "e_stages_run").string(), report);
    row("report", msSince(start), report.results.size(),
        "writeRunFiles: results.json, junit.xml, index.html (no images)");
    if (!written)
        st.findings.push_back("the report could not be written: " + written.error().message);

    double total = 0.0;
    for (const std::vector<std::string>& r : st.table.rows) total += std::stod(r[1]);
    st.what = "The catalogue in " + s.casesDir + (s.quick ? " (every eighth case, --quick)" : "") +
              " on every driver that starts, replayed by the bench one stage after another in "
              "one process (each driver's renders in a forked child): not `shadecheck run` "
              "itself, whose reference, drivers and report overlap on threads and in worker "
              "processes, and which also draws the Gouraud and Phong views, the analytic truth "
              "and the images, which this replay leaves out. Negative cases are judged as "
              "drawn (their perturbed band). Each stage timed once, in all " +
              csvNumber(total) + " ms.";
    Plot plot{"Time per stage",
              "stage (1 parse, 2 geometry, 3 reference, 4 drivers, 5 judge, "
              "6 report)",
              "time (ms)",
              false,
              true,
              {{"stage", {}, false}},
              {},
              ""};
    for (std::size_t i = 0; i < st.table.rows.size(); ++i)
        plot.series[0].points.push_back(
            {static_cast<double>(i + 1), std::stod(st.table.rows[i][1])});
    st.plots.push_back(plot);
    return st;
}

}  // namespace shadecheck
