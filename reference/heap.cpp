#include "heap.h"

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string_view>

namespace shadecheck {

void keepFreedMemory() {
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

#if !SHADECHECK_ASAN
namespace {

// Whether the process's address space is its own to spend: no limit on it or on the data
// segment, and the kernel does not count untouched memory against a commit limit (mode 2 of
// vm.overcommit_memory). Otherwise the heap's untouched extension would take from what the
// drivers may need.
bool addressSpaceIsFree() {
    for (auto resource : {RLIMIT_AS, RLIMIT_DATA}) {
        rlimit limit{};
        if (getrlimit(resource, &limit) != 0 || limit.rlim_cur != RLIM_INFINITY) return false;
    }
    std::ifstream mode("/proc/sys/vm/overcommit_memory");
    int overcommit = 0;
    return !(mode >> overcommit) || overcommit != 2;
}

}  // namespace
#endif

bool adviseHugePages(std::size_t bytes) {
#if SHADECHECK_ASAN
    // The sanitizer's allocator replaces glibc's heap.
    (void)bytes;
    return false;
#else
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables &&
        std::string_view(tunables).find("glibc.malloc.hugetlb") != std::string_view::npos)
        return false;
    if (!addressSpaceIsFree()) return false;
    // One block, below the mapping threshold, extends the heap by `bytes` without touching
    // its pages; freed, it joins the top of the heap, which is never trimmed below 1 GiB.
    void* block = std::malloc(bytes);
    if (!block) return false;
    const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
    const auto begin = (reinterpret_cast<std::uintptr_t>(block) + page - 1) / page * page;
    const auto end = (reinterpret_cast<std::uintptr_t>(block) + bytes) / page * page;
    const bool advised =
        end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0;
    std::free(block);
    return advised;
#endif
}

}  // namespace shadecheck
