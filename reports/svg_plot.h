// A scatter plot of named series as inline SVG, drawn by the suite itself (bench.html has no
// script and fetches nothing): axes linear or logarithmic, ticks, a legend, and a marked
// subset of points (bench's Pareto front) joined by a dashed line.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace shadecheck {

// A map from the domain [d0, d1] to the range [r0, r1], linear or linear in log10.
struct Scale {
    double d0 = 0.0, d1 = 1.0, r0 = 0.0, r1 = 1.0;
    bool log = false;

    double operator()(double v) const;
};

// The ticks of a scale's domain: for a log scale the powers of ten inside it (with 2 and 5
// times them where there are fewer than three), else about five round numbers.
std::vector<double> ticks(const Scale& s);

using Point = std::pair<double, double>;  // x, y in data units

struct PlotSeries {
    std::string name;
    std::vector<Point> points;
    bool joined = false;  // a line through the points in their order
};

struct Plot {
    std::string title, xLabel, yLabel;
    bool logX = false, logY = false;
    std::vector<PlotSeries> series;
    std::vector<Point> marked;  // drawn as rings joined by a dashed line (in this order)
    std::string markedName;     // its legend entry
};

// The plot, 640 x 400 pixels. On a log axis a point with a coordinate <= 0 is left out (and
// counted in a note under the plot). Text is escaped.
std::string svgPlot(const Plot& plot);

}  // namespace shadecheck
