// Frame-sized buffers kept in the heap: an interactive application allocates and frees buffers of
// a frame's size (megabytes) many times a second. By default glibc serves such a block with a
// fresh mmap and returns it on free (up to a threshold it adjusts), and trims a heap's free top
// back to the kernel: every frame then pays page faults and unmapping again. In the studio, during
// a FZK-Haus drag, that was a third of the UI thread's CPU (perf, docs/studio.md).
#pragma once

#include <cstddef>

namespace sf {

// From now on blocks below `mmapBelowBytes` come from the heap and a heap keeps up to
// `trimAboveBytes` of free memory for reuse. False where the allocator has no such settings
// (not glibc) or refused them.
bool keepFrameBuffersInTheHeap(std::size_t mmapBelowBytes = std::size_t{64} << 20,
                               std::size_t trimAboveBytes = std::size_t{256} << 20);

}  // namespace sf
