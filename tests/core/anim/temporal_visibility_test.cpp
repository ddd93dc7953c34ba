// Beyond the paper: the degree of visibility coherent in time (sf/lines/temporal_visibility.h):
// an oscillating v damped, a step or a ramp reaching its steady state within the stated lag
// bound and never faster than the rate, a hysteresis at the drawing threshold, and a state that
// is a function of the last few frames alone (what lets a render be split anywhere).
#include "sf/lines/temporal_visibility.h"

#include <functional>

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
  all.maxStep = rate;
  std::vector<std::vector<float>> seq;
  for (auto v : frames) {
    all.apply(s, 2, kVisible, v);
    seq.push_back(v);
  }
  for (int start = 1; start < 40; ++start) {
    lines::TemporalVisibility part;
    part.maxStep = rate;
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
  h.maxStep = 0.25f;  // a window of 4 frames
  const auto s = twoPaths();
  auto v = frameOf(1.f, 1.f);
  h.apply(s, 1, kVisible, v);
  v = frameOf(0.2f, 0.2f);
  h.apply(s, 1, kVisible, v);
  EXPECT_NEAR(v[0], 0.8f, 1e-6f);  // the window's mean, the first frame standing for those before it
  EXPECT_FLOAT_EQ(v[3], 0.2f);
  EXPECT_EQ(h.state.size(), 1u);
}

TEST(TemporalVisibility, APathThinnedAwayFadesOutOverItsVisibleSamples) {
  lines::TemporalVisibility h;
  h.maxStep = 0.25f;  // a window of 4 frames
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

// A frame of one path whose three samples all have v = x.
std::vector<float> steady(float x) { return frameOf(x, x); }

TEST(TemporalVisibility, AnOscillatingVIsDampedToAtMostItsSwingOverTheWindow) {
  for (float rate : {0.25f, 0.2f, 0.1f}) {
    const int K = lines::TemporalVisibility::windowFrames(rate);
    lines::TemporalVisibility h;
    h.maxStep = rate;
    const auto s = twoPaths();
    // v flips between 0.2 and 0.9 every frame (the binary test's aliasing, a priority width
    // dithering): once the window is full, the filtered v moves by at most the swing / K.
    std::vector<float> out;
    for (int f = 0; f < 30; ++f) {
      auto v = steady(f % 2 ? 0.9f : 0.2f);
      h.apply(s, 2, kVisible, v);
      out.push_back(v[0]);
    }
    for (int f = K; f < 30; ++f)
      EXPECT_LE(std::fabs(out[f] - out[f - 1]), 0.7f / K + 1e-6f) << "rate " << rate << " frame " << f;
    // A bounded rate (the filter before this one) swings by min(0.7, rate) here for ever: a
    // slope limit, not damping.
    EXPECT_LT(std::fabs(out[29] - out[28]), 0.75f * std::min(0.7f, rate)) << rate;
  }
}

TEST(TemporalVisibility, AMonotoneRampReachesItsSteadyStateWithinTheLagBound) {
  for (float rate : {0.25f, 0.15f, 0.5f}) {
    const int lag = lines::TemporalVisibility::lagBoundFrames(rate);
    lines::TemporalVisibility h;
    h.maxStep = rate;
    const auto s = twoPaths();
    // v ramps from 0.1 to 0.8 over 12 frames, then holds.
    const int kRamp = 12;
    auto raw = [kRamp](int f) { return 0.1f + 0.7f * std::min(f, kRamp) / kRamp; };
    float prev = 0.f;
    for (int f = 0; f <= kRamp + lag + 3; ++f) {
      auto v = steady(raw(f));
      h.apply(s, 2, kVisible, v);
      if (f > 0) {
        EXPECT_LE(std::fabs(v[0] - prev), rate + 1e-6f) << "faster than the rate at frame " << f;
      }
      prev = v[0];
      // The steady state is first held at frame kRamp; the lag-th frame at it is kRamp + lag - 1.
      if (f >= kRamp + lag - 1) {
        EXPECT_FLOAT_EQ(v[0], 0.8f) << "rate " << rate << " frame " << f;
      }
    }
  }
}

TEST(TemporalVisibility, AVHoveringAtTheDrawingThresholdIsNotSwitchedOnAndOffEachFrame) {
  lines::TemporalVisibility h;
  const auto s = twoPaths();
  const float thr = h.drawThreshold;
  // Drawn for a long while, then v dithering just either side of the threshold (thr ± the band):
  // it stays drawn (the band keeps it above thr), faint; the unfiltered value toggles each frame.
  for (int f = 0; f < 8; ++f) {
    auto v = steady(0.5f);
    h.apply(s, 2, kVisible, v);
  }
  int toggles = 0;
  bool wasDrawn = true;
  for (int f = 0; f < 40; ++f) {
    auto v = steady(f % 2 ? thr + h.toggleBand : thr - h.toggleBand);
    h.apply(s, 2, kVisible, v);
    const bool drawn = v[0] > thr;
    toggles += drawn != wasDrawn;
    wasDrawn = drawn;
  }
  EXPECT_LE(toggles, 1) << "the unfiltered v would have toggled 40 times";
  // And a value that settles below the band is let go within the lag bound.
  for (int f = 0; f < lines::TemporalVisibility::lagBoundFrames(h.maxStep); ++f) {
    auto v = steady(0.f);
    h.apply(s, 2, kVisible, v);
    if (f + 1 == lines::TemporalVisibility::lagBoundFrames(h.maxStep)) {
      EXPECT_FLOAT_EQ(v[0], 0.f);
    }
  }
}

namespace {
// One static path along x in world space, from 0 to `to`, sampled at `count` points from `from`
// (a moving camera samples it at other points every frame; the part before `from` out of view).
lines::ScreenSamples sampledPath(float from, float to, int count) {
  lines::ScreenSamples s;
  for (int i = 0; i < count; ++i) {
    const float x = from + (to - from) * static_cast<float>(i) / static_cast<float>(count - 1);
    s.world.emplace_back(x, 0.f, 0.f);
    s.along.push_back(x / 10.0);  // a path of four pieces, 10 long each
    s.pixel.emplace_back(3.f * x, 0.f);
  }
  s.pathSampleStart = {0, static_cast<std::uint32_t>(count)};
  return s;
}
// Frame f's sampling: the count changes every frame, so no two frames share their samples.
lines::ScreenSamples movingView(int f) { return sampledPath(0.f, 40.f, 21 + (f * 7) % 13); }
// A raw v that is a function of the point of the path alone (and the frame).
std::vector<float> rawAt(const lines::ScreenSamples& s, const std::function<float(float)>& v) {
  std::vector<float> out;
  for (double u : s.along) out.push_back(v(static_cast<float>(10.0 * u)));
  return out;
}
}  // namespace

// With a moving camera each sample's window is carried from the frame before's samples at the
// same point of the path: a line that holds still on the model is left as it is however the view
// resamples it, a step at every point fades over the window as with a camera held still, a part
// coming into view starts at its own v, and the state is still a function of the last window of
// frames alone.
TEST(TemporalVisibility, WithAMovingCameraEachSampleIsFilteredAtItsPointOfThePath) {
  const float rate = 0.25f;  // a window of 4 frames
  const auto half = [](float x) { return x < 17.f ? 0.8f : (x < 23.f ? 0.3f : 0.1f); };
  lines::TemporalVisibility still;
  still.maxStep = rate;
  for (int f = 0; f < 8; ++f) {
    const auto s = movingView(f);
    auto v = rawAt(s, half);
    const auto raw = v;
    still.apply(s, 1, std::vector<std::uint8_t>(s.size(), 1), v);
    // Carried values are linear between the frame before's samples: where v changes along the
    // path they blur by about a sample's spacing per frame of the window, and nowhere else.
    for (std::size_t i = 0; i < v.size(); ++i) {
      const float x = s.world[i].x;
      if (x < 11.f || x > 29.f) {
        EXPECT_NEAR(v[i], raw[i], 1e-6f) << "frame " << f << " x " << x;
      } else {
        EXPECT_GE(v[i], 0.f);
        EXPECT_LE(v[i], 1.f);
      }
    }
  }

  lines::TemporalVisibility step;
  step.maxStep = rate;
  for (int f = 0; f < 6; ++f) {
    const auto s = movingView(f);
    auto v = rawAt(s, [&](float) { return f < 2 ? 1.f : 0.f; });
    step.apply(s, 1, std::vector<std::uint8_t>(s.size(), 1), v);
    const float expected = f < 2 ? 1.f : std::max(0.f, 1.f - 0.25f * static_cast<float>(f - 1));
    for (float x : v) EXPECT_NEAR(x, std::max(expected, 0.f), 1e-6f) << "frame " << f;
  }

  // The view widens to the path's first half: those points start at their own v.
  lines::TemporalVisibility enter;
  enter.maxStep = rate;
  auto s = sampledPath(20.f, 40.f, 11);
  auto v = rawAt(s, [](float) { return 1.f; });
  enter.apply(s, 1, std::vector<std::uint8_t>(s.size(), 1), v);
  s = sampledPath(0.f, 40.f, 23);
  v = rawAt(s, [](float x) { return x < 19.f ? 0.4f : 0.f; });
  enter.apply(s, 1, std::vector<std::uint8_t>(s.size(), 1), v);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float x = s.world[i].x;
    if (x < 19.f) {
      EXPECT_NEAR(v[i], 0.4f, 1e-6f) << "x " << x;
    } else if (x > 21.f) {
      EXPECT_NEAR(v[i], 0.75f, 1e-6f) << "x " << x;  // 1 then 0 over a window of 4 frames
    }
  }

  // Split anywhere, with the look-back: the same v, bit for bit.
  const auto wave = [](int f) { return [f](float x) { return 0.5f + 0.5f * std::sin(0.3f * x + 0.9f * static_cast<float>(f)); }; };
  lines::TemporalVisibility all;
  all.maxStep = rate;
  std::vector<std::vector<float>> seq;
  for (int f = 0; f < 20; ++f) {
    const auto sf = movingView(f);
    auto vf = rawAt(sf, wave(f));
    all.apply(sf, 1, std::vector<std::uint8_t>(sf.size(), 1), vf);
    seq.push_back(vf);
  }
  for (int start = 1; start < 20; ++start) {
    lines::TemporalVisibility part;
    part.maxStep = rate;
    for (int f = std::max(0, start - lines::TemporalVisibility::lookBackFrames(rate)); f < 20; ++f) {
      const auto sf = movingView(f);
      auto vf = rawAt(sf, wave(f));
      part.apply(sf, 1, std::vector<std::uint8_t>(sf.size(), 1), vf);
      if (f >= start) {
        ASSERT_EQ(vf, seq[static_cast<std::size_t>(f)]) << "start " << start << " frame " << f;
      }
    }
  }
}

// lines.temporal_rate may be keyframed: the window then shrinks (the oldest frames dropped) or
// grows (the oldest it still has standing for the frames it no longer has), as a list of the
// last frames would.
TEST(TemporalVisibility, AWindowThatChangesLengthKeepsItsNewestFrames) {
  const auto s = twoPaths();
  const std::vector<float> rates{0.25f, 0.25f, 0.25f, 0.25f, 0.25f, 0.5f, 0.5f, 0.2f, 0.2f, 0.2f, 1.f, 0.25f, 0.25f};
  lines::TemporalVisibility h;
  std::vector<float> kept;  // the reference: path 0's raw values in the window, oldest first
  for (std::size_t f = 0; f < rates.size(); ++f) {
    const float raw = 0.3f + 0.1f * static_cast<float>(f % 7);  // above the drawing threshold's band
    h.maxStep = rates[f];
    const int window = lines::TemporalVisibility::windowFrames(rates[f]);
    kept.push_back(raw);
    while (static_cast<int>(kept.size()) > window) kept.erase(kept.begin());
    double sum = static_cast<double>(window - static_cast<int>(kept.size())) * kept.front();
    for (float x : kept) sum += x;
    auto v = steady(raw);
    h.apply(s, 2, kVisible, v);
    EXPECT_FLOAT_EQ(v[0], static_cast<float>(sum / window)) << "frame " << f << " window " << window;
  }
}

TEST(TemporalVisibility, SamplesWithoutPositionsAreFilteredPerPath) {
  // The samples change from frame to frame and carry no world positions to match: per path,
  // each path's samples are scaled so that their mean is the window's mean of the path's means.
  lines::TemporalVisibility h;
  h.maxStep = 0.25f;  // a window of 4 frames
  lines::ScreenSamples a = twoPaths(), b;
  b.pathSampleStart = {0, 2, 6};  // other samples: path 0 has two, path 1 four
  b.pixel.assign(6, glm::vec2(0.f));
  auto v = frameOf(1.f, 0.4f);
  h.apply(a, 2, kVisible, v);
  std::vector<float> w{0.2f, 0.6f, 0.4f, 0.4f, 0.4f, 0.4f};  // path 0's mean 0.4
  h.apply(b, 2, kVisible, w);
  // The window (K = 4) so far: path 0's means 1 (standing for the frames before too) and 0.4.
  EXPECT_NEAR(h.state[0], (3 * 1.f + 0.4f) / 4, 1e-6f);
  EXPECT_NEAR(w[0], 0.2f * h.state[0] / 0.4f, 1e-6f);
  EXPECT_NEAR(w[1], 1.f, 1e-6f);  // 0.6 scaled past 1: clamped
  EXPECT_NEAR(h.state[1], 0.4f, 1e-6f);
  EXPECT_NEAR(w[2], 0.4f, 1e-6f);
}
