#include "heap.h"

#include <malloc.h>

namespace shadecheck {

void keepFreedMemory() {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace shadecheck
