#include "driver_pairs_html.h"

#include <algorithm>
#include <array>

#include "markup_escape.h"
#include "number_format.h"

namespace shadecheck {
namespace {

std::string esc(std::string_view text) {
    return escapeHtml(text);
}

std::string lsb(double value) {
    return formatFixed(value, 2);
}

std::string count(std::size_t n) {
    return std::string("<td class=\"n") + (n == 0 ? " zero" : "") + "\">" + std::to_string(n) +
           "</td>";
}

// "coverage 12 (<= 255.00 LSB), color 3 (<= 1.00 LSB)": the allowed differences by cause.
std::string byCause(const std::vector<AllowedDifference>& within) {
    std::string text;
    for (const AllowedDifference& w : within)
        text += (text.empty() ? "" : ", ") +
                esc(w.cause == Cause::none ? "rounding" : causeName(w.cause)) + " " +
                std::to_string(w.pixels) + " (&le; " + lsb(w.maxLsb) + " LSB)";
    return text;
}

// Where the largest unexplained difference is, and whose band it breaks.
std::string worstAt(const DriverDifference& d) {
    if (d.worstX < 0 || d.worstY < 0) return "";
    std::string who = d.worstOutside == "both" ? "both outside"
                      : d.worstOutside == "a"  ? "a outside"
                                               : "b outside";
    return "(" + std::to_string(d.worstX) + ", " + std::to_string(d.worstY) + "), " + who;
}

void addWithin(std::vector<AllowedDifference>& sum, const std::vector<AllowedDifference>& add) {
    for (const AllowedDifference& w : add) {
        auto it = std::find_if(sum.begin(), sum.end(),
                               [&](const AllowedDifference& s) { return s.cause == w.cause; });
        if (it == sum.end()) it = sum.insert(sum.end(), AllowedDifference{w.cause, 0, 0.0});
        it->pixels += w.pixels;
        it->maxLsb = std::max(it->maxLsb, w.maxLsb);
    }
    std::sort(sum.begin(), sum.end(), [](const AllowedDifference& a, const AllowedDifference& b) {
        return a.cause < b.cause;
    });
}

}  // namespace

std::string driverPairsTable(const RunReport& report,
                             const std::function<std::string(const std::string&)>& caseLink) {
    struct Pair {
        std::string a, b;
        std::size_t cases = 0, identical = 0, outsidePixels = 0;
        std::vector<AllowedDifference> within;
        const DriverDifference* worst = nullptr;  // the largest difference outside a band
    };
    std::vector<Pair> pairs;
    for (const DriverDifference& d : report.driverDifferences) {
        auto it = std::find_if(pairs.begin(), pairs.end(),
                               [&](const Pair& p) { return p.a == d.a && p.b == d.b; });
        if (it == pairs.end()) {
            it = pairs.insert(pairs.end(), Pair{});
            it->a = d.a;
            it->b = d.b;
        }
        ++it->cases;
        it->identical += d.pixelsDiffering == 0 ? 1 : 0;
        it->outsidePixels += d.pixelsOutsideBand;
        addWithin(it->within, d.withinBands);
        if (d.pixelsOutsideBand > 0 &&
            (!it->worst || d.outsideBand.maxLsb > it->worst->outsideBand.maxLsb))
            it->worst = &d;
    }
    if (pairs.empty()) return "";
    std::string html =
        "<h3>Driver against driver</h3><p class=\"muted\">Differing pixels where both drivers "
        "are inside their bands, by the cause that lets them differ (an edge either may draw, "
        "a depth tie, a texture or lighting tolerance, or only the rounding to 8 bits), apart "
        "from those where one is outside its band: the largest difference is one of "
        "these.</p><table id=\"driver-pairs\"><thead><tr><th>a</th><th>b</th><th>cases both "
        "drew</th><th>identical</th><th>differing within both bands</th><th>differing outside "
        "a band</th><th>largest |a &minus; b| outside a band</th><th>in case</th></tr></thead>"
        "<tbody>";
    for (const Pair& p : pairs) {
        html += "<tr><td>" + esc(p.a) + "</td><td>" + esc(p.b) + "</td>" + count(p.cases) +
                count(p.identical) + "<td>" + byCause(p.within) + "</td>" + count(p.outsidePixels) +
                "<td class=\"n\">" +
                (p.worst ? lsb(p.worst->outsideBand.maxLsb) + " LSB" : std::string("&ndash;")) +
                "</td><td>" +
                (p.worst ? caseLink(p.worst->caseId) + " " + esc(worstAt(*p.worst)) : "") +
                "</td></tr>";
    }
    return html + "</tbody></table>";
}

std::string caseDriverDifferences(const RunReport& report, const std::string& caseId) {
    std::string body;
    for (const DriverDifference& d : report.driverDifferences) {
        if (d.caseId != caseId) continue;
        const DifferenceStats& o = d.outsideBand;
        body +=
            "<tr><td>" + esc(d.a) + "</td><td>" + esc(d.b) + "</td>" + count(d.pixelsDiffering) +
            "<td>" + byCause(d.withinBands) + "</td>" + count(d.pixelsOutsideBand) +
            "<td class=\"n\">" + lsb(o.maxLsb) + "</td><td class=\"n\">" + lsb(o.meanLsb) +
            "</td><td class=\"n\">" + lsb(o.p99Lsb) + "</td><td>" + esc(worstAt(d)) + "</td><td>" +
            (d.stats.image.empty()
                 ? std::string()
                 : "<a href=\"" + esc(urlPath(d.stats.image)) + "\"><img loading=\"lazy\" src=\"" +
                       esc(urlPath(d.stats.image)) + "\" alt=\"difference\"></a>") +
            "</td></tr>";
    }
    if (body.empty()) return "";
    return "<details class=\"driver-diffs\"><summary>Driver against driver</summary><table "
           "class=\"diffs\"><thead><tr><th rowspan=\"2\">a</th><th rowspan=\"2\">b</th><th "
           "rowspan=\"2\">pixels differing</th><th rowspan=\"2\">within both bands, by "
           "cause</th><th colspan=\"5\">outside a band</th><th rowspan=\"2\">|a &minus; "
           "b|</th></tr><tr><th>pixels</th><th>max LSB</th><th>mean LSB</th><th>p99 "
           "LSB</th><th>largest at</th></tr></thead><tbody>" +
           body + "</tbody></table></details>";
}

}  // namespace shadecheck
