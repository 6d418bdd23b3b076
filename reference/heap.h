// The process's heap: how freed memory is kept for the next render, and in what pages.
#pragma once

#include <cstddef>

// Whether AddressSanitizer's allocator replaces glibc's (GCC defines the first, Clang has
// the second).
#if defined(__SANITIZE_ADDRESS__)
#define SHADECHECK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHADECHECK_ASAN 1
#endif
#endif
#ifndef SHADECHECK_ASAN
#define SHADECHECK_ASAN 0
#endif

namespace shadecheck {

// The reference allocates images, depth buffers and vertex arrays of tens of MB for each
// render, on several threads. glibc would map each from the kernel and unmap it on free
// (above its dynamic limit of 32 MB, or in a thread's arena when that empties), so every
// render paid for its pages again. With one arena, no block mapped on its own below 1 GiB
// and no trimming below 1 GiB, freed memory stays in the heap for the next render to reuse.
// Without it the microbenchmarks' nominal image of a 1024 x 1024 torus took 115 ms instead
// of 38. A process's setting, made once by main() before any thread starts.
void keepFreedMemory();

// More than the default run's peak (280 MB) and the 1024 x 1024 torus run's (290 MB), below
// keepFreedMemory's mapping threshold; only the pages a render touches are ever backed.
constexpr std::size_t kAdvisedHeapBytes = std::size_t{768} << 20;

// Asks the kernel to back the next `bytes` of the heap with transparent huge pages (madvise
// mode, the default here), unless GLIBC_TUNABLES already says how (glibc.malloc.hugetlb),
// the address space or the data segment has a limit (ulimit -v, -d), or the kernel commits
// memory strictly (vm.overcommit_memory = 2): a first block extends the heap by that much,
// untouched, and goes back to its top, where keepFreedMemory keeps it. Renders then fault
// in 2 MB at a time: `run` of a 1024 x 1024 torus of 131072 triangles takes 0.92 s instead
// of 1.36-1.43 s. Whether the advice was taken. Call after keepFreedMemory, before any
// thread starts.
bool adviseHugePages(std::size_t bytes = kAdvisedHeapBytes);

}  // namespace shadecheck
