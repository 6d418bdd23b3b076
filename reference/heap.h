// The process's heap: how freed memory is kept for the next case.
#pragma once

namespace shadecheck {

// The reference allocates images, depth buffers and vertex arrays of tens of MB for each
// render. glibc would map each from the kernel and unmap it on free, so every render paid
// for its pages again: freed memory stays in the heap, for the next render to reuse (up to
// 1 GiB a block; the default's dynamic limit is 32 MB). Without it the microbenchmarks'
// nominal image of a 1024 x 1024 torus took 115 ms instead of 38. Peak memory is unchanged.
// A process's setting, made once by main() before any thread starts.
void keepFreedMemory();

}  // namespace shadecheck
