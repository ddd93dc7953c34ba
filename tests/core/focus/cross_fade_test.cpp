// The focus pull between parts (beyond Cole et al. 2006 §3.1's segmentation model): between two
// segmentation keys each component's emphasis moves linearly, never through a stretch where
// neither part is emphasised.
#include <gtest/gtest.h>

#include "sf/focus/focus.h"

using namespace sf;

TEST(FocusCrossFade, EachComponentsEmphasisMovesLinearlyFromOneKeyToTheOther) {
  const focus::EmphasisParams e{0.05f, 0.45f, 1.f, 0.f};
  const std::vector<float> from{1.f, 0.f, 0.3f, 0.7f}, to{0.f, 1.f, 0.3f, 0.9f};
  auto E = [&](float fi) { return focus::emphasis(1.f - fi, e); };
  for (int k = 0; k <= 20; ++k) {
    const float u = static_cast<float>(k) / 20.f;
    const std::vector<float> v = focus::crossFadeFocusValues(from, to, u, e);
    ASSERT_EQ(v.size(), from.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_GE(v[i], 0.f);
      EXPECT_LE(v[i], 1.f);
      EXPECT_NEAR(E(v[i]), E(from[i]) + u * (E(to[i]) - E(from[i])), 1e-5f) << i << " at " << u;
    }
    // The two parts swapping focus share it: their emphases always add up to e0 + e1.
    EXPECT_NEAR(E(v[0]) + E(v[1]), 1.f, 1e-5f) << u;
  }
  // The ends are the keys; a component whose emphasis is the same at both keeps its value.
  EXPECT_EQ(focus::crossFadeFocusValues(from, to, 0.f, e)[0], 1.f);
  EXPECT_EQ(focus::crossFadeFocusValues(from, to, 1.f, e)[1], 1.f);
  EXPECT_FLOAT_EQ(focus::crossFadeFocusValues(from, to, 0.5f, e)[2], 0.3f);
  // Lerping f_i instead would leave both parts unemphasised half-way (1 − 0.5 > d1).
  EXPECT_EQ(E(0.5f), 0.f);
  EXPECT_NEAR(E(focus::crossFadeFocusValues(from, to, 0.5f, e)[0]), 0.5f, 1e-5f);
}

TEST(FocusCrossFade, AStepOrAFlatTransferFallsBackToTheValuesThemselves) {
  const std::vector<float> from{1.f, 0.f}, to{0.f, 1.f};
  for (const focus::EmphasisParams& e : {focus::EmphasisParams{0.3f, 0.3f, 1.f, 0.f}, focus::EmphasisParams{0.05f, 0.45f, 0.6f, 0.6f}}) {
    const std::vector<float> v = focus::crossFadeFocusValues(from, to, 0.25f, e);
    EXPECT_FLOAT_EQ(v[0], 0.75f);
    EXPECT_FLOAT_EQ(v[1], 0.25f);
  }
}
