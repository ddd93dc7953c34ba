// H.264 (libx264, yuv420p) through libavcodec, muxed by libavformat with the input's audio.
#include "encoder.h"

#include "av_error.h"
#include "av_input.h"

#include <vector>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace sf::video {

namespace fs = std::filesystem;

Result<InputTiming> probeInputTiming(const fs::path& input) {
  AvInput in;
  SF_TRY(in.open(input, "cannot open as a video"));
  SF_ASSIGN(const int i, in.videoStream());
  return streamTiming(in.ctx, i);
}

InputTiming streamTiming(AVFormatContext* ctx, int stream) {
  AVStream* s = ctx->streams[stream];
  InputTiming t;
  if (s->time_base.num > 0 && s->time_base.den > 0) t.timeBase = s->time_base;
  const AVRational fr = av_guess_frame_rate(ctx, s, nullptr);
  if (fr.num > 0 && fr.den > 0) t.frameRate = fr;
  t.frames = static_cast<long>(s->nb_frames);
  return t;
}

Result<std::string> videoEncoderFor(const fs::path& output) {
  const AVOutputFormat* f = av_guess_format(nullptr, output.filename().string().c_str(), nullptr);
  if (!f) return Error::at(output.string(), "FFmpeg has no muxer for \"" + output.extension().string() + "\"");
  // 1: the container can hold H.264; 0: it cannot; negative: it does not say (MPEG program and
  // transport streams can; Ogg cannot).
  const int q = avformat_query_codec(f, AV_CODEC_ID_H264, FF_COMPLIANCE_NORMAL);
  const std::string fmt = f->name;
  if (q == 1 || (q < 0 && (fmt == "mpeg" || fmt == "mpegts" || fmt == "vob"))) {
    if (const AVCodec* c = avcodec_find_encoder_by_name("libx264")) return std::string(c->name);
    if (const AVCodec* c = avcodec_find_encoder(AV_CODEC_ID_H264)) return std::string(c->name);
  }
  if (f->video_codec != AV_CODEC_ID_NONE)
    if (const AVCodec* c = avcodec_find_encoder(f->video_codec)) return std::string(c->name);
  return Error::at(output.string(), std::string("this FFmpeg has no video encoder for the ") + f->name + " container");
}

struct VideoEncoder::Impl {
  fs::path output;
  AVFormatContext* out = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* vst = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  cv::Size size, encSize;
  int64_t lastPts = INT64_MIN;
  AVRational inTimeBase{1, 25};
  bool headerWritten = false;
  // Audio: copied packet by packet, interleaved by time with the video.
  AVFormatContext* ain = nullptr;
  struct AudioMap {
    int in, out;
  };
  std::vector<AudioMap> audio;
  AVPacket* apkt = nullptr;
  bool audioPending = false;  // apkt holds a packet not yet written
  bool audioDone = true;

  ~Impl() {
    if (out) {
      if (!(out->oformat->flags & AVFMT_NOFILE) && out->pb) avio_closep(&out->pb);
      avformat_free_context(out);
    }
    avcodec_free_context(&enc);
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&pkt);
    av_packet_free(&apkt);
    if (ain) avformat_close_input(&ain);
  }

  const AudioMap* mapOf(int inIndex) const {
    for (const auto& m : audio)
      if (m.in == inIndex) return &m;
    return nullptr;
  }
  // Reads the next audio packet of a copied stream into apkt.
  void readAudio() {
    audioPending = false;
    while (!audioDone) {
      if (av_read_frame(ain, apkt) < 0) {
        audioDone = true;
        return;
      }
      if (mapOf(apkt->stream_index)) {
        audioPending = true;
        return;
      }
      av_packet_unref(apkt);
    }
  }
  static double seconds(int64_t t, AVRational tb) { return static_cast<double>(t) * av_q2d(tb); }
  // Writes the audio packets that start before `untilSec` (all of them when infinite).
  Status writeAudioUntil(double untilSec) {
    while (audioPending) {
      AVStream* is = ain->streams[apkt->stream_index];
      const int64_t t = apkt->dts != AV_NOPTS_VALUE ? apkt->dts : apkt->pts;
      if (t != AV_NOPTS_VALUE && seconds(t, is->time_base) > untilSec) return okStatus();
      const AudioMap* m = mapOf(apkt->stream_index);
      AVStream* os = out->streams[m->out];
      av_packet_rescale_ts(apkt, is->time_base, os->time_base);
      apkt->stream_index = m->out;
      apkt->pos = -1;
      const int r = av_interleaved_write_frame(out, apkt);
      if (r < 0) return Error::at(output.string(), "cannot write an audio packet: " + avError(r));
      readAudio();
    }
    return okStatus();
  }
  // Sends `f` (nullptr: flush) and writes what the encoder gives back.
  Status encode(AVFrame* f) {
    int r = avcodec_send_frame(enc, f);
    if (r < 0) return Error::at(output.string(), "cannot encode a frame: " + avError(r));
    for (;;) {
      r = avcodec_receive_packet(enc, pkt);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return okStatus();
      if (r < 0) return Error::at(output.string(), "cannot encode a frame: " + avError(r));
      SF_TRY(writeAudioUntil(seconds(pkt->dts != AV_NOPTS_VALUE ? pkt->dts : pkt->pts, enc->time_base)));
      av_packet_rescale_ts(pkt, enc->time_base, vst->time_base);
      pkt->stream_index = vst->index;
      r = av_interleaved_write_frame(out, pkt);
      if (r < 0) return Error::at(output.string(), "cannot write a video packet: " + avError(r));
    }
  }
};

VideoEncoder::VideoEncoder() : impl_(std::make_unique<Impl>()) {}
VideoEncoder::~VideoEncoder() = default;

bool VideoEncoder::audioKept() const { return !impl_->audio.empty(); }
std::string VideoEncoder::codecName() const { return impl_->enc ? impl_->enc->codec->name : ""; }

Status VideoEncoder::open(const fs::path& output, cv::Size size, const InputTiming& timing,
                          const fs::path& audioSource, const EncoderSettings& st) {
  Impl& m = *impl_;
  m.output = output;
  const std::string where = output.string();
  auto encName = videoEncoderFor(output);
  if (!encName) return encName.error();
  const AVCodec* codec = avcodec_find_encoder_by_name(encName->c_str());
  if (!codec) return Error::at(where, "no encoder " + *encName);
  int r = avformat_alloc_output_context2(&m.out, nullptr, nullptr, output.string().c_str());
  if (r < 0 || !m.out) return Error::at(where, "unknown output container: " + avError(r));

  // yuv420p halves the chroma: odd sizes get one replicated column / row (right, bottom).
  m.size = size;
  m.encSize = {size.width + (size.width & 1), size.height + (size.height & 1)};
  m.enc = avcodec_alloc_context3(codec);
  if (!m.enc) return Error::at(where, "cannot allocate the encoder");
  m.enc->width = m.encSize.width;
  m.enc->height = m.encSize.height;
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  // The frames keep the input's pts in its time base, except in AVI, whose time base is its
  // frame rate (a tick per frame: 1/12800 would claim 12,800 fps and pad with empty frames).
  m.inTimeBase = timing.timeBase;
  const bool tickPerFrame = std::string(m.out->oformat->name) == "avi";
  m.enc->time_base = tickPerFrame ? av_inv_q(timing.frameRate) : timing.timeBase;
  m.enc->framerate = timing.frameRate;
  m.enc->sample_aspect_ratio = {1, 1};
  m.enc->color_range = AVCOL_RANGE_MPEG;  // swscale's default: BT.601, limited range
  m.enc->colorspace = AVCOL_SPC_SMPTE170M;
  m.enc->color_primaries = AVCOL_PRI_SMPTE170M;
  m.enc->color_trc = AVCOL_TRC_SMPTE170M;
  if (m.out->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = nullptr;
  const std::string name = codec->name;
  if (name == "libx264") {
    av_dict_set(&opts, "preset", st.preset.c_str(), 0);
    av_dict_set(&opts, "crf", std::to_string(st.crf).c_str(), 0);
  } else if (name == "libvpx-vp9") {
    av_dict_set(&opts, "crf", "32", 0);
    av_dict_set(&opts, "b", "0", 0);
    av_dict_set(&opts, "deadline", "good", 0);
    av_dict_set(&opts, "cpu-used", "4", 0);
    av_dict_set(&opts, "row-mt", "1", 0);
  } else {
    m.enc->flags |= AV_CODEC_FLAG_QSCALE;  // e.g. Theora, MPEG-1/2: a constant quality
    m.enc->global_quality = FF_QP2LAMBDA * 4;
  }
  r = avcodec_open2(m.enc, codec, &opts);
  av_dict_free(&opts);
  if (r < 0) return Error::at(where, "cannot open the " + name + " encoder: " + avError(r));

  m.vst = avformat_new_stream(m.out, nullptr);
  if (!m.vst) return Error::at(where, "cannot add a stream");
  avcodec_parameters_from_context(m.vst->codecpar, m.enc);
  m.vst->time_base = m.enc->time_base;  // a muxer may refine it (MP4's timescale); AVI keeps it
  m.vst->avg_frame_rate = timing.frameRate;
  m.vst->r_frame_rate = timing.frameRate;
  m.vst->sample_aspect_ratio = m.enc->sample_aspect_ratio;

  // The source's audio streams, when the container can hold them (else an error: use .mkv).
  if (!audioSource.empty() && avformat_open_input(&m.ain, audioSource.string().c_str(), nullptr, nullptr) >= 0 &&
      avformat_find_stream_info(m.ain, nullptr) >= 0) {
    for (unsigned i = 0; i < m.ain->nb_streams; ++i) {
      AVStream* s = m.ain->streams[i];
      if (s->codecpar->codec_type != AVMEDIA_TYPE_AUDIO) continue;
      if (avformat_query_codec(m.out->oformat, s->codecpar->codec_id, FF_COMPLIANCE_NORMAL) == 0)
        return Error::at(where, std::string("the container cannot hold the ") + avcodec_get_name(s->codecpar->codec_id) +
                                    " audio stream; use .mkv or .mov");
      AVStream* o = avformat_new_stream(m.out, nullptr);
      if (!o) return Error::at(where, "cannot add a stream");
      avcodec_parameters_copy(o->codecpar, s->codecpar);
      o->codecpar->codec_tag = 0;
      o->time_base = s->time_base;
      m.audio.push_back({static_cast<int>(i), o->index});
    }
  }
  if (!(m.out->oformat->flags & AVFMT_NOFILE)) {
    r = avio_open(&m.out->pb, output.string().c_str(), AVIO_FLAG_WRITE);
    if (r < 0) return Error::at(where, "cannot open for writing: " + avError(r));
  }
  // MP4 / MOV: the index (moov) before the data, so a browser starts playing while it loads.
  AVDictionary* muxOpts = nullptr;
  const std::string fmtName = m.out->oformat->name;
  if (fmtName == "mp4" || fmtName == "mov" || fmtName == "ipod") av_dict_set(&muxOpts, "movflags", "+faststart", 0);
  r = avformat_write_header(m.out, &muxOpts);
  av_dict_free(&muxOpts);
  if (r < 0) return Error::at(where, "cannot write the header: " + avError(r));
  m.headerWritten = true;

  m.sws = sws_getContext(m.encSize.width, m.encSize.height, AV_PIX_FMT_BGR24, m.encSize.width, m.encSize.height,
                         AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_ACCURATE_RND, nullptr, nullptr,
                         nullptr);
  m.frame = av_frame_alloc();
  m.pkt = av_packet_alloc();
  m.apkt = av_packet_alloc();
  if (!m.sws || !m.frame || !m.pkt || !m.apkt) return Error::at(where, "cannot allocate the converter");
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = m.encSize.width;
  m.frame->height = m.encSize.height;
  r = av_frame_get_buffer(m.frame, 0);
  if (r < 0) return Error::at(where, "cannot allocate a frame: " + avError(r));
  m.audioDone = m.audio.empty();
  m.readAudio();
  return okStatus();
}

Status VideoEncoder::write(const cv::Mat& bgr, int64_t pts) {
  Impl& m = *impl_;
  if (!m.enc) return Error{"video: the encoder is not open"};
  if (bgr.type() != CV_8UC3 || bgr.size() != m.size)
    return Error::at(m.output.string(), "a frame of another size or type than the first");
  cv::Mat src = bgr;
  if (m.encSize != m.size)
    cv::copyMakeBorder(bgr, src, 0, m.encSize.height - m.size.height, 0, m.encSize.width - m.size.width,
                       cv::BORDER_REPLICATE);
  else if (!src.isContinuous())
    src = src.clone();
  int r = av_frame_make_writable(m.frame);
  if (r < 0) return Error::at(m.output.string(), "cannot reuse a frame: " + avError(r));
  const uint8_t* srcData[1] = {src.data};
  const int srcStride[1] = {static_cast<int>(src.step[0])};
  sws_scale(m.sws, srcData, srcStride, 0, src.rows, m.frame->data, m.frame->linesize);
  pts = av_rescale_q(pts, m.inTimeBase, m.enc->time_base);
  if (pts <= m.lastPts) pts = m.lastPts + 1;  // strictly increasing, as encoders require
  m.lastPts = pts;
  m.frame->pts = pts;
  return m.encode(m.frame);
}

Status VideoEncoder::finish() {
  Impl& m = *impl_;
  if (!m.enc || !m.headerWritten) return Error{"video: the encoder is not open"};
  SF_TRY(m.encode(nullptr));
  SF_TRY(m.writeAudioUntil(1e300));
  const int r = av_write_trailer(m.out);
  if (r < 0) return Error::at(m.output.string(), "cannot finish the file: " + avError(r));
  if (!(m.out->oformat->flags & AVFMT_NOFILE)) avio_closep(&m.out->pb);
  return okStatus();
}

}  // namespace sf::video
