// Reading and writing a run's folder: results.json, junit.xml and index.html, for the
// subcommands that work on finished runs (compare, merge).
#pragma once

#include <string>

#include "result.h"
#include "run_report.h"

namespace shadecheck {

// A case id or backend name as a file or folder name below the run folder: every character
// but [A-Za-z0-9._-] (a space, a quote, a slash in a device name) becomes '_'.
std::string safeName(const std::string& s);

// DIR/results.json, parsed; an error names the file.
Result<RunReport> readRunFolder(const std::string& dir);

// DIR/results.json, DIR/junit.xml and DIR/index.html, each written whole (the folder is
// created). The images are the caller's.
Result<void> writeRunFiles(const std::string& dir, const RunReport& report);

}  // namespace shadecheck
