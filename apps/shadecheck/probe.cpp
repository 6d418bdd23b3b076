#include "probe.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <thread>

#include "number_format.h"
#include "parallel.h"
#include "report_files.h"
#include "terminal_text.h"

namespace shadecheck {

namespace {

constexpr double kStartTimeoutSeconds = 60.0;

const char* failureStatus(RenderReply::Kind kind) {
    switch (kind) {
        case RenderReply::Kind::unsupported:
            return "skip";
        case RenderReply::Kind::crash:
            return "crash";
        case RenderReply::Kind::timeout:
            return "timeout";
        default:
            return "error";
    }
}

}  // namespace

ProbeRun runProbes(const std::vector<std::string>& backends, double timeoutSeconds,
                   const BackendFactory& makeBackend, StopActions* stop, std::size_t jobs) {
    const std::vector<Probe> probes = probeCatalogue();
    // Tessellated before the fork: the worker shares them. On the heap, not on this
    // thread's stack: a run draws the probes on a thread of its own, and in a forked child
    // glibc hands the stacks of the parent's other threads to the threads the driver starts
    // (worker.h), which overwrote the list there.
    const auto owned = std::make_unique<std::vector<PreparedCase>>();
    std::vector<PreparedCase>& cases = *owned;
    for (const Probe& p : probes) cases.push_back({p.c, buildGeometry(p.c)});

    // Each backend in a worker of its own, up to `jobs` at once; the rows in the backends'
    // order.
    struct Part {
        std::optional<BackendInfo> info;
        std::string skipped;  // why the backend could not start
        std::vector<ProbeRow> rows;
    };
    std::vector<Part> parts(backends.size());
    forEachParallel(backends.size(), jobs, [&](std::size_t b) {
        Part& part = parts[b];
        Result<std::unique_ptr<BackendWorker>> worker =
            BackendWorker::start(backends[b], makeBackend, cases, kStartTimeoutSeconds, stop);
        if (!worker) {
            part.skipped = formatError(worker.error());
            return;
        }
        const BackendInfo info = (*worker)->info();
        part.info = info;
        for (const std::string& path : info.paths)
            for (std::size_t i = 0; i < probes.size(); ++i) {
                const Probe& p = probes[i];
                ProbeRow row{p.id, probeKindName(p.kind), p.what, info.name, path, "", "", {}};
                RenderReply reply = (*worker)->renderFloat({i, path}, timeoutSeconds);
                if (reply.kind != RenderReply::Kind::image) {
                    row.status = failureStatus(reply.kind);
                    row.message = reply.message;
                } else if (Result<ProbeFigure> f =
                               measureProbe(p, cases[i].geometry, reply.floatImage, info.precision);
                           !f) {
                    row.status = "error";
                    row.message = formatError(f.error());
                } else {
                    row.status = "measured";
                    row.figure = *f;
                }
                part.rows.push_back(row);
            }
    });
    ProbeRun run;
    for (std::size_t b = 0; b < backends.size(); ++b) {
        Part& part = parts[b];
        if (!part.info) {
            run.skipped.emplace_back(backends[b], part.skipped);
            continue;
        }
        run.backends.push_back(*part.info);
        run.rows.insert(run.rows.end(), part.rows.begin(), part.rows.end());
    }
    return run;
}

int probeCommand(const std::vector<std::string>& backends, const std::string& outDir,
                 double timeoutSeconds, std::ostream& terminal, std::ostream& err) {
    // Backend names, driver messages and reasons reach the terminal escaped (terminal_text.h).
    TerminalSafeBuffer safe(*terminal.rdbuf());
    std::ostream out(&safe);
    StopActions stop;  // SIGINT and SIGTERM kill the workers (stop_signals.h)
    SignalStop signals(stop);
    const ProbeRun run = runProbes(backends, timeoutSeconds, createBackend, &stop,
                                   std::max(1u, std::thread::hardware_concurrency()));
    for (const auto& [name, reason] : run.skipped) out << name << ": skipped: " << reason << "\n";
    for (const ProbeRow& r : run.rows) {
        out << r.backend << " " << r.path << " " << r.probe << ": ";
        if (r.status != "measured") {
            out << r.status << ": " << r.message << "\n";
            continue;
        }
        const ProbeFigure& f = r.figure;
        out << "max " << formatShort(f.maxError, 4) << " " << f.unit;
        if (f.unit != "bits") out << ", rms " << formatShort(f.rmsError, 4);
        if (f.onGrid >= 0) out << ", on 8-bit grid " << formatFixed(100.0 * f.onGrid, 1) << "%";
        out << ", band allows " << formatShort(f.bandAllows, 4) << ", outside band "
            << f.outsideBand << "/" << f.samples;
        if (f.outsideBand > 0) out << " by up to " << formatShort(f.beyondBand, 4);
        if (f.outsideWeightsBand > 0)
            out << " (" << f.outsideWeightsBand << " outside the weights' band, by up to "
                << formatShort(f.beyondWeightsBand, 4) << ")";
        out << (f.covered ? ", covered" : ", NOT covered");
        if (!f.note.empty()) out << " (" << f.note << ")";
        out << "\n";
    }
    Result<void> written = writeProbeFiles(outDir, run);
    if (!written) {
        err << formatError(written.error()) << "\n";
        return 2;
    }
    out << "wrote " << (std::filesystem::path(outDir) / "probe.html").string() << "\n";
    return probesCovered(run) ? 0 : 1;
}

}  // namespace shadecheck
