#include "svg_plot.h"

#include <algorithm>
#include <cmath>

#include "markup_escape.h"
#include "number_format.h"

namespace shadecheck {
namespace {

constexpr double kWidth = 640, kHeight = 400;
constexpr double kLeft = 70, kRight = 170, kTop = 30, kBottom = 50;  // margins

// Colors that stay apart for the usual number of backends (Okabe and Ito's palette).
const char* const kColors[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7",
                               "#56b4e9", "#d55e00", "#f0e442", "#000000"};

std::string n(double v) {
    return formatFixed(v, 1);
}

bool drawable(const Point& p, const Plot& plot) {
    return std::isfinite(p.first) && std::isfinite(p.second) && (!plot.logX || p.first > 0.0) &&
           (!plot.logY || p.second > 0.0);
}

// The domain of the drawable coordinates, widened a little (a factor on a log axis), never
// empty.
Scale axis(std::vector<double> values, bool log, double r0, double r1) {
    Scale s{0.0, 1.0, r0, r1, log};
    if (values.empty()) {
        if (log) s.d0 = 0.1;
        return s;
    }
    auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    s.d0 = *lo;
    s.d1 = *hi;
    if (log) {
        s.d0 /= 1.25;
        s.d1 *= 1.25;
    } else {
        double pad = s.d1 > s.d0 ? 0.05 * (s.d1 - s.d0) : std::max(1.0, std::abs(s.d0) * 0.1);
        s.d0 -= pad;
        s.d1 += pad;
    }
    return s;
}

std::string tickLabel(double v) {
    if (v != 0.0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-3)) {
        int e = static_cast<int>(std::floor(std::log10(std::abs(v))));
        return formatShort(v / std::pow(10.0, e), 2) + "e" + std::to_string(e);
    }
    return formatShort(v, 3);
}

}  // namespace

double Scale::operator()(double v) const {
    double t = log ? (std::log10(v) - std::log10(d0)) / (std::log10(d1) - std::log10(d0))
                   : (v - d0) / (d1 - d0);
    return r0 + t * (r1 - r0);
}

std::vector<double> ticks(const Scale& s) {
    std::vector<double> out;
    const double lo = std::min(s.d0, s.d1), hi = std::max(s.d0, s.d1);
    if (s.log) {
        for (int e = static_cast<int>(std::floor(std::log10(lo)));
             e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
            double p = std::pow(10.0, e);
            if (p >= lo && p <= hi) out.push_back(p);
        }
        if (out.size() < 3) {
            out.clear();
            for (int e = static_cast<int>(std::floor(std::log10(lo)));
                 e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
                for (double m : {1.0, 2.0, 5.0}) {
                    double v = m * std::pow(10.0, e);
                    if (v >= lo && v <= hi) out.push_back(v);
                }
        }
        return out;
    }
    // A step of 1, 2 or 5 times a power of ten giving about five ticks.
    const double raw = (hi - lo) / 5.0;
    if (!(raw > 0.0) || !std::isfinite(raw)) return {lo};
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / p < 1.5 ? p : raw / p < 3.5 ? 2 * p : raw / p < 7.5 ? 5 * p : 10 * p;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
        out.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    return out;
}

std::string svgPlot(const Plot& plot) {
    std::vector<double> xs, ys;
    std::size_t leftOut = 0;
    for (const PlotSeries& s : plot.series)
        for (const Point& p : s.points) {
            if (!drawable(p, plot)) {
                ++leftOut;
                continue;
            }
            xs.push_back(p.first);
            ys.push_back(p.second);
        }
    const Scale x = axis(xs, plot.logX, kLeft, kWidth - kRight);
    const Scale y = axis(ys, plot.logY, kHeight - kBottom, kTop);

    std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" +
                      n(kWidth) + "\" height=\"" + n(kHeight) + "\" viewBox=\"0 0 " + n(kWidth) +
                      " " + n(kHeight) + "\" role=\"img\" aria-label=\"" + escapeHtml(plot.title) +
                      "\">";
    svg += "<rect x=\"0\" y=\"0\" width=\"" + n(kWidth) + "\" height=\"" + n(kHeight) +
           "\" fill=\"#fff\"/>";
    svg += "<text x=\"" + n(kLeft) + "\" y=\"18\" font-size=\"13\" font-weight=\"bold\">" +
           escapeHtml(plot.title) + "</text>";
    // The axes, their ticks and grid lines, and their labels.
    svg += "<g font-size=\"11\" fill=\"#333\">";
    for (double t : ticks(x))
        svg += "<line x1=\"" + n(x(t)) + "\" y1=\"" + n(kTop) + "\" x2=\"" + n(x(t)) + "\" y2=\"" +
               n(kHeight - kBottom) + "\" stroke=\"#ddd\"/><text x=\"" + n(x(t)) + "\" y=\"" +
               n(kHeight - kBottom + 15) + "\" text-anchor=\"middle\">" + tickLabel(t) + "</text>";
    for (double t : ticks(y))
        svg += "<line x1=\"" + n(kLeft) + "\" y1=\"" + n(y(t)) + "\" x2=\"" + n(kWidth - kRight) +
               "\" y2=\"" + n(y(t)) + "\" stroke=\"#ddd\"/><text x=\"" + n(kLeft - 5) + "\" y=\"" +
               n(y(t) + 4) + "\" text-anchor=\"end\">" + tickLabel(t) + "</text>";
    svg += "<rect x=\"" + n(kLeft) + "\" y=\"" + n(kTop) + "\" width=\"" +
           n(kWidth - kLeft - kRight) + "\" height=\"" + n(kHeight - kTop - kBottom) +
           "\" fill=\"none\" stroke=\"#333\"/>";
    svg += "<text x=\"" + n((kLeft + kWidth - kRight) / 2) + "\" y=\"" + n(kHeight - 12) +
           "\" text-anchor=\"middle\">" + escapeHtml(plot.xLabel) + "</text>";
    svg += "<text transform=\"translate(16 " + n((kTop + kHeight - kBottom) / 2) +
           ") rotate(-90)\" text-anchor=\"middle\">" + escapeHtml(plot.yLabel) + "</text></g>";

    // The series, each in its color, with its legend entry.
    double legendY = kTop + 10;
    for (std::size_t k = 0; k < plot.series.size(); ++k) {
        const PlotSeries& s = plot.series[k];
        const std::string color = kColors[k % std::size(kColors)];
        std::string line;
        for (const Point& p : s.points) {
            if (!drawable(p, plot)) continue;
            svg += "<circle cx=\"" + n(x(p.first)) + "\" cy=\"" + n(y(p.second)) +
                   "\" r=\"3.5\" fill=\"" + color + "\"><title>" + escapeHtml(s.name) + ": " +
                   tickLabel(p.first) + ", " + tickLabel(p.second) + "</title></circle>";
            line += (line.empty() ? "" : " ") + n(x(p.first)) + "," + n(y(p.second));
        }
        if (s.joined && !line.empty())
            svg += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"" + color + "\"/>";
        svg += "<circle cx=\"" + n(kWidth - kRight + 15) + "\" cy=\"" + n(legendY) +
               "\" r=\"4\" fill=\"" + color + "\"/><text x=\"" + n(kWidth - kRight + 25) +
               "\" y=\"" + n(legendY + 4) + "\" font-size=\"11\">" + escapeHtml(s.name) + "</text>";
        legendY += 16;
    }
    if (!plot.marked.empty()) {
        std::string line;
        for (const Point& p : plot.marked) {
            if (!drawable(p, plot)) continue;
            svg += "<circle class=\"marked\" cx=\"" + n(x(p.first)) + "\" cy=\"" + n(y(p.second)) +
                   "\" r=\"7\" fill=\"none\" stroke=\"#000\"/>";
            line += (line.empty() ? "" : " ") + n(x(p.first)) + "," + n(y(p.second));
        }
        svg += "<polyline points=\"" + line +
               "\" fill=\"none\" stroke=\"#000\" stroke-dasharray=\"4 3\"/>";
        svg += "<circle cx=\"" + n(kWidth - kRight + 15) + "\" cy=\"" + n(legendY) +
               "\" r=\"6\" fill=\"none\" stroke=\"#000\"/><text x=\"" + n(kWidth - kRight + 25) +
               "\" y=\"" + n(legendY + 4) + "\" font-size=\"11\">" + escapeHtml(plot.markedName) +
               "</text>";
    }
    if (leftOut > 0)
        svg += "<text x=\"" + n(kLeft) + "\" y=\"" + n(kHeight - 1) + "\" font-size=\"10\">" +
               std::to_string(leftOut) + " point(s) at 0 left out of the logarithmic axis</text>";
    return svg + "</svg>";
}

}  // namespace shadecheck
