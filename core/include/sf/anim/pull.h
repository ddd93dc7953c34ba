// The focus pull rendered (issue 13; beyond the paper): the frames of a timeline
// (sf/anim/timeline.h) written as a video (H.264, the project's one encoder), a numbered PNG
// sequence and/or an SVG per frame of the visible stylized lines, over any sub-range, split for
// render farms (shards, chunks) and resumable.
//
// A frame does not depend on how the range was split: the one state carried from frame to frame,
// the line history, is a function of the last few frames alone (sf/lines/temporal_visibility.h),
// so each run of consecutive frames first replays lookBack frames before its first (rendered, not
// written). A frame written is complete: each file is written to a temporary name and renamed.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sf/anim/timeline.h"
#include "sf/base/result.h"
#include "sf/frame/renderer.h"
#include "sf/video/video_compose.h"

namespace sf::anim {

// Global frame numbers, inclusive.
struct FrameRange {
  int first = 0, last = -1;
  int count() const { return last >= first ? last - first + 1 : 0; }
  bool operator==(const FrameRange&) const = default;
};
// "A-B" or "N" (--frames), within 0..frameCount-1; errors name the flag.
Result<FrameRange> parseFrameRange(const std::string& text, int frameCount);

// Shard `index` of `count` (0-based).
struct Shard {
  int index = 0, count = 1;
};
// "I/N" (--shard), 0 <= I < N.
Result<Shard> parseShard(const std::string& text);
// SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT (the index counted from SLURM_ARRAY_TASK_MIN when
// set), from `getenv`; nothing when they are unset.
Result<std::optional<Shard>> shardFromSlurm(const std::function<const char*(const char*)>& getenv);

// The runs of frames a shard renders. Without chunks (chunk <= 0), shard I takes the I-th of N
// contiguous, near-equal parts of the range; with chunks of `chunk` frames, it takes chunks I,
// I + N, I + 2N, ... Each run is rendered as an independent job would (its own look-back).
std::vector<FrameRange> framesOf(FrameRange range, Shard shard, int chunk);

// A numbered file name, printf style with one integer field: "frames/f_%05d.png".
class FramePattern {
 public:
  static Result<FramePattern> parse(const std::string& text, const char* flag);
  std::filesystem::path at(int frame) const;
  const std::string& text() const { return text_; }
  // The frame numbers of the files in the pattern's folder that it names, sorted.
  std::vector<int> existing() const;

 private:
  std::string text_, prefix_, suffix_;
  int width_ = 0;  // zero-padded digits (0: as many as needed)
};

struct PullJob {
  FrameRange range;                       // the frames to make (after shards and chunks: runs)
  std::vector<FrameRange> runs;           // filled by the caller from framesOf
  std::optional<std::filesystem::path> video;  // .mp4 etc.
  std::optional<FramePattern> png, svg;
  video::EncoderSettings encoder;         // the video's quality and speed
  int msaa = 4;
  bool lines = true;
  bool resume = false;                    // skip frames whose files all exist
  // Asked before each frame (the studio's export): true stops the job with the error
  // "cancelled"; a video is then not written at all, and every image written is whole.
  std::function<bool()> cancelled;
};

struct PullProgress {
  int done = 0, total = 0;  // frames written (or skipped) of this job
  int frame = 0;            // the global number just written
  double elapsedSeconds = 0;
  double framesPerSecond = 0;  // of the frames rendered so far
  double remainingSeconds = 0;
};

struct PullReport {
  int written = 0, skipped = 0, replayed = 0;  // replayed: rendered for the look-back only
  int lookBack = 0;
  double seconds = 0, framesPerSecond = 0;
  std::string codec;
};

// The look-back a run needs before its first frame: the temporal window's, for the slowest
// lines.temporal_rate the timeline reaches (0 without hysteresis).
int lookBackFrames(const Timeline& tl);

Result<PullReport> renderPull(frame::Renderer& renderer, const Timeline& tl, const PullJob& job,
                              const std::function<void(const PullProgress&)>& progress = {});

// `stylefocus encode`: the PNG sequence (every frame from the lowest number found to the
// highest, none missing, one size) as a video at `fps`.
struct EncodeReport {
  int frames = 0, first = 0;
  std::string codec;
};
Result<EncodeReport> encodeSequence(const FramePattern& in, const std::filesystem::path& out, double fps,
                                    const video::EncoderSettings& encoder = {});

}  // namespace sf::anim
