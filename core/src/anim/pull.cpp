// The focus pull's frame loop: runs of frames with their look-back replay, shards, chunks,
// resume, and the outputs (video, PNG and SVG sequences). Beyond the paper (issue 13).
#include "sf/anim/pull.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>

#include "../video/encoder.h"
#include "sf/base/atomic_file.h"
#include "sf/base/library_quiet.h"
#include "sf/io/image_io.h"
#include "sf/io/svg_lines.h"
#include "sf/style/style.h"

extern "C" {
#include <libavutil/rational.h>
}

namespace sf::anim {
namespace fs = std::filesystem;

namespace {
std::optional<long> wholeNumber(const std::string& s) {
  long v = 0;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || s.empty()) return std::nullopt;
  return v;
}
}  // namespace

Result<FrameRange> parseFrameRange(const std::string& text, int frameCount) {
  const auto dash = text.find('-', 1);
  const auto a = wholeNumber(dash == std::string::npos ? text : text.substr(0, dash));
  const auto b = dash == std::string::npos ? a : wholeNumber(text.substr(dash + 1));
  if (!a || !b) return Error{"--frames " + text + ": expected A-B or N (global frame numbers)"};
  if (*a < 0 || *b < *a || *b >= frameCount)
    return Error{"--frames " + text + ": must lie within 0-" + std::to_string(frameCount - 1) + ", first <= last"};
  return FrameRange{static_cast<int>(*a), static_cast<int>(*b)};
}

Result<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
  if (!i || !n) return Error{"--shard " + text + ": expected I/N (shard I of N, counted from 0)"};
  if (*n < 1 || *n > 100000 || *i < 0 || *i >= *n)
    return Error{"--shard " + text + ": I must lie in 0..N-1 and N in 1..100000"};
  return Shard{static_cast<int>(*i), static_cast<int>(*n)};
}

Result<std::optional<Shard>> shardFromSlurm(const std::function<const char*(const char*)>& getenv) {
  const char* id = getenv("SLURM_ARRAY_TASK_ID");
  const char* count = getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::optional<Shard>{};
  const char* minS = getenv("SLURM_ARRAY_TASK_MIN");
  const auto i = wholeNumber(id), n = wholeNumber(count);
  const auto lo = minS ? wholeNumber(minS) : std::optional<long>(0);
  if (!i || !n || !lo) return Error{"SLURM_ARRAY_TASK_ID/COUNT/MIN must be whole numbers"};
  SF_ASSIGN(Shard s, parseShard(std::to_string(*i - *lo) + "/" + std::to_string(*n)));
  return std::optional<Shard>(s);
}

std::vector<FrameRange> framesOf(FrameRange range, Shard shard, int chunk) {
  std::vector<FrameRange> out;
  const long n = range.count();
  if (n <= 0) return out;
  if (chunk <= 0) {
    const long a = range.first + n * shard.index / shard.count, b = range.first + n * (shard.index + 1) / shard.count - 1;
    if (b >= a) out.push_back({static_cast<int>(a), static_cast<int>(b)});
    return out;
  }
  const long chunks = (n + chunk - 1) / chunk;
  for (long c = shard.index; c < chunks; c += shard.count) {
    const long a = range.first + c * chunk;
    out.push_back({static_cast<int>(a), static_cast<int>(std::min<long>(a + chunk - 1, range.last))});
  }
  return out;
}

Result<FramePattern> FramePattern::parse(const std::string& text, const char* flag) {
  FramePattern p;
  p.text_ = text;
  const auto pc = text.find('%');
  if (pc == std::string::npos || text.find('%', pc + 1) != std::string::npos)
    return Error{std::string(flag) + " " + text + ": a numbered sequence needs one %d or %0Nd (e.g. frames/f_%05d.png)"};
  std::size_t i = pc + 1;
  int width = 0;
  if (i < text.size() && text[i] == '0') {
    ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') width = width * 10 + (text[i++] - '0');
    if (width < 1 || width > 12) return Error{std::string(flag) + " " + text + ": the width in %0Nd must be 1..12"};
  }
  if (i >= text.size() || text[i] != 'd')
    return Error{std::string(flag) + " " + text + ": a numbered sequence needs one %d or %0Nd (e.g. frames/f_%05d.png)"};
  p.prefix_ = text.substr(0, pc);
  p.suffix_ = text.substr(i + 1);
  p.width_ = width;
  if (p.suffix_.find('/') != std::string::npos)
    return Error{std::string(flag) + " " + text + ": the number must be in the file name, not a folder"};
  return p;
}

fs::path FramePattern::at(int frame) const {
  std::string n = std::to_string(frame);
  if (static_cast<int>(n.size()) < width_) n.insert(0, static_cast<std::size_t>(width_) - n.size(), '0');
  return fs::path(prefix_ + n + suffix_);
}

std::vector<int> FramePattern::existing() const {
  std::vector<int> out;
  const fs::path pre(prefix_);
  const fs::path dir = pre.has_filename() ? pre.parent_path() : pre;
  const std::string stem = pre.has_filename() ? pre.filename().string() : "";
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? fs::path(".") : dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= stem.size() + suffix_.size() || name.compare(0, stem.size(), stem) != 0 ||
        name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0)
      continue;
    const std::string digits = name.substr(stem.size(), name.size() - stem.size() - suffix_.size());
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    if (width_ > 0 && static_cast<int>(digits.size()) < width_) continue;
    if (const auto v = wholeNumber(digits); v && *v <= 1000000000) out.push_back(static_cast<int>(*v));
  }
  std::sort(out.begin(), out.end());
  return out;
}

int lookBackFrames(const Timeline& tl) {
  const auto& table = style::styleParams();
  float slowest = 1.f;
  bool hysteresis = false;
  // The base style and every keyed value of the two parameters that set the window.
  auto setup = tl.setupAt(0);
  if (setup) {
    slowest = setup->style.lineTemporalRate;
    hysteresis = setup->style.lineHysteresis;
  }
  for (const auto& k : tl.animation().keys) {
    style::Style probe;
    if (k.set.contains("lines.temporal_rate") &&
        table.set(probe, *table.find("lines.temporal_rate"), k.set["lines.temporal_rate"]).ok())
      slowest = std::min(slowest, probe.lineTemporalRate);
    if (k.set.contains("lines.hysteresis") && table.set(probe, *table.find("lines.hysteresis"), k.set["lines.hysteresis"]).ok())
      hysteresis = hysteresis || probe.lineHysteresis;
  }
  return hysteresis ? lines::TemporalVisibility::lookBackFrames(slowest) : 0;
}

namespace {
using Clock = std::chrono::steady_clock;

Result<frame::FrameSpec> specAt(const Timeline& tl, const PullJob& job, int f) {
  SF_ASSIGN(frame::RenderSetup s, tl.setupAt(f));
  frame::FrameSpec spec = frame::frameSpecFor(s);
  spec.msaa = job.msaa;
  spec.lines = job.lines;
  spec.wantStrokes = job.svg.has_value();
  return spec;
}

bool frameDone(const PullJob& job, int f) {
  std::error_code ec;
  if (job.png && !fs::exists(job.png->at(f), ec)) return false;
  if (job.svg && !fs::exists(job.svg->at(f), ec)) return false;
  return job.png || job.svg;
}

AVRational rateOf(double fps) { return av_d2q(fps, 100000); }

// libx264 prints its statistics when closed: closed in a quiet scope.
struct QuietClose {
  void operator()(video::VideoEncoder* e) const {
    LibraryQuiet quiet;
    delete e;
  }
};
using Encoder = std::unique_ptr<video::VideoEncoder, QuietClose>;
// An encoder call (open, write, finish) with FFmpeg's and libx264's own lines silenced.
template <class F>
Status quietly(F&& f) {
  LibraryQuiet quiet;
  return f();
}
}  // namespace

Result<PullReport> renderPull(frame::Renderer& renderer, const Timeline& tl, const PullJob& job,
                              const std::function<void(const PullProgress&)>& progress) {
  if (!job.video && !job.png && !job.svg) return Error{"pull: no output (give -o or --svg)"};
  if (job.video && job.resume) return Error{"--resume works with image sequences (-o 'frames/f_%05d.png'), not a video"};
  PullReport rep;
  rep.lookBack = lookBackFrames(tl);
  int total = 0;
  for (const auto& r : job.runs) total += r.count();
  const auto t0 = Clock::now();
  int rendered = 0, done = 0;

  Encoder enc;
  video::InputTiming timing;
  int64_t pts = 0;
  frame::LineHistory history;
  int previous = -2;  // the last frame this renderer drew with `history`

  auto drawFrames = [&]() -> Status {
    for (const FrameRange& run : job.runs) {
      for (int f = run.first; f <= run.last; ++f) {
        if (job.cancelled && job.cancelled()) return Error{"cancelled"};
        if (job.resume && frameDone(job, f)) {
          ++rep.skipped;
          ++done;
          continue;
        }
        if (previous != f - 1) {
          // A new run: the history of a sequential run at f, from the look-back frames alone.
          history.reset();
          for (int g = std::max(0, f - rep.lookBack); g < f; ++g) {
            SF_ASSIGN(frame::FrameSpec spec, specAt(tl, job, g));
            if (auto r = renderer.render(spec, &history); !r) return r.error();
            ++rep.replayed;
          }
        }
        SF_ASSIGN(frame::FrameSpec spec, specAt(tl, job, f));
        SF_ASSIGN(frame::Frame fr, renderer.render(spec, &history));
        previous = f;
        if (job.png) SF_TRY(io::writeImage(job.png->at(f), fr.image));
        if (job.svg) {
          io::SvgLinesOptions so;
          so.width = spec.width;
          so.height = spec.height;
          so.colour = spec.style.lineColour;
          SF_TRY(io::writeLinesSvg(job.svg->at(f), fr.lines.strokes, so));
        }
        if (enc) SF_TRY(enc->write(fr.image, pts++));
        ++rep.written;
        ++rendered;
        ++done;
        if (progress) {
          PullProgress p;
          p.done = done;
          p.total = total;
          p.frame = f;
          p.elapsedSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
          p.framesPerSecond = p.elapsedSeconds > 0 ? rendered / p.elapsedSeconds : 0;
          p.remainingSeconds = p.framesPerSecond > 0 ? (total - done) / p.framesPerSecond : 0;
          progress(p);
        }
      }
    }
    return okStatus();
  };

  if (job.video) {
    SF_ASSIGN(frame::RenderSetup s0, tl.setupAt(job.runs.empty() ? 0 : job.runs.front().first));
    timing.frameRate = rateOf(tl.fps());
    timing.timeBase = av_inv_q(timing.frameRate);
    timing.frames = total;
    const Status written = produceFileAtomic(*job.video, [&](const fs::path& tmp) -> Status {
      enc = Encoder(new video::VideoEncoder);
      SF_TRY(quietly([&] { return enc->open(tmp, cv::Size(s0.width, s0.height), timing, fs::path(), job.encoder); }));
      SF_TRY(drawFrames());
      SF_TRY(quietly([&] { return enc->finish(); }));
      rep.codec = enc->codecName();
      return okStatus();
    });
    if (!written.ok()) return written.error();
  } else {
    SF_TRY(drawFrames());
  }
  rep.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  rep.framesPerSecond = rep.seconds > 0 ? rep.written / rep.seconds : 0;
  return rep;
}

Result<EncodeReport> encodeSequence(const FramePattern& in, const fs::path& out, double fps,
                                    const video::EncoderSettings& encoder) {
  const std::vector<int> frames = in.existing();
  if (frames.empty()) return Error{"encode: no frames named like " + in.text()};
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (frames[i] != frames[i - 1] + 1)
      return Error{"encode: frame " + std::to_string(frames[i - 1] + 1) + " (" + in.at(frames[i - 1] + 1).string() +
                   ") is missing between " + std::to_string(frames.front()) + " and " + std::to_string(frames.back())};
  EncodeReport rep;
  rep.first = frames.front();
  SF_ASSIGN(cv::Mat first, io::readBgr8(in.at(frames.front()), "frame"));
  video::InputTiming timing;
  timing.frameRate = rateOf(fps);
  timing.timeBase = av_inv_q(timing.frameRate);
  timing.frames = static_cast<long>(frames.size());
  const Status written = produceFileAtomic(out, [&](const fs::path& tmp) -> Status {
    Encoder owner(new video::VideoEncoder);
    video::VideoEncoder& enc = *owner;
    SF_TRY(quietly([&] { return enc.open(tmp, first.size(), timing, fs::path(), encoder); }));
    int64_t pts = 0;
    for (int f : frames) {
      SF_ASSIGN(cv::Mat img, f == frames.front() ? Result<cv::Mat>(first) : io::readBgr8(in.at(f), "frame"));
      if (img.size() != first.size())
        return Error::at(in.at(f).string(), "is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                                ", the first frame " + std::to_string(first.cols) + "x" +
                                                std::to_string(first.rows));
      SF_TRY(enc.write(img, pts++));
    }
    SF_TRY(quietly([&] { return enc.finish(); }));
    rep.codec = enc.codecName();
    return okStatus();
  });
  if (!written.ok()) return written.error();
  rep.frames = static_cast<int>(frames.size());
  return rep;
}

}  // namespace sf::anim
