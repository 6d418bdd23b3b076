// `shadecheck merge SHARD_DIR... --out DIR`: the runs of shards (--fraction N
// --fraction-start K) joined into the one run that all their cases make together.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "result.h"
#include "run_report.h"

namespace shadecheck {

// One report from shards, in the order a single run of all their cases writes: the
// backends once each (first seen first), the rows case by case in sorted id order with the
// backends in that order, then the rows of backends that could not start, the case files
// that could not be read sorted by path. A row (case, backend, path) found in two shards is
// an error: shards cover disjoint cases.
Result<RunReport> mergeReports(const std::vector<RunReport>& shards);

// Reads each SHARD_DIR/results.json, writes the merged results.json, junit.xml and
// index.html to outDir and copies the shards' images there. Returns the exit code: 0, 1
// when the merged run has an unexpected result, 2 on bad input (an output folder that is a
// shard's or one inside the other is refused before anything is read or written).
int mergeRuns(const std::vector<std::string>& shardDirs, const std::string& outDir,
              std::ostream& out, std::ostream& err);

}  // namespace shadecheck
