// `shadecheck probe`: the probes (probes.h) on every backend and path, each rendered into a
// float target in the backend's worker process (a crash is a row, not a dead run), measured
// (probe_measure.h), written as probe.json and probe.html.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "probe_report.h"
#include "worker.h"

namespace shadecheck {

// Runs every probe on every path of each backend, each backend in a worker of its own, up to
// `jobs` backends at once; the rows in the backends' order. A backend that cannot start is
// in `skipped` with its reason. `stop` as for BackendWorker::start.
ProbeRun runProbes(const std::vector<std::string>& backends, double timeoutSeconds,
                   const BackendFactory& makeBackend = createBackend, StopActions* stop = nullptr,
                   std::size_t jobs = 1);

// The subcommand: runs the probes, writes DIR/probe.json and DIR/probe.html (each whole or
// not at all), prints a line per backend and path. Exit 0 when every measured figure is
// covered by its band, 1 when one is not or a probe crashed, timed out or failed, 2 when
// the files cannot be written.
int probeCommand(const std::vector<std::string>& backends, const std::string& outDir,
                 double timeoutSeconds, std::ostream& out, std::ostream& err);

}  // namespace shadecheck
