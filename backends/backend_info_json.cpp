#include "backend_info_json.h"

#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <utility>

#include "json_number.h"

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;
using ProvokingVertex = PrecisionProfile::ProvokingVertex;

const char* provokingVertexName(ProvokingVertex v) {
    return v == ProvokingVertex::first ? "first" : "last";
}

// PrecisionProfile::Reasons, keyed by the number each explains.
constexpr std::pair<const char*, std::string PrecisionProfile::Reasons::*> kReasonKeys[] = {
    {"subpixel_bits", &PrecisionProfile::Reasons::subpixel},
    {"subtexel_bits", &PrecisionProfile::Reasons::subtexel},
    {"filtered_value_bits", &PrecisionProfile::Reasons::filteredValue},
    {"color_bits", &PrecisionProfile::Reasons::color},
    {"relative_error", &PrecisionProfile::Reasons::relativeError},
    {"provoking_vertex", &PrecisionProfile::Reasons::provokingVertex},
};

Json number(double value) {
    return std::isfinite(value) ? Json(value) : Json(nullptr);
}

// A key that is absent keeps `value` as it is; a number must fit its field.
template <class T>
void read(const Json& j, const char* key, T& value) {
    if (auto it = j.find(key); it != j.end()) {
        if constexpr (std::is_arithmetic_v<T>)
            value = fitting<T>(*it, key);
        else
            value = it->get<T>();
    }
}

}  // namespace

Json backendInfoToJson(const BackendInfo& info) {
    const PrecisionProfile& p = info.precision;
    Json j;
    j["name"] = info.name;
    j["api"] = info.api;
    j["driver"] = info.driver;
    j["renderer"] = info.renderer;
    j["version"] = info.version;
    j["precision"] = {{"subpixel_bits", p.subpixelBits},
                      {"subtexel_bits", p.subtexelBits},
                      {"filtered_value_bits", p.filteredValueBits},
                      {"color_bits", p.colorBits},
                      {"relative_error", number(p.relativeError)},
                      {"provoking_vertex", provokingVertexName(p.provokingVertex)}};
    j["precision_reason"] = precisionReason(p);
    Json reasons = Json::object();
    for (const auto& [key, field] : kReasonKeys) reasons[key] = p.reasons.*field;
    j["precision_reasons"] = reasons;
    j["paths"] = info.paths;
    return j;
}

Result<BackendInfo> backendInfoFromJson(const Json& j) {
    // nlohmann reports a wrong type by throwing; that stays in here and becomes an Error.
    try {
        if (!j.is_object() || !j.contains("name")) return Error{"a backend without a \"name\""};
        BackendInfo info;
        read(j, "name", info.name);
        read(j, "api", info.api);
        read(j, "driver", info.driver);
        read(j, "renderer", info.renderer);
        read(j, "version", info.version);
        PrecisionProfile& p = info.precision;
        if (auto precision = j.find("precision"); precision != j.end()) {
            read(*precision, "subpixel_bits", p.subpixelBits);
            read(*precision, "subtexel_bits", p.subtexelBits);
            read(*precision, "filtered_value_bits", p.filteredValueBits);
            read(*precision, "color_bits", p.colorBits);
            if (auto e = precision->find("relative_error"); e != precision->end())
                p.relativeError = e->is_null() ? std::nan("") : e->get<double>();
            if (auto v = precision->find("provoking_vertex"); v != precision->end()) {
                std::string name = v->get<std::string>();
                if (name != "first" && name != "last")
                    return Error{info.name + ": unknown provoking_vertex \"" + name +
                                 "\" (first or last)"};
                p.provokingVertex =
                    name == "first" ? ProvokingVertex::first : ProvokingVertex::last;
            }
        }
        // precision_reason is the reasons joined (precisionReason): written, not read.
        if (auto r = j.find("precision_reasons"); r != j.end() && r->is_object())
            for (const auto& [key, field] : kReasonKeys) read(*r, key, p.reasons.*field);
        read(j, "paths", info.paths);
        return info;
    } catch (const std::exception& e) {
        return Error{std::string("backend: ") + e.what()};
    }
}

}  // namespace shadecheck
