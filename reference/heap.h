// The process's heap: how freed memory is kept for the next render, and in what pages.
#pragma once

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

// Restarts the process (the same executable and arguments) with glibc's malloc asked to
// back its heap with transparent huge pages (the tunable glibc.malloc.hugetlb=1, which only
// the environment sets), unless the environment already says how: a 1024 x 1024 torus of
// 131072 triangles then takes 1.5 s to run instead of 2.1, with a tenth of the page faults.
// Returns where there is nothing to do or the restart failed (the process goes on as it
// is). Call first thing in main(), with main's argv.
void restartWithHugePages(char** argv);

}  // namespace shadecheck
