// Cole et al. 2006, §3.3: "we step along each line at a small, fixed screen space interval".
// Paths are clipped to the near plane (in clip space) and to the viewport grown by a margin (in
// screen space, Liang–Barsky); attributes follow perspective-correctly.
#include "sf/lines/screen_samples.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "sf/base/check.h"

namespace sf::lines {

namespace {

// Calls f(dst.array, src.array) for each per-sample array of ScreenSamples: the one list of them
// for resizing, copying and appending.
template <class F>
void forEachArray(ScreenSamples& dst, const ScreenSamples& src, F&& f) {
  f(dst.pixel, src.pixel);
  f(dst.depth, src.depth);
  f(dst.world, src.world);
  f(dst.arcPx, src.arcPx);
  f(dst.along, src.along);
  f(dst.pathId, src.pathId);
  f(dst.flags, src.flags);
}

struct Walker {
  ScreenSamples& s;
  glm::mat4 mvp;
  float width, height;
  SampleOptions opt;

  void emit(const glm::vec2& px, float depth, const glm::vec3& world, double along, float arcPx, std::uint32_t id,
            std::uint8_t flags) {
    s.pixel.push_back(px);
    s.depth.push_back(depth);
    s.world.push_back(world);
    s.along.push_back(along);
    s.arcPx.push_back(arcPx);
    s.pathId.push_back(id);
    s.flags.push_back(flags);
  }
  glm::vec2 toScreen(const glm::vec4& c) const {
    return {(c.x / c.w * 0.5f + 0.5f) * width, (0.5f - c.y / c.w * 0.5f) * height};
  }

  void walkPath(std::span<const glm::vec3> pts, std::uint32_t id) {
    float arcPx = 0.f;
    bool open = false;  // the previous segment's end was emitted and continues into this one
    const float lo = -opt.marginPx, hiX = width + opt.marginPx, hiY = height + opt.marginPx;
    const float spacing = std::max(opt.spacingPx, 1e-3f);
    glm::vec4 cNext = mvp * glm::vec4(pts[0], 1.f);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const glm::vec4 c0 = cNext;
      cNext = mvp * glm::vec4(pts[i + 1], 1.f);
      const glm::vec4 c1 = cNext;
      // Near plane z >= -w.
      const float d0 = c0.z + c0.w, d1 = c1.z + c1.w;
      if (d0 < 0.f && d1 < 0.f) {
        open = false;
        continue;
      }
      float tA = 0.f, tB = 1.f;
      if (d0 < 0.f) tA = d0 / (d0 - d1);
      if (d1 < 0.f) tB = d0 / (d0 - d1);
      const glm::vec4 cA = glm::mix(c0, c1, tA), cB = glm::mix(c0, c1, tB);
      const glm::vec2 sA = toScreen(cA), sB = toScreen(cB);
      const glm::vec2 ds = sB - sA;
      const float lenPx = glm::length(ds);
      // Viewport clip in the screen parameter u.
      float u0 = 0.f, u1 = 1.f;
      auto clip = [&](float p, float q) {  // p·u <= q
        if (p == 0.f) return q >= 0.f;
        const float r = q / p;
        if (p < 0.f) u0 = std::max(u0, r);
        else u1 = std::min(u1, r);
        return true;
      };
      const bool in = clip(-ds.x, sA.x - lo) && clip(ds.x, hiX - sA.x) && clip(-ds.y, sA.y - lo) &&
                      clip(ds.y, hiY - sA.y) && u0 <= u1;
      if (!in) {
        open = false;
        arcPx += lenPx;
        continue;
      }
      auto at = [&](float u, std::uint8_t flags) {
        // Screen-linear u -> clip-linear t' between cA and cB (1/w is linear in screen space).
        const float tp = (u / cB.w) / ((1.f - u) / cA.w + u / cB.w);
        const float t = tA + (tB - tA) * tp;
        emit(sA + ds * u, cA.w + (cB.w - cA.w) * tp, glm::mix(pts[i], pts[i + 1], t), static_cast<double>(i) + t,
             arcPx + u * lenPx, id, flags);
      };
      const bool startsAtVertex = u0 == 0.f && tA == 0.f;
      if (!(open && startsAtVertex))
        at(u0, static_cast<std::uint8_t>(kSampleBreakBefore | (startsAtVertex ? kSampleCorner : 0)));
      if (lenPx > 0.f) {
        const float a0 = arcPx + u0 * lenPx, a1 = arcPx + u1 * lenPx;
        for (float k = std::floor(a0 / spacing + 1e-3f) + 1.f; k * spacing < a1 - 1e-3f * spacing; k += 1.f) at((k * spacing - arcPx) / lenPx, 0);
      }
      const bool endsAtVertex = u1 == 1.f && tB == 1.f;
      if (u1 > u0 && lenPx > 0.f) at(u1, endsAtVertex ? kSampleCorner : 0);
      open = endsAtVertex;
      arcPx += lenPx;
    }
  }
};

}  // namespace

ScreenSamples sampleScreenPaths(const LinePaths& paths, const scene::Camera& cam, int width,
                                int height, const SampleOptions& opt, std::uint32_t firstPathId) {
  SF_CHECK_GT(width, 0);
  SF_CHECK_GT(height, 0);
  SF_CHECK_GE(firstPathId, 1u);
  const glm::mat4 mvp = cam.projection(static_cast<float>(width) / static_cast<float>(height)) * cam.view();
  const std::size_t n = paths.pathCount();
  const std::size_t grain = 512;
  const std::size_t chunks = (n + grain - 1) / grain;
  std::vector<ScreenSamples> parts(chunks);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    ScreenSamples& part = parts[c];
    part.pathSampleStart.clear();
    Walker w{part, mvp, static_cast<float>(width), static_cast<float>(height), opt};
    for (std::size_t p = c * grain; p < std::min(n, (c + 1) * grain); ++p) {
      part.pathSampleStart.push_back(static_cast<std::uint32_t>(part.size()));
      w.walkPath(paths.pathPoints(p), firstPathId + static_cast<std::uint32_t>(p));
    }
  });
  // Concatenate the chunks in parallel: offsets first, then each chunk copies into its place.
  ScreenSamples out;
  out.firstPathId = firstPathId;
  std::vector<std::size_t> offset(chunks + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c) offset[c + 1] = offset[c] + parts[c].size();
  const std::size_t total = offset[chunks];
  forEachArray(out, out, [&](auto& d, const auto&) { d.resize(total); });
  out.pathSampleStart.resize(n + 1);
  out.pathSampleStart[n] = static_cast<std::uint32_t>(total);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    const ScreenSamples& p = parts[c];
    const auto at = static_cast<std::ptrdiff_t>(offset[c]);
    for (std::size_t k = 0; k < p.pathSampleStart.size(); ++k)
      out.pathSampleStart[c * grain + k] = static_cast<std::uint32_t>(offset[c]) + p.pathSampleStart[k];
    forEachArray(out, p, [&](auto& d, const auto& src) { std::copy(src.begin(), src.end(), d.begin() + at); });
  });
  return out;
}

void appendSamples(ScreenSamples& dst, const ScreenSamples& src) {
  SF_CHECK_EQ(src.firstPathId, dst.firstPathId + static_cast<std::uint32_t>(dst.pathCount()));
  const auto base = static_cast<std::uint32_t>(dst.size());
  for (std::size_t i = 1; i < src.pathSampleStart.size(); ++i) dst.pathSampleStart.push_back(base + src.pathSampleStart[i]);
  forEachArray(dst, src, [](auto& d, const auto& from) { d.insert(d.end(), from.begin(), from.end()); });
}

}  // namespace sf::lines
