// The composed frames encoded with FFmpeg's libavcodec (H.264 through libx264, yuv420p) and
// muxed with libavformat together with the input's audio streams (copied, not re-encoded).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/video/video_compose.h"

extern "C" {
#include <libavutil/rational.h>
}

struct AVFormatContext;

namespace sf::video {

// The input's first video stream as libavformat sees it.
struct InputTiming {
  AVRational timeBase{1, 25};   // of the stream: composed frames keep their pts in it
  AVRational frameRate{25, 1};  // av_guess_frame_rate (nominal; the pts carry the truth)
  long frames = 0;              // as the container states it (0 when unknown)
};
Result<InputTiming> probeInputTiming(const std::filesystem::path& input);
// The same for stream `stream` of an input already open.
InputTiming streamTiming(AVFormatContext* ctx, int stream);

// The video codec written to a container: H.264 where it can hold it, else the container's own
// (VP9 for .webm, Theora for .ogv). The name of the encoder, or an error naming the container.
Result<std::string> videoEncoderFor(const std::filesystem::path& output);

class VideoEncoder {
 public:
  VideoEncoder();
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Opens `output` (container from its extension) for frames of `size`; copies every audio
  // stream of `audioSource` when it has any (sets audioKept).
  Status open(const std::filesystem::path& output, cv::Size size, const InputTiming& timing,
              const std::filesystem::path& audioSource, const EncoderSettings& settings);
  // A BGR 8-bit frame of the size given to open; pts in the input stream's time base.
  Status write(const cv::Mat& bgr, int64_t pts);
  // Flushes the encoder and the remaining audio, writes the trailer.
  Status finish();
  bool audioKept() const;
  std::string codecName() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sf::video
