// A hand-built run that every report writer's test reads: each status once, a backend that
// could not start, a case file that could not be read, and strings that try to inject markup.
#pragma once

#include <string>

#include "run_report.h"

namespace shadecheck::testing {

inline constexpr const char* kHostileId = "<script>alert(1)</script>";
inline constexpr const char* kHostileReason = "&\"'";

RunReport sampleReport();

// How many times `needle` occurs in `haystack`.
std::size_t occurrences(const std::string& haystack, const std::string& needle);

}  // namespace shadecheck::testing
