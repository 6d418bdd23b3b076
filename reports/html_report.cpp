#include "html_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "driver_pairs_html.h"
#include "error_images.h"
#include "html_page.h"
#include "markup_escape.h"
#include "negative_cases.h"
#include "number_format.h"
#include "report_layout.h"
#include "worst_pixel_box.h"

namespace shadecheck {
namespace {

constexpr Status kStatuses[] = {Status::pass,           Status::fail,    Status::skip,
                                Status::crash,          Status::timeout, Status::expectedFail,
                                Status::unexpectedPass, Status::flake};

std::string esc(std::string_view text) {
    return escapeHtml(text);
}

std::string badge(Status s) {
    return std::string("<span class=\"st st-") + statusName(s) + "\">" + statusName(s) + "</span>";
}

// Anchors: a case id made of [A-Za-z0-9._-] names its own anchor, so that links such as
// index.html#case-lighting.spot.cutoff stay stable; any other id gets its index ('~' never
// occurs in a plain name, so the two cannot collide). A row is its case's anchor, '/' and
// its backend named the same way: "case-lighting.spot.cutoff/gl-llvmpipe".
bool plainName(std::string_view name) {
    if (name.empty()) return false;
    for (char c : name) {
        bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                     c == '.' || c == '_' || c == '-';
        if (!plain) return false;
    }
    return true;
}
std::string anchor(std::string_view prefix, std::string_view name, std::size_t index) {
    return std::string(prefix) +
           (plainName(name) ? std::string(name) : "~" + std::to_string(index));
}

std::string lsb(double value) {
    return formatFixed(value, 2);
}

std::string header(const RunReport& report, std::size_t caseCount) {
    std::size_t unexpected = 0;
    for (const CaseResult& r : report.results) unexpected += isUnexpected(r.status) ? 1 : 0;
    unexpected += report.caseErrors.size();
    std::string html = "<header><h1>shadecheck run</h1><p class=\"muted\">shadecheck " +
                       esc(report.toolVersion) + " &middot; " + std::to_string(caseCount) +
                       " cases &middot; " + std::to_string(report.backends.size()) +
                       " backends started, " + std::to_string(report.skippedBackends.size()) +
                       " skipped &middot; " + std::to_string(report.results.size()) +
                       " results</p>";
    if (unexpected == 0) {
        html += "<p class=\"verdict good\">Nothing unexpected.</p>";
    } else {
        html += "<p class=\"verdict bad\">" + std::to_string(unexpected) +
                " unexpected: failures, crashes, timeouts, unexpected passes and unreadable "
                "case files.</p>";
    }
    return html +
           "<nav><a href=\"#summary\">summary</a> &middot; <a href=\"#matrix\">matrix</a> "
           "&middot; <a href=\"#backends\">backends</a> &middot; <a "
           "href=\"#reading\">how to read</a> &middot; <a href=\"#cases\">cases</a></nav>"
           "</header>\n";
}

std::string caseErrors(const RunReport& report) {
    if (report.caseErrors.empty()) return "";
    std::string html = "<section id=\"case-errors\" class=\"alert\"><h2>" +
                       std::to_string(report.caseErrors.size()) +
                       " case file(s) could not be read</h2><ul>";
    for (const CaseError& e : report.caseErrors) {
        std::istringstream lines(formatError(e));  // a line per problem
        for (std::string line; std::getline(lines, line);) html += "<li>" + esc(line) + "</li>";
    }
    return html + "</ul></section>\n";
}

// A driver's results by what they say about it: exact (every pixel the correctly rounded
// nominal value), conformant (inside the band, not exact), failing (outside it, or no image:
// fail, crash, timeout, unexpected pass), and the rest (skip, expected fail, flake).
std::string driverCounts(const RunReport& report, const std::vector<Column>& columns) {
    std::string html =
        "<h3>Per driver</h3><table id=\"driver-counts\"><thead><tr><th>backend</th><th>path</th>"
        "<th>exact</th><th>conformant</th><th>failing</th><th>other</th></tr></thead><tbody>";
    for (const Column& c : columns) {
        std::size_t exact = 0, conformant = 0, failing = 0, other = 0;
        for (const CaseResult& r : report.results) {
            if (r.backend != c.backend || r.path != c.path) continue;
            if (r.status == Status::pass) {
                ++(r.judgement.exact && r.judgement.pixels > 0 ? exact : conformant);
            } else if (isUnexpected(r.status)) {
                ++failing;
            } else {
                ++other;
            }
        }
        auto cell = [](std::size_t n) {
            return std::string("<td class=\"n") + (n == 0 ? " zero" : "") + "\">" +
                   std::to_string(n) + "</td>";
        };
        html += "<tr><th>" + esc(c.backend) + "</th><td class=\"path\">" + esc(c.path) + "</td>" +
                cell(exact) + cell(conformant) + cell(failing) + cell(other) + "</tr>";
    }
    return html + "</tbody></table>";
}

// A case's id, linked to its section.
std::string caseLink(const std::string& caseId, const std::vector<CaseRow>& rows) {
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].caseId == caseId)
            return "<a href=\"#" + esc(anchor("case-", caseId, i)) + "\">" + esc(caseId) + "</a>";
    return esc(caseId);
}

std::string summary(const RunReport& report, const std::vector<std::string>& backends) {
    std::string html = "<section id=\"summary\"><h2>Summary</h2><table><thead><tr><th>backend</th>";
    for (Status s : kStatuses) html += "<th>" + badge(s) + "</th>";
    html += "<th>total</th><th>unexpected</th></tr></thead><tbody>";
    for (const std::string& name : backends) {
        html += "<tr><th>" + esc(name) + "</th>";
        std::size_t total = 0, unexpected = 0;
        for (Status s : kStatuses) {
            std::size_t n = 0;
            for (const CaseResult& r : report.results) n += r.backend == name && r.status == s;
            total += n;
            unexpected += isUnexpected(s) ? n : 0;
            html += std::string("<td class=\"n") + (n == 0 ? " zero" : "") + "\">" +
                    std::to_string(n) + "</td>";
        }
        html += "<td class=\"n\">" + std::to_string(total) + "</td><td class=\"n" +
                (unexpected == 0 ? " zero" : "") + "\">" + std::to_string(unexpected) +
                "</td></tr>";
    }
    return html + "</tbody></table></section>\n";
}

// A row's anchor: its case's, '/' and its backend, and '/' and its path where it has one.
std::string rowAnchor(const std::string& caseAnchor, const Column& c, std::size_t index) {
    std::string a = anchor(caseAnchor + "/", c.backend, index);
    return c.path.empty() ? a : a + "/" + anchor("", c.path, index);
}

std::string matrix(const RunReport& report, const std::vector<CaseRow>& rows,
                   const std::vector<Column>& columns) {
    std::string html =
        "<section id=\"matrix\"><h2>Cases &times; backends</h2><p class=\"muted\">"
        "Status and the largest error against the nominal value, in LSB.</p>"
        "<table class=\"matrix\"><thead><tr><th>case</th>";
    for (const Column& c : columns)
        html +=
            "<th>" + esc(c.backend) + "<br><span class=\"path\">" + esc(c.path) + "</span></th>";
    html += "</tr></thead><tbody>";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        std::string caseAnchor = anchor("case-", rows[i].caseId, i);
        html += "<tr><th><a href=\"#" + esc(caseAnchor) + "\">" + esc(rows[i].caseId) + "</a></th>";
        for (std::size_t b = 0; b < columns.size(); ++b) {
            const CaseResult* r = rows[i].resultFor(columns[b]);
            if (!r) {
                html += "<td class=\"muted\">&ndash;</td>";
                continue;
            }
            html += (r->reason.empty() ? "<td>" : "<td title=\"" + esc(r->reason) + "\">") +
                    "<a href=\"#" + esc(rowAnchor(caseAnchor, columns[b], b)) + "\">" +
                    badge(r->status);
            if (!r->baseline.empty()) html += "<small class=\"known\">known</small>";
            if (r->judgement.pixels > 0)
                html += "<small>" + lsb(r->judgement.maxErrorLsb) + "</small>";
            html += "</a></td>";
        }
        html += "</tr>";
    }
    return html + "</tbody></table>" + driverCounts(report, columns) +
           driverPairsTable(report, [&](const std::string& id) { return caseLink(id, rows); }) +
           "</section>\n";
}

std::string backendsSection(const RunReport& report) {
    std::string html =
        "<section id=\"backends\"><h2>Backends</h2><table><thead><tr><th>name</th><th>api</th>"
        "<th>driver</th><th>renderer</th><th>version</th><th>subpixel bits</th><th>subtexel "
        "bits</th><th>filtered value bits</th><th>color bits</th><th>relative error</th>"
        "<th>precision profile from</th>"
        "</tr></thead><tbody>";
    for (const BackendInfo& b : report.backends) {
        const PrecisionProfile& p = b.precision;
        html += "<tr><th>" + esc(b.name) + "</th><td>" + esc(b.api) + "</td><td>" + esc(b.driver) +
                "</td><td>" + esc(b.renderer) + "</td><td>" + esc(b.version) +
                "</td><td class=\"n\">" + std::to_string(p.subpixelBits) + "</td><td class=\"n\">" +
                std::to_string(p.subtexelBits) + "</td><td class=\"n\">" +
                std::to_string(p.filteredValueBits) + "</td><td class=\"n\">" +
                std::to_string(p.colorBits) + "</td><td class=\"n\">" +
                esc(formatShort(p.relativeError, 12)) + "</td><td class=\"pre\">" +
                esc(precisionReason(p)) + "</td></tr>";
    }
    html += "</tbody></table>";
    if (!report.skippedBackends.empty()) {
        html +=
            "<h3>Skipped on this machine</h3><table><thead><tr><th>name</th><th>reason</th>"
            "</tr></thead><tbody>";
        for (const SkippedBackend& s : report.skippedBackends) {
            html +=
                "<tr><th>" + esc(s.name) + "</th><td class=\"pre\">" + esc(s.reason) + "</td></tr>";
        }
        html += "</tbody></table>";
    }
    return html + "</section>\n";
}

// The page's legends, drawn once at its top (legendDefs) and shown by every heatmap, cause
// mask and band width image and in "how to read".
MagmaLegend heatmapLegend(const RunReport& report) {
    return {"legend-heatmap", report.heatmapScaleLsb};
}
MagmaLegend bandWidthLegend(const RunReport& report) {
    return {"legend-band", report.bandWidthScaleLsb};
}
constexpr std::string_view kCauseLegend = "legend-causes";

// An SVG of no size holding the legends' symbols. Not display: none, under which Chromium
// draws no gradient that refers into it.
std::string legendDefs(const RunReport& report) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"defs\" aria-hidden=\"true\"><defs>" +
           magmaLegendSymbols({heatmapLegend(report), bandWidthLegend(report)}) +
           causeLegendSymbol(kCauseLegend) + "</defs></svg>\n";
}

std::string reading(const RunReport& report) {
    return "<section id=\"reading\"><h2>How to read the images</h2><p><b>Heatmap</b>: per "
           "pixel, the largest channel's |driver &minus; 255 &times; nominal| in LSB (8-bit "
           "units), on the same fixed scale in every case, saturating at " +
           formatShort(report.heatmapScaleLsb, 3) + " LSB:</p>" +
           magmaLegendUse(heatmapLegend(report)) +
           "<p><b>Cause mask</b>: pixels outside the band of conformant values, colored by the "
           "bound they broke:</p>" +
           causeLegendUse(kCauseLegend) +
           "<p><b>Band width</b>: per pixel, the widest channel's hi &minus; lo in LSB on "
           "a fixed scale; coverage-ambiguous pixels (either side of an edge may cover them) "
           "saturate:</p>" +
           magmaLegendUse(bandWidthLegend(report)) +
           "<p><b>Blink</b>: check the box to see the driver's image over the reference. "
           "<b>Worst region</b>: 16 &times; 16 pixels around the worst pixel (outlined), each "
           "drawn as a 12 &times; 12 block with the pixel grid. <b>Driver against driver</b>: "
           "|a &minus; b| on the heatmap's scale. <b>Interpolation artefacts</b>: each lit mesh "
           "drawn with Gouraud (smooth) and Phong shading, against each other and the analytic "
           "truth; max, mean and 99th percentile in LSB, and the highlight energy Gouraud "
           "loses (the positive part of Phong &minus; Gouraud luma, relative to Phong's). "
           "Against the truth each is also split: the <i>silhouette</i>, pixels the tessellated "
           "and the exact surface cover differently (or either may: geometry), and the "
           "<i>interior</i>, pixels both cover (shading).</p>"
           "</section>\n";
}

std::string figure(const std::string& path, const char* caption, const std::string& extra = "") {
    if (path.empty()) return "";
    std::string url = esc(urlPath(path));
    return "<figure><a href=\"" + url + "\"><img loading=\"lazy\" class=\"px\" src=\"" + url +
           "\" alt=\"" + caption + "\"></a><figcaption>" + caption + "</figcaption>" + extra +
           "</figure>";
}

// The blink toggle: the reference with the driver's image over it, shown while the
// checkbox `box` is checked (CSS :checked, no script).
std::string flip(const CaseResult& r, const std::string& box) {
    if (r.referenceImage.empty() || r.driverImage.empty()) return "";
    return "<figure class=\"flip\"><input type=\"checkbox\" id=\"" + box + "\"><label for=\"" +
           box +
           "\">blink: <span class=\"on-reference\">reference</span><span "
           "class=\"on-driver\">driver</span></label><div class=\"stack\"><img loading=\"lazy\" "
           "class=\"px "
           "flip-reference\" src=\"" +
           esc(urlPath(r.referenceImage)) +
           "\" alt=\"reference\"><img loading=\"lazy\" class=\"px flip-driver\" src=\"" +
           esc(urlPath(r.driverImage)) +
           "\" alt=\"driver\"></div><figcaption>check to see the "
           "driver over the reference</figcaption></figure>";
}

std::string zoomFigure(const std::string& path, const char* caption) {
    if (path.empty()) return "";
    return "<figure><img loading=\"lazy\" class=\"zoom\" src=\"" + esc(urlPath(path)) +
           "\" alt=\"" + caption + "\"><figcaption>" + caption + "</figcaption></figure>";
}

std::string resultRow(const CaseResult& r, const std::string& id, std::size_t rowIndex,
                      const RunReport& report) {
    std::string html = "<div class=\"result" +
                       std::string(isUnexpected(r.status) ? " unexpected" : "") + "\" id=\"" +
                       esc(id) + "\"><div class=\"head\">" + badge(r.status) + "<b>" +
                       esc(r.backend) + "</b><span class=\"path\">" + esc(r.path) + "</span>";
    if (!r.reason.empty()) html += "<span class=\"pre\">" + esc(r.reason) + "</span>";
    if (!r.baseline.empty())
        html += "<span class=\"known\">known, in the baseline: " + esc(r.baseline) + "</span>";
    if (!r.perturbation.empty())
        html += "<span class=\"pre\">reference drawn with " + esc(r.perturbation) + "</span>";
    html += "</div>";
    if (r.judgement.pixels > 0) {
        double outsidePercent = 100.0 * static_cast<double>(r.judgement.pixelsOutsideBand) /
                                static_cast<double>(r.judgement.pixels);
        // Its cells right-aligned by the style sheet (table.stats td).
        html +=
            "<table class=\"stats\"><thead><tr><th>pixels</th><th>outside band</th><th>max "
            "error</th><th>mean error</th><th>exact</th><th>time</th></tr></thead><tbody><tr><td>" +
            std::to_string(r.judgement.pixels) + "</td><td>" +
            std::to_string(r.judgement.pixelsOutsideBand) + " (" + formatShort(outsidePercent, 2) +
            "%)</td><td>" + lsb(r.judgement.maxErrorLsb) + " LSB</td><td>" +
            lsb(r.judgement.meanErrorLsb) + " LSB</td><td>" + (r.judgement.exact ? "yes" : "no") +
            "</td><td>" + formatFixed(r.timeMs, 1) + " ms</td></tr></tbody></table>";
    } else if (r.timeMs > 0.0) {
        html += "<p class=\"muted\">" + formatFixed(r.timeMs, 1) + " ms</p>";
    }
    std::string n = std::to_string(rowIndex);
    std::string images =
        figure(r.referenceImage, "reference") + figure(r.driverImage, "driver") +
        figure(r.analyticImage, "analytic truth") +
        figure(r.heatmapImage, "error heatmap", magmaLegendUse(heatmapLegend(report))) +
        figure(r.maskImage, "cause mask", causeLegendUse(kCauseLegend)) +
        figure(r.bandWidthImage, "band width", magmaLegendUse(bandWidthLegend(report))) +
        flip(r, "flip-" + n);
    if (!images.empty()) html += "<div class=\"images\">" + images + "</div>";
    std::string zoom = zoomFigure(r.zoomReferenceImage, "reference, worst region") +
                       zoomFigure(r.zoomDriverImage, "driver, worst region") +
                       zoomFigure(r.zoomHeatmapImage, "heatmap, worst region");
    std::string worst = worstPixelBox(r.judgement.worst, r.worstTrace);
    if (!zoom.empty() || !worst.empty())
        html += "<div class=\"zoomrow worst-region\">" + zoom + "<div>" + worst + "</div></div>";
    if (!r.errorExr.empty())
        html +=
            "<p class=\"muted\">Float error maps (OpenEXR; channels bandwidth, error, "
            "excess, in LSB): <a href=\"" +
            esc(urlPath(r.errorExr)) + "\">" + esc(r.errorExr) + "</a></p>";
    return html + "</div>";
}

std::string statsCells(const DifferenceStats& s) {
    return "<td class=\"n\">" + lsb(s.maxLsb) + "</td><td class=\"n\">" + lsb(s.meanLsb) +
           "</td><td class=\"n\">" + lsb(s.p99Lsb) + "</td><td>" +
           (s.image.empty()
                ? std::string()
                : "<a href=\"" + esc(urlPath(s.image)) + "\"><img loading=\"lazy\" src=\"" +
                      esc(urlPath(s.image)) + "\" alt=\"difference\"></a>") +
           "</td>";
}

// A difference from the truth, then its interior's and its silhouette's max and mean (blank
// where the regions are not known).
std::string truthCells(const DifferenceStats& s, const std::optional<CoverageSplit>& regions) {
    auto region = [](const RegionStats& r) {
        return "<td class=\"n\">" + lsb(r.maxLsb) + "</td><td class=\"n\">" + lsb(r.meanLsb) +
               "</td><td class=\"n\">" + std::to_string(r.pixels) + "</td>";
    };
    return statsCells(s) + (regions ? region(regions->interior) + region(regions->silhouette)
                                    : std::string("<td colspan=\"6\"></td>"));
}

// Gouraud against Phong against the analytic truth, per source.
std::string artefacts(const RunReport& report, const std::string& caseId) {
    std::string body;
    auto thumb = [](const std::string& path) {
        return path.empty()
                   ? std::string("<td></td>")
                   : "<td><img loading=\"lazy\" src=\"" + esc(urlPath(path)) + "\" alt=\"\"></td>";
    };
    for (const InterpolationArtefacts& a : report.artefacts) {
        if (a.caseId != caseId) continue;
        body += "<tr><th>" + esc(a.source) + "</th>";
        if (!a.notExpressible.empty()) {
            body += thumb(a.gouraudImage) + thumb(a.phongImage) +
                    "<td colspan=\"25\" class=\"muted\">not expressible: " + esc(a.notExpressible) +
                    "</td></tr>";
            continue;
        }
        // Without an analytic truth (a texture or a normal map), its columns say so.
        std::string truth = a.truthImage.empty()
                                ? "<td colspan=\"20\" class=\"muted\">no analytic truth (the ray "
                                  "caster applies no texture or normal map)</td>"
                                : truthCells(a.gouraudTruth, a.gouraudTruthRegions) +
                                      truthCells(a.phongTruth, a.phongTruthRegions);
        body += thumb(a.gouraudImage) + thumb(a.phongImage) + statsCells(a.gouraudPhong) + truth +
                "<td class=\"n\">" + formatFixed(100.0 * a.highlightEnergyLost, 2) + "%</td></tr>";
    }
    if (body.empty()) return "";
    const std::string truthHeads =
        "<th>max</th><th>mean</th><th>p99</th><th></th><th>interior max</th><th>interior "
        "mean</th><th>interior pixels</th><th>silhouette max</th><th>silhouette "
        "mean</th><th>silhouette pixels</th>";
    return "<details class=\"artefacts\" open><summary>Interpolation artefacts: Gouraud, Phong, "
           "analytic truth</summary><table class=\"diffs\"><thead><tr><th rowspan=\"2\">source</th>"
           "<th rowspan=\"2\">Gouraud</th><th rowspan=\"2\">Phong</th><th colspan=\"4\">Gouraud "
           "&minus; Phong</th><th colspan=\"10\">Gouraud &minus; truth</th><th "
           "colspan=\"10\">Phong "
           "&minus; truth</th><th rowspan=\"2\">highlight energy Gouraud loses</th></tr><tr>"
           "<th>max</th><th>mean</th><th>p99</th><th></th>" +
           truthHeads + truthHeads + "</tr></thead><tbody>" + body + "</tbody></table></details>";
}

std::string cases(const RunReport& report, const std::vector<CaseRow>& rows,
                  const std::vector<Column>& columns) {
    std::string html = "<section id=\"cases\"><h2>Cases</h2>";
    std::size_t rowIndex = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const CaseRow& row = rows[i];
        std::string caseAnchor = anchor("case-", row.caseId, i);
        html += "<section class=\"case\" id=\"" + esc(caseAnchor) + "\"><h3>" + esc(row.caseId) +
                "</h3>";
        if (!row.summary.empty()) html += "<p class=\"pre\">" + esc(row.summary) + "</p>";
        if (!row.casePath.empty())
            html += "<p class=\"muted\"><code>" + esc(row.casePath) + "</code></p>";
        for (std::size_t b = 0; b < columns.size(); ++b) {
            const CaseResult* r = row.resultFor(columns[b]);
            if (!r) continue;
            html += resultRow(*r, rowAnchor(caseAnchor, columns[b], b), rowIndex++, report);
        }
        html += caseDriverDifferences(report, row.caseId) + artefacts(report, row.caseId);
        html += "</section>\n";
    }
    return html + "</section>\n";
}

}  // namespace

std::string htmlReport(const RunReport& report) {
    std::vector<std::string> backends = backendOrder(report);
    std::vector<CaseRow> rows = caseRows(report);
    std::vector<Column> columns = columnOrder(report);
    return htmlPage("shadecheck run",
                    legendDefs(report) + header(report, rows.size()) + caseErrors(report) +
                        summary(report, backends) + matrix(report, rows, columns) +
                        negativeCasesSection(report) + backendsSection(report) +
                        (report.probes ? probeSectionHtml(*report.probes) : std::string()) +
                        reading(report) + cases(report, rows, columns));
}

}  // namespace shadecheck
