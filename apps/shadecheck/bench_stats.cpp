#include "bench_stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace shadecheck {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::vector<std::size_t> paretoFront(const std::vector<TimeError>& points) {
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    // By time, then error, then index: a point is on the front when it is less wrong than
    // every point before it.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (points[a].timeMs != points[b].timeMs) return points[a].timeMs < points[b].timeMs;
        return points[a].errorLsb < points[b].errorLsb;
    });
    std::vector<std::size_t> front;
    for (std::size_t i : order)
        if (front.empty() || points[i].errorLsb < points[front.back()].errorLsb) front.push_back(i);
    return front;
}

std::optional<double> convergenceOrder(const std::vector<double>& segments,
                                       const std::vector<double>& errors) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < std::min(segments.size(), errors.size()); ++i)
        if (segments[i] > 0.0 && errors[i] > 0.0) {
            x.push_back(std::log(segments[i]));
            y.push_back(std::log(errors[i]));
        }
    if (x.size() < 2) return std::nullopt;
    const double n = static_cast<double>(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n;
    const double my = std::accumulate(y.begin(), y.end(), 0.0) / n;
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
    }
    if (sxx == 0.0) return std::nullopt;
    return sxy / sxx;
}

}  // namespace shadecheck
