// What streams a file holds, read with FFmpeg's libavformat (tests check outputs with it).
#include <algorithm>
#include <vector>

#include "av_error.h"
#include "sf/video/video_compose.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/mathematics.h>
}

namespace sf::video {

namespace fs = std::filesystem;

namespace {
struct InputCtx {
  AVFormatContext* ctx = nullptr;
  ~InputCtx() {
    if (ctx) avformat_close_input(&ctx);
  }
};
Status openInput(const fs::path& p, InputCtx& in) {
  int r = avformat_open_input(&in.ctx, p.string().c_str(), nullptr, nullptr);
  if (r < 0) return Error::at(p.string(), "cannot open: " + avError(r));
  r = avformat_find_stream_info(in.ctx, nullptr);
  if (r < 0) return Error::at(p.string(), "cannot read stream info: " + avError(r));
  return okStatus();
}
}  // namespace

Result<StreamInfo> probeStreams(const fs::path& path) {
  InputCtx in;
  SF_TRY(openInput(path, in));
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
