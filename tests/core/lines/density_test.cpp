// Beyond the paper: per-path hysteresis of the degree of visibility (lines::PathHysteresis). The
// density and priority of Cole et al. 2006, §3.3 on fields of lines are tested through the frame
// (tests/core/frame/line_density_test.cpp).
#include <gtest/gtest.h>

#include "sf/lines/visibility.h"

namespace sf::lines {
namespace {

TEST(PriorityBuffer, HysteresisLimitsTheChangeOfAPathPerFrame) {
  ScreenSamples s;
  s.pathSampleStart = {0, 3};
  s.pixel.assign(3, glm::vec2(0.f));
  std::vector<float> v{1.f, 1.f, 1.f};
  PathHysteresis h;
  h.maxStep = 0.25f;
  h.apply(s, v);
  std::vector<float> drop{0.2f, 0.2f, 0.2f};
  h.apply(s, drop);
  EXPECT_NEAR(drop[0], 0.75f, 1e-5f);
}

}  // namespace
}  // namespace sf::lines
