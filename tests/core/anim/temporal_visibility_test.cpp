// Beyond the paper: the degree of visibility coherent in time (sf/lines/temporal_visibility.h):
// a bounded rate, a stated lag bound, and a state that is a function of the last few frames alone
// (what lets a render be split anywhere).
#include "sf/lines/temporal_visibility.h"

#include <gtest/gtest.h>

using namespace sf;

namespace {
// Two paths of three samples each.
lines::ScreenSamples twoPaths() {
  lines::ScreenSamples s;
  s.pathSampleStart = {0, 3, 6};
  s.pixel.assign(6, glm::vec2(0.f));
  return s;
}
std::vector<float> frameOf(float a, float b) { return {a, a, a, b, b, b}; }
const std::vector<std::uint8_t> kVisible(6, 1);
}  // namespace

TEST(TemporalVisibility, AStepSettlesWithinTheLagBoundMovingAtMostTheRatePerFrame) {
  for (float rate : {0.25f, 0.1f, 0.3f, 1.f}) {
    const int lag = lines::TemporalVisibility::lagBoundFrames(rate);
    EXPECT_EQ(lag, static_cast<int>(std::ceil(1.f / rate - 1e-4f))) << rate;
    lines::TemporalVisibility h;
    h.maxStep = rate;
    const auto s = twoPaths();
    auto v = frameOf(0.f, 1.f);
    h.apply(s, 2, kVisible, v);
    float prev = h.state[0];
    for (int f = 1; f <= lag; ++f) {
      v = frameOf(1.f, 1.f);
      h.apply(s, 2, kVisible, v);
      EXPECT_LE(h.state[0] - prev, rate + 1e-6f) << rate << " frame " << f;
      prev = h.state[0];
      EXPECT_NEAR(v[0], h.state[0], 1e-6f);  // the samples follow the path's state
    }
    EXPECT_FLOAT_EQ(h.state[0], 1.f) << "not settled within " << lag << " frames at rate " << rate;
    EXPECT_FLOAT_EQ(h.state[1], 1.f);
  }
}

TEST(TemporalVisibility, TheStateIsAFunctionOfTheLastWindowOfFramesAlone) {
  const float rate = 0.25f;
  const int window = lines::TemporalVisibility::windowFrames(rate);
  const auto s = twoPaths();
  std::vector<std::vector<float>> frames;
  for (int f = 0; f < 40; ++f)
    frames.push_back(frameOf(0.5f + 0.5f * std::sin(0.7f * f), (f / 3) % 2 ? 0.9f : 0.1f));
  // A run from frame 0, and runs that start anywhere later with a look-back of window - 1 frames:
  // from the first written frame on, the same v, bit for bit.
  lines::TemporalVisibility all;
  std::vector<std::vector<float>> seq;
  for (auto v : frames) {
    all.apply(s, 2, kVisible, v);
    seq.push_back(v);
  }
  for (int start = 1; start < 40; ++start) {
    lines::TemporalVisibility part;
    for (int g = std::max(0, start - lines::TemporalVisibility::lookBackFrames(rate)); g < start; ++g) {
      auto v = frames[static_cast<std::size_t>(g)];
      part.apply(s, 2, kVisible, v);
    }
    for (int f = start; f < 40; ++f) {
      auto v = frames[static_cast<std::size_t>(f)];
      part.apply(s, 2, kVisible, v);
      ASSERT_EQ(v, seq[static_cast<std::size_t>(f)]) << "start " << start << " frame " << f << " window " << window;
    }
  }
}

TEST(TemporalVisibility, PathsPastTheStaticOnesAreLeftAlone) {
  lines::TemporalVisibility h;
  const auto s = twoPaths();
  auto v = frameOf(1.f, 1.f);
  h.apply(s, 1, kVisible, v);
  v = frameOf(0.2f, 0.2f);
  h.apply(s, 1, kVisible, v);
  EXPECT_NEAR(v[0], 0.75f, 1e-6f);
  EXPECT_FLOAT_EQ(v[3], 0.2f);
  EXPECT_EQ(h.state.size(), 1u);
}

TEST(TemporalVisibility, APathThinnedAwayFadesOutOverItsVisibleSamples) {
  lines::TemporalVisibility h;
  const auto s = twoPaths();
  auto v = frameOf(1.f, 1.f);
  h.apply(s, 2, kVisible, v);
  const std::vector<std::uint8_t> visible{1, 0, 1, 1, 1, 1};
  v = frameOf(0.f, 1.f);
  h.apply(s, 2, visible, v);
  EXPECT_FLOAT_EQ(v[0], 0.75f);
  EXPECT_FLOAT_EQ(v[1], 0.f);  // hidden by the item test: stays hidden
  EXPECT_FLOAT_EQ(v[2], 0.75f);
  for (int f = 0; f < 3; ++f) {
    v = frameOf(0.f, 1.f);
    h.apply(s, 2, visible, v);
  }
  EXPECT_FLOAT_EQ(v[0], 0.f);  // gone within the lag bound (4 frames)
}
