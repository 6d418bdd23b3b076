#include "run.h"

#include <filesystem>
#include <map>
#include <ostream>
#include <regex>
#include <tuple>

#include "atomic_file.h"
#include "case_parser.h"
#include "error_images.h"
#include "html_report.h"
#include "image_io.h"
#include "judge.h"
#include "junit.h"
#include "raster.h"
#include "results_json.h"
#include "run_report.h"
#include "worker.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

constexpr double kHeatmapScaleLsb = 16.0;
constexpr double kStartTimeoutSeconds = 60.0;

// The verdict on one rendered image, from the case's expectation.
Status verdict(const Case& c, bool inBand) {
    if (c.expect == Expectation::fail)
        return inBand ? Status::unexpectedPass : Status::expectedFail;
    return inBand ? Status::pass : Status::fail;
}

// Case ids and backend names become file and folder names: every character but
// [A-Za-z0-9._-] (a space, a quote, a slash in a device name) becomes '_'.
std::string safeName(const std::string& s) {
    std::string r = s;
    for (char& ch : r)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_')
            ch = '_';
    return r;
}

// The band depends on the profile that judges it; backends that share one share the band.
using ProfileKey = std::tuple<int, int, int, double>;
ProfileKey keyOf(const PrecisionProfile& p) {
    return {p.subpixelBits, p.subtexelBits, p.colorBits, p.relativeError};
}

class Run {
  public:
    Run(const RunOptions& o, std::ostream& out, std::ostream& err) : o_(o), out_(out), err_(err) {}

    int execute() {
        report_.toolVersion = SHADECHECK_VERSION;
        report_.heatmapScaleLsb = kHeatmapScaleLsb;
        if (!loadCases()) return 2;
        std::error_code ec;
        fs::create_directories(o_.outDir, ec);
        if (ec) {
            err_ << o_.outDir << ": " << ec.message() << "\n";
            return 2;
        }
        startBackends();
        std::size_t done = 0, total = cases_.size() * workers_.size();
        for (std::size_t i = 0; i < cases_.size(); ++i) runCase(i, done, total);
        for (const SkippedBackend& s : report_.skippedBackends)
            for (const PreparedCase& pc : cases_) {
                CaseResult r = resultFor(pc.c, s.name);
                r.status = Status::skip;
                r.reason = "the backend could not start: " + s.reason;
                report_.results.push_back(r);
            }
        workers_.clear();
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
        for (const CaseFile& f : *files) {
            if (!std::regex_search(f.id, filter)) continue;
            Result<Case> c = loadCase(f.path, f.id);
            if (!c) {
                err_ << c.error().message << "\n";
                report_.caseErrors.push_back({f.path, c.error().message});
                continue;
            }
            SceneGeometry g = buildGeometry(*c);
            cases_.push_back({std::move(*c), std::move(g)});
        }
        return true;
    }

    void startBackends() {
        for (const std::string& name : o_.backends) {
            out_.flush();  // a forked child must not inherit unwritten output
            Result<std::unique_ptr<BackendWorker>> w =
                BackendWorker::start(name, o_.makeBackend, cases_, kStartTimeoutSeconds);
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
        fs::path rel = fs::path("images") / safeName(caseId) / (safeName(name) + ".png");
        fs::path full = fs::path(o_.outDir) / rel;
        std::error_code ec;
        fs::create_directories(full.parent_path(), ec);
        Result<bool> w = writePng(full.string(), img);
        if (!w) {
            err_ << w.error().message << "\n";
            return "";
        }
        return rel.generic_string();
    }

    void runCase(std::size_t index, std::size_t& done, std::size_t total) {
        const PreparedCase& pc = cases_[index];
        std::map<ProfileKey, BandImage> bands;
        std::string referencePath;
        // One row per (backend, path); the progress counts rows, not workers.
        std::vector<std::pair<BackendWorker*, std::string>> rows;
        for (auto& worker : workers_)
            for (const std::string& path : worker->info().paths)
                rows.emplace_back(worker.get(), path);
        total = 0;
        for (const auto& w : workers_) total += w->info().paths.size() * cases_.size();
        for (auto& [worker, path] : rows) {
            const BackendInfo& info = worker->info();
            CaseResult r = resultFor(pc.c, info.name);
            r.path = path;
            RenderReply reply = worker->render(index, path, o_.timeoutSeconds);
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
                    ProfileKey key = keyOf(info.precision);
                    auto it = bands.find(key);
                    if (it == bands.end())
                        it = bands.emplace(key, renderReference(pc.c, pc.geometry, info.precision))
                                 .first;
                    if (referencePath.empty())
                        referencePath = image(pc.c.id, "reference", it->second.nominalImage());
                    judgeImage(pc.c, it->second, reply.image, r);
                    r.referenceImage = referencePath;
                    break;
                }
            }
            ++done;
            out_ << "[" << done << "/" << total << "] " << statusName(r.status) << " " << info.name
                 << " " << path << " " << pc.c.id;
            if (!r.reason.empty()) out_ << ": " << r.reason;
            out_ << std::endl;
            report_.results.push_back(std::move(r));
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
        std::string base = r.backend + "." + r.path;  // one image per (backend, path)
        r.driverImage = image(r.caseId, base, driver);
        r.heatmapImage = image(r.caseId, base + "-heatmap", errorHeatmap(*j, kHeatmapScaleLsb));
        r.maskImage = image(r.caseId, base + "-mask", causeMask(*j, driver));
    }

    bool writeOutputs() {
        bool ok = true;
        auto write = [&](const char* name, const std::string& text) {
            Result<bool> w = writeFileAtomically((fs::path(o_.outDir) / name).string(), text);
            if (!w) {
                err_ << w.error().message << "\n";
                ok = false;
            }
        };
        write("results.json", resultsJson(report_));
        write("junit.xml", junitXml(report_));
        write("index.html", htmlReport(report_));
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
    std::vector<PreparedCase> cases_;
    std::vector<std::unique_ptr<BackendWorker>> workers_;
};

}  // namespace

int runCases(const RunOptions& options, std::ostream& out, std::ostream& err) {
    return Run(options, out, err).execute();
}

}  // namespace shadecheck
