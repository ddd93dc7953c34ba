// Chen et al., §VI: video composed frame by frame, with temporal smoothing of the importance
// map (the paper leaves temporal coherence open, §VII) and a flicker measure.
#include "sf/video/video_compose.h"

#include <algorithm>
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

Status checkVideoOutput(const fs::path& output) {
  if (!looksLikeVideo(output))
    return Error::at(output.string(), "the input is a video: give a video output (" + videoExtensionList() + ")");
  auto enc = videoEncoderFor(output);  // the muxer and an encoder for it, or an error
  if (!enc) return enc.error();
  return okStatus();
}

double meanAbsChange(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.size() != b.size()) return 0;
  cv::Mat d;
  cv::absdiff(a, b, d);
  return cv::mean(d)[0];
}

const cv::Mat& TemporalSmoother::push(const cv::Mat& I) {
  if (state_.empty() || state_.size() != I.size() || alpha_ >= 1.f) {
    state_ = I.clone();
  } else {
    cv::addWeighted(I, alpha_, state_, 1.0 - alpha_, 0.0, state_);
  }
  return state_;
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
  TemporalSmoother smoother(o.temporalAlpha);
  cv::Mat prevRaw, prevSmooth;
  double sumRaw = 0, sumSmooth = 0;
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
      const int index = rep.frames;
      // The frame's time in the input (OpenCV's position is its pts, from the stream's start).
      const double ms = cap.get(cv::CAP_PROP_POS_MSEC);
      const int64_t pts = index > 0 && ms <= 0 ? -1 : std::llround(ms / 1000.0 / tb);
      auto raw = o.importance(frame, index);
      if (!raw) return Error::at(input.string(), "frame " + std::to_string(index) + ": " + raw.error().message);
      const cv::Mat& I = smoother.push(*raw);
      if (index > 0) {
        sumRaw += meanAbsChange(*raw, prevRaw);
        sumSmooth += meanAbsChange(I, prevSmooth);
      }
      prevRaw = raw->clone();
      prevSmooth = I.clone();
      auto c = compose::compose(frame, I, o.compose);
      if (!c) return Error::at(input.string(), "frame " + std::to_string(index) + ": " + c.error().message);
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
  rep.audioKept = audio;
  return rep;
}

}  // namespace sf::video
