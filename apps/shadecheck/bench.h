// `shadecheck bench`: run time against error (docs/bench.md). Studies a-e (bench_studies.h)
// written to --out as one CSV file per study and bench.html.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace shadecheck {

struct BenchOptions {
    bool quick = false;  // few sizes, few segment counts, one repetition: under a minute
    std::string outDir = "bench";
    std::vector<std::string> drivers;  // the backends besides the reference
    std::string casesDir;              // the catalogue, for study e
    int repetitions = 3;               // timed renders per measurement; --quick: 1
    double timeoutSeconds = 600.0;     // per driver process
};

// Exit 0 when every study was measured and written, 1 when a driver failed a render it
// should have drawn (the files are still written), 2 when the folder cannot be written.
int benchCommand(const BenchOptions& options, std::ostream& out, std::ostream& err);

// The names bench.html's studies are written under: "<id>.csv" for each.
std::vector<std::string> benchStudyIds();

}  // namespace shadecheck
