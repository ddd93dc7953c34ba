// The CPU geometry pass's rasteriser (core/colour/triangle_raster.h): GL's rules — pixel centres,
// each pixel of a shared edge drawn once, the nearest surface kept (the first on a tie), GL's
// window depth with the polygon offset, near clipping — independent of the thread count.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "sf/colour/triangle_raster.h"
#include "sf/scene/camera.h"
#include "sf/scene/primitives.h"

using namespace sf;

namespace {

// Triangles given directly in window coordinates: an orthographic projection of pixel space
// (x right, y down, z in [0, 1] maps to window depth z).
glm::mat4 pixelSpace(int W, int H) {
  // clip.x = 2x/W - 1, clip.y = 1 - 2y/H, clip.z = 2z - 1, w = 1.
  glm::mat4 m(1.f);
  m[0][0] = 2.f / static_cast<float>(W);
  m[1][1] = -2.f / static_cast<float>(H);
  m[2][2] = 2.f;
  m[3] = glm::vec4(-1.f, 1.f, -1.f, 1.f);
  return m;
}

scene::Mesh meshOf(const std::vector<glm::vec3>& corners) {
  scene::Mesh m;
  m.positions = corners;
  m.normals.assign(corners.size(), glm::vec3(0, 0, 1));
  m.componentOfVertex.assign(corners.size(), 0);
  for (std::uint32_t i = 0; i < corners.size(); ++i) m.indices.push_back(i);
  return m;
}

std::size_t count(const colour::VisibilityBuffer& v, std::uint32_t id) {
  std::size_t n = 0;
  for (std::uint32_t t : v.triangle) n += t == id;
  return n;
}

}  // namespace

TEST(TriangleRaster, SharedEdgesLeaveNoGapAndNoPixelTwice) {
  // A fan of triangles around an off-grid centre, with edges through pixel centres and corners:
  // each triangle drawn alone, every pixel of the disc is covered by exactly one of them.
  const int W = 64, H = 48;
  const glm::vec3 c(31.5f, 23.5f, 0.5f);  // a pixel centre: the worst case for the fill rule
  std::vector<glm::vec3> ring;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / n;
    ring.push_back(c + glm::vec3(20.f * std::cos(a), 20.f * std::sin(a), 0.f));
  }
  ring[3] = glm::vec3(31.5f, 43.5f, 0.5f);  // an edge exactly along a pixel column
  ring[6] = glm::vec3(11.5f, 23.5f, 0.5f);  // and one along a row
  colour::TriangleRasteriser r;
  std::vector<int> hits(static_cast<std::size_t>(W * H), 0);
  std::size_t total = 0;
  for (int i = 0; i < n; ++i) {
    scene::Mesh m = meshOf({c, ring[static_cast<std::size_t>(i)], ring[static_cast<std::size_t>((i + 1) % n)]});
    colour::VisibilityBuffer v;
    r.draw(m, pixelSpace(W, H), W, H, v);
    for (std::size_t p = 0; p < v.triangle.size(); ++p) hits[p] += v.triangle[p] != 0;
    total += count(v, 1);
  }
  // The whole fan drawn at once covers the union: compare per pixel.
  std::vector<glm::vec3> all;
  for (int i = 0; i < n; ++i) {
    all.push_back(c);
    all.push_back(ring[static_cast<std::size_t>(i)]);
    all.push_back(ring[static_cast<std::size_t>((i + 1) % n)]);
  }
  colour::VisibilityBuffer u;
  r.draw(meshOf(all), pixelSpace(W, H), W, H, u);
  int twice = 0, gaps = 0;
  for (std::size_t p = 0; p < hits.size(); ++p) {
    twice += hits[p] > 1;
    gaps += (u.triangle[p] != 0) != (hits[p] == 1);
  }
  EXPECT_EQ(twice, 0) << "pixels drawn by two triangles of the fan";
  EXPECT_EQ(gaps, 0);
  EXPECT_GT(total, 1000u) << "the fan covers about pi 20^2 = 1257 pixels";
  EXPECT_LT(total, 1300u);
  // Pixel centres strictly inside the polygon are covered (a ring of 12 is within 1.4 px of its circle).
  EXPECT_NE(u.triangle[u.at(31, 23)], 0u);
  EXPECT_NE(u.triangle[u.at(31 + 17, 23)], 0u);
  EXPECT_EQ(u.triangle[u.at(31 + 21, 23)], 0u);
}

TEST(TriangleRaster, NearestSurfaceWinsAndTheFirstOnATie) {
  const int W = 40, H = 30;
  // Three full-screen triangles: far (drawn first), near, then one at the near depth again.
  auto big = [](float z) {
    return std::vector<glm::vec3>{{-5.f, -5.f, z}, {100.f, -5.f, z}, {-5.f, 100.f, z}};
  };
  std::vector<glm::vec3> corners;
  for (float z : {0.8f, 0.3f, 0.3f}) {
    auto t = big(z);
    corners.insert(corners.end(), t.begin(), t.end());
  }
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer v;
  r.draw(meshOf(corners), pixelSpace(W, H), W, H, v);
  EXPECT_EQ(count(v, 2), static_cast<std::size_t>(W * H)) << "the near triangle, drawn before its twin, wins every pixel";
  // In the other order the near one still wins.
  std::vector<glm::vec3> reversed(corners.begin() + 3, corners.begin() + 6);
  auto far = big(0.8f);
  reversed.insert(reversed.end(), far.begin(), far.end());
  r.draw(meshOf(reversed), pixelSpace(W, H), W, H, v);
  EXPECT_EQ(count(v, 1), static_cast<std::size_t>(W * H));
}

TEST(TriangleRaster, DepthIsGlWindowDepthPlusThePolygonOffset) {
  const int W = 64, H = 64;
  // A sloped plane: z = 0.2 + 0.004 x + 0.002 y (window units), so the offset's slope term is 0.004.
  auto zAt = [](float x, float y) { return 0.2f + 0.004f * x + 0.002f * y; };
  const glm::vec3 a(-10.f, -10.f, zAt(-10, -10)), b(200.f, -10.f, zAt(200, -10)), c(-10.f, 200.f, zAt(-10, 200));
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer v;
  colour::TriangleRasterOptions opt;  // glPolygonOffset(1, 1)
  r.draw(meshOf({a, b, c}), pixelSpace(W, H), W, H, v, opt);
  double worst = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      // r = 2^(e - 23) for the largest vertex depth (0.2 + 0.004*200 - 0.02 = 0.98: e = -1).
      const double expected = zAt(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f) + 0.004 + std::ldexp(1.0, -24);
      worst = std::max(worst, std::abs(v.depth[v.at(x, y)] - expected));
    }
  EXPECT_LT(worst, 2e-6) << "window depth at pixel centres, offset by the max slope + r";
  opt.offsetFactor = opt.offsetUnits = 0.f;
  r.draw(meshOf({a, b, c}), pixelSpace(W, H), W, H, v, opt);
  EXPECT_NEAR(v.depth[v.at(10, 20)], zAt(10.5f, 20.5f), 1e-6);
}

TEST(TriangleRaster, TrianglesThroughTheNearPlaneAreClippedNotWrapped) {
  // A ground plane the camera stands on: it reaches behind the eye. Below the horizon every pixel
  // is ground, above it none; GL clips at the near plane, and so must this.
  scene::Scene s;
  scene::addGrid(s, {-50.f, 0.f, -50.f}, {50.f, 0.f, 50.f}, 1, 1, "ground");
  scene::finalizeScene(s);
  scene::Camera cam;
  cam.eye = {0.f, 1.f, 0.f};
  cam.target = {0.f, 1.f, -10.f};
  cam.nearPlane = 0.1f;
  cam.farPlane = 200.f;
  const int W = 80, H = 60;
  const glm::mat4 vp = cam.projection(static_cast<float>(W) / H) * cam.view();
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer v;
  colour::TriangleRasterStats stats;
  r.draw(s.mesh, vp, W, H, v, {}, &stats);
  EXPECT_GT(stats.clipped, 0u);
  int wrong = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const bool ground = v.triangle[v.at(x, y)] != 0;
      // The horizon is the middle row (a level camera); the plane's far edge, 50 units away and 1
      // below the eye, projects to y = 30 (1 + (1/50) / tan 20deg) = 31.6 px: rows 0..31 are
      // sky and 32..59 ground.
      if (y <= H / 2 + 1) wrong += ground;
      else wrong += !ground;
    }
  EXPECT_EQ(wrong, 0);
  // Depth stays a valid window depth everywhere.
  for (float z : v.depth) {
    EXPECT_GE(z, 0.f);
    EXPECT_LE(z, 1.f);
  }
}

TEST(TriangleRaster, TheResultDoesNotDependOnTheThreadCount) {
  scene::Scene s;
  for (int i = 0; i < 40; ++i) {
    const float x = static_cast<float>(i % 8) * 1.3f, z = static_cast<float>(i / 8) * 1.1f;
    scene::addBox(s, {x, 0.f, z}, {x + 1.f + 0.1f * static_cast<float>(i % 3), 0.6f + 0.05f * static_cast<float>(i), z + 0.9f},
                  "box" + std::to_string(i), glm::vec3(0.5f));
  }
  scene::addGrid(s, {-1.f, 0.f, -1.f}, {11.f, 0.f, 7.f}, 12, 8, "ground");
  scene::finalizeScene(s);
  const int W = 320, H = 200;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  const glm::mat4 vp = cam.projection(static_cast<float>(W) / H) * cam.view();
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer many, one;
  r.draw(s.mesh, vp, W, H, many);
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    r.draw(s.mesh, vp, W, H, one);
  }
  EXPECT_EQ(many.triangle, one.triangle);
  EXPECT_EQ(many.depth, one.depth);
  EXPECT_GT(W * H - static_cast<int>(count(many, 0)), W * H / 4) << "the scene should fill a good part of the frame";
}

TEST(TriangleRaster, ATriangleWithANonFiniteVertexDrawsNothing) {
  const int W = 32, H = 32;
  const float nan = std::nanf("");
  scene::Mesh m = meshOf({{2.f, 2.f, 0.5f}, {30.f, 2.f, 0.5f}, {nan, 30.f, 0.5f},    // dropped
                          {2.f, 2.f, 0.6f}, {30.f, 2.f, 0.6f}, {2.f, 30.f, 0.6f}});  // drawn
  colour::TriangleRasteriser r;
  colour::VisibilityBuffer v;
  r.draw(m, pixelSpace(W, H), W, H, v);
  EXPECT_EQ(count(v, 1), 0u);
  EXPECT_GT(count(v, 2), 300u);
}
