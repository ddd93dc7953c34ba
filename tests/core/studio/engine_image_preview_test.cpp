// Image mode's preview (issue 14): the background job's work. It opens the input when the UI
// holds none, reads a video's frame at the playhead only when it is not the one held, composes as
// the export does, and makes the canvas's pictures at most the canvas's size, in BGRA.
#include "sf/studio/image_preview.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "sf/compose/levels.h"
#include "sf/io/image_io.h"
#include "test_support.h"

namespace sf::studio {
namespace {

namespace fs = std::filesystem;

cv::Mat picture(int w, int h, int seed) {
  cv::Mat m(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at<cv::Vec3b>(y, x) = cv::Vec3b((x * 3 + seed * 40) % 256, (y * 2 + seed * 17) % 256, ((x + y) / 2 + seed * 9) % 256);
  cv::circle(m, {w / 2 + seed * 7, h / 2}, h / 5, cv::Scalar(30, 220, 240), cv::FILLED);
  return m;
}

ImageDoc docFor(const fs::path& input) {
  ImageDoc d;
  d.input = input.string();
  d.importance = {"radial:0.5,0.5,0.9,0.5"};
  d.styles = {"original", "desaturate", "lines"};
  return d;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

fs::path strokes() { return test::outputDir() / "preview.strokes.json"; }

}  // namespace

TEST(ImagePreview, OpensAPhotoComposesItAsTheExportAndFitsTheCanvas) {
  const fs::path dir = test::outputDir();
  const cv::Mat photo = picture(400, 300, 1);
  ASSERT_TRUE(io::writeImage(dir / "photo.png", photo).ok());
  const ImageDoc d = docFor(dir / "photo.png");
  ImagePreview p = makeImagePreview(d, 0, {}, 200, strokes());
  ASSERT_TRUE(p.status.ok()) << p.status.error().message;
  EXPECT_TRUE(p.opened);
  EXPECT_TRUE(p.inputChanged);
  EXPECT_TRUE(sameBytes(p.input.picture, photo));
  EXPECT_EQ(p.input.reader, nullptr);
  auto full = composeImageDoc(d, photo, strokes());
  ASSERT_TRUE(full.ok()) << full.error().message;
  EXPECT_TRUE(sameBytes(p.image, canvasPicture(full->image, 200))) << "the export's composition, fitted";
  for (const cv::Mat* m : {&p.shownPhoto, &p.image, &p.importance, &p.weights}) {
    EXPECT_EQ(m->type(), CV_8UC4);
    EXPECT_EQ(m->size(), cv::Size(200, 150));
  }
  cv::Mat imp8;
  full->importance.convertTo(imp8, CV_8U, 255.0);
  EXPECT_TRUE(sameBytes(p.importance, canvasPicture(imp8, 200)));
  EXPECT_TRUE(sameBytes(p.weights, canvasPicture(compose::visualizeLevels(full->importance, levelsOf(d)), 200)));

  // Held: not opened again, the same picture composed.
  ImagePreview again = makeImagePreview(d, 0, p.input, 800, strokes());
  ASSERT_TRUE(again.status.ok());
  EXPECT_FALSE(again.opened);
  EXPECT_FALSE(again.inputChanged);
  EXPECT_EQ(again.image.size(), cv::Size(400, 300)) << "a canvas larger than the photo: its own size";
  EXPECT_TRUE(sameBytes(again.image, canvasPicture(full->image, 800)));
}

TEST(ImagePreview, AVideosFrameAtThePlayheadIsReadOnlyWhenNotHeld) {
  const fs::path clip = test::outputDir() / "clip.avi";
  {
    cv::VideoWriter w(clip.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {160, 120});
    ASSERT_TRUE(w.isOpened());
    for (int i = 0; i < 20; ++i) w.write(picture(160, 120, i));
  }
  const ImageDoc d = docFor(clip);
  ImagePreview first = makeImagePreview(d, 1.25, {}, 640, strokes());  // a restored session's playhead
  ASSERT_TRUE(first.status.ok()) << first.status.error().message;
  ASSERT_NE(first.input.reader, nullptr);
  EXPECT_EQ(first.input.frame, 12);
  auto f12 = inputPicture(clip.string(), 12);
  ASSERT_TRUE(f12.ok()) << f12.error().message;
  EXPECT_TRUE(sameBytes(first.input.picture, *f12)) << "the export's reader reads the same frame";
  auto full = composeImageDoc(d, *f12, strokes());
  ASSERT_TRUE(full.ok());
  EXPECT_TRUE(sameBytes(first.image, canvasPicture(full->image, 640)));

  ImagePreview same = makeImagePreview(d, 1.29, first.input, 640, strokes());  // still frame 12
  EXPECT_FALSE(same.inputChanged);
  ImagePreview next = makeImagePreview(d, 0.3, first.input, 640, strokes());
  ASSERT_TRUE(next.status.ok());
  EXPECT_TRUE(next.inputChanged);
  EXPECT_EQ(next.input.frame, 3);
  EXPECT_FALSE(sameBytes(next.image, first.image));
}

TEST(ImagePreview, AnInputThatCannotBeOpenedIsAnErrorNamingIt) {
  const ImageDoc d = docFor(test::outputDir() / "no-such-photo.png");
  ImagePreview p = makeImagePreview(d, 0, {}, 640, strokes());
  ASSERT_FALSE(p.status.ok());
  EXPECT_NE(p.status.error().message.find("no-such-photo.png"), std::string::npos) << p.status.error().message;
  EXPECT_TRUE(p.opened);
  EXPECT_TRUE(p.input.picture.empty());
  auto bad = inputPicture(test::outputDir() / "no-such-video.mp4", 3);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("no-such-video.mp4"), std::string::npos);
}

TEST(ImagePreview, TheCanvasPictureKeepsTheAspectAndIsBgra) {
  const cv::Mat wide = picture(1000, 250, 2);
  const cv::Mat c = canvasPicture(wide, 300);
  EXPECT_EQ(c.size(), cv::Size(300, 75));
  EXPECT_EQ(c.type(), CV_8UC4);
  cv::Mat grey(50, 40, CV_8U, cv::Scalar(77));
  const cv::Mat g = canvasPicture(grey, 300);
  EXPECT_EQ(g.size(), grey.size());
  EXPECT_EQ(g.at<cv::Vec4b>(10, 10), cv::Vec4b(77, 77, 77, 255));
  EXPECT_TRUE(canvasPicture(cv::Mat(), 300).empty());
}

}  // namespace sf::studio
