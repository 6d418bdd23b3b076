// Work split over the machine's cores: no pool, no global state; each call starts its
// threads and joins them before it returns.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace shadecheck {

// How many threads are worth starting for `items` independent items of which each thread
// should get at least `minimumPerThread`.
inline std::size_t workerCount(std::size_t items, std::size_t minimumPerThread) {
    std::size_t cores = std::max<std::size_t>(1, std::thread::hardware_concurrency());
    return std::clamp<std::size_t>(items / std::max<std::size_t>(1, minimumPerThread), 1, cores);
}

// Calls body(begin, end) on disjoint ranges covering [0, items), one range per thread.
template <class Body>
void parallelFor(std::size_t items, std::size_t minimumPerThread, const Body& body) {
    std::size_t n = workerCount(items, minimumPerThread);
    std::vector<std::thread> threads;
    for (std::size_t k = 1; k < n; ++k)
        threads.emplace_back([&, k] { body(items * k / n, items * (k + 1) / n); });
    body(0, items / n);
    for (std::thread& t : threads) t.join();
}

// Runs task(0) ... task(count - 1), each once, on at most `jobs` threads at once, this
// thread one of them (the only one when jobs is 1); returns when all are done.
template <class Task>
void forEachParallel(std::size_t count, std::size_t jobs, const Task& task) {
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < count;) task(i);
    };
    std::vector<std::thread> threads;
    for (std::size_t t = 1; t < std::min(jobs, count); ++t) threads.emplace_back(work);
    work();
    for (std::thread& t : threads) t.join();
}

}  // namespace shadecheck
