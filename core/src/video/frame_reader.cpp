// Chen et al. §VI composes a video frame by frame; this reads one frame of it by index, for the
// studio's scrubbing (issue 14) and `stylefocus compose VIDEO --frame N`. Beyond the paper.
#include "sf/video/frame_reader.h"

#include <algorithm>
#include <cmath>

#include <opencv2/videoio.hpp>

extern "C" {
#include <libavformat/avformat.h>
}

#include "av_input.h"
#include "encoder.h"
#include "sf/base/input_file.h"
#include "sf/base/library_quiet.h"

namespace sf::video {

namespace fs = std::filesystem;

namespace {

// A jump ahead of up to this many frames decodes on rather than seeks: a seek decodes from the
// keyframe before the frame anyway, and a scrub's small steps stay sequential.
constexpr long kDecodeAhead = 48;

struct StreamIndex {
  std::vector<int64_t> pts;  // per frame, sorted (presentation order), in timing.timeBase
  InputTiming timing;        // as composeVideo probes it
};

// The video stream's packets, demuxed without decoding: one frame each (empty packets, which
// some AVI writers leave for dropped frames, hold none).
Result<StreamIndex> indexStream(const fs::path& path) {
  AvInput in;
  SF_TRY(in.open(path, "cannot open as a video"));
  SF_ASSIGN(const int v, in.videoStream());
  AVFormatContext* ctx = in.ctx;
  StreamIndex ix;
  ix.timing = streamTiming(ctx, v);
  AVPacket* pkt = av_packet_alloc();
  if (!pkt) return Error{"out of memory"};
  bool known = true;
  while (av_read_frame(ctx, pkt) >= 0) {
    if (pkt->stream_index == v && pkt->size > 0) {
      int64_t t = pkt->pts != AV_NOPTS_VALUE ? pkt->pts : pkt->dts;
      if (t == AV_NOPTS_VALUE) known = false;
      ix.pts.push_back(t);
    }
    av_packet_unref(pkt);
  }
  av_packet_free(&pkt);
  if (!known) {
    // No times in the stream (raw elementary streams): frames at the nominal rate.
    const double perFrame = 1.0 / (av_q2d(ix.timing.frameRate) * av_q2d(ix.timing.timeBase));
    for (std::size_t i = 0; i < ix.pts.size(); ++i) ix.pts[i] = std::llround(static_cast<double>(i) * perFrame);
  }
  std::sort(ix.pts.begin(), ix.pts.end());
  return ix;
}

}  // namespace

struct FrameReader::Capture {
  cv::VideoCapture cap;
};

FrameReader::~FrameReader() = default;

Result<std::unique_ptr<FrameReader>> FrameReader::open(const fs::path& path) {
  SF_TRY(checkInputFile(path));
  std::unique_ptr<FrameReader> r(new FrameReader);
  r->path_ = path;
  Result<StreamIndex> ix = Error{""};
  {
    LibraryQuiet quiet;
    ix = indexStream(path);
  }
  if (!ix) return ix.error();
  if (ix->pts.empty()) return Error::at(path.string(), "no frame could be read from the video");
  r->fps_ = av_q2d(ix->timing.frameRate);
  const double tb = av_q2d(ix->timing.timeBase), step = 1.0 / r->fps_;
  for (int64_t p : ix->pts) r->times_.push_back(static_cast<double>(p - ix->pts.front()) * tb);
  // Regular: frame i starts at i / fps (to a quarter frame), as a seek by frame number assumes.
  for (std::size_t i = 0; i < r->times_.size() && r->regular_; ++i)
    r->regular_ = std::abs(r->times_[i] - static_cast<double>(i) * step) < 0.25 * step;
  r->cap_ = std::make_unique<Capture>();
  SF_TRY(r->restart());
  SF_ASSIGN(cv::Mat first, r->read(0));
  r->size_ = first.size();
  r->firstMs_ = r->cap_->cap.get(cv::CAP_PROP_POS_MSEC);
  return r;
}

bool FrameReader::seekByTime(long index) {
  // OpenCV seeks by a frame number it maps to a time at the nominal rate, and on a variable-rate
  // stream lands seconds away from it (and not monotonically). So: a frame number a little before
  // the frame's time, then, while it lands past the frame, back by the overshoot and a margin.
  const double target = times_[static_cast<std::size_t>(index)];
  long guess = static_cast<long>(std::floor(target * fps_)) - 2;
  for (int attempt = 0; attempt < 6; ++attempt) {
    if (guess <= 0) return false;
    LibraryQuiet quiet;
    if (!cap_->cap.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(guess)) || !cap_->cap.grab()) return false;
    ++decoded_;
    // Which frame this is: the one whose time the decoder states, to half a millisecond.
    const double t = (cap_->cap.get(cv::CAP_PROP_POS_MSEC) - firstMs_) / 1000.0;
    const auto it = std::lower_bound(times_.begin(), times_.end(), t - 5e-4);
    if (it == times_.end() || std::abs(*it - t) > 5e-4) return false;
    const long at = static_cast<long>(it - times_.begin());
    if (at > index) {  // landed past it: further back
      guess -= static_cast<long>(std::ceil((t - target) * fps_)) + 2 * (attempt + 1);
      continue;
    }
    next_ = at + 1;
    positioned_ = true;
    last_.release();
    if (at == index) {
      cv::Mat f;
      if (!cap_->cap.retrieve(f) || f.empty()) return false;
      last_ = f;
    }
    return true;
  }
  return false;
}

double FrameReader::duration() const { return times_.back() + 1.0 / fps_; }

double FrameReader::timeOf(long index) const {
  return times_[static_cast<std::size_t>(std::clamp(index, 0L, frameCount() - 1))];
}

long FrameReader::frameAt(double seconds) const {
  if (!(seconds > 0)) return 0;  // NaN too
  // A frame's own time shows it, whatever the rounding of its time.
  const auto it = std::upper_bound(times_.begin(), times_.end(), seconds + 1e-9);
  return std::max(0L, static_cast<long>(it - times_.begin()) - 1);
}

Status FrameReader::restart() {
  {
    // FFmpeg only, as composeVideo reads it (GStreamer would print its own warnings).
    LibraryQuiet quiet;
    cap_->cap.open(path_.string(), cv::CAP_FFMPEG);
  }
  if (!cap_->cap.isOpened()) return Error::at(path_.string(), "cannot open as a video");
  next_ = 0;
  positioned_ = true;
  last_.release();
  return okStatus();
}

Result<cv::Mat> FrameReader::read(long index) {
  const auto where = [&] { return "frame " + std::to_string(index); };
  if (index < 0 || index >= frameCount())
    return Error::at(path_.string(), where() + ": outside the video (frames 0.." + std::to_string(frameCount() - 1) + ")");
  if (index == next_ - 1 && !last_.empty()) return last_.clone();
  if (!positioned_ || index < next_ || index > next_ + kDecodeAhead) {
    if (index < kDecodeAhead) {
      SF_TRY(restart());  // from the start, exactly
    } else if (!regular_) {
      if (!seekByTime(index)) SF_TRY(restart());
      if (index == next_ - 1 && !last_.empty()) return last_.clone();
    } else {
      LibraryQuiet quiet;
      const bool ok = cap_->cap.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index));
      if (!ok) return Error::at(path_.string(), where() + ": cannot seek to it");
      next_ = index;
      last_.release();
    }
  }
  cv::Mat f;
  {
    LibraryQuiet quiet;  // a damaged stream makes FFmpeg print a line per bad packet
    while (next_ < index && cap_->cap.grab()) {
      ++next_;
      ++decoded_;
    }
    if (next_ == index && cap_->cap.read(f) && !f.empty()) {
      ++next_;
      ++decoded_;
    } else {
      f.release();
    }
  }
  if (f.empty()) {
    positioned_ = false;  // where the stream stands is unknown: the next read starts again
    return Error::at(path_.string(), where() + ": could not be decoded");
  }
  last_ = f;
  return f.clone();
}

}  // namespace sf::video
