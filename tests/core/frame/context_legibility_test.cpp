// Issue 11, item 2: the paper directs the gaze, it does not delete the scene (Cole et al. 2006,
// §3.3: density and opacity fall with emphasis, the longest lines survive). With the default
// style and a 2D focus on one side, the far third keeps its silhouette readable — at least half of
// the model's outline there lies under a line of alpha ≥ 0.25 — while the focus third still holds
// at least twice the far third's line ink. On the CPU backend, at the default 1280 x 720.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "../../support/test_support.h"
#include "sf/focus/focus.h"
#include "sf/frame/renderer.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"

namespace sf::frame {
namespace {

constexpr int W = 1280, H = 720;

struct Thirds {
  double silhouetteCoverage = 0;  // far third: outline pixels under a line of alpha >= 0.25
  double focusInk = 0, farInk = 0;  // mean line alpha per pixel in each outer third
};

// The model's outline: covered pixels with an uncovered 4-neighbour (or the image edge inside).
cv::Mat outlineOf(const cv::Mat& coverage) {
  cv::Mat on = coverage > 0.5f, eroded;
  cv::erode(on, eroded, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}), {-1, -1}, 1,
            cv::BORDER_REPLICATE);
  return on & ~eroded;
}

// The thirds are of the model's extent on screen (`box`), so that a model smaller than the image
// is measured where it is.
Thirds measure(const Frame& f, const cv::Rect& box, bool focusLeft) {
  const int w3 = box.width / 3;
  const cv::Rect left(box.x, 0, w3, H), right(box.br().x - w3, 0, w3, H);
  const cv::Rect focusR = focusLeft ? left : right, farR = focusLeft ? right : left;
  // A line "covers" an outline pixel when one of alpha >= 0.25 lies within 1 px of it (strokes
  // straddle the silhouette edge, anti-aliased).
  cv::Mat strong = f.lines.coverage >= 64, near;
  cv::dilate(strong, near, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  const cv::Mat outline = outlineOf(f.coverage)(farR);
  Thirds t;
  const int n = cv::countNonZero(outline);
  t.silhouetteCoverage = n ? cv::countNonZero(outline & near(farR)) / static_cast<double>(n) : 0;
  t.focusInk = cv::sum(f.lines.coverage(focusR))[0] / 255.0 / focusR.area();
  t.farInk = cv::sum(f.lines.coverage(farR))[0] / 255.0 / farR.area();
  return t;
}

void checkModel(const std::filesystem::path& path, const std::string& styleName = "ink-wash",
                double minInkRatio = 2.0) {
  auto s = scene::loadModel(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto st = style::resolveStyle(styleName);
  ASSERT_TRUE(st.ok()) << st.error().message;
  Renderer r(makeCpuBackend());
  r.setScene(*s);
  const scene::Camera cam = scene::frameBounds(s->bounds, static_cast<float>(W) / H);
  // Where the model lies on screen: a first frame's coverage.
  cv::Rect box;
  {
    FrameSpec spec;
    spec.camera = cam;
    spec.style = *st;
    spec.width = W;
    spec.height = H;
    spec.lines = false;
    spec.readEmphasis = true;
    auto ff = focus::makeFocusFrame(focus::Focus{}, *s, cam, W, H);
    ASSERT_TRUE(ff.ok()) << ff.error().message;
    spec.focus = *ff;
    auto f = r.render(spec);
    ASSERT_TRUE(f.ok()) << f.error().message;
    box = cv::boundingRect(f->coverage > 0.5f);
    ASSERT_GT(box.width, W / 4) << "the model must fill a good part of the view";
  }
  for (bool focusLeft : {true, false}) {
    FrameSpec spec;
    spec.camera = cam;
    spec.style = *st;
    spec.style.lineHysteresis = false;
    spec.width = W;
    spec.height = H;
    spec.readEmphasis = true;
    // The focus in the middle of the model's outer third on that side.
    focus::Focus fo;
    fo.model = focus::FocusModel::Point2D;
    const float u = (box.x + (focusLeft ? box.width / 6.f : box.width * 5.f / 6.f)) / W;
    fo.point2d = {u, (box.y + 0.5f * box.height) / H};
    auto ff = focus::makeFocusFrame(fo, *s, cam, W, H);
    ASSERT_TRUE(ff.ok()) << ff.error().message;
    spec.focus = *ff;
    auto f = r.render(spec);
    ASSERT_TRUE(f.ok()) << f.error().message;
    const Thirds t = measure(*f, box, focusLeft);
    SCOPED_TRACE(path.filename().string() + ", " + styleName + (focusLeft ? ", focus left" : ", focus right"));
    std::printf("%s %s %s: far-third outline covered %.1f %%, ink focus %.4f far %.4f (x%.2f)\n",
                path.filename().string().c_str(), styleName.c_str(), focusLeft ? "left" : "right",
                100 * t.silhouetteCoverage, t.focusInk, t.farInk, t.focusInk / t.farInk);
    EXPECT_GE(t.silhouetteCoverage, 0.5) << "the context's silhouette must stay readable";
    EXPECT_GE(t.focusInk, minInkRatio * t.farInk) << "the focus side must still win";
    if (::testing::Test::HasFailure()) test::dumpImages("context_" + path.stem().string(), f->image);
  }
}

TEST(ContextLegibility, TheCityKeepsItsOutlineAwayFromTheFocus) {
  SF_REQUIRE_SHARED_ASSET(path, "models/architecture/0ad_napata_city_247k.obj");
  checkModel(path);
}

TEST(ContextLegibility, FallingwaterKeepsItsOutlineAwayFromTheFocus) {
  SF_REQUIRE_SHARED_ASSET(path, "models/architecture/dpix_fallingwater.dae");
  checkModel(path);
}

// Every built-in style with emphasis keeps the context's outline, and its lines still favour the
// focus (line ink 1.3x: some styles show their emphasis mostly in colour).
TEST(ContextLegibility, EveryBuiltInStyleKeepsTheOutline) {
  SF_REQUIRE_SHARED_ASSET(path, "models/architecture/dpix_fallingwater.dae");
  for (const std::string& name : style::builtinStyleNames())
    if (name != "uniform") checkModel(path, name, 1.3);
}

}  // namespace
}  // namespace sf::frame
