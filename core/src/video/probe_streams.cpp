// What streams a file holds, read with FFmpeg's libavformat (tests check outputs with it).
#include <algorithm>
#include <vector>

#include "av_input.h"
#include "sf/video/video_compose.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/mathematics.h>
}

namespace sf::video {

namespace fs = std::filesystem;

Result<StreamInfo> probeStreams(const fs::path& path) {
  AvInput in;
  SF_TRY(in.open(path));
  StreamInfo info;
  for (unsigned i = 0; i < in.ctx->nb_streams; ++i) {
    const auto type = in.ctx->streams[i]->codecpar->codec_type;
    info.videoStreams += type == AVMEDIA_TYPE_VIDEO;
    info.audioStreams += type == AVMEDIA_TYPE_AUDIO;
  }
  if (in.ctx->duration > 0) info.durationSec = static_cast<double>(in.ctx->duration) / AV_TIME_BASE;
  return info;
}

}  // namespace sf::video
