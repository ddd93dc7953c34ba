// The lines style (Chen et al., §V.B; Winnemoller et al. 2006): a line drawing over the
// picture's abstracted tones, without the isolated specks a DoG finds in texture.
#include "sf/compose/compose.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "compose_fixtures.h"
#include "test_support.h"

using namespace sf::compose;

namespace {
cv::Mat renderLines(const cv::Mat& img, const StyleSettings& s, float weight = 1.f) {
  StyleInput in;
  in.image = img;
  auto r = renderStyle(StyleKind::Lines, in, cv::Mat(img.size(), CV_32F, cv::Scalar(weight)), s);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : cv::Mat();
}
cv::Mat greyOf(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

// A vertical gradient, black at the top to white at the bottom.
cv::Mat verticalGradient(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) img.row(y).setTo(cv::Scalar::all(std::lround(255.0 * y / (h - 1))));
  return img;
}

// Largest |row mean of out - row mean of in| (in 8-bit levels), and whether the row means of
// `out` never fall down the rows (0.5 level of slack for rounding).
struct RowTone {
  double maxError = 0;
  bool monotonic = true;
};
RowTone rowTone(const cv::Mat& in, const cv::Mat& out) {
  cv::Mat mi, mo;
  cv::reduce(greyOf(in), mi, 1, cv::REDUCE_AVG, CV_64F);
  cv::reduce(greyOf(out), mo, 1, cv::REDUCE_AVG, CV_64F);
  RowTone r;
  for (int y = 0; y < mi.rows; ++y) {
    r.maxError = std::max(r.maxError, std::fabs(mo.at<double>(y) - mi.at<double>(y)));
    if (y > 0 && mo.at<double>(y) < mo.at<double>(y - 1) - 0.5) r.monotonic = false;
  }
  return r;
}

// 8-connected components of ink (grey < 45: the ink is 20, the lightest tone wash on the
// noise below is above 60) of fewer than `maxArea` pixels, per megapixel.
double specksPerMp(const cv::Mat& out, int maxArea) {
  cv::Mat ink = greyOf(out) < 45, labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(ink, labels, stats, centroids, 8, CV_32S);
  int small = 0;
  for (int i = 1; i < n; ++i) small += stats.at<int>(i, cv::CC_STAT_AREA) < maxArea;
  return small * 1e6 / static_cast<double>(out.total());
}

cv::Mat uniformNoise(int w, int h) {
  cv::Mat g(h, w, CV_8U);
  cv::RNG rng(12);
  rng.fill(g, cv::RNG::UNIFORM, 0, 256);
  cv::Mat bgr;
  cv::cvtColor(g, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}
}  // namespace

TEST(ComposeLines, KeepTheTonesOfASmoothGradient) {
  const cv::Mat img = verticalGradient(200, 256);
  const RowTone on = rowTone(img, renderLines(img, {}));
  RecordProperty("max_row_error_levels", std::to_string(on.maxError));
  EXPECT_LE(on.maxError, 0.15 * 255) << "row mean luminance within 15 % of the input's";
  EXPECT_TRUE(on.monotonic) << "the lines style must not invert the gradient";
  // The old style (blank paper where there are no lines) fails this.
  StyleSettings paper;
  paper.lines.tone = 0.f;
  const RowTone off = rowTone(img, renderLines(img, paper));
  EXPECT_GT(off.maxError, 0.15 * 255) << "without the tone wash a dark sky turns white";
  std::printf("[          ] gradient: max row error %.1f levels with the tone wash, %.1f without\n",
              on.maxError, off.maxError);
}

TEST(ComposeLines, KeepTheTonesAtEveryWeight) {
  const cv::Mat img = verticalGradient(64, 128);
  for (float w : {0.f, 0.3f, 0.5f, 0.8f}) {
    const RowTone r = rowTone(img, renderLines(img, {}, w));
    EXPECT_LE(r.maxError, 0.15 * 255) << "weight " << w;
    EXPECT_TRUE(r.monotonic) << "weight " << w;
  }
}

TEST(ComposeLines, FewIsolatedFragmentsOnNoise) {
  const cv::Mat img = uniformNoise(1024, 1024);  // 1 MP of texture
  const int speck = 12;                           // px: an isolated fragment
  const double after = specksPerMp(renderLines(img, {}), speck);
  StyleSettings unfiltered;
  unfiltered.lines.minFragment = 0.f;
  const double before = specksPerMp(renderLines(img, unfiltered), speck);
  std::printf("[          ] noise: %.0f fragments < %d px per MP with the filter, %.0f without\n",
              after, speck, before);
  EXPECT_LE(after, 500.0);
  EXPECT_GT(before, 2000.0) << "the unfiltered DoG must show the specks this test is about";
}

TEST(ComposeLines, TheOutlinesOfAShapeAreKept) {
  cv::Mat img(160, 200, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::circle(img, {60, 80}, 35, cv::Scalar(60, 60, 60), cv::FILLED);
  cv::rectangle(img, cv::Rect(120, 40, 50, 80), cv::Scalar(90, 90, 90), cv::FILLED);
  cv::Mat edges;
  cv::Canny(greyOf(img), edges, 50, 150);
  cv::dilate(edges, edges, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
  auto inkNearEdges = [&](const StyleSettings& s) {
    cv::Mat ink = greyOf(renderLines(img, s)) < 45;
    return cv::countNonZero(ink & edges);
  };
  StyleSettings unfiltered;
  unfiltered.lines.minFragment = 0.f;
  const int kept = inkNearEdges({}), all = inkNearEdges(unfiltered);
  EXPECT_GT(all, 300) << "the outlines (about 220 + 260 px long) must be drawn";
  EXPECT_EQ(kept, all) << "the fragment filter must keep real lines";
}

// The fragment filter sees far enough beyond each 128 px tile that a tiled composition equals
// the style computed on the whole image.
TEST(ComposeLines, TilesAgreeWithTheWholeImage) {
  const cv::Mat img = uniformNoise(300, 270);
  ComposeOptions o;
  o.styles = {StyleKind::Lines};
  auto tiled = compose(img, cv::Mat(img.size(), CV_32F, cv::Scalar(1.f)), o);
  ASSERT_TRUE(tiled.ok()) << tiled.error().message;
  EXPECT_EQ(sf::test::maxAbsDiff(*tiled, renderLines(img, {})), 0);
}
