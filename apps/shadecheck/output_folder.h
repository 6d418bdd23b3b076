// An output folder apart from the folders read: `compare A B --out A` would replace A's
// index.html, and `merge t1 s2 --out t1` t1's results.json while t1's images are still
// being copied.
#pragma once

#include <string>
#include <vector>

#include "result.h"

namespace shadecheck {

// An error (at `outDir`) where the output folder is one of `inputDirs` (the same folder
// after symbolic links, `.` and `..` are resolved, or the same file) or one lies inside the
// other. Nothing is read or written; checked before anything is.
Result<void> checkOutputApart(const std::string& outDir, const std::vector<std::string>& inputDirs);

}  // namespace shadecheck
