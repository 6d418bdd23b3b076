// `shadecheck run`: every case through every backend, judged by the reference's band,
// written as results.json, junit.xml, index.html and images.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "worker.h"

namespace shadecheck {

struct RunOptions {
    std::string casesDir;
    std::string outDir;
    std::vector<std::string> backends;
    std::string filter;  // an RE2 pattern searched in case ids; empty: all
    bool strict = false;
    double timeoutSeconds = 60.0;  // per case and backend
    std::string baselineFile;      // --baseline: known failures, flakes, skips; empty: none
    // --fraction N --fraction-start K: only the cases whose index among the selected ones,
    // in sorted id order, is K-1 modulo N (deqp-runner's interleaved shards).
    std::size_t fraction = 1;
    std::size_t fractionStart = 1;
    std::size_t jobs = 1;            // backends rendering at the same time
    bool ctestMeasurements = false;  // print CDash's <DartMeasurementFile> tags for failures
    bool progressLine = false;       // one updating line (a terminal), not a line per result
    bool allowTexturesOutsideCases = false;  // texture files from anywhere, not only casesDir
    // --cache DIR: the reference cache's folder (reference_cache.h); empty: no cache
    // (--no-cache, and the library's default: only the command line picks the user's).
    std::string cacheDir;
    // The drivers' probes beside the cases, in a whole run (no --filter, no --fraction);
    // `stress` turns them off: they measure the drivers, not its scenes.
    bool probes = true;
    BackendFactory makeBackend = createBackend;
};

// The process exit code: 0 nothing unexpected, 1 an unexpected result, 2 bad input.
int runCases(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck
