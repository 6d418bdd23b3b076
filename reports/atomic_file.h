// Writing a file whole or not at all: a reader (or a crash) never sees half a report.
#pragma once

#include <string>
#include <string_view>

#include "result.h"

namespace shadecheck {

// Writes `contents` to a new temporary file in the folder of `path`, flushes it to disk and
// renames it over `path` (POSIX rename is atomic within a file system). On any error the
// temporary file is removed, `path` keeps what it held before, and nothing is created; a
// folder that does not exist is an error, not created. An error's location is `path`.
Result<void> writeFileAtomically(const std::string& path, std::string_view contents);

}  // namespace shadecheck
