// Image mode's preview (issue 14; Chen et al. §IV-V compose it): sf/studio/image_preview.h.
#include "sf/studio/image_preview.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "sf/compose/levels.h"
#include "sf/io/image_io.h"
#include "sf/studio/image_job.h"
#include "sf/video/video_compose.h"

namespace sf::studio {

namespace fs = std::filesystem;

namespace {

// The input opened: a photo, or a video's reader and its first frame.
Status openInput(const std::string& path, HeldInput& in) {
  if (video::looksLikeVideo(path)) {
    SF_ASSIGN(std::unique_ptr<video::FrameReader> r, video::FrameReader::open(path));
    SF_ASSIGN(in.picture, r->read(0));
    in.reader = std::move(r);
  } else {
    SF_ASSIGN(in.picture, io::readBgr8(path, "input"));
  }
  in.frame = 0;
  return okStatus();
}

}  // namespace

cv::Mat canvasPicture(const cv::Mat& picture, int longSide) {
  if (picture.empty()) return picture;
  const int l = std::max(picture.cols, picture.rows);
  cv::Mat small = picture;
  if (l > longSide && longSide > 0) {
    const double k = static_cast<double>(longSide) / l;
    const cv::Size size(std::max(1, static_cast<int>(std::lround(picture.cols * k))),
                        std::max(1, static_cast<int>(std::lround(picture.rows * k))));
    cv::resize(picture, small, size, 0, 0, cv::INTER_AREA);
  }
  cv::Mat out;
  cv::cvtColor(small, out, small.channels() == 1 ? cv::COLOR_GRAY2BGRA : cv::COLOR_BGR2BGRA);
  return out;
}

Result<compose::ComposeOutput> composeImageDoc(const ImageDoc& doc, const cv::Mat& picture, const fs::path& strokesFile) {
  SF_ASSIGN(compose::ComposeJobText text, jobTextFor(doc, strokesFile));
  SF_ASSIGN(compose::ComposeJob job, compose::parseComposeJob(text));
  compose::StyleInput in;
  in.image = picture;
  return compose::runComposeJob(job, in);
}

Result<cv::Mat> inputPicture(const std::string& path, long frame) {
  if (!video::looksLikeVideo(path)) return io::readBgr8(path, "input");
  SF_ASSIGN(std::unique_ptr<video::FrameReader> reader, video::FrameReader::open(path));
  return reader->read(frame);
}

ImagePreview makeImagePreview(const ImageDoc& doc, double time, HeldInput held, int shownPx, const fs::path& strokesFile) {
  ImagePreview p;
  p.input = std::move(held);
  const auto shown = [&] { p.shownPhoto = p.image = canvasPicture(p.input.picture, shownPx); };
  if (p.input.picture.empty()) {
    p.opened = true;
    p.input = {};
    if (Status st = openInput(doc.input, p.input); !st.ok()) {
      p.input = {};
      p.status = st;
      return p;
    }
    p.inputChanged = true;
  }
  if (p.input.reader) {
    const long frame = p.input.reader->frameAt(time);
    if (frame != p.input.frame) {
      auto f = p.input.reader->read(frame);
      if (!f) {
        p.status = f.error();
        shown();
        return p;
      }
      p.input.picture = *f;
      p.input.frame = frame;
      p.inputChanged = true;
    }
  }
  auto r = composeImageDoc(doc, p.input.picture, strokesFile);
  if (!r) {
    p.status = r.error();
    shown();
    return p;
  }
  p.shownPhoto = canvasPicture(p.input.picture, shownPx);
  p.image = canvasPicture(r->image, shownPx);
  cv::Mat imp8;
  r->importance.convertTo(imp8, CV_8U, 255.0);
  p.importance = canvasPicture(imp8, shownPx);
  p.weights = canvasPicture(compose::visualizeLevels(r->importance, levelsOf(doc)), shownPx);
  return p;
}

}  // namespace sf::studio
