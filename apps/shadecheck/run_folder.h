// The names of a run folder's images (the files the run writes are reports/report_files.h's).
#pragma once

#include <string>

namespace shadecheck {

// A case id or backend name as a file or folder name below the run folder: every character
// but [A-Za-z0-9._-] (a space, a quote, a slash in a device name) becomes '_'.
std::string safeName(const std::string& s);

}  // namespace shadecheck
