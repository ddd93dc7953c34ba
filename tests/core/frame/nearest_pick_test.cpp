// Renderer::nearestPick (issue 11, item 8): the model's pixel nearest to a point off it, with
// its 3D position, so that `render` can say where a 2D focus that misses the model should go.
#include <gtest/gtest.h>

#include "sf/frame/renderer.h"
#include "sf/scene/camera.h"
#include "sf/scene/primitives.h"

namespace sf::frame {
namespace {

// A unit box framed in a view of w x h on the CPU backend.
struct BoxView {
  Renderer r{makeCpuBackend()};
  FrameSpec spec;
  BoxView(int w, int h) {
    scene::Scene s;
    scene::addBox(s, {-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}, "box");
    scene::finalizeScene(s);
    r.setScene(s);
    spec.width = w;
    spec.height = h;
    spec.camera = scene::frameBounds(s.bounds, static_cast<float>(w) / static_cast<float>(h));
  }
};

TEST(NearestPick, FindsTheModelsNearestPixelFromOffTheModel) {
  BoxView b(320, 180);
  Renderer& r = b.r;
  const FrameSpec& spec = b.spec;
  auto on = r.nearestPick(spec, 160, 90);  // the centre: on the box
  ASSERT_TRUE(on.ok()) << on.error().message;
  ASSERT_TRUE(on->has_value());
  EXPECT_EQ((*on)->distancePx, 0.f);
  EXPECT_EQ((*on)->x, 160);
  auto off = r.nearestPick(spec, 2, 90);  // the left edge: off the box
  ASSERT_TRUE(off.ok()) << off.error().message;
  ASSERT_TRUE(off->has_value());
  const auto& n = **off;
  EXPECT_GT(n.distancePx, 10.f);
  EXPECT_EQ(n.pick.component, 0);
  auto at = r.pick(spec, n.x, n.y);
  ASSERT_TRUE(at.ok() && at->has_value());
  EXPECT_LT(glm::distance((*at)->position, n.pick.position), 1e-4f);
  // The straight way there crosses only background, and nothing lies on the row nearer.
  for (int k = 0; k < 16; ++k) {
    const float t = k / 16.f;
    auto p = r.pick(spec, static_cast<int>(2 + t * (n.x - 2)), static_cast<int>(90 + t * (n.y - 90)));
    ASSERT_TRUE(p.ok());
    EXPECT_FALSE(p->has_value()) << k;
  }
  for (int x = 2; x < 2 + static_cast<int>(n.distancePx); ++x) {
    auto p = r.pick(spec, x, 90);
    ASSERT_TRUE(p.ok());
    EXPECT_FALSE(p->has_value()) << x;
  }
}

TEST(NearestPick, NothingWhenTheModelIsOutOfView) {
  BoxView b(64, 64);
  Renderer& r = b.r;
  FrameSpec& spec = b.spec;
  spec.camera.target += glm::vec3(100.f, 0.f, 0.f);  // looking far to the side
  spec.camera.eye += glm::vec3(100.f, 0.f, 0.f);
  auto n = r.nearestPick(spec, 32, 32);
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_FALSE(n->has_value());
}

}  // namespace
}  // namespace sf::frame
