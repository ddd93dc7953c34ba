#include "sf/base/allocator.h"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sf {

void tuneAllocatorForFrames() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);   // large arrays from the heap, not mmap
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);  // keep freed memory for the next frame
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);           // grow the heap in large steps
#endif
}

}  // namespace sf
