#include "run.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <list>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <regex>
#include <thread>

#include "artefacts.h"
#include "atomic_file.h"
#include "baseline.h"
#include "case_parser.h"
#include "error_images.h"
#include "html_report.h"
#include "image_io.h"
#include "judge.h"
#include "junit.h"
#include "perturbation.h"
#include "pipeline.h"
#include "probe.h"
#include "progress.h"
#include "results_json.h"
#include "run_folder.h"
#include "run_report.h"
#include "trace_text.h"
#include "worker.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

constexpr double kHeatmapScaleLsb = 16.0;
// Most bands are under 2 LSB wide; a coverage-ambiguous one spans 0..255 and saturates.
constexpr double kBandWidthScaleLsb = 4.0;
constexpr double kStartTimeoutSeconds = 60.0;

// The verdict on one rendered image, from the case's expectation.
Status verdict(const Case& c, bool inBand) {
    if (c.expect == Expectation::fail)
        return inBand ? Status::unexpectedPass : Status::expectedFail;
    return inBand ? Status::pass : Status::fail;
}

// The band depends on the whole profile that judges it, but for its reasons (text only):
// backends whose profiles differ in nothing else share one band.
PrecisionProfile bandKey(PrecisionProfile p) {
    p.reasons = {};
    return p;
}

// What the backends of one case share: the reference's bands, one per precision profile,
// and the path of its image. Backends that render at the same time (--jobs) take turns.
struct CaseReference {
    std::mutex mutex;
    // By bandKey; a list, since a band is read unlocked while another is added.
    std::list<std::pair<PrecisionProfile, BandImage>> bands;
    std::string referencePath;
};

// Runs task(0) ... task(count - 1) on at most `jobs` threads at once (in this thread when
// jobs is 1); returns when all are done.
template <class Task>
void forEachParallel(std::size_t count, std::size_t jobs, const Task& task) {
    if (jobs <= 1 || count <= 1) {
        for (std::size_t i = 0; i < count; ++i) task(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < std::min(jobs, count); ++t)
        threads.emplace_back([&] {
            for (std::size_t i; (i = next.fetch_add(1)) < count;) task(i);
        });
    for (std::thread& t : threads) t.join();
}

class Run {
  public:
    Run(const RunOptions& o, std::ostream& out, std::ostream& err) : o_(o), out_(out), err_(err) {}

    int execute() {
        report_.toolVersion = SHADECHECK_VERSION;
        report_.heatmapScaleLsb = kHeatmapScaleLsb;
        if (!loadBaseline() || !loadCases()) return 2;
        const std::size_t caseCount = cases_.size();
        extras_.addVariants(cases_);  // Gouraud/Phong variants, drawn but never reported
        std::error_code ec;
        fs::create_directories(o_.outDir, ec);
        if (ec) {
            err_ << o_.outDir << ": " << ec.message() << "\n";
            return 2;
        }
        startBackends();
        Progress progress(out_, o_.progressLine, caseCount);
        std::vector<std::size_t> everyWorker;
        for (std::size_t w = 0; w < workers_.size(); ++w) everyWorker.push_back(w);
        std::vector<Rerun> reruns;
        for (std::size_t i = 0; i < caseCount; ++i) {
            progress.caseStarted(i + 1, cases_[i].c.id);
            for (CaseResult& r : runCase(i, everyWorker)) settle(std::move(r), i, progress, reruns);
            extras_.afterCase(cases_[i], report_.results);  // analytic truth, driver pairs
        }
        // The variants' rows are no conformance rows: no baseline, no rerun, no progress.
        for (std::size_t i = caseCount; i < cases_.size(); ++i) {
            for (CaseResult& r : runCase(i, everyWorker)) report_.results.push_back(std::move(r));
            extras_.afterCase(cases_[i], report_.results);
        }
        rerunFailures(reruns, progress);
        progress.finish();
        for (const SkippedBackend& s : report_.skippedBackends)
            for (std::size_t i = 0; i < caseCount; ++i) {
                const PreparedCase& pc = cases_[i];
                CaseResult r = resultFor(pc.c, s.name);
                r.status = Status::skip;
                r.reason = "the backend could not start: " + s.reason;
                report_.results.push_back(r);
            }
        workers_.clear();
        extras_.finish(report_);  // variant rows out; artefacts and driver differences in
        // The probes, when the run is whole: small, one worker per backend after the cases.
        if (o_.filter.empty() && o_.fraction == 1)
            report_.probes = runProbes(o_.backends, o_.timeoutSeconds, o_.makeBackend);
        if (!writeOutputs()) return 2;
        return exitCode();
    }

  private:
    bool loadCases() {
        Result<std::vector<CaseFile>> files = findCaseFiles(o_.casesDir);
        if (!files) {
            err_ << files.error().message << "\n";
            return false;
        }
        std::regex filter;
        try {
            filter = std::regex(o_.filter.empty() ? ".*" : o_.filter);
        } catch (const std::regex_error& e) {
            err_ << "--filter '" << o_.filter << "': " << e.what() << "\n";
            return false;
        }
        std::size_t selected = 0;  // the cases --filter kept so far, for --fraction
        for (const CaseFile& f : *files) {
            if (!std::regex_search(f.id, filter)) continue;
            if (selected++ % o_.fraction != o_.fractionStart - 1) continue;
            Result<Case> c = loadCase(f.path, f.id);
            if (!c) {
                err_ << c.error().message << "\n";
                report_.caseErrors.push_back({f.path, c.error().message});
                continue;
            }
            SceneGeometry g = buildGeometry(*c);
            cases_.push_back({std::move(*c), std::move(g)});
        }
        // By path, as `merge` orders them too.
        std::stable_sort(report_.caseErrors.begin(), report_.caseErrors.end(),
                         [](const CaseError& a, const CaseError& b) { return a.path < b.path; });
        return true;
    }

    // --baseline FILE, and the shard's numbers (checked here too: the library is no CLI).
    bool loadBaseline() {
        if (o_.fraction < 1 || o_.fractionStart < 1 || o_.fractionStart > o_.fraction) {
            err_ << "--fraction-start " << o_.fractionStart << " must lie in 1.." << o_.fraction
                 << " (--fraction)\n";
            return false;
        }
        if (o_.baselineFile.empty()) return true;
        Result<Baseline> b = Baseline::load(o_.baselineFile);
        if (!b) {
            err_ << b.error().message << "\n";
            return false;
        }
        baseline_ = std::move(*b);
        return true;
    }

    // Starts the workers, up to --jobs at once (a context can take a tenth of a second or
    // more); they are listed, and run, in --backends order whatever the number of jobs.
    void startBackends() {
        std::vector<std::optional<Result<std::unique_ptr<BackendWorker>>>> started(
            o_.backends.size());
        out_.flush();  // a forked child must not inherit unwritten output
        forEachParallel(o_.backends.size(), o_.jobs, [&](std::size_t k) {
            started[k] =
                BackendWorker::start(o_.backends[k], o_.makeBackend, cases_, kStartTimeoutSeconds);
        });
        for (std::size_t k = 0; k < o_.backends.size(); ++k) {
            const std::string& name = o_.backends[k];
            Result<std::unique_ptr<BackendWorker>>& w = *started[k];
            if (!w) {
                out_ << "skip " << name << ": " << w.error().message << "\n";
                report_.skippedBackends.push_back({name, w.error().message});
                continue;
            }
            out_ << "backend " << name << ": " << (*w)->info().renderer << ", "
                 << (*w)->info().version << "\n";
            report_.backends.push_back((*w)->info());
            workers_.push_back(std::move(*w));
        }
    }

    CaseResult resultFor(const Case& c, const std::string& backend) const {
        CaseResult r;
        r.caseId = c.id;
        r.casePath = c.path;
        r.summary = c.summary;
        r.backend = backend;
        return r;
    }

    // Writes an image below the run folder; returns its path relative to it, or "" (with
    // the reason on stderr) if it could not be written.
    std::string image(const std::string& caseId, const std::string& name, const Image& img) {
        fs::path rel =
            fs::path("images") / safeName(caseId) / (safeName(name) + imageSuffix_ + ".png");
        fs::path full = fs::path(o_.outDir) / rel;
        std::error_code ec;
        fs::create_directories(full.parent_path(), ec);
        Result<void> w = writePng(full.string(), img);
        if (!w) {
            std::lock_guard<std::mutex> lock(errMutex_);  // backends judge in parallel
            err_ << w.error().message << "\n";
            return "";
        }
        return rel.generic_string();
    }

    // Case `index` on the given workers, at most --jobs of them at once; the rows in the
    // order of `workerIds`, whatever the number of jobs.
    std::vector<CaseResult> runCase(std::size_t index, const std::vector<std::size_t>& workerIds) {
        CaseReference reference;
        std::vector<std::vector<CaseResult>> rows(workerIds.size());
        out_.flush();  // a worker that restarts forks: its child must not inherit unwritten output
        forEachParallel(workerIds.size(), o_.jobs, [&](std::size_t k) {
            rows[k] = backendRows(index, *workers_[workerIds[k]], reference);
        });
        std::vector<CaseResult> all;
        for (std::vector<CaseResult>& r : rows)
            for (CaseResult& row : r) all.push_back(std::move(row));
        return all;
    }

    // The rows one backend gives one case, judged by the case's own expectation.
    std::vector<CaseResult> backendRows(std::size_t index, BackendWorker& worker,
                                        CaseReference& reference) {
        const PreparedCase& pc = cases_[index];
        std::vector<CaseResult> rows;
        // A copy: a worker that restarts (after a crash) replaces its info.
        const BackendInfo info = worker.info();
        for (const std::string& path : info.paths) {  // one row per (backend, path)
            CaseResult r = resultFor(pc.c, info.name);
            r.path = path;
            if (const BaselineEntry* skip = baseline_.skip(r)) {
                r.status = Status::skip;
                r.reason = "skipped by the baseline";
                r.baseline = skip->citation();
                rows.push_back(std::move(r));
                continue;
            }
            RenderReply reply = worker.render(index, path, o_.timeoutSeconds);
            r.timeMs = reply.timeMs;
            switch (reply.kind) {
                case RenderReply::Kind::unsupported:
                    r.status = Status::skip;
                    r.reason = reply.message;
                    break;
                case RenderReply::Kind::error:
                    r.status = Status::fail;
                    r.reason = "render failed: " + reply.message;
                    break;
                case RenderReply::Kind::crash:
                    r.status = Status::crash;
                    r.reason = reply.message;
                    break;
                case RenderReply::Kind::timeout:
                    r.status = Status::timeout;
                    r.reason = reply.message;
                    break;
                case RenderReply::Kind::image: {
                    const PrecisionProfile key = bandKey(info.precision);
                    std::unique_lock<std::mutex> lock(reference.mutex);
                    auto it = std::find_if(reference.bands.begin(), reference.bands.end(),
                                           [&](const auto& b) { return b.first == key; });
                    if (it == reference.bands.end()) {
                        reference.bands.emplace_back(
                            key, renderPerturbedReference(pc.c, pc.geometry, info.precision));
                        it = std::prev(reference.bands.end());
                    }
                    if (reference.referencePath.empty())
                        reference.referencePath =
                            image(pc.c.id, "reference", it->second.nominalImage());
                    r.referenceImage = reference.referencePath;
                    lock.unlock();  // the band is read-only from here on
                    r.perturbation = perturbationDescription(pc.c);
                    judgeImage(pc.c, it->second, reply.image, r);
                    if (r.status == Status::fail && imageSuffix_.empty())
                        r.worstTrace = worstPixelTrace(pc, info.precision, r);
                    break;
                }
            }
            rows.push_back(std::move(r));
        }
        return rows;
    }

    // The worst pixel of a failing row, explained (shadecheck explain's trace).
    static std::string worstPixelTrace(const PreparedCase& pc, const PrecisionProfile& precision,
                                       const CaseResult& r) {
        Result<PixelTrace> trace = tracePixel(pc.c, pc.geometry, precision, r.worst.x, r.worst.y);
        if (!trace) return "";
        DriverSample driver = driverSampleOf(r.worst, r.backend + " " + r.path);
        return traceText(*trace, &driver);
    }

    // A failure the baseline does not explain, to be run once more.
    struct Rerun {
        std::size_t caseIndex;
        std::size_t row;  // in report_.results
    };

    // A row of the run is final but for a rerun: the baseline judges it, it is printed
    // (with CDash's measurement tags where it is unexpected) and recorded.
    void settle(CaseResult r, std::size_t caseIndex, Progress& progress,
                std::vector<Rerun>& reruns) {
        if (applyBaseline(baseline_, r)) reruns.push_back({caseIndex, report_.results.size()});
        progress.result(r);
        if (isUnexpected(r.status)) measurements(r, progress);
        report_.results.push_back(std::move(r));
    }

    // Each unexpected failure runs once more (its images get a "-rerun" suffix, so that the
    // first failure's stay); one that then passes was a flake. deqp-runner does the same.
    void rerunFailures(const std::vector<Rerun>& reruns, Progress& progress) {
        imageSuffix_ = "-rerun";
        for (const Rerun& rerun : reruns) {
            CaseResult& first = report_.results[rerun.row];
            std::size_t worker = workers_.size();
            for (std::size_t w = 0; w < workers_.size(); ++w)
                if (workers_[w]->info().name == first.backend) worker = w;
            if (worker == workers_.size()) continue;
            for (const CaseResult& again : runCase(rerun.caseIndex, {worker})) {
                if (resultKey(again) != resultKey(first)) continue;
                if (again.status == Status::pass) {
                    first.status = Status::flake;
                    first.reason = "failed, then passed on a rerun: " + first.reason;
                }
                progress.note("rerun " + resultLine(again) + " -> " + statusName(first.status));
            }
        }
        imageSuffix_.clear();
    }

    // <DartMeasurementFile> tags: ctest passes them to CDash, which shows the images of a
    // failing test.
    void measurements(const CaseResult& r, Progress& progress) {
        if (!o_.ctestMeasurements) return;
        std::string row = r.backend + (r.path.empty() ? "" : " " + r.path);
        for (const auto& [what, rel] :
             {std::pair<const char*, const std::string&>{"driver", r.driverImage},
              {"heatmap", r.heatmapImage},
              {"mask", r.maskImage}}) {
            if (rel.empty()) continue;
            progress.note(
                "<DartMeasurementFile name=\"" + row + " " + what + "\" type=\"image/png\">" +
                fs::absolute(fs::path(o_.outDir) / rel).string() + "</DartMeasurementFile>");
        }
    }

    void judgeImage(const Case& c, const BandImage& band, const Image& driver, CaseResult& r) {
        Result<Judgement> j = judge(band, driver, o_.strict ? JudgeMode::strict : JudgeMode::band);
        if (!j) {
            r.status = Status::fail;
            r.reason = j.error().message;
            return;
        }
        r.pixels = j->pixels;
        r.pixelsOutsideBand = j->pixelsOutsideBand;
        r.maxErrorLsb = j->maxErrorLsb;
        r.meanErrorLsb = j->meanErrorLsb;
        r.exact = j->exact;
        r.worst = j->worst;
        r.status = verdict(c, j->pass());
        if (!j->pass())
            r.reason = std::to_string(j->pixelsOutsideBand) + " of " + std::to_string(j->pixels) +
                       " pixels outside the band; worst at (" + std::to_string(j->worst.x) + ", " +
                       std::to_string(j->worst.y) + "), cause " + causeName(j->worst.cause);
        // A backend may draw a case on several paths: each row names its images by both.
        std::string base = r.backend + (r.path.empty() ? "" : "-" + r.path);
        r.driverImage = image(r.caseId, base, driver);
        if (!isVariantId(r.caseId)) {  // an interpolation variant: the image is all it needs
            r.heatmapImage = image(r.caseId, base + "-heatmap", errorHeatmap(*j, kHeatmapScaleLsb));
            r.maskImage = image(r.caseId, base + "-mask", causeMask(*j, driver));
        }
        if (!imageSuffix_.empty()) return;  // a rerun: only its verdict counts
        std::lock_guard<std::mutex> lock(extrasMutex_);
        extras_.judged(band, driver, *j, r);
    }

    bool writeOutputs() {
        bool ok = true;
        auto write = [&](const char* name, const std::string& text) {
            Result<void> w = writeFileAtomically((fs::path(o_.outDir) / name).string(), text);
            if (!w) {
                err_ << w.error().message << "\n";
                ok = false;
            }
        };
        write("results.json", resultsJson(report_));
        write("junit.xml", junitXml(report_));
        write("index.html", htmlReport(report_));
        if (report_.probes) write("probe.json", probeJson(*report_.probes));
        return ok;
    }

    int exitCode() {
        std::map<Status, std::size_t> counts;
        bool unexpected = false;
        for (const CaseResult& r : report_.results) {
            ++counts[r.status];
            unexpected = unexpected || isUnexpected(r.status);
        }
        std::string line;
        for (const auto& [status, n] : counts)
            line += (line.empty() ? "" : ", ") + std::to_string(n) + " " + statusName(status);
        out_ << "results: " << (line.empty() ? "none" : line);
        if (!report_.caseErrors.empty())
            out_ << "; " << report_.caseErrors.size() << " bad case files";
        out_ << "\nreport: " << fs::absolute(fs::path(o_.outDir) / "index.html").string() << "\n";
        if (!report_.caseErrors.empty()) return 2;
        return unexpected ? 1 : 0;
    }

    const RunOptions& o_;
    std::ostream& out_;
    std::ostream& err_;
    RunReport report_;
    Baseline baseline_;
    std::string imageSuffix_;  // "-rerun" while failures run a second time
    std::mutex errMutex_;
    ReportExtras extras_{o_.outDir, err_, kHeatmapScaleLsb, kBandWidthScaleLsb};
    std::mutex extrasMutex_;  // judgeImage runs on several threads with --jobs
    std::vector<PreparedCase> cases_;
    std::vector<std::unique_ptr<BackendWorker>> workers_;
};

}  // namespace

int runCases(const RunOptions& options, std::ostream& out, std::ostream& err) {
    return Run(options, out, err).execute();
}

}  // namespace shadecheck
