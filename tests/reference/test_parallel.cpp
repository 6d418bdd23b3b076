#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "parallel.h"

namespace shadecheck {
namespace {

TEST(Parallel, EveryItemIsVisitedExactlyOnce) {
    for (std::size_t items : {0u, 1u, 7u, 1000u, 4097u}) {
        std::vector<std::atomic<int>> visits(items);
        parallelFor(items, 1, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) ++visits[i];
        });
        for (std::size_t i = 0; i < items; ++i) EXPECT_EQ(visits[i].load(), 1) << items << " " << i;
    }
}

TEST(Parallel, SmallJobsStayOnOneThreadLargeOnesUseEveryCore) {
    EXPECT_EQ(workerCount(10, 16), 1u);
    EXPECT_EQ(workerCount(0, 16), 1u);
    std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    EXPECT_EQ(workerCount(std::size_t{1} << 20, 16), cores);
    EXPECT_EQ(workerCount(32, 16), std::min<std::size_t>(2, cores));
}

// forEachParallel runs each task once, on at most `jobs` threads of which the caller is
// one: with one job, or one task, nothing but the caller.
TEST(Parallel, EachTaskRunsOnceOnAtMostJobsThreadsTheCallerAmongThem) {
    for (std::size_t count : {0u, 1u, 2u, 9u, 500u})
        for (std::size_t jobs : {1u, 2u, 3u, 8u}) {
            std::vector<std::atomic<int>> runs(count);
            std::mutex mutex;
            std::set<std::thread::id> threads;
            forEachParallel(count, jobs, [&](std::size_t i) {
                ++runs[i];
                std::lock_guard lock(mutex);
                threads.insert(std::this_thread::get_id());
            });
            for (std::size_t i = 0; i < count; ++i)
                EXPECT_EQ(runs[i].load(), 1) << count << " " << jobs << " " << i;
            EXPECT_LE(threads.size(), std::min(jobs, std::max<std::size_t>(count, 1)));
            if (count > 0 && (jobs == 1 || count == 1)) {
                EXPECT_EQ(threads, std::set{std::this_thread::get_id()}) << count << " " << jobs;
            }
        }
}

// The caller takes tasks too: two tasks that each wait until both have begun run on two
// threads at once, the caller and the one thread it starts.
TEST(Parallel, TheCallerWorksBesideTheThreadItStarts) {
    std::atomic<int> started{0};
    std::set<std::thread::id> threads;
    std::mutex mutex;
    forEachParallel(2, 2, [&](std::size_t) {
        {
            std::lock_guard lock(mutex);
            threads.insert(std::this_thread::get_id());
        }
        ++started;
        // Not forever: run one after the other, the first would wait for itself.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (started.load() < 2 && std::chrono::steady_clock::now() < deadline)
            std::this_thread::yield();
    });
    EXPECT_EQ(threads.size(), 2u);
    EXPECT_EQ(threads.count(std::this_thread::get_id()), 1u);
}

}  // namespace
}  // namespace shadecheck
