// restartWithHugePages (heap.h): the process runs again, the same executable with the same
// arguments, with glibc.malloc.hugetlb=1 added to the tunables it had; a setting already
// there is left alone. The restarted process is this test binary, running only
// Heap.RestartedProcessWritesItsTunables, which writes what it was given to a file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "heap.h"

namespace shadecheck {
namespace {

constexpr const char* kReportTo = "SHADECHECK_HEAP_TEST_REPORT";

TEST(Heap, RestartedProcessWritesItsTunables) {
    const char* path = std::getenv(kReportTo);
    if (!path) GTEST_SKIP() << "only as the process the other Heap tests restart";
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    std::ofstream(path) << (tunables ? tunables : "(none)");
}

// GLIBC_TUNABLES as the process restarted from a child with `before` saw it.
std::string tunablesAfterRestart(const char* before) {
    const std::string report =
        (std::filesystem::temp_directory_path() / ("heap-test-" + std::to_string(getpid())))
            .string();
    std::filesystem::remove(report);
    const pid_t child = fork();
    if (child == 0) {
        if (before)
            setenv("GLIBC_TUNABLES", before, 1);
        else
            unsetenv("GLIBC_TUNABLES");
        setenv(kReportTo, report.c_str(), 1);
        std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
        std::string filter = "--gtest_filter=Heap.RestartedProcessWritesItsTunables";
        char* argv[] = {self.data(), filter.data(), nullptr};
        restartWithHugePages(argv);
        // No restart: report what this process has.
        const char* now = std::getenv("GLIBC_TUNABLES");
        std::ofstream(report) << "not restarted: " << (now ? now : "(none)");
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    std::ifstream in(report);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(report);
    return text;
}

#if SHADECHECK_ASAN
constexpr bool kRestarts = false;  // the sanitizer's allocator would not read the tunable
#else
constexpr bool kRestarts = true;
#endif

TEST(Heap, RestartAddsTheHugePageTunable) {
    EXPECT_EQ(tunablesAfterRestart(nullptr),
              kRestarts ? "glibc.malloc.hugetlb=1" : "not restarted: (none)");
    EXPECT_EQ(tunablesAfterRestart("glibc.malloc.arena_max=2"),
              kRestarts ? "glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"
                        : "not restarted: glibc.malloc.arena_max=2");
}

TEST(Heap, ASettingAlreadyMadeIsLeftAlone) {
    EXPECT_EQ(tunablesAfterRestart("glibc.malloc.hugetlb=0"),
              "not restarted: glibc.malloc.hugetlb=0");
}

}  // namespace
}  // namespace shadecheck
