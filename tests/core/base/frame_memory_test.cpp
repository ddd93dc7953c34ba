// sf/base/frame_memory.h: once set, a frame-sized block comes from the heap (no mmap of its own)
// and, freed, stays there for the next frame (the heap is not trimmed back to the kernel).
#include "sf/base/frame_memory.h"

#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

TEST(FrameMemory, AFrameSizedBlockComesFromTheHeapAndStaysThereWhenFreed) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "not glibc: keepFrameBuffersInTheHeap has nothing to set";
#else
  ASSERT_TRUE(sf::keepFrameBuffersInTheHeap());
  constexpr std::size_t kFrame = std::size_t{1280} * 720 * 4;  // a BGRA frame at 720p
  const std::size_t mappedBefore = mallinfo2().hblkhd;
  void* p = std::malloc(kFrame);
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, kFrame);
  EXPECT_EQ(mallinfo2().hblkhd, mappedBefore) << "the block was given an mmap of its own";
  std::free(p);
  EXPECT_GE(mallinfo2().fordblks, kFrame) << "the freed block went back to the kernel";
  // The next frame's block reuses it.
  const std::size_t arenaBefore = mallinfo2().arena;
  void* q = std::malloc(kFrame);
  ASSERT_NE(q, nullptr);
  EXPECT_EQ(mallinfo2().arena, arenaBefore) << "the heap grew for a block it had free";
  std::free(q);
#endif
}
