#include "worst_pixel_box.h"

#include "markup_escape.h"
#include "number_format.h"

namespace shadecheck {

namespace {

std::string value(double v) {
    return formatFixed(255.0 * v, 2);
}

// The trace, collapsed: a driver developer opens it when chasing the failure.
std::string traceBlock(const std::string& trace) {
    if (trace.empty()) return "";
    return "<details class=\"trace\"><summary>how this pixel comes about, stage by stage "
           "(<code>shadecheck explain</code>)</summary><pre>" +
           escapeHtml(trace) + "</pre></details>";
}

}  // namespace

std::string worstPixelBox(const WorstPixel& w, const std::string& trace) {
    if (w.x < 0 || w.y < 0) return "";
    std::string html = "<table class=\"worst\"><caption class=\"muted\">worst pixel (" +
                       std::to_string(w.x) + ", " + std::to_string(w.y) +
                       "): " + escapeHtml(causeName(w.cause)) + ", error " +
                       formatFixed(w.errorLsb, 2) +
                       " LSB; values in 8-bit units</caption><thead><tr><th></th><th>R</th>"
                       "<th>G</th><th>B</th><th>A</th></tr></thead><tbody><tr><th>nominal</th>";
    // Every cell a number, right-aligned by the style sheet (table.worst td).
    for (float v : w.nominal) html += "<td>" + value(v) + "</td>";
    html += "</tr><tr><th>band</th>";
    for (std::size_t c = 0; c < 4; ++c)
        html += "<td>" + value(w.lo[c]) + " &ndash; " + value(w.hi[c]) + "</td>";
    html += "</tr><tr><th>driver</th>";
    for (std::size_t c = 0; c < 4; ++c) {
        bool outside = !withinBand(w.driver[c], w.lo[c], w.hi[c]);  // the judge's own rule
        html += std::string(outside ? "<td class=\"out\">" : "<td>") + std::to_string(w.driver[c]) +
                "</td>";
    }
    return html + "</tr></tbody></table>" + traceBlock(trace);
}

}  // namespace shadecheck
