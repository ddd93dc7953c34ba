// Stream copy with FFmpeg's libavformat: the composed video stream plus the source's audio.
#include <algorithm>
#include <vector>

#include "sf/video/video_compose.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/mathematics.h>
}

namespace sf::video {

namespace fs = std::filesystem;

namespace {
std::string avError(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}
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

Status remuxWithAudio(const fs::path& videoOnly, const fs::path& audioSource,
                      const fs::path& output, bool* audioKept) {
  InputCtx vin, ain;
  SF_TRY(openInput(videoOnly, vin));
  const bool haveAudioSource = openInput(audioSource, ain).ok();

  AVFormatContext* out = nullptr;
  int r = avformat_alloc_output_context2(&out, nullptr, nullptr, output.string().c_str());
  if (r < 0 || !out) return Error::at(output.string(), "unknown output container: " + avError(r));
  struct OutGuard {
    AVFormatContext* c;
    ~OutGuard() {
      if (c && !(c->oformat->flags & AVFMT_NOFILE) && c->pb) avio_closep(&c->pb);
      avformat_free_context(c);
    }
  } guard{out};

  // Map: (input, stream) -> output stream index.
  struct Map {
    AVFormatContext* in;
    int inIndex;
    int outIndex;
  };
  std::vector<Map> maps;
  auto addStream = [&](AVFormatContext* in, int i) -> Status {
    AVStream* s = in->streams[i];
    if (avformat_query_codec(out->oformat, s->codecpar->codec_id, FF_COMPLIANCE_NORMAL) != 1)
      return Error::at(output.string(), std::string("the container cannot hold the ") +
                                            avcodec_get_name(s->codecpar->codec_id) +
                                            " stream; use .mkv or .mov");
    AVStream* o = avformat_new_stream(out, nullptr);
    if (!o) return Error::at(output.string(), "cannot add a stream");
    avcodec_parameters_copy(o->codecpar, s->codecpar);
    o->codecpar->codec_tag = 0;
    o->time_base = s->time_base;
    maps.push_back({in, i, o->index});
    return okStatus();
  };
  for (unsigned i = 0; i < vin.ctx->nb_streams; ++i)
    if (vin.ctx->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
      SF_TRY(addStream(vin.ctx, static_cast<int>(i)));
      break;
    }
  bool audio = false;
  if (haveAudioSource)
    for (unsigned i = 0; i < ain.ctx->nb_streams; ++i)
      if (ain.ctx->streams[i]->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) {
        SF_TRY(addStream(ain.ctx, static_cast<int>(i)));
        audio = true;
      }
  if (maps.empty()) return Error::at(videoOnly.string(), "no video stream was written");

  if (!(out->oformat->flags & AVFMT_NOFILE)) {
    r = avio_open(&out->pb, output.string().c_str(), AVIO_FLAG_WRITE);
    if (r < 0) return Error::at(output.string(), "cannot open for writing: " + avError(r));
  }
  r = avformat_write_header(out, nullptr);
  if (r < 0) return Error::at(output.string(), "cannot write the header: " + avError(r));

  // Merge the two inputs' packets by time.
  AVPacket* pv = av_packet_alloc();
  AVPacket* pa = av_packet_alloc();
  struct PktGuard {
    AVPacket** a;
    AVPacket** b;
    ~PktGuard() {
      av_packet_free(a);
      av_packet_free(b);
    }
  } pg{&pv, &pa};
  auto next = [&](AVFormatContext* in, AVPacket* p) -> const Map* {
    if (!in) return nullptr;
    while (av_read_frame(in, p) >= 0) {
      for (const auto& m : maps)
        if (m.in == in && m.inIndex == p->stream_index) return &m;
      av_packet_unref(p);
    }
    return nullptr;
  };
  auto secondsOf = [](const AVPacket* p, const AVStream* s) {
    const int64_t t = p->dts != AV_NOPTS_VALUE ? p->dts : p->pts;
    return t == AV_NOPTS_VALUE ? 0.0 : static_cast<double>(t) * av_q2d(s->time_base);
  };
  const Map* mv = next(vin.ctx, pv);
  const Map* ma = audio ? next(ain.ctx, pa) : nullptr;
  while (mv || ma) {
    bool takeVideo = mv && (!ma || secondsOf(pv, vin.ctx->streams[mv->inIndex]) <=
                                        secondsOf(pa, ain.ctx->streams[ma->inIndex]));
    AVPacket* p = takeVideo ? pv : pa;
    const Map* m = takeVideo ? mv : ma;
    AVStream* is = m->in->streams[m->inIndex];
    AVStream* os = out->streams[m->outIndex];
    av_packet_rescale_ts(p, is->time_base, os->time_base);
    p->stream_index = m->outIndex;
    p->pos = -1;
    r = av_interleaved_write_frame(out, p);
    if (r < 0) return Error::at(output.string(), "cannot write a packet: " + avError(r));
    if (takeVideo) mv = next(vin.ctx, pv);
    else ma = next(ain.ctx, pa);
  }
  r = av_write_trailer(out);
  if (r < 0) return Error::at(output.string(), "cannot finish the file: " + avError(r));
  if (audioKept) *audioKept = audio;
  return okStatus();
}

}  // namespace sf::video
