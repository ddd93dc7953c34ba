// A video's frames by index (Chen et al. §VI composes a video frame by frame; issue 14's image
// mode scrubs and plays one, and `stylefocus compose VIDEO --frame N` composes one frame). Frame
// i is the i-th frame that composeVideo's sequential decode meets, shown from its own time in the
// stream. Opening demuxes the video stream once (packets, no decoding) for the frames' count and
// times, which containers may misstate (an AVI's header can count frames it does not hold).
// A step forward decodes on; a jump back, or far ahead, seeks (FFmpeg seeks to the keyframe
// before the frame and decodes up to it). Where the frames' times are irregular (a phone's
// variable-rate video), a seek by frame number lands on an unknown frame: the reader seeks to a
// little before the frame's time, learns which frame it landed on from that frame's own time,
// and decodes on from there; from the start only where that fails.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/result.h"

namespace sf::video {

class FrameReader {
 public:
  // The error names the file: missing, not a video, no frame in it.
  static Result<std::unique_ptr<FrameReader>> open(const std::filesystem::path& path);
  ~FrameReader();
  FrameReader(const FrameReader&) = delete;
  FrameReader& operator=(const FrameReader&) = delete;

  // What opening found; fixed from then on, so another thread may ask while one reads.
  long frameCount() const { return static_cast<long>(times_.size()); }
  double fps() const { return fps_; }  // nominal, as composeVideo reports it
  bool regularTimes() const { return regular_; }
  double duration() const;             // the last frame's time plus its nominal length
  cv::Size size() const { return size_; }
  const std::filesystem::path& path() const { return path_; }
  // The time of frame `index` from the first frame's, in seconds; the frame shown at `seconds`
  // (the last one starting at or before it; the first before the start, the last after the end).
  double timeOf(long index) const;
  long frameAt(double seconds) const;

  // Frame `index` (from 0), BGR 8-bit, a copy of its own. An index outside the video, or a
  // frame that cannot be decoded, is an error naming the file and the frame. One thread at a time.
  Result<cv::Mat> read(long index);
  // Frames decoded (or skipped over by decoding) since opening: what a read cost.
  long framesDecoded() const { return decoded_; }

 private:
  FrameReader() = default;
  Status restart();
  // Irregular times: positions the stream at a frame at or before `index` by its time; false
  // where no seek found one (the caller restarts).
  bool seekByTime(long index);

  std::filesystem::path path_;
  std::vector<double> times_;  // per frame, presentation order
  double fps_ = 25;
  bool regular_ = true;
  cv::Size size_;

  struct Capture;
  std::unique_ptr<Capture> cap_;
  long next_ = 0;  // the index the next sequential read returns
  bool positioned_ = false;  // false after a failed read: next_ is not known
  cv::Mat last_;   // frame next_ - 1 (read again without decoding)
  double firstMs_ = 0;  // the first frame's time as the decoder states it (CAP_PROP_POS_MSEC)
  long decoded_ = 0;
};

}  // namespace sf::video
