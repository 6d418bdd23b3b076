// A JSON number read into a field of a narrower type (results.json and BackendInfo's codec):
// nlohmann converts with a plain cast, undefined where the value does not fit (1e300 into a
// count, 1e20 into a pixel coordinate or a bit count, 1e300 into a float).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace shadecheck {

// The value as T where it fits; otherwise throws std::runtime_error naming `what`. A float
// field reads null (written for a number that was not finite) as NaN.
template <class T>
T fitting(const nlohmann::ordered_json& v, const std::string& what) {
    if constexpr (std::is_floating_point_v<T>) {
        if (v.is_null()) return std::numeric_limits<T>::quiet_NaN();
        const double d = v.get<double>();
        if (std::abs(d) > static_cast<double>(std::numeric_limits<T>::max()))
            throw std::runtime_error(what + " is out of range");
        return static_cast<T>(d);
    } else {
        if (v.is_number_unsigned() && std::in_range<T>(v.get<std::uint64_t>()))
            return static_cast<T>(v.get<std::uint64_t>());
        if (v.is_number_integer() && !v.is_number_unsigned() &&
            std::in_range<T>(v.get<std::int64_t>()))
            return static_cast<T>(v.get<std::int64_t>());
        throw std::runtime_error(what + " must be an integer from " +
                                 std::to_string(std::numeric_limits<T>::min()) + " to " +
                                 std::to_string(std::numeric_limits<T>::max()));
    }
}

}  // namespace shadecheck
