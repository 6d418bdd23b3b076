#include "explain.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <ostream>

#include "case_loader.h"
#include "case_parser.h"
#include "judge.h"
#include "perturbation.h"
#include "pipeline.h"
#include "trace_text.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

Result<int> parseCoordinate(std::string_view text) {
    int v = -1;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || v < 0)
        return Error{""};
    return v;
}

// A case `explain` was asked about, and whether it lies in the cases folder (whose tree its
// texture files must then lie in, as for `run`).
struct FoundCase {
    CaseFile file;
    bool inCasesFolder = false;
};

// --case: a file, or an id below the cases folder; the id as `run` names it.
Result<FoundCase> findCase(const std::string& arg, const std::string& casesDir) {
    Result<std::vector<CaseFile>> files = findCaseFiles(casesDir);
    std::error_code ec;
    if (files)
        for (const CaseFile& f : *files)
            if (f.id == arg || (fs::exists(arg, ec) && fs::equivalent(f.path, arg, ec)))
                return FoundCase{f, true};
    if (fs::is_regular_file(arg, ec))
        return FoundCase{CaseFile{fs::path(arg).stem().string(), arg}, false};
    return Error{"--case " + arg + ": no such case file, nor a case id in " + casesDir};
}

// The driver's image of the case on `path`, judged by the same band as `run`.
DriverSample driverSample(const ExplainOptions& o, BackendWorker& worker, const std::string& path,
                          const BandImage& band, int x, int y) {
    DriverSample d;
    d.source = worker.info().name + " " + path;
    RenderReply reply = worker.render({0, path}, o.timeoutSeconds);
    switch (reply.kind) {
        case RenderReply::Kind::image:
            break;
        case RenderReply::Kind::unsupported:
            d.problem = "skip: " + reply.message;
            return d;
        case RenderReply::Kind::error:
            d.problem = "render failed: " + reply.message;
            return d;
        case RenderReply::Kind::crash:
            d.problem = "crash: " + reply.message;
            return d;
        case RenderReply::Kind::timeout:
            d.problem = "timeout: " + reply.message;
            return d;
    }
    Result<PixelJudgement> j = judge(band, reply.image, JudgeMode::band);
    if (!j) {
        d.problem = formatError(j.error());
        return d;
    }
    const std::size_t p = band.index(x, y);
    d.rendered = true;
    for (int ch = 0; ch < 4; ++ch) d.rgba[ch] = reply.image.rgba[p * 4 + ch];
    d.errorLsb = j->errorLsb[p];
    d.excessLsb = j->excessLsb[p];
    d.cause = j->cause[p];
    d.outside = d.cause != Cause::none;
    return d;
}

}  // namespace

Result<std::pair<int, int>> parsePixel(const std::string& text) {
    const std::size_t comma = text.find(',');
    Error bad{"--pixel '" + text +
              "': takes X,Y, two non-negative integers (row 0 at the top, as the report shows)"};
    if (comma == std::string::npos) return bad;
    Result<int> x = parseCoordinate(std::string_view(text).substr(0, comma));
    Result<int> y = parseCoordinate(std::string_view(text).substr(comma + 1));
    if (!x || !y) return bad;
    return std::pair<int, int>{*x, *y};
}

int explainPixel(const ExplainOptions& o, std::ostream& out, std::ostream& err) {
    // Before any thread starts: SIGINT and SIGTERM kill the worker (in a process group of
    // its own) and end the process (stop_signals.h).
    StopActions stop;
    SignalStop signals(stop);
    Result<std::pair<int, int>> pixel = parsePixel(o.pixel);
    if (!pixel) {
        err << formatError(pixel.error()) << "\n";
        return 2;
    }
    const std::vector<std::string>& known = o.backendNames;
    if (std::find(known.begin(), known.end(), o.backend) == known.end()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        err << "unknown backend '" << o.backend << "' (known: " << list << ")\n";
        return 2;
    }
    Result<FoundCase> found = findCase(o.caseArg, o.casesDir);
    if (!found) {
        err << formatError(found.error()) << "\n";
        return 2;
    }
    const CaseFile& file = found->file;
    Result<Case> c =
        loadCase(file.path, file.id, {found->inCasesFolder ? o.casesDir : std::string(), false});
    if (!c) {
        err << formatError(c.error()) << "\n";
        return 2;
    }
    const auto [x, y] = *pixel;
    if (x >= c->width || y >= c->height) {
        err << "--pixel " << x << "," << y << " is outside the " << c->width << "x" << c->height
            << " image of " << c->id << "\n";
        return 2;
    }
    std::vector<PreparedCase> cases;
    SceneGeometry geometry = buildGeometry(*c);
    cases.push_back({*c, geometry});

    // The driver's profile judges it, as in `run`; one that cannot start is reported.
    out.flush();  // the worker forks: its child must not inherit unwritten output
    Result<std::unique_ptr<BackendWorker>> worker =
        BackendWorker::start(o.backend, o.makeBackend, cases, o.timeoutSeconds, &stop);
    PrecisionProfile precision;
    std::string path = o.path;
    if (worker) {
        const BackendInfo& info = (*worker)->info();
        precision = info.precision;
        if (path.empty() && !info.paths.empty()) path = info.paths.front();
        if (!hasPath(info, path)) {
            err << "--path: " << unknownPathReason(info, path) << "\n";
            return 2;
        }
    }
    Result<PixelTrace> trace = tracePixel(*c, geometry, precision, x, y);
    if (!trace) {
        err << formatError(trace.error()) << "\n";
        return 2;
    }
    DriverSample driver;
    if (!worker) {
        driver.source = o.backend;
        driver.problem = "the backend could not start: " + formatError(worker.error()) +
                         " (the trace uses the default precision profile)";
    } else {
        BandImage band = renderPerturbedReference(*c, geometry, precision);
        driver = driverSample(o, **worker, path, band, x, y);
    }
    out << traceText(*trace, &driver);
    return 0;
}

}  // namespace shadecheck
