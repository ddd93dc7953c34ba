// See sf/base/frame_memory.h.
#include "sf/base/frame_memory.h"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace sf {

bool keepFrameBuffersInTheHeap(std::size_t mmapBelowBytes, std::size_t trimAboveBytes) {
#if defined(__GLIBC__)
  auto asInt = [](std::size_t n) { return static_cast<int>(n > static_cast<std::size_t>(INT_MAX) ? INT_MAX : n); };
  // A fixed M_MMAP_THRESHOLD also turns off glibc's own adjustment of it (and of the trim threshold).
  return mallopt(M_MMAP_THRESHOLD, asInt(mmapBelowBytes)) == 1 && mallopt(M_TRIM_THRESHOLD, asInt(trimAboveBytes)) == 1;
#else
  (void)mmapBelowBytes;
  (void)trimAboveBytes;
  return false;
#endif
}

}  // namespace sf
