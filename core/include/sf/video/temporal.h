// Temporal coherence of a video's importance map — beyond the paper (Chen et al. §VII leaves
// temporal coherence open). The map is smoothed over time either in place (an exponential
// moving average, `ema`) or along the motion (`flow`): the previous smoothed map is first
// warped into the current frame with a dense optical flow (cv::DISOpticalFlow at reduced
// resolution, forward-backward checked), so that the smoothing follows a moving camera instead
// of lagging behind it and leaving grey ghosts. Flicker is measured both plainly (mean change
// per pixel between frames) and motion-compensated (the change left after warping the previous
// frame along the input's flow: what the stylisation adds beyond the motion).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace cv {
class DISOpticalFlow;
}

namespace sf::video {

// How the importance map is smoothed over time.
enum class TemporalMode { Flow, Ema, None };
constexpr const char* temporalModeChoices() { return "flow|ema|none"; }
Result<TemporalMode> parseTemporalMode(const std::string& name);
const char* temporalModeName(TemporalMode mode);

// Where each pixel of the current frame was in the previous one, and whether to trust it.
struct FrameMotion {
  cv::Mat mapX, mapY;    // CV_32F, the current frame's size: previous-frame coordinates
  cv::Mat valid;         // CV_8U, 255 where the flow is forward-backward consistent and on-frame
  double validFraction = 0;
};

struct FlowOptions {
  int workWidthPx = 480;  // the flow is computed at most this wide, then upscaled
  // Forward-backward test (Sundaram, Brox & Keutzer 2010): a pixel is trusted when
  // |f + b(x + f)|^2 <= fbRelative (|f|^2 + |b|^2) + fbAbsolutePx^2, in working pixels.
  float fbRelative = 0.01f;
  float fbAbsolutePx = 0.7f;
};

// Dense motion between consecutive frames: DIS optical flow (PRESET_FAST) on the grey frames
// at reduced resolution, from the current frame to the previous one and back.
class MotionEstimator {
 public:
  explicit MotionEstimator(FlowOptions options = {});
  ~MotionEstimator();
  MotionEstimator(const MotionEstimator&) = delete;
  MotionEstimator& operator=(const MotionEstimator&) = delete;
  // Takes the next frame (8-bit BGR or grey). Returns false (and leaves `out` alone) for the
  // first frame or after a size change, when there is no previous frame to move from, and for
  // frames under 16 px wide or high.
  bool push(const cv::Mat& frame, FrameMotion& out);
  void reset() { prev_.release(); }

 private:
  FlowOptions o_;
  cv::Ptr<cv::DISOpticalFlow> dis_;
  cv::Mat prev_;        // the previous frame, grey, at working size
  cv::Size fullSize_;
};

// `prev` (a map or a picture of the previous frame) moved into the current frame along `m`;
// pixels whose source lies off the frame are replicated from its border.
cv::Mat warpToCurrent(const cv::Mat& prev, const FrameMotion& m);

// Flicker of a map sequence: the mean absolute change per pixel between consecutive frames.
double meanAbsChange(const cv::Mat& a, const cv::Mat& b);
// Motion-compensated flicker: the mean |cur - warp(prev)| per pixel and channel over the
// pixels `m` trusts (in the images' units: [0, 1] for maps, 8-bit levels for pictures).
double compensatedChange(const cv::Mat& cur, const cv::Mat& prev, const FrameMotion& m);

// I_s(t) = alpha I(t) + (1 - alpha) P(t), with P(t) = I_s(t - 1) (ema), I_s(t - 1) warped
// along the motion where the flow is trusted and I(t) elsewhere (flow), or I_s = I (none).
// alpha = 1 is no smoothing.
class TemporalSmoother {
 public:
  explicit TemporalSmoother(float alpha, TemporalMode mode = TemporalMode::Ema) : alpha_(alpha), mode_(mode) {}
  // `motion`: from the previous frame to this one (flow mode; null: none known, as ema).
  const cv::Mat& push(const cv::Mat& importance, const FrameMotion* motion = nullptr);
  void reset() { state_.release(); }

 private:
  float alpha_;
  TemporalMode mode_;
  cv::Mat state_, warped_;
};

}  // namespace sf::video
