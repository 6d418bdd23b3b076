// `shadecheck explain`: how the value at one pixel comes about, stage by stage (reference/
// trace.h), with the driver's value there, rendered through the same isolated worker as
// `run`, and the judge's verdict on it.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "worker.h"

namespace shadecheck {

struct ExplainOptions {
    std::string casesDir;  // where a case id is looked up
    std::string caseArg;   // --case: a case file, or a case id ("lighting.spot_cutoff_30")
    std::string backend;   // --backend: a name knownBackendNames lists
    std::string pixel;     // --pixel X,Y: as the report shows it, row 0 at the top
    std::string path;      // --path: one of the backend's paths; empty: its first
    double timeoutSeconds = 60.0;
    BackendFactory makeBackend = createBackend;
    std::vector<std::string> backendNames = knownBackendNames();  // what --backend may name
};

// "X,Y" as two non-negative integers, or an Error saying what --pixel takes.
Result<std::pair<int, int>> parsePixel(const std::string& text);

// Prints the trace to `out`; exit code 0 when the pixel was explained (whatever the driver
// did: a crash or a skip is reported in the trace), 2 on bad usage (a bad --pixel, a pixel
// outside the image, an unknown backend or path, a case that cannot be read).
int explainPixel(const ExplainOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck
