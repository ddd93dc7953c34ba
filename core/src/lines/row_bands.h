// Parallel rasterisation over bands of image rows that keeps the draw order: the items are first
// binned to the bands their rows reach, in order, then each band (one task) draws its items in
// order — the result equals drawing them one after another. Internal to core/src/lines.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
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

// The columns of row y whose pixel centres (x + 0.5, y + 0.5) may lie within `reach` of the
// segment a-b, clipped to [0, width); x0 > x1 where none can. The capsule of that radius is convex,
// so it meets the row's centre line in one interval: the hull of what its two end disks and its
// slab give, widened by a hair against rounding — a rasteriser still tests each pixel exactly and
// only skips the ones no test would keep (most of a long diagonal segment's bounding box).
inline std::pair<int, int> capsuleColumns(glm::vec2 a, glm::vec2 b, float reach, int y, int width) {
  const float cy = static_cast<float>(y) + 0.5f;
  float lo = INFINITY, hi = -INFINITY;
  for (const glm::vec2 p : {a, b}) {
    const float dy = cy - p.y;
    if (std::abs(dy) > reach) continue;
    const float h = std::sqrt(std::max(reach * reach - dy * dy, 0.f));
    lo = std::min(lo, p.x - h);
    hi = std::max(hi, p.x + h);
  }
  const glm::vec2 d = b - a;
  const float L2 = glm::dot(d, d);
  if (L2 > 1e-12f) {
    // Along: 0 <= (c - a) . d <= L2; across: |(c - a) . n| <= reach, n the unit normal.
    const float ey = cy - a.y;
    float sl = -INFINITY, sh = INFINITY;
    if (d.x != 0.f) {
      const float k0 = -d.y * ey;  // (x - a.x) d.x + ey d.y in [0, L2]
      const float u0 = k0 / d.x, u1 = (k0 + L2) / d.x;
      sl = std::max(sl, a.x + std::min(u0, u1));
      sh = std::min(sh, a.x + std::max(u0, u1));
    } else if (ey * d.y < 0.f || ey * d.y > L2) {
      sl = INFINITY;
    }
    const float len = std::sqrt(L2);
    const glm::vec2 n(-d.y / len, d.x / len);
    if (n.x != 0.f) {
      const float w0 = (-reach - n.y * ey) / n.x, w1 = (reach - n.y * ey) / n.x;
      sl = std::max(sl, a.x + std::min(w0, w1));
      sh = std::min(sh, a.x + std::max(w0, w1));
    } else if (std::abs(n.y * ey) > reach) {
      sl = INFINITY;
    }
    if (sl <= sh) {
      lo = std::min(lo, sl);
      hi = std::max(hi, sh);
    }
  }
  if (!(lo <= hi)) return {0, -1};
  const float pad = 0.01f + 1e-5f * (std::abs(a.x) + std::abs(b.x) + reach);
  return {std::max(0, static_cast<int>(std::ceil(lo - 0.5f - pad))),
          std::min(width - 1, static_cast<int>(std::floor(hi - 0.5f + pad)))};
}

// The columns each row of a capsule is drawn over: its bounding box's, or, for a long diagonal
// capsule whose box is mostly empty, capsuleColumns row by row (its square roots pay only there:
// on FZK-Haus's long creases the priority buffer draws in 60 % of the time, on the city's short
// wide capsules it would be slower).
class CapsuleSpans {
 public:
  CapsuleSpans(glm::vec2 a, glm::vec2 b, float reach, int width)
      : a_(a), b_(b), reach_(reach), width_(width),
        perRow_(std::min(std::abs(b.x - a.x), std::abs(b.y - a.y)) > 2.f * reach),
        box_(std::max(0, static_cast<int>(std::ceil(std::min(a.x, b.x) - reach - 0.5f))),
             std::min(width - 1, static_cast<int>(std::floor(std::max(a.x, b.x) + reach - 0.5f)))) {}
  std::pair<int, int> at(int y) const { return perRow_ ? capsuleColumns(a_, b_, reach_, y, width_) : box_; }

 private:
  glm::vec2 a_, b_;
  float reach_;
  int width_;
  bool perRow_;
  std::pair<int, int> box_;
};

}  // namespace sf::lines::detail
