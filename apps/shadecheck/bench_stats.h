// The arithmetic of `shadecheck bench`: the median of repeated timings, the Pareto front of
// time against error, and the order of convergence fitted to errors over segment counts.
#pragma once

#include <chrono>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace shadecheck {

// The median (the mean of the middle two for an even count); 0 for none.
double median(std::vector<double> values);

// The median time in ms (std::chrono::steady_clock) of `repetitions` calls of f after one
// untimed call, and the last call's result.
template <class F>
auto timed(int repetitions, F&& f) {
    auto value = f();
    std::vector<double> times;
    for (int k = 0; k < repetitions; ++k) {
        auto start = std::chrono::steady_clock::now();
        value = f();
        times.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    return std::pair{median(times), std::move(value)};
}

struct TimeError {
    double timeMs = 0.0;
    double errorLsb = 0.0;
};

// The points no other point dominates (one at most as slow and at most as wrong, and better
// in one of the two), as indices in order of increasing time. Of equal points the first.
std::vector<std::size_t> paretoFront(const std::vector<TimeError>& points);

// The least-squares slope of log(error) against log(segments) over the points with both
// positive: p in error ~ C segments^p (a second-order method gives p = -2). None with fewer
// than two such points or a single segment count.
std::optional<double> convergenceOrder(const std::vector<double>& segments,
                                       const std::vector<double>& errors);

}  // namespace shadecheck
