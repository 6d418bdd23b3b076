// keepFreedMemory and adviseHugePages (heap.h), each in a child process of its own, since
// both change the process's heap for good: a block allocated after the advice lies in a
// mapping the kernel may back with huge pages (VmFlags "hg" in /proc/self/smaps); a setting
// of glibc.malloc.hugetlb in the environment, or a limit on the address space, is left alone.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "heap.h"

namespace shadecheck {
namespace {

// The VmFlags line of the mapping of /proc/self/smaps that holds `address`; empty if none.
std::string vmFlagsAt(const void* address) {
    const auto at = reinterpret_cast<std::uintptr_t>(address);
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    bool inside = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t begin = 0, end = 0;
        char dash = 0;
        std::istringstream range(line);
        if (range >> std::hex >> begin >> dash >> end && dash == '-')
            inside = begin <= at && at < end;
        else if (inside && line.rfind("VmFlags:", 0) == 0)
            return line;
    }
    return "";
}

// The flags of the middle of a 64 MB block allocated after adviseHugePages(256 MB), with
// GLIBC_TUNABLES set to `tunables` (nullptr: unset), as a child process found them: "advised:
// FLAGS" or "not advised: FLAGS".
std::string flagsAfterAdvice(const char* tunables, bool limitAddressSpace = false) {
    int pipeEnds[2];
    if (pipe(pipeEnds) != 0) return "no pipe";
    const pid_t child = fork();
    if (child == 0) {
        close(pipeEnds[0]);
        if (tunables)
            setenv("GLIBC_TUNABLES", tunables, 1);
        else
            unsetenv("GLIBC_TUNABLES");
        if (limitAddressSpace) {
            // A limit far above what the child uses: only its presence counts.
            const rlimit limit{rlim_t{64} << 30, rlim_t{64} << 30};
            setrlimit(RLIMIT_AS, &limit);
        }
        keepFreedMemory();
        const bool advised = adviseHugePages(std::size_t{256} << 20);
        constexpr std::size_t kBytes = std::size_t{64} << 20;
        char* block = static_cast<char*>(std::malloc(kBytes));
        // Its middle: its first bytes may share a page with the heap before the advice.
        const std::string text =
            (advised ? "advised: " : "not advised: ") + vmFlagsAt(block + kBytes / 2);
        std::free(block);
        (void)!write(pipeEnds[1], text.data(), text.size());
        _exit(0);
    }
    close(pipeEnds[1]);
    std::string text;
    char buffer[256];
    for (ssize_t n; (n = read(pipeEnds[0], buffer, sizeof buffer)) > 0;)
        text.append(buffer, static_cast<std::size_t>(n));
    close(pipeEnds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    return text;
}

bool hasHugePageFlag(const std::string& text) {
    return (text + " ").find(" hg ") != std::string::npos;
}

#if SHADECHECK_ASAN
constexpr bool kAdvises = false;  // the sanitizer's allocator replaces glibc's heap
#else
constexpr bool kAdvises = true;
#endif

TEST(Heap, ABlockAllocatedAfterTheAdviceMayBeHugePages) {
    if (!std::filesystem::exists("/sys/kernel/mm/transparent_hugepage"))
        GTEST_SKIP() << "this kernel has no transparent huge pages";
    for (auto resource : {RLIMIT_AS, RLIMIT_DATA}) {
        rlimit limit{};
        if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
            GTEST_SKIP() << "this test runs under a limit on its address space or data";
    }
    int overcommit = 0;
    if (std::ifstream("/proc/sys/vm/overcommit_memory") >> overcommit; overcommit == 2)
        GTEST_SKIP() << "this kernel commits memory strictly (vm.overcommit_memory = 2)";
    for (const char* tunables : {static_cast<const char*>(nullptr), "glibc.malloc.arena_max=1"}) {
        const std::string text = flagsAfterAdvice(tunables);
        SCOPED_TRACE(tunables ? tunables : "(no tunables)");
        ASSERT_EQ(text.rfind(kAdvises ? "advised: VmFlags:" : "not advised: ", 0), 0u) << text;
        EXPECT_EQ(hasHugePageFlag(text), kAdvises) << text;
    }
}

TEST(Heap, ASettingInTheEnvironmentIsLeftAlone) {
    for (const char* tunables :
         {"glibc.malloc.hugetlb=0", "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=0"}) {
        const std::string text = flagsAfterAdvice(tunables);
        SCOPED_TRACE(tunables);
        EXPECT_EQ(text.rfind("not advised: ", 0), 0u) << text;
        EXPECT_FALSE(hasHugePageFlag(text)) << text;
    }
}

// Under a limit on the address space (ulimit -v) the heap is not extended: its untouched
// 768 MB would take from what the drivers may map.
TEST(Heap, NothingIsAdvisedUnderAnAddressSpaceLimit) {
    if (!kAdvises)
        GTEST_SKIP() << "the sanitizer advises nothing, and its shadow memory cannot be mapped "
                        "under an address-space limit";
    const std::string text = flagsAfterAdvice(nullptr, true);
    EXPECT_EQ(text.rfind("not advised: ", 0), 0u) << text;
    EXPECT_FALSE(hasHugePageFlag(text)) << text;
}

}  // namespace
}  // namespace shadecheck
