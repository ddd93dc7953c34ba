#include "sf/scene/camera.h"

#include <gtest/gtest.h>

using namespace sf;

TEST(Camera, AutomaticFramingFitsEveryCornerWithTheMargin) {
  scene::Bounds b;
  b.extend({-3.f, 0.f, -10.f});
  b.extend({15.f, 7.f, 4.f});
  for (float aspect : {16.f / 9.f, 1.f, 0.6f}) {
    scene::FramingOptions opt;
    scene::Camera cam = scene::frameBounds(b, aspect, opt);
    float xmin = 1e9f, xmax = -1e9f, ymin = 1e9f, ymax = -1e9f;
    const int W = 1000, H = static_cast<int>(1000 / aspect);
    for (int i = 0; i < 8; ++i) {
      glm::vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
      glm::vec3 p = scene::projectToPixel(cam, W, H, c);
      EXPECT_GT(p.z, cam.nearPlane);
      EXPECT_LT(p.z, cam.farPlane);
      xmin = std::min(xmin, p.x); xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y); ymax = std::max(ymax, p.y);
    }
    EXPECT_GE(xmin, -0.5f); EXPECT_LE(xmax, W + 0.5f);
    EXPECT_GE(ymin, -0.5f); EXPECT_LE(ymax, H + 0.5f);
    // Tight in at least one direction (the margin is 6%), centred in both.
    float fill = std::max((xmax - xmin) / W, (ymax - ymin) / H);
    EXPECT_GT(fill, 0.85f) << "aspect " << aspect;
    EXPECT_NEAR((xmin + xmax) / 2, W / 2.f, W * 0.02f);
    EXPECT_NEAR((ymin + ymax) / 2, H / 2.f, H * 0.02f);
    EXPECT_GT(cam.eye.y, b.centre().y) << "a 3/4 view from above";
  }
}
