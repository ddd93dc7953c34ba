// Chen et al., §VI: video composed frame by frame, with temporal smoothing of the importance
// map (the paper leaves temporal coherence open, §VII) and a flicker measure.
#include "sf/video/video_compose.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <opencv2/videoio.hpp>

extern "C" {
#include <libavformat/avformat.h>
}

#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/library_quiet.h"
#include "sf/base/strings.h"
#include "encoder.h"

namespace sf::video {

namespace fs = std::filesystem;

bool looksLikeVideo(const fs::path& path) {
  static const char* kExt[] = {".mp4", ".m4v", ".mov", ".avi", ".mkv", ".webm",
                               ".mpg", ".mpeg", ".wmv", ".flv", ".ogv", ".ts"};
  const std::string e = toLower(path.extension().string());
  return std::any_of(std::begin(kExt), std::end(kExt), [&](const char* k) { return e == k; });
}

std::string videoExtensionList() { return ".mp4, .m4v, .mov, .avi, .mkv, .webm, .mpg, .mpeg, .wmv, .flv, .ogv, .ts"; }

const std::vector<std::string>& x264Presets() {
  static const std::vector<std::string> p = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                             "medium",    "slow",      "slower",   "veryslow", "placebo"};
  return p;
}

Status checkEncoderSettings(const EncoderSettings& e) {
  if (e.crf < 0 || e.crf > 51) return Error{"--crf " + std::to_string(e.crf) + ": must lie in 0..51"};
  const auto& p = x264Presets();
  if (std::find(p.begin(), p.end(), e.preset) == p.end()) {
    std::string list;
    for (const auto& n : p) list += (list.empty() ? "" : ", ") + n;
    return Error{"--preset \"" + e.preset + "\": expected one of " + list};
  }
  return okStatus();
}

Status checkVideoOutput(const fs::path& output) {
  if (!looksLikeVideo(output))
    return Error::at(output.string(), "the input is a video: give a video output (" + videoExtensionList() + ")");
  auto enc = videoEncoderFor(output);  // the muxer and an encoder for it, or an error
  if (!enc) return enc.error();
  return okStatus();
}

VideoComposeOptions videoOptionsFor(const compose::ComposeJob& job) {
  VideoComposeOptions vo;
  vo.compose = job.options;
  auto j = std::make_shared<const compose::ComposeJob>(job);
  vo.importance = [j](const cv::Mat& frame, int) { return importance::frameImportance(j->importance, frame, j->context); };
  return vo;
}

Result<VideoReport> composeVideo(const fs::path& input, const fs::path& output,
                                 const VideoComposeOptions& o) {
  if (!o.importance) return Error{"video: no importance source given"};
  if (!(o.temporalAlpha > 0.f && o.temporalAlpha <= 1.f))
    return Error{"video: temporal smoothing alpha must lie in (0, 1]"};
  SF_TRY(checkInputFile(input));
  SF_TRY(checkVideoOutput(output));
  Result<InputTiming> timing = Error{""};
  {
    LibraryQuiet quiet;
    timing = probeInputTiming(input);
  }
  if (!timing) return timing.error();
  cv::VideoCapture cap;
  {
    // FFmpeg only (GStreamer would print its own warnings and may wait on odd files).
    LibraryQuiet quiet;
    cap.open(input.string(), cv::CAP_FFMPEG);
  }
  if (!cap.isOpened()) return Error::at(input.string(), "cannot open as a video");
  const long total = static_cast<long>(cap.get(cv::CAP_PROP_FRAME_COUNT));

  VideoReport rep;
  rep.fps = av_q2d(timing->frameRate);
  TemporalSmoother smoother(o.temporalAlpha, o.temporal);
  MotionEstimator motionOf(o.flow);
  FrameMotion motion;
  cv::Mat prevRaw, prevSmooth, styled, prevStyled;
  double sumRaw = 0, sumSmooth = 0, sumRawC = 0, sumSmoothC = 0, sumStyled = 0, sumValid = 0, flowMs = 0, measureMs = 0;
  int moved = 0;  // frames with a motion estimate (all but the first)
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  cv::Mat frame;
  auto readFrame = [&] {
    LibraryQuiet quiet;  // a damaged stream makes FFmpeg print a line per bad packet
    return cap.read(frame);
  };
  const double tb = av_q2d(timing->timeBase);
  bool audio = false;
  // The frames are encoded straight into the (atomic) output, with the input's audio copied.
  fs::path staged;  // errors name `output`, not the temporary file written
  auto encodeAll = [&](const fs::path& tmp) -> Status {
    staged = tmp;
    // libx264 prints its statistics when closed: that too happens in a quiet scope.
    auto closeQuietly = [](VideoEncoder* e) {
      LibraryQuiet quiet;
      delete e;
    };
    std::unique_ptr<VideoEncoder, decltype(closeQuietly)> enc(new VideoEncoder, closeQuietly);
    while (readFrame()) {
      if (frame.empty()) break;
      if (o.cancelled && o.cancelled()) return Error{"cancelled"};
      const int index = rep.frames;
      // The frame's time in the input (OpenCV's position is its pts, from the stream's start).
      const double ms = cap.get(cv::CAP_PROP_POS_MSEC);
      const int64_t pts = index > 0 && ms <= 0 ? -1 : std::llround(ms / 1000.0 / tb);
      auto raw = o.importance(frame, index);
      if (!raw) return Error::at(input.string(), "frame " + std::to_string(index) + ": " + raw.error().message);
      // The motion from the previous frame (also measured under ema and none, for the
      // motion-compensated flicker) and the smoothed map, timed together.
      const auto t0 = std::chrono::steady_clock::now();
      const bool hasMotion = motionOf.push(frame, motion);
      const cv::Mat& I = smoother.push(*raw, hasMotion ? &motion : nullptr);
      if (hasMotion) flowMs += since(t0);
      if (index > 0) {
        sumRaw += meanAbsChange(*raw, prevRaw);
        sumSmooth += meanAbsChange(I, prevSmooth);
      }
      auto t1 = std::chrono::steady_clock::now();
      if (hasMotion) {
        sumRawC += compensatedChange(*raw, prevRaw, motion);
        sumSmoothC += compensatedChange(I, prevSmooth, motion);
        sumValid += motion.validFraction;
        measureMs += since(t1);
      }
      prevRaw = raw->clone();
      prevSmooth = I.clone();
      auto c = compose::compose(frame, I, o.compose);
      if (!c) return Error::at(input.string(), "frame " + std::to_string(index) + ": " + c.error().message);
      // What the stylisation adds to the frame (output - input), compared along the motion.
      t1 = std::chrono::steady_clock::now();
      cv::subtract(*c, frame, styled, cv::noArray(), CV_16SC3);
      if (hasMotion) {
        sumStyled += compensatedChange(styled, prevStyled, motion);
        ++moved;
      }
      std::swap(styled, prevStyled);
      measureMs += since(t1);
      if (index == 0) {
        const auto bytes = static_cast<std::uint64_t>(c->total()) * 3 * 24;  // frame, map, style layers
        SF_TRY(checkMemoryEstimate(bytes, "composing frames of " + std::to_string(c->cols) + "x" + std::to_string(c->rows)));
        LibraryQuiet quiet;
        SF_TRY(enc->open(tmp, c->size(), *timing, input, o.encoder));
      }
      {
        LibraryQuiet quiet;
        SF_TRY(enc->write(*c, pts));  // a pts not after the last one becomes last + 1
      }
      ++rep.frames;
      if (o.progress) o.progress(rep.frames, std::max(total, static_cast<long>(rep.frames)));
    }
    if (rep.frames == 0) return Error::at(input.string(), "the video has no frames");
    LibraryQuiet quiet;
    SF_TRY(enc->finish());
    audio = enc->audioKept();
    rep.codec = enc->codecName();
    return okStatus();
  };
  if (Status st = produceFileAtomic(output, encodeAll); !st.ok()) {
    std::string msg = st.error().message;
    if (const std::string t = staged.string(); !t.empty())
      for (auto at = msg.find(t); at != std::string::npos; at = msg.find(t, at + output.string().size()))
        msg.replace(at, t.size(), output.string());
    return Error{msg};
  }
  if (rep.frames > 1) {
    rep.flickerRaw = sumRaw / (rep.frames - 1);
    rep.flickerSmoothed = sumSmooth / (rep.frames - 1);
  }
  if (moved > 0) {
    rep.flickerRawCompensated = sumRawC / moved;
    rep.flickerSmoothedCompensated = sumSmoothC / moved;
    rep.stylisationFlicker = sumStyled / moved;
    rep.flowValidFraction = sumValid / moved;
    rep.flowMsPerFrame = flowMs / moved;
    rep.measureMsPerFrame = measureMs / moved;
  }
  rep.audioKept = audio;
  return rep;
}

}  // namespace sf::video
