// Image mode's preview (issue 14; the composition is Chen et al.'s, §IV-V): what the studio's
// background job makes of the document — the input opened when the UI holds none yet, a video's
// frame at the playhead read when it is not the one held, the composition as `stylefocus compose`
// makes it (the job image_job.h states), and what the canvas shows: the picture, the result, the
// importance map and the per-style weights, shrunk to the canvas and in BGRA, so that the UI
// thread only uploads them. No GL, no ImGui.
#pragma once

#include <filesystem>
#include <memory>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/compose/compose_job.h"
#include "sf/studio/document.h"
#include "sf/video/frame_reader.h"

namespace sf::studio {

// The input as the UI holds it: a photo, or a video's reader and the frame its picture is. An
// empty picture (and no reader): not opened yet.
struct HeldInput {
  cv::Mat picture;  // BGR 8-bit, full size
  std::shared_ptr<video::FrameReader> reader;
  long frame = 0;
};

struct ImagePreview {
  bool opened = false;   // this preview opened the input (or tried to)
  HeldInput input;       // the input after it: what was composed
  bool inputChanged = false;  // input.picture is another picture than the one held
  cv::Mat shownPhoto, image, importance, weights;  // BGRA, at most the canvas's long side
  Status status = okStatus();  // an error: the preview as far as it got (the input as opened)
};

// The preview of `doc` at the playhead `time` (a video's frame there), from what the UI holds;
// the canvas pictures fit `shownPx` pixels on their long side. Painted strokes go through
// `strokesFile` (image_job.h). Thread-safe for one call per reader at a time.
ImagePreview makeImagePreview(const ImageDoc& doc, double time, HeldInput held, int shownPx,
                              const std::filesystem::path& strokesFile);

// The input's picture: a photo, or a video's frame `frame` read by a reader of its own — what an
// export composes. Errors name the file (and the frame).
Result<cv::Mat> inputPicture(const std::string& path, long frame);

// The composition of `doc` on `picture`, as the export and `stylefocus compose` make it.
Result<compose::ComposeOutput> composeImageDoc(const ImageDoc& doc, const cv::Mat& picture,
                                               const std::filesystem::path& strokesFile);

// A BGR or grey 8-bit picture as a canvas shows it: shrunk (INTER_AREA, the aspect kept) to fit
// `longSide` pixels when larger, and in BGRA.
cv::Mat canvasPicture(const cv::Mat& picture, int longSide);

}  // namespace sf::studio
