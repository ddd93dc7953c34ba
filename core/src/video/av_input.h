// A media file opened with libavformat, its stream info read (private to core/src/video): the
// one way probeStreams, probeInputTiming and FrameReader's index open an input.
#pragma once

#include <filesystem>
#include <string>

extern "C" {
#include <libavformat/avformat.h>
}

#include "av_error.h"
#include "sf/base/result.h"

namespace sf::video {

struct AvInput {
  AVFormatContext* ctx = nullptr;
  AvInput() = default;
  AvInput(const AvInput&) = delete;
  AvInput& operator=(const AvInput&) = delete;
  ~AvInput() {
    if (ctx) avformat_close_input(&ctx);
  }
  // `cannot` begins the error when libavformat cannot open the file ("cannot open as a video").
  Status open(const std::filesystem::path& p, const std::string& cannot = "cannot open") {
    path = p.string();
    int r = avformat_open_input(&ctx, path.c_str(), nullptr, nullptr);
    if (r < 0) return Error::at(path, cannot + ": " + avError(r));
    r = avformat_find_stream_info(ctx, nullptr);
    if (r < 0) return Error::at(path, "cannot read stream info: " + avError(r));
    return okStatus();
  }
  // The best video stream's index.
  Result<int> videoStream() const {
    const int i = av_find_best_stream(ctx, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (i < 0) return Error::at(path, "has no video stream");
    return i;
  }
  std::string path;
};

}  // namespace sf::video
