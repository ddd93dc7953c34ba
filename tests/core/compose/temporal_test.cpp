// Temporal smoothing along the optical flow (sf/video/temporal.h): on a synthetic moving camera
// (a crop panning across a textured picture, so the answers are known) the flow is the pan, the
// smoothed importance follows the subject instead of lagging, and the motion-compensated flicker
// is lower with flow-guided smoothing than with the in-place moving average.
#include "sf/video/temporal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sf/importance/saliency.h"
#include "sf/video/video_compose.h"
#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 160, kH = 120;  // frame size
constexpr int kPan = 4;            // px per frame: the camera pans right, the picture moves left
const cv::Point kSubject(150, 60);  // the subject's centre in the world picture

// The world the camera pans across: textured (blurred noise, for the flow to hold on) with a
// red disc, the subject.
cv::Mat world() {
  cv::Mat w(kH, 480, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(w, cv::RNG::UNIFORM, 0, 255);
  cv::GaussianBlur(w, w, cv::Size(), 2.5);
  cv::normalize(w, w, 40, 200, cv::NORM_MINMAX);
  cv::circle(w, kSubject, 14, cv::Scalar(30, 40, 230), cv::FILLED);
  return w;
}
int panX(int i) { return 20 + kPan * i; }
cv::Mat frameAt(const cv::Mat& w, int i) { return w(cv::Rect(panX(i), 0, kW, kH)).clone(); }
cv::Point subjectAt(int i) { return {kSubject.x - panX(i), kSubject.y}; }

// An importance map that follows the subject exactly: a Gaussian bump at its position.
cv::Mat bumpAt(cv::Point c) {
  cv::Mat m(kH, kW, CV_32F);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float dx = static_cast<float>(x - c.x), dy = static_cast<float>(y - c.y);
      m.at<float>(y, x) = std::exp(-(dx * dx + dy * dy) / (2.f * 10.f * 10.f));
    }
  return m;
}

cv::Point peakOf(const cv::Mat& m) {
  cv::Point at;
  cv::minMaxLoc(m, nullptr, nullptr, nullptr, &at);
  return at;
}

fs::path panClip(const fs::path& dir, int frames) {
  const cv::Mat w = world();
  const fs::path p = dir / "pan.avi";
  cv::VideoWriter out(p.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {kW, kH});
  for (int i = 0; i < frames; ++i) out.write(frameAt(w, i));
  return p;
}

}  // namespace

TEST(Temporal, ParsesTheModeNames) {
  for (auto m : {video::TemporalMode::Flow, video::TemporalMode::Ema, video::TemporalMode::None}) {
    auto p = video::parseTemporalMode(video::temporalModeName(m));
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(*p, m);
  }
  auto bad = video::parseTemporalMode("optical");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("flow|ema|none"), std::string::npos) << bad.error().message;
}

// The flow of a pan is the pan; the columns that came into view have no source and are not
// trusted.
TEST(Temporal, TheFlowOfAPanIsThePan) {
  const cv::Mat w = world();
  video::MotionEstimator est;
  video::FrameMotion m;
  EXPECT_FALSE(est.push(frameAt(w, 0), m)) << "no motion for the first frame";
  ASSERT_TRUE(est.push(frameAt(w, 1), m));
  std::vector<float> dx;
  for (int y = 10; y < kH - 10; ++y)
    for (int x = 10; x < kW - 10 - kPan; ++x) dx.push_back(m.mapX.at<float>(y, x) - static_cast<float>(x));
  std::nth_element(dx.begin(), dx.begin() + dx.size() / 2, dx.end());
  EXPECT_NEAR(dx[dx.size() / 2], kPan, 0.25) << "median horizontal motion";
  int trustedAtRight = 0;
  for (int y = 0; y < kH; ++y) trustedAtRight += m.valid.at<uchar>(y, kW - 1) ? 1 : 0;
  EXPECT_LT(trustedAtRight, kH / 10) << "the column that came into view has no source";
  EXPECT_GT(m.validFraction, 0.8);
  EXPECT_LT(m.validFraction, 1.0);
}

// Ghosting: after a pan the in-place average lags behind the subject; warped along the flow the
// smoothed map's peak stays on it.
TEST(Temporal, FlowSmoothingFollowsTheSubjectAfterAPan) {
  const cv::Mat w = world();
  video::TemporalSmoother ema(0.3f, video::TemporalMode::Ema), flow(0.3f, video::TemporalMode::Flow);
  video::MotionEstimator est;
  video::FrameMotion m;
  cv::Mat e, f;
  const int n = 12;
  for (int i = 0; i < n; ++i) {
    const bool moved = est.push(frameAt(w, i), m);
    const cv::Mat I = bumpAt(subjectAt(i));
    e = ema.push(I).clone();
    f = flow.push(I, moved ? &m : nullptr).clone();
  }
  const cv::Point truth = subjectAt(n - 1);
  const double errEma = cv::norm(peakOf(e) - truth), errFlow = cv::norm(peakOf(f) - truth);
  std::printf("[          ] peak error after a %d px/frame pan: ema %.1f px, flow %.1f px\n", kPan, errEma, errFlow);
  EXPECT_LT(errFlow, errEma);
  EXPECT_LE(errFlow, 1.5);
  EXPECT_GE(errEma, 4.0) << "the in-place average must show the lag this test is about";
  // The ghost: importance left where the subject was 6 frames before.
  const cv::Point behind = subjectAt(n - 7);
  std::printf("[          ] importance 6 frames behind: ema %.2f, flow %.2f (the map there: %.2f)\n",
              e.at<float>(behind), f.at<float>(behind), bumpAt(truth).at<float>(behind));
  EXPECT_LT(f.at<float>(behind), e.at<float>(behind));
}

// Issue 12 (6): on a moving camera, flow-guided smoothing flickers less than the in-place
// average, measured motion-compensated (the change beyond the motion), with the project's
// saliency as the importance.
TEST(Temporal, FlowSmoothingFlickersLessOnAPan) {
  const fs::path dir = test::outputDir();
  const fs::path in = panClip(dir, 20);
  std::map<video::TemporalMode, video::VideoReport> rep;
  for (auto mode : {video::TemporalMode::Flow, video::TemporalMode::Ema, video::TemporalMode::None}) {
    video::VideoComposeOptions o;
    o.compose.styles = {compose::StyleKind::Original, compose::StyleKind::Desaturate};
    o.temporal = mode;
    o.importance = [](const cv::Mat& frame, int) { return importance::computeSaliency(frame); };
    auto r = video::composeVideo(in, dir / (std::string("pan_") + video::temporalModeName(mode) + ".mp4"), o);
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->frames, 20);
    EXPECT_GT(r->flowValidFraction, 0.8);
    std::printf("[          ] %-4s: map flicker %.4f (compensated %.4f, raw %.4f), stylisation %.2f levels, "
                "flow %.2f ms/frame\n",
                video::temporalModeName(mode), r->flickerSmoothed, r->flickerSmoothedCompensated,
                r->flickerRawCompensated, r->stylisationFlicker, r->flowMsPerFrame);
    rep[mode] = *r;
  }
  const auto& flow = rep[video::TemporalMode::Flow];
  const auto& ema = rep[video::TemporalMode::Ema];
  const auto& none = rep[video::TemporalMode::None];
  EXPECT_LT(flow.flickerSmoothedCompensated, ema.flickerSmoothedCompensated);
  EXPECT_LT(flow.flickerSmoothedCompensated, none.flickerSmoothedCompensated);
  EXPECT_LT(flow.stylisationFlicker, ema.stylisationFlicker);
  EXPECT_LT(flow.stylisationFlicker, none.stylisationFlicker);
  EXPECT_NEAR(none.flickerSmoothedCompensated, none.flickerRawCompensated, 1e-9) << "none: the map as computed";
}
