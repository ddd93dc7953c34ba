// The per-path passes over a frame's samples (runs, the run filter, the priority buffer's
// capsules) in blocks of paths: each block is a task, the blocks in parallel only where the frame
// is large. On a small one (FZK-Haus: 136,000 samples, 8,000 paths) the passes take about a
// millisecond, and splitting them costs more than it gains once the studio's UI thread holds a
// core: a block taken by a thread that is then preempted is waited for. Internal to core/src.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>

#include <tbb/parallel_for.h>

#include "sf/lines/screen_samples.h"

namespace sf::lines::detail {

inline constexpr std::size_t kPathBlock = 1024;            // paths per block
inline constexpr std::size_t kParallelSamples = 1u << 18;  // frames with fewer run on one thread

inline std::size_t pathBlocks(const ScreenSamples& s) { return (s.pathCount() + kPathBlock - 1) / kPathBlock; }

// Calls fn(first, last) for each maximal run of consecutive flagged samples of path p (split
// where a sample is not joined to the one before it).
template <class Fn>
void forEachRunOf(const ScreenSamples& s, std::size_t p, std::span<const std::uint8_t> flagged, Fn&& fn) {
  const std::uint32_t b = s.pathSampleStart[p], e = s.pathSampleStart[p + 1];
  std::uint32_t i = b;
  while (i < e) {
    if (!flagged[i]) {
      ++i;
      continue;
    }
    std::uint32_t j = i;
    while (j + 1 < e && flagged[j + 1] && !(s.flags[j + 1] & kSampleBreakBefore)) ++j;
    fn(i, j);
    i = j + 1;
  }
}

// body(k, first, last): block k, its paths [first, last). Blocks run in any order, in parallel
// on a large frame; each must touch only what its own paths own.
template <class Body>
void forEachPathBlock(const ScreenSamples& s, Body&& body) {
  const std::size_t blocks = pathBlocks(s), paths = s.pathCount();
  auto run = [&](std::size_t k) { body(k, k * kPathBlock, std::min(paths, (k + 1) * kPathBlock)); };
  if (s.size() < kParallelSamples) {
    for (std::size_t k = 0; k < blocks; ++k) run(k);
  } else {
    tbb::parallel_for(std::size_t{0}, blocks, run);
  }
}

}  // namespace sf::lines::detail
