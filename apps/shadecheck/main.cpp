// shadecheck: the command line (DESIGN.md fixes its subcommands and options).
#include <signal.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string_view>

#include "backend.h"
#include "backend_list.h"
#include "bench.h"
#include "case_loader.h"
#include "case_parser.h"
#include "compare.h"
#include "explain.h"
#include "heap.h"
#include "image_io.h"
#include "merge.h"
#include "probe.h"
#include "reference_cache.h"
#include "run.h"
#include "stress.h"
#include "terminal_text.h"

namespace {

using namespace shadecheck;

// ./cases when run from the project's root, else the cases of the source tree it was
// built from.
std::string defaultCasesDir() {
    if (std::filesystem::is_directory("cases")) return "cases";
    return SHADECHECK_SOURCE_CASES;
}

int listCases(const std::string& dir, bool allowTexturesOutside, std::ostream& err) {
    Result<std::vector<CaseFile>> files = findCaseFiles(dir);
    if (!files) {
        err << formatError(files.error()) << "\n";
        return 2;
    }
    int code = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id, {dir, allowTexturesOutside});
        if (!c) {
            err << formatError(c.error()) << "\n";
            code = 2;
            continue;
        }
        std::cout << terminalSafe(f.id) << "\n";
    }
    return code;
}

// The case at `path` drawn by the backend on `renderPath` (its first path where empty).
int renderCase(const std::string& path, const std::string& backendName, std::string renderPath,
               const std::string& out, bool allowTexturesOutside, std::ostream& err) {
    std::string id = std::filesystem::path(path).stem().string();
    Result<Case> c = loadCase(path, id, {"", allowTexturesOutside});
    if (!c) {
        err << formatError(c.error()) << "\n";
        return 2;
    }
    Result<std::unique_ptr<Backend>> backend = createBackend(backendName);
    if (!backend) {
        err << backendName << ": " << formatError(backend.error()) << "\n";
        return 2;
    }
    const std::vector<std::string>& paths = (*backend)->describe().paths;
    if (renderPath.empty() && !paths.empty()) renderPath = paths.front();
    if (std::find(paths.begin(), paths.end(), renderPath) == paths.end()) {
        std::string known;
        for (const std::string& p : paths) known += (known.empty() ? "" : ", ") + p;
        err << "--path " << renderPath << ": " << backendName << " draws on " << known << "\n";
        return 2;
    }
    if (auto why = (*backend)->unsupportedReason(*c, renderPath)) {
        err << backendName << " cannot render " << path << " on " << renderPath << ": " << *why
            << "\n";
        return 1;
    }
    Result<Image> image = (*backend)->render(*c, buildGeometry(*c), renderPath);
    if (!image) {
        err << backendName << ": " << formatError(image.error()) << "\n";
        return 1;
    }
    Result<void> written = writePng(out, *image);
    if (!written) {
        err << formatError(written.error()) << "\n";
        return 2;
    }
    return 0;
}

// Seconds for a timeout: a finite number in (0, 86400], a day. CLI11's PositiveNumber lets
// "nan" through (nan <= 0 is false), and 1e10 s overflows the worker's clock arithmetic.
CLI::Validator timeoutSeconds() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0 || v > 86400.0)
                return "a timeout is a number of seconds in (0, 86400], not " + text;
            return "";
        },
        "SECONDS in (0, 86400]");
}

// run, merge and compare handle SIGINT and SIGTERM while they work (stop_signals.h); one
// that comes after their work is done stays blocked, pending, and the process ends with
// the command's own exit code rather than half way through its last lines.
void blockStopSignalsHereafter() {
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
    keepFreedMemory();
    adviseHugePages();

    // A file past the size limit (ulimit -f) is a write error, EFBIG, that the command
    // reports and cleans up after, not the end of the process by SIGXFSZ.
    signal(SIGXFSZ, SIG_IGN);
    // Everything on stderr is lines of text that may quote case files, keys, file names and
    // driver strings: made terminalSafe on the way (stdout is made so where it is printed).
    TerminalSafeBuffer safeErr(*std::cerr.rdbuf());
    std::ostream err(&safeErr);

    CLI::App app{"shadecheck: a conformance suite for OpenGL and Vulkan lighting and texturing"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string(SHADECHECK_VERSION));

    std::string casesDir = defaultCasesDir();
    CLI::App* list = app.add_subcommand("list", "Print the case ids, one a line");
    list->add_option("--cases", casesDir, "The folder of cases")->capture_default_str();
    // Texture files must lie in the cases folder (the case file's folder for render) unless
    // this flag is given (docs/cases.md).
    const std::string outsideFlag = "--allow-textures-outside-cases";
    const std::string outsideHelp = "Read texture files from anywhere, not only the cases folder";
    bool allowTexturesOutside = false;
    list->add_flag(outsideFlag, allowTexturesOutside, outsideHelp);

    std::string casePath, backendName, renderPath, imagePath;
    CLI::App* render = app.add_subcommand("render", "Render one case with one backend to a PNG");
    render->add_option("--case", casePath, "The case file")->required();
    render->add_option("--backend", backendName, "The backend: reference, gl-llvmpipe, ...")
        ->required();
    render->add_option(
        "--path", renderPath,
        "The backend's path: fixed-function or glsl for OpenGL (default: its first)");
    render->add_option("--out", imagePath, "The PNG file to write")->required();
    render->add_flag(outsideFlag, allowTexturesOutside, outsideHelp);

    RunOptions run;
    run.casesDir = casesDir;
    run.outDir = "shadecheck-out";
    std::string backends = "gl-llvmpipe";
    CLI::App* runCmd = app.add_subcommand("run", "Run the cases and write the report");
    runCmd->add_option("--cases", run.casesDir, "The folder of cases")->capture_default_str();
    runCmd->add_option("--backends", backends, "Backends, comma-separated, or 'all'")
        ->capture_default_str();
    runCmd->add_option("--filter", run.filter,
                       "Only cases whose id matches this regular expression");
    runCmd->add_option("--out", run.outDir, "The folder to write the report to")
        ->capture_default_str();
    runCmd->add_flag("--strict", run.strict,
                     "Judge against the correctly rounded nominal value, not the band");
    runCmd->add_option("--timeout", run.timeoutSeconds, "Seconds a backend may take for one case")
        ->capture_default_str()
        ->check(timeoutSeconds());
    runCmd->add_option("--baseline", run.baselineFile,
                       "Known failures, flakes and skips, each with its reason (docs/harness.md)");
    CLI::Option* fraction =
        runCmd->add_option("--fraction", run.fraction, "Run one shard of N: every Nth case")
            ->check(CLI::PositiveNumber);
    runCmd
        ->add_option("--fraction-start", run.fractionStart,
                     "Which shard, 1..N: the cases at index K-1 modulo N in sorted id order")
        ->needs(fraction)
        ->check(CLI::PositiveNumber);
    runCmd->add_option("--jobs", run.jobs, "Backends that render at the same time")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    runCmd->add_flag("--ctest-measurements", run.ctestMeasurements,
                     "Print <DartMeasurementFile> tags with the images of each failure (CDash)");
    runCmd->add_flag(outsideFlag, run.allowTexturesOutsideCases, outsideHelp);
    run.cacheDir = defaultCacheFolder(std::getenv("XDG_CACHE_HOME"), std::getenv("HOME"));
    CLI::Option* cacheOption =
        runCmd->add_option("--cache", run.cacheDir, "The reference cache's folder")
            ->capture_default_str();
    bool noCache = false;
    runCmd
        ->add_flag("--no-cache", noCache, "Compute the reference's work anew, and store none of it")
        ->excludes(cacheOption);

    std::vector<std::string> compareDirs;
    std::string compareOut;
    CLI::App* compareCmd = app.add_subcommand(
        "compare", "Regressions, fixes and changes from run A to run B (exit 1 on a regression)");
    compareCmd->add_option("RUN_DIRS", compareDirs, "RUN_DIR_A RUN_DIR_B: two run folders")
        ->required()
        ->expected(2);
    compareCmd->add_option("--out", compareOut, "The folder for index.html and compare.json")
        ->required();

    std::vector<std::string> shardDirs;
    std::string mergeOut;
    CLI::App* mergeCmd =
        app.add_subcommand("merge", "Join the run folders of shards (--fraction) into one run");
    mergeCmd->add_option("SHARD_DIRS", shardDirs, "The shards' run folders")->required();
    mergeCmd->add_option("--out", mergeOut, "The folder of the merged run")->required();

    ExplainOptions explain;
    CLI::App* explainCmd = app.add_subcommand(
        "explain", "How the value at one pixel comes about, stage by stage, and the driver's");
    explainCmd->add_option("--case", explain.caseArg, "The case file, or its id")->required();
    explainCmd->add_option("--backend", explain.backend, "The backend: gl-llvmpipe, ...")
        ->required();
    explainCmd
        ->add_option("--pixel", explain.pixel, "X,Y as the report shows it (row 0 at the top)")
        ->required();
    explainCmd->add_option("--path", explain.path, "The backend's path (default: its first)");
    explainCmd->add_option("--cases", casesDir, "The folder of cases")->capture_default_str();
    std::string probeBackends = "all", probeOut = "shadecheck-probe";
    double probeTimeout = 60.0;
    CLI::App* probeCmd = app.add_subcommand(
        "probe", "Measure each driver's filtering, snapping, depth and lighting in float");
    probeCmd->add_option("--backends", probeBackends, "Backends, comma-separated, or 'all'")
        ->capture_default_str();
    probeCmd->add_option("--out", probeOut, "The folder for probe.json and probe.html")
        ->capture_default_str();
    probeCmd->add_option("--timeout", probeTimeout, "Seconds a backend may take for one probe")
        ->capture_default_str()
        ->check(timeoutSeconds());

    BenchOptions bench;
    bench.casesDir = casesDir;
    std::string benchBackends = "all";
    CLI::App* benchCmd = app.add_subcommand(
        "bench", "Run time against error: CSV files and bench.html (docs/bench.md)");
    benchCmd->add_flag("--quick", bench.quick,
                       "Few sizes and segment counts, one repetition (under a minute)");
    benchCmd->add_option("--out", bench.outDir, "The folder for the CSV files and bench.html")
        ->capture_default_str();
    benchCmd
        ->add_option("--backends", benchBackends,
                     "Drivers, comma-separated, or 'all' (the reference is always measured)")
        ->capture_default_str();
    benchCmd->add_option("--cases", bench.casesDir, "The catalogue of study e")
        ->capture_default_str();
    benchCmd->add_option("--repetitions", bench.repetitions, "Timed renders per measurement")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);

    StressOptions stress;
    stress.textureSource = casesDir;
    std::string stressBackends = "all";
    CLI::App* stressCmd = app.add_subcommand(
        "stress", "Seeded random and extreme scenes through the reference and the drivers");
    stressCmd->add_option("--seed", stress.seed, "The seed: the same seed, the same scenes")
        ->capture_default_str();
    stressCmd->add_option("--count", stress.count, "How many scenes")
        ->capture_default_str()
        ->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
    stressCmd
        ->add_option("--backends", stressBackends,
                     "Drivers, comma-separated, or 'all' (the reference always runs)")
        ->capture_default_str();
    stressCmd
        ->add_option("--out", stress.outDir,
                     "The run's folder; the scenes go to the folder beside it, OUT.cases")
        ->capture_default_str();
    stressCmd->add_option("--jobs", stress.jobs, "Backends that render at the same time")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    stressCmd
        ->add_option("--timeout", stress.timeoutSeconds, "Seconds a backend may take for one scene")
        ->capture_default_str()
        ->check(timeoutSeconds());

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // CLI11 exits 0 for --help and --version, 106/109/... for errors: bad usage is 2.
        int code = app.exit(e, std::cout, err);
        return code == 0 ? 0 : 2;
    }

    if (*list) return listCases(casesDir, allowTexturesOutside, err);
    if (*render)
        return renderCase(casePath, backendName, renderPath, imagePath, allowTexturesOutside, err);
    if (*compareCmd) {
        blockStopSignalsHereafter();
        return compareRuns(compareDirs[0], compareDirs[1], compareOut, std::cout, err);
    }
    if (*mergeCmd) {
        blockStopSignalsHereafter();
        return mergeRuns(shardDirs, mergeOut, std::cout, err);
    }
    if (*explainCmd) {
        explain.casesDir = casesDir;
        return explainPixel(explain, std::cout, err);
    }
    if (*probeCmd) {
        Result<std::vector<std::string>> names = backendList(probeBackends, knownBackendNames());
        if (!names) {
            err << formatError(names.error()) << "\n";
            return 2;
        }
        return probeCommand(*names, probeOut, probeTimeout, std::cout, err);
    }
    if (*benchCmd) {
        Result<std::vector<std::string>> names = backendList(benchBackends, knownBackendNames());
        if (!names) {
            err << formatError(names.error()) << "\n";
            return 2;
        }
        // The reference is measured in every study anyway; the analytic truth is the truth.
        for (const std::string& n : *names)
            if (n != "reference" && n != "analytic") bench.drivers.push_back(n);
        return benchCommand(bench, std::cout, err);
    }
    if (*stressCmd) {
        Result<std::vector<std::string>> names = backendList(stressBackends, knownBackendNames());
        if (!names) {
            err << formatError(names.error()) << "\n";
            return 2;
        }
        stress.backends = *names;
        blockStopSignalsHereafter();
        return stressCommand(stress, std::cout, err);
    }
    Result<std::vector<std::string>> names = backendList(backends, knownBackendNames());
    if (!names) {
        err << formatError(names.error()) << "\n";
        return 2;
    }
    run.backends = *names;
    if (noCache) run.cacheDir.clear();
    run.progressLine = isatty(STDOUT_FILENO) != 0;
    blockStopSignalsHereafter();
    return runCases(run, std::cout, err);
}
