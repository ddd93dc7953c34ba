// Chen et al., §VI (video): the composition applied frame by frame, with what the paper leaves
// open — temporal coherence. The importance map of each frame is smoothed over time, along the
// optical flow by default (sf/video/temporal.h), and flicker is measured with and without it.
// The frames are encoded as H.264 (libx264, yuv420p) with FFmpeg's libavcodec, keeping the
// input's time base and pts; the input's audio streams are copied (libavformat, not re-encoded).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/compose/compose.h"
#include "sf/compose/compose_job.h"
#include "sf/video/temporal.h"

namespace sf::video {

// By extension: .mp4 .m4v .mov .avi .mkv .webm .mpg .mpeg .wmv .flv .ogv .ts
bool looksLikeVideo(const std::filesystem::path& path);

// The extensions looksLikeVideo accepts, as a list for messages.
std::string videoExtensionList();
// A video output path FFmpeg can mux and encode video for, by extension; checked before any
// frame is composed.
Status checkVideoOutput(const std::filesystem::path& output);

// How the composed frames are encoded: H.264 (libx264), yuv420p, wherever the container can
// hold it (.mp4 .m4v .mov .mkv .avi .flv .ts .mpg ...); .webm gets VP9 and .ogv Theora.
struct EncoderSettings {
  int crf = 21;                  // libx264's constant rate factor (18 near lossless, 28 small)
  std::string preset = "medium"; // libx264's preset: slower ones give smaller files
};
// libx264's presets, fastest first.
const std::vector<std::string>& x264Presets();
// crf within 0..51, a preset of x264Presets(); the error names the option (--crf, --preset).
Status checkEncoderSettings(const EncoderSettings& e);

struct VideoComposeOptions {
  compose::ComposeOptions compose;
  TemporalMode temporal = TemporalMode::Flow;  // how the map is smoothed over time
  float temporalAlpha = 0.3f;  // weight of the current frame's map (1 = no smoothing)
  FlowOptions flow;            // the motion estimate (for flow smoothing and the flicker measures)
  EncoderSettings encoder;
  // The importance map of one frame (CV_32F in [0, 1], the frame's size). Required.
  std::function<Result<cv::Mat>(const cv::Mat& frame, int index)> importance;
  std::function<void(long done, long total)> progress;  // optional
  // Asked before each frame (optional): true stops with the error "cancelled", nothing written.
  std::function<bool()> cancelled;
};

// The options that compose a video as `job` composes an image — its styles, levels and settings,
// and its importance sources run on each frame — with the other fields at their defaults: what
// `stylefocus compose` and the studio's image mode both run on a video.
VideoComposeOptions videoOptionsFor(const compose::ComposeJob& job);

struct VideoReport {
  int frames = 0;
  double fps = 0;         // the input's (nominal) rate; each frame keeps its input pts
  std::string codec;      // the encoder used, e.g. "libx264"
  bool audioKept = false;
  double flickerRaw = 0;       // mean |I(t) - I(t-1)| of the per-frame maps
  double flickerSmoothed = 0;  // the same for the smoothed maps the composition used
  // Motion-compensated (previous frame warped along the input's flow, trusted pixels only):
  double flickerRawCompensated = 0;       // of the per-frame maps, in [0, 1]
  double flickerSmoothedCompensated = 0;  // of the smoothed maps
  // Of what the stylisation adds (output - input frame, so the input's own noise and what the
  // flow cannot explain cancel), in 8-bit levels per channel.
  double stylisationFlicker = 0;
  double flowValidFraction = 0;  // mean share of pixels whose flow is trusted
  double flowMsPerFrame = 0;     // motion estimate and smoothing, per frame after the first
  double measureMsPerFrame = 0;  // the motion-compensated flicker measures, per frame
};

// Reads `input`, writes `output` (format from its extension) atomically: on any error no file
// is left. A video without frames is an error.
Result<VideoReport> composeVideo(const std::filesystem::path& input,
                                 const std::filesystem::path& output,
                                 const VideoComposeOptions& options);

// What a media file holds (libavformat).
struct StreamInfo {
  int videoStreams = 0;
  int audioStreams = 0;
  double durationSec = 0;
};
Result<StreamInfo> probeStreams(const std::filesystem::path& path);

}  // namespace sf::video
