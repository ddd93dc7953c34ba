#include "sf/lines/line_paths.h"

#include "sf/base/check.h"

namespace sf::lines {

void LinePaths::addPath(std::span<const glm::vec3> pts, std::uint8_t kind, std::uint32_t comp,
                        bool isClosed) {
  SF_CHECK_GE(pts.size(), std::size_t{2});
  float len = 0.f;
  for (std::size_t i = 1; i < pts.size(); ++i) len += glm::length(pts[i] - pts[i - 1]);
  points.insert(points.end(), pts.begin(), pts.end());
  pointStart.push_back(static_cast<std::uint32_t>(points.size()));
  kinds.push_back(kind);
  component.push_back(comp);
  length3d.push_back(len);
  closed.push_back(isClosed ? 1 : 0);
}

void appendPaths(LinePaths& dst, const LinePaths& src) {
  const auto base = static_cast<std::uint32_t>(dst.points.size());
  dst.points.insert(dst.points.end(), src.points.begin(), src.points.end());
  for (std::size_t i = 1; i < src.pointStart.size(); ++i) dst.pointStart.push_back(base + src.pointStart[i]);
  dst.kinds.insert(dst.kinds.end(), src.kinds.begin(), src.kinds.end());
  dst.component.insert(dst.component.end(), src.component.begin(), src.component.end());
  dst.length3d.insert(dst.length3d.end(), src.length3d.begin(), src.length3d.end());
  dst.closed.insert(dst.closed.end(), src.closed.begin(), src.closed.end());
}

std::size_t countPaths(const LinePaths& paths, std::uint8_t mask) {
  std::size_t n = 0;
  for (std::uint8_t k : paths.kinds) n += (k & mask) ? 1 : 0;
  return n;
}

}  // namespace sf::lines
