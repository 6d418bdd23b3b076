#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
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

}  // namespace
}  // namespace shadecheck
