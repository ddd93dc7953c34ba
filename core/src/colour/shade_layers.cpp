#include "sf/colour/shade_layers.h"

#include <cmath>
#include <limits>

#include <tbb/parallel_for.h>

#include "sf/colour/lighting.h"

namespace sf::colour {

SceneShading::SceneShading(const scene::Scene& s) {
  const scene::Mesh& m = s.mesh;
  faceNormal_.resize(m.triangleCount());
  // As gl/GpuScene's flat vertices: the normalised cross product, the first vertex's normal when
  // the face is degenerate.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faceNormal_.size(), 16384), [&](const auto& r) {
    for (std::size_t t = r.begin(); t < r.end(); ++t) {
      const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
      const glm::vec3 n = glm::cross(b - a, c - a);
      const float len = glm::length(n);
      faceNormal_[t] = len > 0.f ? n / len : m.normals[m.indices[3 * t]];
    }
  });
  for (const auto& c : s.components) textured_ |= c.textureIndex >= 0 && c.indexCount > 0;
  textures_.reserve(s.textures.size());
  for (const auto& t : s.textures) textures_.emplace_back(t);
}

const ShadingNormals& SceneShading::autoNormals(const scene::Scene& s, float creaseAngleDeg) const {
  std::lock_guard lock(autoMutex_);
  if (autoAngle_ != creaseAngleDeg) {
    auto_ = shadingNormals(s, creaseAngleDeg);
    autoAngle_ = creaseAngleDeg;
  }
  return auto_;
}

// The Emphasis part of shade() on kept points: E from the focus model at each covered pixel's
// point, the same floats as the loop below computes (the point found the same way, the
// component from the provoking vertex, read only where the focus model asks for it).
void SceneShading::emphasisFromPoints(const scene::Scene& s, const VisibilityBuffer& vis, const ShadeSpec& spec,
                                      ShadedLayers& out) const {
  const int W = vis.width, H = vis.height;
  const scene::Mesh& m = s.mesh;
  const style::Style& st = spec.style;
  const focus::EmphasisParams ep{st.d0, st.d1, st.e0, st.e1};
  const focus::FocusFrame& ff = spec.focus;
  const bool perComponent = ff.model == focus::FocusModel::Segmentation;
  out.emphasisTimesCoverage.create(H, W, CV_32F);
  if (spec.aux) out.exactEmphasis.create(H, W, CV_32F);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  tbb::parallel_for(tbb::blocked_range<int>(0, H, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      float* eTc = out.emphasisTimesCoverage.ptr<float>(y);
      float* exact = spec.aux ? out.exactEmphasis.ptr<float>(y) : nullptr;
      const glm::vec3* pts = out.points.ptr<glm::vec3>(y);
      const std::uint32_t* tri = vis.triangle.data() + vis.at(0, y);
      const float cy = static_cast<float>(y) + spec.samplePosition.y;
      for (int x = 0; x < W; ++x) {
        if (tri[x] == 0) {
          eTc[x] = 0.f;
          if (exact) exact[x] = nan;
          continue;
        }
        const std::uint32_t comp = perComponent ? m.componentOfVertex[m.indices[3 * (tri[x] - 1) + 2]] : 0;
        const float cx = static_cast<float>(x) + spec.samplePosition.x;
        const float E = focus::emphasis(focus::focusValue(ff, pts[x], glm::vec2(cx, cy), comp), ep);
        eTc[x] = E;
        if (exact) exact[x] = E;
      }
    }
  });
}

void SceneShading::shade(const scene::Scene& s, const VisibilityBuffer& vis, const ShadeSpec& spec, ShadedLayers& out,
                         ShadeParts parts) const {
  const int W = vis.width, H = vis.height;
  const scene::Mesh& m = s.mesh;
  const style::Style& st = spec.style;
  const bool colour = hasPart(parts, ShadeParts::Colour), emphasis = hasPart(parts, ShadeParts::Emphasis);
  const bool auxColour = spec.aux && colour, auxEmphasis = spec.aux && emphasis;
  if (colour) out.sharp.create(H, W, CV_8UC4);
  if (emphasis) out.emphasisTimesCoverage.create(H, W, CV_32F);
  if (auxEmphasis) out.exactEmphasis.create(H, W, CV_32F);
  if (auxColour) {
    out.positions.create(H, W, CV_32FC3);
    out.ids.create(H, W, CV_32S);
  }
  const Lighting L = lightingFor(st, spec.camera);
  const focus::EmphasisParams ep{st.d0, st.d1, st.e0, st.e1};
  const focus::FocusFrame& ff = spec.focus;
  // The view ray through a pixel centre: affine in the pixel (a pinhole camera, glm::lookAt +
  // glm::perspective as scene::Camera builds them).
  const scene::Camera& cam = spec.camera;
  const glm::vec3 fwd = cam.viewDir();
  const glm::vec3 right = glm::normalize(glm::cross(fwd, cam.up));
  const glm::vec3 up = glm::cross(right, fwd);
  const float tanY = std::tan(glm::radians(cam.fovYDeg) * 0.5f);
  const float tanX = tanY * static_cast<float>(W) / static_cast<float>(H);
  const glm::vec3 dx = right * (tanX * 2.f / static_cast<float>(W));
  const glm::vec3 dy = -up * (tanY * 2.f / static_cast<float>(H));
  const glm::vec3 d00 = fwd - right * tanX + up * tanY;  // the ray at pixel coordinates (0, 0)
  // Flat: every face lit once from its face normal; smooth: the file's vertex normals; auto: the
  // faces of smooth components from their corner normals, the others flat.
  const bool flat = st.shading == style::Shading::Flat;
  const ShadingNormals* perCorner = st.shading == style::Shading::Auto ? &autoNormals(s, st.creaseAngleDeg) : nullptr;
  const bool hasUvs = m.uvs.size() == m.positions.size();
  // The pixel's world point: for smooth light, the aux positions and textures, and the focus models
  // measured in the world.
  const bool needPoint = (colour && (!flat || spec.aux || textured_)) ||
                         (emphasis && (ff.model == focus::FocusModel::FocalPlane || ff.model == focus::FocusModel::Point3D));
  const std::size_t ncomp = spec.componentColours.size();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const ShadedLayers::Rays rays{cam.eye, d00, dx, dy, spec.samplePosition, W, H};
  // Emphasis alone on the points a Colour shade of these rays kept: no vertex is gathered.
  if (!colour && !out.points.empty() && out.pointsRays == rays) {
    emphasisFromPoints(s, vis, spec, out);
    return;
  }
  const bool keepPoints = colour && spec.keepPoints;
  if (keepPoints) {
    out.points.create(H, W, CV_32FC3);
    out.pointsRays = rays;
  } else if (colour) {
    out.points.release();  // of another view now
  }

  tbb::parallel_for(tbb::blocked_range<int>(0, H, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      auto* rgba = colour ? out.sharp.ptr<cv::Vec4b>(y) : nullptr;
      float* eTc = emphasis ? out.emphasisTimesCoverage.ptr<float>(y) : nullptr;
      float* exact = auxEmphasis ? out.exactEmphasis.ptr<float>(y) : nullptr;
      auto* pos = auxColour ? out.positions.ptr<cv::Vec3f>(y) : nullptr;
      std::int32_t* ids = auxColour ? out.ids.ptr<std::int32_t>(y) : nullptr;
      auto* kept = keepPoints ? out.points.ptr<glm::vec3>(y) : nullptr;
      const std::uint32_t* tri = vis.triangle.data() + vis.at(0, y);
      const float cy = static_cast<float>(y) + spec.samplePosition.y;
      for (int x = 0; x < W; ++x) {
        if (tri[x] == 0) {
          if (colour) rgba[x] = cv::Vec4b(0, 0, 0, 0);
          if (emphasis) eTc[x] = 0.f;
          if (auxEmphasis) exact[x] = nan;
          if (auxColour) {
            pos[x] = cv::Vec3f(0, 0, 0);
            ids[x] = 0;
          }
          if (kept) kept[x] = glm::vec3(0.f);
          continue;
        }
        const std::size_t t = tri[x] - 1;
        const std::uint32_t i0 = m.indices[3 * t], i1 = m.indices[3 * t + 1], i2 = m.indices[3 * t + 2];
        const std::uint32_t comp = m.componentOfVertex[i2];  // the provoking vertex, as GL's flat varyings
        const glm::vec3& n = faceNormal_[t];
        const float cx = static_cast<float>(x) + spec.samplePosition.x;
        const glm::vec3 &a = m.positions[i0], &b = m.positions[i1], &c = m.positions[i2];
        // The point of the triangle's plane on the view ray through window point (px, py).
        auto pointAt = [&](float px, float py, const glm::vec3& fallback) {
          const glm::vec3 d = d00 + dx * px + dy * py;
          const float denom = glm::dot(d, n);
          return std::abs(denom) > 1e-12f ? cam.eye + d * (glm::dot(a - cam.eye, n) / denom) : fallback;
        };
        const glm::vec3 p = needPoint ? pointAt(cx, cy, c) : c;
        if (kept) kept[x] = needPoint ? p : pointAt(cx, cy, c);  // the point, whatever this shade needed
        if (colour) {
          // Barycentric weights of a point of the plane (GL's perspective-correct interpolation).
          const float area = glm::dot(glm::cross(b - a, c - a), n);
          auto weightsAt = [&](const glm::vec3& q) {
            if (!(std::abs(area) > 0.f)) return glm::vec3(1.f / 3.f);
            const float wa = glm::dot(glm::cross(b - q, c - q), n) / area, wb = glm::dot(glm::cross(c - q, a - q), n) / area;
            return glm::vec3(wa, wb, 1.f - wa - wb);
          };
          const glm::vec3 base = comp < ncomp ? spec.componentColours[comp] : glm::vec3(0.8f);
          float light;
          if (flat || (perCorner && !perCorner->smoothTriangle[t])) {
            light = lightOf(L, n, c);  // the face lit once, at its provoking vertex
          } else {
            const glm::vec3 w = weightsAt(p);
            const glm::vec3 ns = perCorner ? w.x * perCorner->corner[3 * t] + w.y * perCorner->corner[3 * t + 1] + w.z * perCorner->corner[3 * t + 2]
                                           : w.x * m.normals[i0] + w.y * m.normals[i1] + w.z * m.normals[i2];
            const float len = glm::length(ns);
            light = lightOf(L, len > 0.f ? ns / len : n, p);
          }
          glm::vec3 texel(1.f);
          const int texture = comp < s.components.size() ? s.components[comp].textureIndex : -1;
          if (texture >= 0 && static_cast<std::size_t>(texture) < textures_.size()) {
            // uv at the pixel and one pixel right and down on the same plane: the derivatives GL
            // takes across its 2x2 quads, for the level of detail.
            const TexturePyramid& tex = textures_[static_cast<std::size_t>(texture)];
            auto uvAt = [&](const glm::vec3& q) {
              if (!hasUvs) return glm::vec2(0.f);
              const glm::vec3 w = weightsAt(q);
              return w.x * m.uvs[i0] + w.y * m.uvs[i1] + w.z * m.uvs[i2];
            };
            const glm::vec2 uv = uvAt(p);
            const glm::vec2 size(static_cast<float>(tex.width()), static_cast<float>(tex.height()));
            const glm::vec2 ddx = (uvAt(pointAt(cx + 1.f, cy, p)) - uv) * size, ddy = (uvAt(pointAt(cx, cy + 1.f, p)) - uv) * size;
            const float rho = std::max(glm::length(ddx), glm::length(ddy));
            texel = tex.sample(uv, rho > 0.f ? std::log2(rho) : 0.f);
          }
          const glm::vec3 lit = glm::clamp(base * light * texel, 0.f, 1.f);
          rgba[x] = cv::Vec4b(static_cast<uchar>(lit.r * 255.f + 0.5f), static_cast<uchar>(lit.g * 255.f + 0.5f),
                              static_cast<uchar>(lit.b * 255.f + 0.5f), 255);
          if (auxColour) {
            pos[x] = cv::Vec3f(p.x, p.y, p.z);
            ids[x] = static_cast<std::int32_t>(comp) + 1;
          }
        }
        if (emphasis) {
          const float E = focus::emphasis(focus::focusValue(ff, p, glm::vec2(cx, cy), comp), ep);
          eTc[x] = E;
          if (auxEmphasis) exact[x] = E;
        }
      }
    }
  });
}

}  // namespace sf::colour
