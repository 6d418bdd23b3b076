// The files the tool writes into a folder, each written whole (atomic_file.h), the folder
// created where it is missing; and a run's folder read back (compare, merge).
#pragma once

#include <string>

#include "compare_report.h"
#include "probe_report.h"
#include "result.h"
#include "run_report.h"

namespace shadecheck {

// DIR/results.json, parsed; an error has the file as its location.
Result<RunReport> readRunFolder(const std::string& dir);

// A run: results.json, junit.xml, index.html, and probe.json where the run has probes. The
// images are the caller's.
Result<void> writeRunFiles(const std::string& dir, const RunReport& report);

// `shadecheck probe`: probe.json and probe.html.
Result<void> writeProbeFiles(const std::string& dir, const ProbeRun& run);

// `shadecheck compare`: compare.json and index.html, whose links lead to the index.html of
// the run folders runA and runB.
Result<void> writeCompareFiles(const std::string& dir, const Comparison& c, const std::string& runA,
                               const std::string& runB);

}  // namespace shadecheck
