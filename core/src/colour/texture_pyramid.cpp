#include "sf/colour/texture_pyramid.h"

#include "sf/base/srgb.h"

#include <algorithm>
#include <cmath>

namespace sf::colour {

namespace {
int wrap(int i, int n) {
  const int m = i % n;
  return m < 0 ? m + n : m;
}
}  // namespace

TexturePyramid::TexturePyramid(const scene::Texture& t) {
  if (t.width < 1 || t.height < 1 || t.rgba.size() < static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) * 4)
    return;
  levels_.push_back({t.width, t.height, t.rgba});
  // Each level halves (floor, at least 1) and samples the one above bilinearly at its texel
  // centres — a 2x2 box for even sizes — in linear light, as Mesa's mipmap generation blits.
  while (levels_.back().w > 1 || levels_.back().h > 1) {
    const Level& src = levels_.back();
    Level dst;
    dst.w = std::max(1, src.w / 2);
    dst.h = std::max(1, src.h / 2);
    dst.rgba.resize(static_cast<std::size_t>(dst.w) * static_cast<std::size_t>(dst.h) * 4);
    const float sx = static_cast<float>(src.w) / static_cast<float>(dst.w), sy = static_cast<float>(src.h) / static_cast<float>(dst.h);
    for (int y = 0; y < dst.h; ++y)
      for (int x = 0; x < dst.w; ++x) {
        const float fx = (static_cast<float>(x) + 0.5f) * sx - 0.5f, fy = (static_cast<float>(y) + 0.5f) * sy - 0.5f;
        const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
        const float ax = fx - static_cast<float>(x0), ay = fy - static_cast<float>(y0);
        float acc[4] = {0, 0, 0, 0};
        for (int j = 0; j < 2; ++j)
          for (int i = 0; i < 2; ++i) {
            const int xi = std::clamp(x0 + i, 0, src.w - 1), yj = std::clamp(y0 + j, 0, src.h - 1);
            const float w = (i ? ax : 1.f - ax) * (j ? ay : 1.f - ay);
            const std::uint8_t* p = src.rgba.data() + (static_cast<std::size_t>(yj) * static_cast<std::size_t>(src.w) + static_cast<std::size_t>(xi)) * 4;
            for (int c = 0; c < 3; ++c) acc[c] += w * srgbToLinear(p[c]);
            acc[3] += w * (static_cast<float>(p[3]) / 255.f);
          }
        std::uint8_t* o = dst.rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(dst.w) + static_cast<std::size_t>(x)) * 4;
        for (int c = 0; c < 3; ++c) o[c] = linearToSrgb(acc[c]);
        o[3] = static_cast<std::uint8_t>(std::lround(std::clamp(acc[3], 0.f, 1.f) * 255.f));
      }
    levels_.push_back(std::move(dst));
  }
}

glm::vec3 TexturePyramid::bilinear(const Level& L, glm::vec2 uv) const {
  const float fx = uv.x * static_cast<float>(L.w) - 0.5f, fy = uv.y * static_cast<float>(L.h) - 0.5f;
  const float flx = std::floor(fx), fly = std::floor(fy);
  const float ax = fx - flx, ay = fy - fly;
  // Texel indices of uv far outside [0, 1] stay representable: reduce the coordinate first.
  const int x0 = wrap(static_cast<int>(std::fmod(flx, static_cast<float>(L.w))), L.w);
  const int y0 = wrap(static_cast<int>(std::fmod(fly, static_cast<float>(L.h))), L.h);
  const int x1 = wrap(x0 + 1, L.w), y1 = wrap(y0 + 1, L.h);
  auto texel = [&](int x, int y) {
    const std::uint8_t* p = L.rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(L.w) + static_cast<std::size_t>(x)) * 4;
    return glm::vec3(srgbToLinear(p[0]), srgbToLinear(p[1]), srgbToLinear(p[2]));
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x1, y0), ax), glm::mix(texel(x0, y1), texel(x1, y1), ax), ay);
}

glm::vec3 TexturePyramid::sample(glm::vec2 uv, float lod) const {
  if (levels_.empty() || !std::isfinite(uv.x) || !std::isfinite(uv.y)) return glm::vec3(1.f);
  const float maxLod = static_cast<float>(levels_.size() - 1);
  lod = std::isfinite(lod) ? std::clamp(lod, 0.f, maxLod) : 0.f;
  const int l0 = static_cast<int>(lod);
  const float f = lod - static_cast<float>(l0);
  const glm::vec3 a = bilinear(levels_[static_cast<std::size_t>(l0)], uv);
  if (f <= 0.f || l0 + 1 >= static_cast<int>(levels_.size())) return a;
  return glm::mix(a, bilinear(levels_[static_cast<std::size_t>(l0) + 1], uv), f);
}

}  // namespace sf::colour
