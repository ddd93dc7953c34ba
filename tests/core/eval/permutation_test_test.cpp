// The stratified permutation test of test > control: it finds a real shift, does not find one
// that is not there, is reproducible, and is not fooled by a scene's own pull on the eye.
#include <gtest/gtest.h>

#include <random>

#include "sf/eval/permutation_test.h"

namespace sf::eval {
namespace {

std::vector<LabelledValue> draw(int nTest, int nControl, double shift, int stratum, double base, std::mt19937& rng) {
  std::normal_distribution<double> noise(0, 0.1);
  std::vector<LabelledValue> v;
  for (int i = 0; i < nTest; ++i) v.push_back({base + shift + noise(rng), stratum, true});
  for (int i = 0; i < nControl; ++i) v.push_back({base + noise(rng), stratum, false});
  return v;
}

TEST(PermutationTest, FindsARealShift) {
  std::mt19937 rng(7);
  auto v = draw(13, 13, 0.2, 0, 0.3, rng);
  const auto r = permutationTest(v, 4000);
  EXPECT_EQ(r.nTest, 13);
  EXPECT_EQ(r.nControl, 13);
  EXPECT_NEAR(r.difference, 0.2, 0.08);
  EXPECT_LT(r.pValue, 0.001);
  EXPECT_EQ(r.permutations, 4000);
}

TEST(PermutationTest, FindsNoShiftWhereThereIsNone) {
  // Under the null hypothesis p is uniform: over 40 draws, about 5 % fall below 0.05.
  std::mt19937 rng(11);
  int small = 0;
  double sum = 0;
  for (int k = 0; k < 40; ++k) {
    const auto r = permutationTest(draw(10, 10, 0.0, 0, 0.3, rng), 500, static_cast<std::uint64_t>(k) + 1);
    small += r.pValue < 0.05;
    sum += r.pValue;
  }
  EXPECT_LE(small, 6);
  EXPECT_NEAR(sum / 40, 0.5, 0.15);
}

TEST(PermutationTest, TheSameSeedGivesTheSameP) {
  std::mt19937 rng(3);
  const auto v = draw(6, 6, 0.05, 0, 0.3, rng);
  EXPECT_EQ(permutationTest(v, 2000, 42).pValue, permutationTest(v, 2000, 42).pValue);
  EXPECT_GT(permutationTest(v, 2000, 42).pValue, 1.0 / 2001);
}

TEST(PermutationTest, AScenesOwnPullIsNotTakenForEmphasis) {
  // Scene 0 is looked at near its emphasis anyway (values 0.9) and most of its viewers had the
  // test version; scene 1 draws no eye there (0.1) and most of its viewers had the control. The
  // pooled means differ by a lot (0.77 against 0.23), but within each scene test and control are
  // alike: the stratified test finds nothing, where a pooled one would.
  std::mt19937 rng(5);
  auto v = draw(10, 2, 0.0, 0, 0.9, rng);
  const auto w = draw(2, 10, 0.0, 1, 0.1, rng);
  v.insert(v.end(), w.begin(), w.end());
  const auto r = permutationTest(v, 4000);
  EXPECT_GT(r.meanTest - r.meanControl, 0.4) << "the pooled means are confounded by the scenes";
  EXPECT_LT(std::abs(r.difference), 0.15);
  EXPECT_GT(r.pValue, 0.05);
}

TEST(PermutationTest, NothingToCompareIsPOne) {
  const std::vector<LabelledValue> onlyTests{{0.5, 0, true}, {0.6, 0, true}};
  EXPECT_EQ(permutationTest(onlyTests).pValue, 1.0);
  EXPECT_EQ(permutationTest({}).pValue, 1.0);
}

}  // namespace
}  // namespace sf::eval
