#include "stress.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "case_loader.h"
#include "case_parser.h"
#include "results_json.h"
#include "run.h"
#include "staged_folder.h"
#include "stop_signals.h"
#include "stress_summary.h"
#include "stress_toml.h"
#include "terminal_text.h"

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

// What marks a folder as a stress run's scenes (StagedFolder replaces only such a folder).
constexpr const char* kMarker = "stress.txt";

// The catalogue's PNG files, by their path below it, sorted (so the scenes' choice among them
// is the same on every machine with the same catalogue).
std::vector<fs::path> catalogueTextures(const std::string& dir) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (dir.empty() || !fs::is_directory(dir, ec)) return files;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().extension() == ".png" && it->is_regular_file(ec))
            files.push_back(fs::relative(it->path(), dir, ec));
    std::sort(files.begin(), files.end());
    return files;
}

// textures/<its path below the catalogue, '/' as '_'>.
std::string copiedName(const fs::path& relative) {
    std::string name = relative.generic_string();
    std::replace(name.begin(), name.end(), '/', '_');
    return "textures/" + name;
}

Result<void> writeText(const fs::path& file, const std::string& text) {
    std::ofstream f(file, std::ios::binary);
    f << text;
    f.close();
    if (!f) return Error{"cannot write " + file.string()};
    return {};
}

// The scenes and the textures they use, written into the staged cases folder.
Result<void> writeScenes(const std::string& dir, const StressOptions& o,
                         const std::vector<fs::path>& textures,
                         const std::vector<StressScene>& scenes) {
    std::error_code ec;
    if (!textures.empty()) fs::create_directories(fs::path(dir) / "textures", ec);
    for (const fs::path& t : textures) {
        fs::copy_file(fs::path(o.textureSource) / t, fs::path(dir) / copiedName(t), ec);
        if (ec) return Error{"cannot copy " + t.string() + ": " + ec.message()};
    }
    for (const StressScene& s : scenes)
        if (Result<void> w = writeText(fs::path(dir) / (s.id + ".toml"), caseToml(s.c)); !w)
            return w;
    std::ostringstream marker;
    marker << "shadecheck stress --seed " << o.seed << " --count " << o.count
           << ": these scenes; run one again with\n  shadecheck run --cases <this folder> "
              "--filter '^ID$' --backends BACKEND\n";
    return writeText(fs::path(dir) / kMarker, marker.str());
}

Result<std::string> readFile(const fs::path& file) {
    std::ifstream f(file, std::ios::binary);
    if (!f) return Error{"cannot read " + file.string()};
    std::ostringstream text;
    text << f.rdbuf();
    return text.str();
}

}  // namespace

std::string stressCasesFolder(const std::string& outDir) {
    std::string dir = outDir;
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    return dir + ".cases";
}

int stressCommand(const StressOptions& o, std::ostream& out, std::ostream& err) {
    if (o.count == 0) {
        err << "--count must be at least 1\n";
        return 2;
    }
    const std::string casesDir = stressCasesFolder(o.outDir);
    const std::vector<fs::path> textures = catalogueTextures(o.textureSource);
    std::vector<std::string> textureNames;
    for (const fs::path& t : textures) textureNames.push_back(copiedName(t));
    std::vector<StressScene> scenes;
    for (std::size_t i = 0; i < o.count; ++i)
        scenes.push_back(stressScene(o.seed, i, textureNames));

    // The scenes' folder, whole or untouched as a run's is (and never a folder of anything
    // but a stress run's scenes).
    {
        StopActions stop;
        Result<std::unique_ptr<StagedFolder>> folder =
            StagedFolder::create(casesDir, kMarker, stop);
        if (!folder) {
            err << formatError(folder.error()) << "\n";
            return 2;
        }
        Result<void> written = (*folder)->write(
            [&](const std::string& dir) { return writeScenes(dir, o, textures, scenes); });
        if (written) written = (*folder)->commit();
        if (!written) {
            err << formatError(written.error()) << "\n";
            return 1;
        }
    }
    // Every scene as the run will read it: one the parser rejects is the generator's bug.
    for (const StressScene& s : scenes) {
        const std::string file = (fs::path(casesDir) / (s.id + ".toml")).string();
        if (Result<Case> c = loadCase(file, s.id, {casesDir, false}); !c) {
            err << formatError(c.error()) << "\nstress: the generator wrote a scene the parser "
                << "rejects (a bug of the generator): " << terminalSafe(file) << "\n";
            return 2;
        }
    }
    out << "stress: " << scenes.size() << " scenes of seed " << o.seed << " in "
        << terminalSafe(casesDir) << "\n";

    RunOptions run;
    run.casesDir = casesDir;
    run.outDir = o.outDir;
    run.backends = {"reference"};
    for (const std::string& b : o.backends)
        if (b != "reference") run.backends.push_back(b);
    run.jobs = o.jobs;
    run.timeoutSeconds = o.timeoutSeconds;
    run.makeBackend = o.makeBackend;
    run.probes = false;  // the drivers' probes do not change with the scenes
    const int code = runCases(run, out, err);
    if (code == 2) {
        err << "stress: the run did not complete\n";
        return 1;
    }
    Result<std::string> text = readFile(fs::path(o.outDir) / "results.json");
    Result<RunReport> report = text ? parseResultsJson(*text) : Result<RunReport>(text.error());
    if (!report) {
        err << formatError(report.error()) << "\n";
        return 1;
    }
    const StressSummary summary = summarizeStress(*report, scenes);
    printStressSummary(summary, scenes.size(), out);
    out << "scenes: " << terminalSafe(casesDir) << " (one again: shadecheck run --cases "
        << terminalSafe(casesDir) << " --filter '^ID$' --backends BACKEND)\n";
    if (!summary.nonFinite.empty()) {
        err << "stress: the reference is not finite in " << summary.nonFinite.size()
            << " rows (a bug of the reference)\n";
        return 1;
    }
    return 0;
}

}  // namespace shadecheck
