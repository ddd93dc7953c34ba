// Chen et al., eq. 8 and §IV levels: the algebra of the weights.
#include "sf/compose/levels.h"

#include <cmath>

#include <gtest/gtest.h>

using namespace sf::compose;

TEST(ComposeLevels, WeightsSumToOneEverywhereForOneToSixStyles) {
  for (int n = 1; n <= 6; ++n) {
    for (auto E : {evenLevels(n), std::vector<float>{}}) {
      if (E.empty()) {  // uneven levels not touching 0 and 1
        for (int i = 0; i < n; ++i) E.push_back(0.05f + 0.9f * std::pow(1.f - static_cast<float>(i) / static_cast<float>(std::max(1, n - 1)), 1.5f));
        if (n == 1) E = {0.4f};
      }
      ASSERT_TRUE(checkLevels(E, static_cast<std::size_t>(n)).ok()) << n;
      for (int s = 0; s <= 1000; ++s) {
        const float I = static_cast<float>(s) / 1000.f;
        float sum = 0.f;
        int nonZero = 0;
        for (int i = 0; i < n; ++i) {
          const float w = hatWeight(I, E, static_cast<std::size_t>(i));
          EXPECT_GE(w, 0.f);
          sum += w;
          nonZero += w > 0.f;
        }
        EXPECT_NEAR(sum, 1.f, 1e-6f) << "N = " << n << ", I = " << I;
        EXPECT_LE(nonZero, 2) << "hat weights: at most two styles at a pixel";
      }
    }
  }
}

TEST(ComposeLevels, AtEachLevelOnlyThatStyleHasWeight) {
  for (int n = 1; n <= 6; ++n) {
    const auto E = evenLevels(n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        EXPECT_EQ(hatWeight(E[static_cast<std::size_t>(i)], E, static_cast<std::size_t>(j)), i == j ? 1.f : 0.f)
            << "N = " << n << ", level " << i << ", style " << j;
  }
}

TEST(ComposeLevels, FirstAndLastStylesKeepFullWeightBeyondTheirLevels) {
  // The slip: as printed, eq. 8 gives W_0 = |I - 1| / |E_0 - 1| = 0 at I = 1.
  const std::vector<float> E{0.8f, 0.5f, 0.2f};
  EXPECT_EQ(hatWeight(1.f, E, 0), 1.f);
  EXPECT_EQ(hatWeight(0.9f, E, 0), 1.f);
  EXPECT_EQ(hatWeight(0.f, E, 2), 1.f);
  EXPECT_EQ(hatWeight(0.1f, E, 2), 1.f);
  // E_0 = 1 (0/0 as printed) is fine too.
  EXPECT_EQ(hatWeight(1.f, evenLevels(3), 0), 1.f);
}

TEST(ComposeLevels, WeightsAreLinearBetweenNeighbouringLevels) {
  const auto E = evenLevels(3);  // 1, 0.5, 0
  EXPECT_NEAR(hatWeight(0.75f, E, 0), 0.5f, 1e-6f);
  EXPECT_NEAR(hatWeight(0.75f, E, 1), 0.5f, 1e-6f);
  EXPECT_NEAR(hatWeight(0.6f, E, 1), 0.8f, 1e-6f);
  EXPECT_NEAR(hatWeight(0.6f, E, 0), 0.2f, 1e-6f);
  EXPECT_EQ(hatWeight(0.6f, E, 2), 0.f);
}

TEST(ComposeLevels, LevelsMustDecreaseAndLieInUnitInterval) {
  EXPECT_FALSE(checkLevels({1.f, 0.5f, 0.5f}, 3).ok());
  EXPECT_FALSE(checkLevels({0.2f, 0.5f, 0.f}, 3).ok());
  EXPECT_FALSE(checkLevels({1.2f, 0.5f, 0.f}, 3).ok());
  EXPECT_FALSE(checkLevels({1.f, 0.f}, 3).ok()) << "one level per style";
  auto r = parseLevels("1,0.6,0.7", 3);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("--levels"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("decrease"), std::string::npos) << r.error().message;
  EXPECT_FALSE(parseLevels("1,x,0", 3).ok());
  auto ok = parseLevels("1,0.3,0", 3);
  ASSERT_TRUE(ok.ok());
  EXPECT_FLOAT_EQ((*ok)[1], 0.3f);
}
