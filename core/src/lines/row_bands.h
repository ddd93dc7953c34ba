// Parallel rasterisation over bands of image rows that keeps the draw order: the items are first
// binned to the bands their rows reach, in order, then each band (one task) draws its items in
// order — the result equals drawing them one after another. Internal to core/src/lines.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>

namespace sf::lines::detail {

// rowsOf(item) -> {y0, y1}: the rows the item may touch (clipped here to [0, height)).
// drawRows(item, y0, y1): draws the item's rows y0..y1 (within one band).
template <class Item, class Rows, class DrawRows>
void drawInRowBands(int height, std::span<const Item> items, Rows&& rowsOf, DrawRows&& drawRows) {
  constexpr int kBand = 32;
  if (height <= 0 || items.empty()) return;
  const int bands = (height + kBand - 1) / kBand;
  auto clipped = [&](const Item& it) {
    auto [y0, y1] = rowsOf(it);
    return std::pair<int, int>(std::max(0, y0), std::min(height - 1, y1));
  };
  std::vector<std::uint32_t> start(static_cast<std::size_t>(bands) + 1, 0);
  for (const Item& it : items) {
    const auto [y0, y1] = clipped(it);
    for (int b = y0 / kBand; y0 <= y1 && b <= y1 / kBand; ++b) ++start[static_cast<std::size_t>(b) + 1];
  }
  for (int b = 0; b < bands; ++b) start[static_cast<std::size_t>(b) + 1] += start[static_cast<std::size_t>(b)];
  std::vector<std::uint32_t> binned(start.back()), fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto [y0, y1] = clipped(items[k]);
    for (int b = y0 / kBand; y0 <= y1 && b <= y1 / kBand; ++b)
      binned[fill[static_cast<std::size_t>(b)]++] = static_cast<std::uint32_t>(k);
  }
  tbb::parallel_for(0, bands, [&](int band) {
    const int by0 = band * kBand, by1 = std::min(height, by0 + kBand) - 1;
    for (std::uint32_t k = start[static_cast<std::size_t>(band)]; k < start[static_cast<std::size_t>(band) + 1]; ++k) {
      const Item& it = items[binned[k]];
      const auto [y0, y1] = clipped(it);
      drawRows(it, std::max(by0, y0), std::min(by1, y1));
    }
  });
}

}  // namespace sf::lines::detail
