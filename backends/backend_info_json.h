// The one JSON form of BackendInfo: the worker sends it from its child process, results.json
// stores it (as "backends[]"), and compare and merge read it back. One codec, so that a field
// cannot travel one way and not the other (issue 11, finding 4).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "backend_info.h"
#include "result.h"

namespace shadecheck {

// {name, api, driver, renderer, version,
//  precision {subpixel_bits, subtexel_bits, filtered_value_bits, color_bits,
//             relative_error (null if not finite), provoking_vertex ("last" or "first")},
//  precision_reason (every number with its reason, one text: precisionReason),
//  precision_reasons {subpixel_bits, subtexel_bits, filtered_value_bits, color_bits,
//             relative_error, provoking_vertex}: the reason of each,
//  paths[]}, in this key order.
nlohmann::ordered_json backendInfoToJson(const BackendInfo& info);

// Reads what backendInfoToJson wrote. Only "name" is required: a key an older writer did not
// write keeps BackendInfo's default. A wrong type or an unknown provoking vertex is an error.
Result<BackendInfo> backendInfoFromJson(const nlohmann::ordered_json& j);

}  // namespace shadecheck
