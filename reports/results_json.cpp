#include "results_json.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "backend_info_json.h"
#include "json_number.h"

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kSchema = 1;
constexpr Status kStatuses[] = {Status::pass,           Status::fail,    Status::skip,
                                Status::crash,          Status::timeout, Status::expectedFail,
                                Status::unexpectedPass, Status::flake};
// A row's images, by their key in "images".
constexpr std::pair<const char*, std::string CaseResult::*> kImages[] = {
    {"reference", &CaseResult::referenceImage},
    {"driver", &CaseResult::driverImage},
    {"heatmap", &CaseResult::heatmapImage},
    {"mask", &CaseResult::maskImage},
    {"analytic", &CaseResult::analyticImage},
    {"band_width", &CaseResult::bandWidthImage},
    {"zoom_reference", &CaseResult::zoomReferenceImage},
    {"zoom_driver", &CaseResult::zoomDriverImage},
    {"zoom_heatmap", &CaseResult::zoomHeatmapImage},
    {"error_exr", &CaseResult::errorExr}};
constexpr Cause kCauses[] = {Cause::none, Cause::color, Cause::coverage, Cause::depth,
                             Cause::texture};

// A float as the double its shortest decimal form names: 0.49f is written 0.49, not
// 0.4900000095367432. Not finite: null.
Json shortest(float value) {
    if (!std::isfinite(value)) return nullptr;
    char buffer[32];
    auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    double result = value;
    if (error == std::errc()) std::from_chars(buffer, end, result);
    return result;
}

Json number(double value) {
    return std::isfinite(value) ? Json(value) : Json(nullptr);
}

template <class T, std::size_t N>
Json floats(const std::array<T, N>& values) {
    Json array = Json::array();
    for (T v : values) {
        if constexpr (std::is_floating_point_v<T>) {
            array.push_back(shortest(v));
        } else {
            array.push_back(v);
        }
    }
    return array;
}

// An Error as results.json keeps it: its place (path, and line and column where known),
// its message, and the further problems found with it.
Json errorJson(const Error& e) {
    Json j = Json::object();
    if (e.location) {
        j["path"] = e.location->file;
        if (e.location->line > 0) j["line"] = e.location->line;
        if (e.location->column > 0) j["column"] = e.location->column;
    }
    j["message"] = e.message;
    if (!e.further.empty()) {
        j["further"] = Json::array();
        for (const Error& f : e.further) j["further"].push_back(errorJson(f));
    }
    return j;
}

// An int: a missing key is 0.
int readInt(const Json& j, const char* key) {
    auto it = j.find(key);
    return it == j.end() ? 0 : fitting<int>(*it, key);
}

Error errorFromJson(const Json& j) {
    Error e{j.value("message", "")};
    if (j.contains("path"))
        e.location = SourceLocation{j.at("path").get<std::string>(), readInt(j, "line"),
                                    readInt(j, "column")};
    for (const Json& f : j.value("further", Json::array())) e.further.push_back(errorFromJson(f));
    return e;
}

Json resultJson(const CaseResult& r) {
    Json j;
    j["case"] = r.caseId;
    j["backend"] = r.backend;
    j["path"] = r.path;
    j["status"] = statusName(r.status);
    j["reason"] = r.reason;
    j["pixels"] = r.judgement.pixels;
    j["pixels_outside_band"] = r.judgement.pixelsOutsideBand;
    j["max_error_lsb"] = number(r.judgement.maxErrorLsb);
    j["mean_error_lsb"] = number(r.judgement.meanErrorLsb);
    j["exact"] = r.judgement.exact;
    j["time_ms"] = number(r.timeMs);
    j["case_path"] = r.casePath;
    j["summary"] = r.summary;

    if (!r.baseline.empty()) j["baseline"] = r.baseline;
    if (!r.perturbation.empty()) j["perturbation"] = r.perturbation;

    Json images = Json::object();
    for (const auto& [key, member] : kImages)
        if (!(r.*member).empty()) images[key] = r.*member;
    if (!images.empty()) j["images"] = std::move(images);

    const WorstPixel& w = r.judgement.worst;
    if (w.x >= 0 && w.y >= 0) {
        j["worst_pixel"] = {{"x", w.x},
                            {"y", w.y},
                            {"nominal", floats(w.nominal)},
                            {"lo", floats(w.lo)},
                            {"hi", floats(w.hi)},
                            {"driver", floats(w.driver)},
                            {"error_lsb", shortest(w.errorLsb)},
                            {"cause", causeName(w.cause)}};
        if (!r.worstTrace.empty()) j["worst_pixel"]["trace"] = r.worstTrace;
    }
    return j;
}

Json regionJson(const RegionStats& r) {
    return {{"pixels", r.pixels},
            {"max_lsb", number(r.maxLsb)},
            {"mean_lsb", number(r.meanLsb)},
            {"fraction_over_1_lsb", number(r.fractionOver1Lsb)}};
}

Json statsJson(const DifferenceStats& d) {
    Json j{{"max_lsb", number(d.maxLsb)},
           {"mean_lsb", number(d.meanLsb)},
           {"p99_lsb", number(d.p99Lsb)}};
    if (!d.image.empty()) j["image"] = d.image;
    return j;
}

// A difference from the truth, with its regions where known.
Json truthJson(const DifferenceStats& d, const std::optional<CoverageSplit>& regions) {
    Json j = statsJson(d);
    if (regions)
        j["regions"] = {{"silhouette", regionJson(regions->silhouette)},
                        {"interior", regionJson(regions->interior)},
                        {"background_pixels", regions->backgroundPixels}};
    return j;
}

Json artefactsJson(const InterpolationArtefacts& a) {
    Json j{{"case", a.caseId}, {"source", a.source}};
    if (!a.notExpressible.empty()) j["not_expressible"] = a.notExpressible;
    Json images = Json::object();
    for (const auto& [key, path] :
         {std::pair{"gouraud", &a.gouraudImage}, std::pair{"phong", &a.phongImage},
          std::pair{"truth", &a.truthImage}})
        if (!path->empty()) images[key] = *path;
    j["images"] = images;
    // Only what was compared: nothing without both views, nothing from the truth without
    // one (a texture or a normal map, which the ray caster does not apply).
    if (!a.notExpressible.empty()) return j;
    j["gouraud_phong"] = statsJson(a.gouraudPhong);
    if (!a.truthImage.empty()) {
        j["gouraud_truth"] = truthJson(a.gouraudTruth, a.gouraudTruthRegions);
        j["phong_truth"] = truthJson(a.phongTruth, a.phongTruthRegions);
    }
    j["highlight_energy_lost"] = number(a.highlightEnergyLost);
    return j;
}

Json differenceJson(const DriverDifference& d) {
    Json within = Json::array();
    for (const AllowedDifference& w : d.withinBands)
        within.push_back(
            {{"cause", causeName(w.cause)}, {"pixels", w.pixels}, {"max_lsb", number(w.maxLsb)}});
    Json outside = statsJson(d.outsideBand);
    outside["pixels"] = d.pixelsOutsideBand;
    if (d.worstX >= 0 && d.worstY >= 0)
        outside["worst"] = {{"x", d.worstX}, {"y", d.worstY}, {"outside", d.worstOutside}};
    return {{"case", d.caseId},
            {"a", d.a},
            {"b", d.b},
            {"pixels_differing", d.pixelsDiffering},
            {"stats", statsJson(d.stats)},
            {"within_bands", std::move(within)},
            {"outside_band", std::move(outside)}};
}

// Reading back. nlohmann reports a missing key or a wrong type by throwing; that stays in
// here and becomes an Error.

// A count: a missing key is 0.
std::size_t readCount(const Json& j, const char* key) {
    auto it = j.find(key);
    return it == j.end() ? 0 : fitting<std::size_t>(*it, key);
}

double readNumber(const Json& j, const char* key) {
    auto it = j.find(key);
    if (it == j.end()) return 0.0;
    if (it->is_null()) return std::nan("");  // written for a number that was not finite
    return it->get<double>();
}

template <class T, std::size_t N>
void readArray(const Json& j, std::array<T, N>& out) {
    if (j.size() != N) throw std::runtime_error("expected " + std::to_string(N) + " values");
    for (std::size_t i = 0; i < N; ++i) {
        out[i] = fitting<T>(j[i], "a value");
    }
}

Cause readCause(const std::string& name) {
    for (Cause c : kCauses)
        if (name == causeName(c)) return c;
    throw std::runtime_error("unknown cause \"" + name + "\"");
}

CaseResult readResult(const Json& j) {
    CaseResult r;
    r.caseId = j.at("case").get<std::string>();
    r.backend = j.at("backend").get<std::string>();
    r.path = j.value("path", "");
    std::string status = j.at("status").get<std::string>();
    bool known = false;
    for (Status s : kStatuses) {
        if (status == statusName(s)) r.status = s, known = true;
    }
    if (!known) throw std::runtime_error("unknown status \"" + status + "\"");
    r.reason = j.value("reason", "");
    r.judgement.pixels = readCount(j, "pixels");
    r.judgement.pixelsOutsideBand = readCount(j, "pixels_outside_band");
    r.judgement.maxErrorLsb = readNumber(j, "max_error_lsb");
    r.judgement.meanErrorLsb = readNumber(j, "mean_error_lsb");
    r.judgement.exact = j.value("exact", false);
    r.timeMs = readNumber(j, "time_ms");
    r.casePath = j.value("case_path", "");
    r.summary = j.value("summary", "");
    r.baseline = j.value("baseline", "");
    r.perturbation = j.value("perturbation", "");
    if (auto images = j.find("images"); images != j.end())
        for (const auto& [key, member] : kImages) r.*member = images->value(key, "");
    if (auto w = j.find("worst_pixel"); w != j.end()) {
        r.judgement.worst.x = fitting<int>(w->at("x"), "worst_pixel.x");
        r.judgement.worst.y = fitting<int>(w->at("y"), "worst_pixel.y");
        readArray(w->at("nominal"), r.judgement.worst.nominal);
        readArray(w->at("lo"), r.judgement.worst.lo);
        readArray(w->at("hi"), r.judgement.worst.hi);
        readArray(w->at("driver"), r.judgement.worst.driver);
        r.judgement.worst.errorLsb =
            w->contains("error_lsb") ? fitting<float>(w->at("error_lsb"), "error_lsb") : 0.0f;
        r.judgement.worst.cause = readCause(w->value("cause", causeName(Cause::none)));
        r.worstTrace = w->value("trace", "");
    }
    return r;
}

RegionStats readRegion(const Json& j) {
    RegionStats r;
    r.pixels = fitting<std::size_t>(j.at("pixels"), "pixels");
    r.maxLsb = readNumber(j, "max_lsb");
    r.meanLsb = readNumber(j, "mean_lsb");
    r.fractionOver1Lsb = readNumber(j, "fraction_over_1_lsb");
    return r;
}

DifferenceStats readStats(const Json& j) {
    DifferenceStats d;
    d.maxLsb = readNumber(j, "max_lsb");
    d.meanLsb = readNumber(j, "mean_lsb");
    d.p99Lsb = readNumber(j, "p99_lsb");
    d.image = j.value("image", "");
    return d;
}

std::optional<CoverageSplit> readRegions(const Json& truth) {
    auto regions = truth.find("regions");
    if (regions == truth.end()) return std::nullopt;
    return CoverageSplit{
        readRegion(regions->at("silhouette")), readRegion(regions->at("interior")),
        fitting<std::size_t>(regions->at("background_pixels"), "background_pixels")};
}

InterpolationArtefacts readArtefacts(const Json& j) {
    InterpolationArtefacts a;
    a.caseId = j.at("case").get<std::string>();
    a.source = j.at("source").get<std::string>();
    a.notExpressible = j.value("not_expressible", "");
    if (auto images = j.find("images"); images != j.end()) {
        a.gouraudImage = images->value("gouraud", "");
        a.phongImage = images->value("phong", "");
        a.truthImage = images->value("truth", "");
    }
    a.gouraudPhong = readStats(j.value("gouraud_phong", Json::object()));
    a.gouraudTruth = readStats(j.value("gouraud_truth", Json::object()));
    a.phongTruth = readStats(j.value("phong_truth", Json::object()));
    a.gouraudTruthRegions = readRegions(j.value("gouraud_truth", Json::object()));
    a.phongTruthRegions = readRegions(j.value("phong_truth", Json::object()));
    a.highlightEnergyLost = readNumber(j, "highlight_energy_lost");
    return a;
}

DriverDifference readDifference(const Json& j) {
    DriverDifference d;
    d.caseId = j.at("case").get<std::string>();
    d.a = j.at("a").get<std::string>();
    d.b = j.at("b").get<std::string>();
    d.pixelsDiffering = readCount(j, "pixels_differing");
    d.stats = readStats(j.value("stats", Json::object()));
    for (const Json& w : j.value("within_bands", Json::array()))
        d.withinBands.push_back({readCause(w.value("cause", causeName(Cause::none))),
                                 readCount(w, "pixels"), readNumber(w, "max_lsb")});
    const Json outside = j.value("outside_band", Json::object());
    d.pixelsOutsideBand = readCount(outside, "pixels");
    d.outsideBand = readStats(outside);
    if (auto w = outside.find("worst"); w != outside.end()) {
        d.worstX = fitting<int>(w->at("x"), "worst.x");
        d.worstY = fitting<int>(w->at("y"), "worst.y");
        d.worstOutside = w->value("outside", "");
    }
    return d;
}

}  // namespace

std::string resultsJson(const RunReport& report) {
    Json doc;
    doc["schema"] = kSchema;
    doc["tool_version"] = report.toolVersion;
    doc["heatmap_scale_lsb"] = number(report.heatmapScaleLsb);
    doc["band_width_scale_lsb"] = number(report.bandWidthScaleLsb);
    doc["backends"] = Json::array();
    for (const BackendInfo& b : report.backends) doc["backends"].push_back(backendInfoToJson(b));
    doc["skipped_backends"] = Json::array();
    for (const SkippedBackend& s : report.skippedBackends) {
        doc["skipped_backends"].push_back({{"name", s.name}, {"reason", s.reason}});
    }
    doc["case_errors"] = Json::array();
    for (const CaseError& e : report.caseErrors) doc["case_errors"].push_back(errorJson(e));
    doc["results"] = Json::array();
    for (const CaseResult& r : report.results) doc["results"].push_back(resultJson(r));
    doc["artefacts"] = Json::array();
    for (const InterpolationArtefacts& a : report.artefacts)
        doc["artefacts"].push_back(artefactsJson(a));
    doc["driver_differences"] = Json::array();
    for (const DriverDifference& d : report.driverDifferences)
        doc["driver_differences"].push_back(differenceJson(d));
    // replace: a driver string that is not UTF-8 must not make dump() throw.
    return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Result<RunReport> parseResultsJson(std::string_view text) {
    Json doc = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded()) return Error{"not valid JSON"};
    try {
        if (!doc.is_object() || doc.value("schema", Json()) != kSchema) {
            return Error{"not schema " + std::to_string(kSchema)};
        }
        RunReport report;
        report.toolVersion = doc.value("tool_version", "");
        report.heatmapScaleLsb = readNumber(doc, "heatmap_scale_lsb");
        report.bandWidthScaleLsb = readNumber(doc, "band_width_scale_lsb");
        for (const Json& b : doc.at("backends")) {
            Result<BackendInfo> info = backendInfoFromJson(b);
            if (!info) return Error{"backends: " + info.error().message};
            report.backends.push_back(std::move(*info));
        }
        for (const Json& s : doc.value("skipped_backends", Json::array())) {
            report.skippedBackends.push_back(
                {s.at("name").get<std::string>(), s.value("reason", "")});
        }
        for (const Json& e : doc.value("case_errors", Json::array())) {
            report.caseErrors.push_back(errorFromJson(e));
        }
        std::size_t index = 0;
        for (const Json& r : doc.at("results")) {
            try {
                report.results.push_back(readResult(r));
            } catch (const std::exception& e) {
                return Error{"results[" + std::to_string(index) + "]: " + e.what()};
            }
            ++index;
        }
        for (const Json& a : doc.value("artefacts", Json::array()))
            report.artefacts.push_back(readArtefacts(a));
        for (const Json& d : doc.value("driver_differences", Json::array()))
            report.driverDifferences.push_back(readDifference(d));
        return report;
    } catch (const std::exception& e) {
        return Error{e.what()};
    }
}

}  // namespace shadecheck
