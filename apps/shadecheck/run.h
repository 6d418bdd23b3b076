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
    std::string filter;  // ECMAScript regex on case ids; empty: all
    bool strict = false;
    double timeoutSeconds = 60.0;  // per case and backend
    BackendFactory makeBackend = createBackend;
};

// The process exit code: 0 nothing unexpected, 1 an unexpected result, 2 bad input.
int runCases(const RunOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck
