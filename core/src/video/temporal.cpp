// Beyond the paper (Chen et al. §VII leaves temporal coherence open): the importance map
// smoothed over time in place (ema) or along the motion (flow: DIS optical flow, Kroeger et al.
// 2016, forward-backward checked as Sundaram, Brox & Keutzer 2010), and flicker measured plainly
// and motion-compensated.
#include "sf/video/temporal.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "sf/base/strings.h"

namespace sf::video {

Result<TemporalMode> parseTemporalMode(const std::string& name) {
  const std::string s = toLower(name);
  if (s == "flow") return TemporalMode::Flow;
  if (s == "ema") return TemporalMode::Ema;
  if (s == "none") return TemporalMode::None;
  return Error{"unknown temporal smoothing \"" + name + "\" (" + temporalModeChoices() + ")"};
}

const char* temporalModeName(TemporalMode mode) {
  switch (mode) {
    case TemporalMode::Flow: return "flow";
    case TemporalMode::Ema: return "ema";
    case TemporalMode::None: return "none";
  }
  return "?";
}

MotionEstimator::MotionEstimator(FlowOptions options)
    : o_(options), dis_(cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_FAST)) {}

MotionEstimator::~MotionEstimator() = default;

bool MotionEstimator::push(const cv::Mat& frame, FrameMotion& out) {
  cv::Mat grey;
  if (frame.channels() == 3) cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  else if (frame.channels() == 4) cv::cvtColor(frame, grey, cv::COLOR_BGRA2GRAY);
  else grey = frame;
  const cv::Size full = grey.size();
  if (full.width < 16 || full.height < 16) return false;  // below DIS's patch pyramid: no motion
  const int w = std::min(full.width, std::max(16, o_.workWidthPx));
  const cv::Size work(w, std::max(1, static_cast<int>(std::lround(static_cast<double>(full.height) * w / full.width))));
  cv::Mat cur;
  if (work == full) cur = grey.clone();
  else cv::resize(grey, cur, work, 0, 0, cv::INTER_AREA);
  const bool have = !prev_.empty() && full == fullSize_;
  fullSize_ = full;
  if (!have) {
    prev_ = cur;
    return false;
  }
  // f: current -> previous (cur(x) ~ prev(x + f(x))); b: previous -> current.
  cv::Mat f, b;
  dis_->calc(cur, prev_, f);
  dis_->calc(prev_, cur, b);
  prev_ = cur;

  // Forward-backward consistency and on-frame test, at working size.
  cv::Mat sx(work, CV_32F), sy(work, CV_32F), ok(work, CV_8U);
  for (int y = 0; y < work.height; ++y) {
    const auto* fp = f.ptr<cv::Vec2f>(y);
    float* px = sx.ptr<float>(y);
    float* py = sy.ptr<float>(y);
    for (int x = 0; x < work.width; ++x) {
      px[x] = static_cast<float>(x) + fp[x][0];
      py[x] = static_cast<float>(y) + fp[x][1];
    }
  }
  cv::Mat bw;
  cv::remap(b, bw, sx, sy, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  const float maxX = static_cast<float>(work.width - 1), maxY = static_cast<float>(work.height - 1);
  for (int y = 0; y < work.height; ++y) {
    const auto* fp = f.ptr<cv::Vec2f>(y);
    const auto* bp = bw.ptr<cv::Vec2f>(y);
    const float* px = sx.ptr<float>(y);
    const float* py = sy.ptr<float>(y);
    uchar* v = ok.ptr<uchar>(y);
    for (int x = 0; x < work.width; ++x) {
      const float ex = fp[x][0] + bp[x][0], ey = fp[x][1] + bp[x][1];
      const float f2 = fp[x][0] * fp[x][0] + fp[x][1] * fp[x][1];
      const float b2 = bp[x][0] * bp[x][0] + bp[x][1] * bp[x][1];
      const bool on = px[x] >= 0.f && px[x] <= maxX && py[x] >= 0.f && py[x] <= maxY;
      v[x] = on && ex * ex + ey * ey <= o_.fbRelative * (f2 + b2) + o_.fbAbsolutePx * o_.fbAbsolutePx ? 255 : 0;
    }
  }

  // Upscaled to the frame: previous-frame coordinates of each full-size pixel.
  const float s = static_cast<float>(full.width) / static_cast<float>(work.width);
  const float t = static_cast<float>(full.height) / static_cast<float>(work.height);
  cv::Mat F;
  if (work == full) F = f;
  else cv::resize(f, F, full, 0, 0, cv::INTER_LINEAR);
  out.mapX.create(full, CV_32F);
  out.mapY.create(full, CV_32F);
  for (int y = 0; y < full.height; ++y) {
    const auto* fp = F.ptr<cv::Vec2f>(y);
    float* mx = out.mapX.ptr<float>(y);
    float* my = out.mapY.ptr<float>(y);
    for (int x = 0; x < full.width; ++x) {
      mx[x] = static_cast<float>(x) + s * fp[x][0];
      my[x] = static_cast<float>(y) + t * fp[x][1];
    }
  }
  if (work == full) out.valid = ok;
  else cv::resize(ok, out.valid, full, 0, 0, cv::INTER_NEAREST);
  out.validFraction = static_cast<double>(cv::countNonZero(out.valid)) / static_cast<double>(full.area());
  return true;
}

cv::Mat warpToCurrent(const cv::Mat& prev, const FrameMotion& m) {
  cv::Mat out;
  cv::remap(prev, out, m.mapX, m.mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

double meanAbsChange(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.size() != b.size()) return 0;
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

double compensatedChange(const cv::Mat& cur, const cv::Mat& prev, const FrameMotion& m) {
  if (cur.empty() || prev.empty() || cur.size() != prev.size() || m.valid.size() != cur.size()) return 0;
  if (m.validFraction <= 0) return 0;
  cv::Mat d;
  cv::absdiff(cur, warpToCurrent(prev, m), d);
  const cv::Scalar s = cv::mean(d, m.valid);
  double sum = 0;
  for (int c = 0; c < cur.channels(); ++c) sum += s[c];
  return sum / cur.channels();
}

const cv::Mat& TemporalSmoother::push(const cv::Mat& I, const FrameMotion* motion) {
  if (mode_ == TemporalMode::None || state_.empty() || state_.size() != I.size() || alpha_ >= 1.f) {
    state_ = I.clone();
    return state_;
  }
  if (mode_ == TemporalMode::Flow && motion && motion->valid.size() == I.size() && I.type() == CV_32F) {
    // The previous state moved into this frame; where the flow is not trusted, this frame's map.
    cv::remap(state_, warped_, motion->mapX, motion->mapY, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const float a = alpha_, b = 1.f - alpha_;
    for (int y = 0; y < I.rows; ++y) {
      const float* i = I.ptr<float>(y);
      const float* w = warped_.ptr<float>(y);
      const uchar* v = motion->valid.ptr<uchar>(y);
      float* s = state_.ptr<float>(y);
      for (int x = 0; x < I.cols; ++x) s[x] = v[x] ? a * i[x] + b * w[x] : i[x];
    }
    return state_;
  }
  cv::addWeighted(I, alpha_, state_, 1.0 - alpha_, 0.0, state_);
  return state_;
}

}  // namespace sf::video
