#include "probe_report.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "backend_info_json.h"
#include "html_page.h"
#include "markup_escape.h"
#include "number_format.h"

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;

Json number(double value) {
    return std::isfinite(value) ? Json(value) : Json(nullptr);
}

const char* provokingName(PrecisionProfile::ProvokingVertex v) {
    return v == PrecisionProfile::ProvokingVertex::first ? "first" : "last";
}

std::string cell(const std::string& text, const std::string& cls = "") {
    return "<td" + (cls.empty() ? "" : " class=\"" + cls + "\"") + ">" + text + "</td>";
}

std::string figureCells(const ProbeRow& r) {
    if (r.status != "measured")
        return "<td colspan=\"8\" class=\"" + r.status + "\">" + escapeHtml(r.status) + ": " +
               escapeHtml(r.message) + "</td>";
    const ProbeFigure& f = r.figure;
    const bool bits = f.unit == "bits";
    std::string out;
    out += cell(bits ? formatFixed(f.maxError, 0) + " bits" : formatShort(f.maxError, 4));
    out += cell(bits ? "" : formatShort(f.rmsError, 4));
    out += cell(f.onGrid < 0 ? "" : formatFixed(100.0 * f.onGrid, 1) + "%");
    out += cell(bits ? formatFixed(f.bandAllows, 0) + " bits" : formatShort(f.bandAllows, 4));
    out += cell(std::to_string(f.outsideBand) + " / " + std::to_string(f.samples));
    out += cell(f.outsideWeightsBand < 0    ? ""
                : f.outsideWeightsBand == 0 ? "0"
                                            : std::to_string(f.outsideWeightsBand) + " by up to " +
                                                  formatShort(f.beyondWeightsBand, 3));
    out += cell(f.covered ? "yes" : "no", f.covered ? "pass" : "fail");
    out += cell(escapeHtml(f.unit + (f.note.empty() ? "" : "; " + f.note)));
    return out;
}

}  // namespace

bool probesCovered(const ProbeRun& run) {
    for (const ProbeRow& r : run.rows) {
        if (r.status == "skip") continue;
        if (r.status != "measured" || !r.figure.covered) return false;
    }
    return true;
}

std::string probeJson(const ProbeRun& run) {
    Json j;
    j["schema"] = 1;
    Json backends = Json::array();
    for (const BackendInfo& b : run.backends) backends.push_back(backendInfoToJson(b));
    j["backends"] = backends;
    Json skipped = Json::array();
    for (const auto& [name, reason] : run.skipped)
        skipped.push_back({{"name", name}, {"reason", reason}});
    j["skipped_backends"] = skipped;
    j["allowances"] = {{"float_readback_slack", kFloatReadbackSlack}};
    Json rows = Json::array();
    for (const ProbeRow& r : run.rows) {
        Json row = {{"probe", r.probe},     {"kind", r.kind}, {"what", r.what},
                    {"backend", r.backend}, {"path", r.path}, {"status", r.status},
                    {"message", r.message}};
        if (r.status == "measured") {
            const ProbeFigure& f = r.figure;
            row["unit"] = f.unit;
            row["samples"] = f.samples;
            row["excluded"] = f.excluded;
            row["max_error"] = number(f.maxError);
            row["rms_error"] = number(f.rmsError);
            row["on_grid"] = f.onGrid < 0 ? Json(nullptr) : number(f.onGrid);
            row["band_allows"] = number(f.bandAllows);
            row["outside_band"] = f.outsideBand;
            row["beyond_band"] = number(f.beyondBand);
            if (f.outsideWeightsBand >= 0) {
                row["outside_weights_band"] = f.outsideWeightsBand;
                row["beyond_weights_band"] = number(f.beyondWeightsBand);
            }
            row["covered"] = f.covered;
            row["note"] = f.note;
        }
        rows.push_back(row);
    }
    j["probes"] = rows;
    return j.dump(2) + "\n";
}

std::string probeSectionHtml(const ProbeRun& run) {
    std::string h =
        "<section id=\"probes\"><h2>Measured precision beside advertised precision</h2>\n";
    h += "<p>Each probe draws one primitive operation into a float target (RGBA32F, float "
         "depth) and compares the value read back with the exact one: filters against exact "
         "bilinear or nearest filtering of the texels, depth against the plane equation, edges "
         "against their placed positions, lighting against the reference's nominal value. "
         "<em>Band allows</em> is the largest error the band of the advertised profile allows "
         "at a measured sample; <em>covered</em> means every sample lies in that band. For "
         "filters, <em>outside the weights' band</em> counts the samples that only the "
         "filtered-value term (the value at the texture format's precision) lets in. Errors "
         "in LSB (1/255) unless the unit says otherwise.</p>\n";
    for (const BackendInfo& b : run.backends) {
        h += "<h3>" + escapeHtml(b.name) + " <small>" + escapeHtml(b.renderer) + "</small></h3>\n";
        h += "<p>Advertised: subpixel " + std::to_string(b.precision.subpixelBits) +
             " bits, subtexel " + std::to_string(b.precision.subtexelBits) +
             " bits, filtered value " + std::to_string(b.precision.filteredValueBits) +
             " bits, color " + std::to_string(b.precision.colorBits) + " bits, relative error " +
             formatShort(b.precision.relativeError, 8) + ", provoking vertex " +
             provokingName(b.precision.provokingVertex) + ". <small>" +
             escapeHtml(precisionReason(b.precision)) + "</small></p>\n";
        h += "<table class=\"probes\"><tr><th>probe</th><th>path</th><th>max error</th>"
             "<th>rms</th><th>on 8-bit grid</th><th>band allows</th><th>outside band</th>"
             "<th>outside the weights' band</th><th>covered</th><th>unit, note</th></tr>\n";
        for (const ProbeRow& r : run.rows) {
            if (r.backend != b.name) continue;
            h += "<tr><td title=\"" + escapeHtml(r.what) + "\">" + escapeHtml(r.probe) + "</td>" +
                 cell(escapeHtml(r.path)) + figureCells(r) + "</tr>\n";
        }
        h += "</table>\n";
    }
    for (const auto& [name, reason] : run.skipped)
        h += "<p>" + escapeHtml(name) + " skipped: " + escapeHtml(reason) + "</p>\n";
    return h + "</section>\n";
}

std::string probePageHtml(const ProbeRun& run) {
    return htmlPage("shadecheck probes", "<h1>shadecheck probes</h1>\n" + probeSectionHtml(run));
}

}  // namespace shadecheck
