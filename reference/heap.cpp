#include "heap.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace shadecheck {

void keepFreedMemory() {
    mallopt(M_ARENA_MAX, 1);
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

void restartWithHugePages(char** argv) {
#if SHADECHECK_ASAN
    // The sanitizer's allocator replaces glibc's, which would read the tunable.
    (void)argv;
#else
    constexpr const char* kTunable = "glibc.malloc.hugetlb";
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    std::string value = tunables ? tunables : "";
    if (value.find(kTunable) != std::string::npos) return;
    value += (value.empty() ? "" : ":") + std::string(kTunable) + "=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // The restart failed: go on without, and leave the environment as it was.
    if (tunables)
        setenv("GLIBC_TUNABLES", tunables, 1);
    else
        unsetenv("GLIBC_TUNABLES");
#endif
}

}  // namespace shadecheck
