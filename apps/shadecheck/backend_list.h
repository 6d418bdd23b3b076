// --backends a,b,...: the backends a run or probe uses, in the order named.
#pragma once

#include <string>
#include <vector>

#include "result.h"

namespace shadecheck {

// `arg` split at commas: backend names from `known`, patterns with one '*' ("vk-*"), or
// "all" for every driver in `known` (not the reference nor the analytic truth, which are
// no drivers to judge). An unknown name, a pattern that matches nothing, or a backend
// named twice (also by a pattern or "all": it would give every case two rows with one
// key) is an error naming it.
Result<std::vector<std::string>> backendList(const std::string& arg,
                                             const std::vector<std::string>& known);

}  // namespace shadecheck
