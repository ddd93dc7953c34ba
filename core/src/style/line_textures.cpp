// Procedural stroke textures: tileable value noise (wrapping along the stroke) shaped into ink,
// pencil, chalk, charcoal and dashes.
#include "sf/style/line_textures.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sf::style {

namespace {

std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}
float rand01(std::uint32_t a, std::uint32_t b, std::uint32_t seed) {
  return static_cast<float>(hash(a * 73856093U ^ hash(b * 19349663U ^ seed * 83492791U)) & 0xffffffU) /
         static_cast<float>(0xffffff);
}
float smooth(float t) { return t * t * (3.f - 2.f * t); }

// Value noise on a lattice of `cellsU` cells along u (wrapping) and `cellsV` across; u, v in [0, 1).
float noise(float u, float v, int cellsU, int cellsV, std::uint32_t seed) {
  const float x = u * static_cast<float>(cellsU), y = v * static_cast<float>(cellsV);
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float fx = smooth(x - static_cast<float>(x0)), fy = smooth(y - static_cast<float>(y0));
  auto at = [&](int i, int j) {
    const auto ii = static_cast<std::uint32_t>(((i % cellsU) + cellsU) % cellsU);
    return rand01(ii, static_cast<std::uint32_t>(j + 1024), seed);
  };
  const float a = at(x0, y0), b = at(x0 + 1, y0), c = at(x0, y0 + 1), d = at(x0 + 1, y0 + 1);
  return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy;
}
// Two octaves.
float fbm(float u, float v, int cellsU, int cellsV, std::uint32_t seed) {
  return 0.65f * noise(u, v, cellsU, cellsV, seed) + 0.35f * noise(u, v, cellsU * 2, cellsV * 2, seed + 7);
}
float clamp01(float x) { return std::clamp(x, 0.f, 1.f); }

}  // namespace

const std::vector<std::string>& lineTextureNames() { return enumNames<LineTexture>(); }

cv::Mat makeLineTexture(LineTexture texture, int length, int across) {
  const auto kind = static_cast<std::size_t>(texture);
  if (kind >= lineTextureNames().size() || length < 4 || across < 2) return {};
  cv::Mat m(across, length, CV_8UC1);
  for (int y = 0; y < across; ++y) {
    const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(across);
    const float edge = std::abs(v - 0.5f) * 2.f;  // 0 on the stroke's centre line, 1 at its edges
    for (int x = 0; x < length; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(length);
      float c = 1.f;
      switch (texture) {
        case LineTexture::Solid: c = 1.f; break;
        case LineTexture::Ink: {  // nearly solid, slow variation of density, slightly ragged edge
          const float slow = noise(u, 0.5f, 3, 1, 11);
          const float rag = fbm(u, v, 24, 2, 13);
          c = 0.86f + 0.14f * slow;
          if (edge > 0.78f + 0.2f * rag) c *= 0.35f;
          break;
        }
        case LineTexture::Pencil: {  // graphite grain streaked along the stroke, lighter toward the edges
          const float grain = fbm(u, v, 96, 10, 21);
          const float streak = noise(u, v, 6, 12, 23);
          c = clamp01(0.25f + 0.95f * grain * (0.7f + 0.5f * streak)) * (1.f - 0.45f * edge * edge);
          break;
        }
        case LineTexture::Chalk: {  // broken, with gaps where the paper's tooth is not touched
          const float tooth = fbm(u, v, 72, 12, 31);
          const float erode = noise(u, 0.5f, 10, 1, 37);
          const float t = tooth - 0.22f * edge - 0.1f * erode;
          c = clamp01((t - 0.25f) * 3.5f);
          break;
        }
        case LineTexture::Charcoal: {  // dark, streaky, soft edges
          const float streak = fbm(u, v, 8, 16, 41);
          const float grain = noise(u, v, 128, 16, 43);
          c = clamp01(0.55f + 0.55f * streak - 0.25f * grain) * (1.f - 0.3f * edge);
          break;
        }
        case LineTexture::Dashed: {  // 4 dashes per tile, 65 % on, soft ends
          const float p = std::fmod(u * 4.f, 1.f);
          c = clamp01(std::min(p, 0.65f - p) * 40.f);
          break;
        }
        default: break;
      }
      m.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::lround(clamp01(c) * 255.f));
    }
  }
  return m;
}

float lineTextureMean(LineTexture texture) {
  static const std::vector<float> means = [] {
    std::vector<float> m;
    for (std::size_t k = 0; k < lineTextureNames().size(); ++k)
      m.push_back(static_cast<float>(cv::mean(makeLineTexture(static_cast<LineTexture>(k)))[0] / 255.0));
    return m;
  }();
  const auto kind = static_cast<std::size_t>(texture);
  return kind < means.size() ? means[kind] : 1.f;
}

}  // namespace sf::style
