// Cole et al. 2006, §3.3 / issue 3 "what it must show" 2 and 3, on synthetic fields of lines,
// through the one frame (sf/frame/renderer.h) on the CPU backend: the paths given
// (Renderer::setFeatureLines) over a slab of polygons just behind them, so that every line is
// visible and only the priority buffer thins them. 720 lines: the pixel-sized style parameters
// (priority-buffer widths, the w x w window) at their nominal size.
#include <algorithm>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "../lines/lines_test_util.h"
#include "sf/frame/renderer.h"
#include "sf/scene/primitives.h"

namespace sf::lines {
namespace {

constexpr int kW = 400, kH = 720;
// The band of the image the fields fill (200 px, as tall as it is from the focus to the far side).
constexpr float kTop = 260.f, kBottom = 460.f;

// The background: polygons 1 % of the view depth behind the lines' plane (beyond the item
// buffer's depth bias), covering the whole image.
scene::Scene slab() {
  scene::Scene s;
  scene::addBox(s, {-50.f, -50.f, -1.f}, {50.f, 50.f, -0.1f}, "slab");
  scene::finalizeScene(s);
  return s;
}

// E = clamp(1 − 1.25 d / W), d the distance in px from `px` (e0 = 1 at the focus, e1 = 0 from
// 0.8 W on): a focus at the left edge's middle gives the left of the band strong emphasis.
const glm::vec2 kFocusLeft{0.f, 0.5f * kH}, kFocusRight{static_cast<float>(kW), 0.5f * kH};

// Density transfer: narrow priority-buffer lines (dense) at high emphasis, wide (sparse) at low.
const Transfer kWidthOfE(0.f, 1.f, 9.f, 1.f);
Transfer constantWidth(float px) { return Transfer(0.f, 1.f, px, px); }

// The frame of `paths` (in pixels of a PlaneView) with this density transfer, focus at `focusPx`.
class Frames {
 public:
  explicit Frames(const LinePaths& paths) {
    r_.setScene(slab());
    FeatureLines fl;
    fl.paths = paths;
    r_.setFeatureLines(std::move(fl));
  }
  frame::LineResult render(const Transfer& width, glm::vec2 focusPx = kFocusLeft, frame::LineHistory* h = nullptr) {
    frame::FrameSpec spec;
    spec.camera = view.cam;
    spec.width = kW;
    spec.height = kH;
    spec.style.lineDensity = width;
    spec.style.drawSilhouettes = false;
    spec.style.lineHysteresis = h != nullptr;
    spec.style.d0 = 0.f;
    spec.style.d1 = 0.8f;
    spec.style.e0 = 1.f;
    spec.style.e1 = 0.f;
    spec.focus.model = focus::FocusModel::Point2D;
    spec.focus.pointPx = focusPx;
    spec.focus.imageDiameterPx = static_cast<float>(kW);
    auto f = r_.render(spec, h);
    EXPECT_TRUE(f.ok()) << f.error().message;
    if (!f.ok()) return {};
    EXPECT_TRUE(f->drewLines);
    EXPECT_EQ(f->lines.staticPaths, paths().pathCount());
    return std::move(f->lines);
  }
  const LinePaths& paths() const { return r_.featureLines().paths; }
  const test::PlaneView view{kW, kH};

 private:
  frame::Renderer r_{frame::makeCpuBackend()};
};

// Horizontal parallel lines `spacing` px apart across the band, their priorities (the 3D length
// that Length3d priority reads) in a fixed pseudo-random order: an arbitrary mix of importance.
// They start at the first pixel centre: a sample on the image's edge may round to just outside
// it, where the frame counts it hidden.
LinePaths field(float spacing, float x0 = 0.5f, float x1 = static_cast<float>(kW - 1)) {
  const test::PlaneView view{kW, kH};
  LinePaths paths;
  for (float y = kTop + 4.5f; y < kBottom - 4.f; y += spacing) view.addLine(paths, {x0, y}, {x1, y});
  std::vector<float> p(paths.pathCount());
  std::iota(p.begin(), p.end(), 1.f);
  std::mt19937 rng(12345);
  std::shuffle(p.begin(), p.end(), rng);
  paths.length3d = p;
  return paths;
}

// Sum of v over the samples in [x0, x1): drawn line pixels (opacity-weighted) per strip.
double densityIn(const frame::LineResult& fr, float x0, float x1) {
  double sum = 0.0;
  for (std::size_t i = 0; i < fr.samples().size(); ++i)
    if (fr.samples().pixel[i].x >= x0 && fr.samples().pixel[i].x < x1) sum += fr.v[i];
  return sum;
}

// Every sample passed the item buffer: the slab hides none.
void expectAllVisible(const frame::LineResult& fr) {
  ASSERT_GT(fr.samples().size(), 0u);
  EXPECT_EQ(static_cast<std::size_t>(std::count(fr.visible.begin(), fr.visible.end(), 1)), fr.samples().size());
}

// The strip of 100 px at the focus's side holds at least twice the ink of the far one.
void expectDenserNearTheFocus(glm::vec2 focusPx) {
  Frames f(field(3.f));
  const frame::LineResult fr = f.render(kWidthOfE, focusPx);
  expectAllVisible(fr);
  const double left = densityIn(fr, 0.f, 100.f), right = densityIn(fr, 300.f, 400.f);
  const bool focusLeft = focusPx.x < 0.5f * kW;
  const double nearF = focusLeft ? left : right, farF = focusLeft ? right : left;
  EXPECT_GE(nearF, 2.0 * farF) << "near " << nearF << " far " << farF;
}

TEST(PriorityBuffer, DensityIsHigherNearTheFocus) { expectDenserNearTheFocus(kFocusLeft); }

TEST(PriorityBuffer, DensityRelationFlipsWithTheFocus) { expectDenserNearTheFocus(kFocusRight); }

TEST(PriorityBuffer, PathsAreDrawnLowestPriorityFirst) {
  Frames f(field(3.f));
  const frame::LineResult fr = f.render(kWidthOfE);
  expectAllVisible(fr);
  // Length priority: the paths' 3D lengths, here the shuffled values.
  ASSERT_EQ(fr.priority.size(), f.paths().pathCount());
  for (std::size_t p = 0; p < fr.priority.size(); ++p) EXPECT_EQ(fr.priority[p], f.paths().length3d[p]) << p;
  std::vector<std::uint32_t> expected(f.paths().pathCount());
  std::iota(expected.begin(), expected.end(), 0u);
  std::sort(expected.begin(), expected.end(), [&](auto a, auto b) { return f.paths().length3d[a] < f.paths().length3d[b]; });
  EXPECT_EQ(fr.drawOrder, expected);
  // Where two paths' swaths overlap the higher priority prevails: the last drawn keeps v = 1.
  const std::uint32_t top = expected.back();
  for (std::uint32_t i = fr.samples().begin(top + 1); i < fr.samples().end(top + 1); ++i) EXPECT_EQ(fr.v[i], 1.f) << i;
}

TEST(PriorityBuffer, UniformWidthShowsNoDensityDifference) {
  Frames f(field(3.f));
  const frame::LineResult fr = f.render(constantWidth(4.f));
  const double left = densityIn(fr, 0.f, 100.f), right = densityIn(fr, 300.f, 400.f);
  ASSERT_GT(left, 0.0);
  EXPECT_NEAR(right / left, 1.0, 0.1) << "left " << left << " right " << right;
}

TEST(PriorityBuffer, FullyVisibleIsolatedLineHasVOne) {
  Frames f(field(20.f));  // far apart: no line overwrites another, even at 9 px
  const frame::LineResult constant = f.render(constantWidth(5.f));
  expectAllVisible(constant);
  for (std::size_t i = 0; i < constant.samples().size(); ++i) ASSERT_EQ(constant.v[i], 1.f) << "sample " << i;
  // Widths varying along the line: the expected count assumes the sample's own width across the
  // window, so a pixel row at the swath's edge may come and go.
  const frame::LineResult varying = f.render(kWidthOfE);
  for (std::size_t i = 0; i < varying.samples().size(); ++i)
    ASSERT_GE(varying.v[i], 0.9f) << "sample " << i << " at " << varying.samples().pixel[i].x << ","
                                  << varying.samples().pixel[i].y << " w " << varying.priorityWidthPx[i];
}

TEST(PriorityBuffer, WiderLinesThinOutNeighbours) {
  Frames f(field(4.f));
  const auto narrow = f.render(constantWidth(1.f));
  const auto wide = f.render(constantWidth(8.f));
  expectAllVisible(narrow);
  const double vn = std::accumulate(narrow.v.begin(), narrow.v.end(), 0.0);
  const double vw = std::accumulate(wide.v.begin(), wide.v.end(), 0.0);
  EXPECT_NEAR(vn / static_cast<double>(narrow.samples().size()), 1.0, 1e-6);
  EXPECT_LT(vw, 0.6 * vn);
}

TEST(PriorityBuffer, LongerPathsSurviveWhereShorterOnesAreThinned) {
  // Alternating long and short lines 4 px apart, drawn 8 px wide with the paper's length
  // priority: the long lines carve their swath over the short ones.
  const test::PlaneView view{kW, kH};
  LinePaths paths;
  for (int k = 0; k < 40; ++k) {
    const float y = kTop + 10.5f + 4.f * static_cast<float>(k);
    if (k % 2 == 0) view.addLine(paths, {20.f, y}, {380.f, y});
    else view.addLine(paths, {100.f, y}, {300.f, y});
  }
  Frames f(paths);
  const frame::LineResult fr = f.render(constantWidth(8.f));
  expectAllVisible(fr);
  const ScreenSamples& s = fr.samples();
  double vLong = 0, vShort = 0;
  std::size_t nLong = 0, nShort = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool isLong = (s.pathId[i] - 1) % 2 == 0;
    const float x = s.pixel[i].x;
    if (x < 110.f || x > 290.f) continue;  // where both kinds overlap
    (isLong ? vLong : vShort) += fr.v[i];
    ++(isLong ? nLong : nShort);
  }
  vLong /= static_cast<double>(nLong);
  vShort /= static_cast<double>(nShort);
  EXPECT_GE(vLong, 0.9);
  EXPECT_LE(vShort, 0.1);
}

TEST(PriorityBuffer, ExpectedCountFollowsTheWindowAtRunEnds) {
  // A short isolated line: its end samples see only half a window of own pixels, which must
  // not read as partial visibility.
  const test::PlaneView view{kW, kH};
  LinePaths paths;
  view.addLine(paths, {100.f, 100.5f}, {112.f, 100.5f});
  view.addLine(paths, {100.f, 150.f}, {140.f, 110.f});  // diagonal
  paths.length3d = {1.f, 2.f};
  Frames f(paths);
  const frame::LineResult fr = f.render(constantWidth(3.f));
  expectAllVisible(fr);
  for (std::size_t i = 0; i < fr.samples().size(); ++i)
    EXPECT_GE(fr.v[i], 0.85f) << "sample " << i << " of path " << fr.samples().pathId[i];
}

TEST(PriorityBuffer, FilterAlongRunsSmoothsButKeepsTheMean) {
  Frames f(field(3.f));
  const frame::LineResult fr = f.render(kWidthOfE);
  const auto smooth = filterAlongRuns(fr.samples(), fr.v, fr.visible, 4);
  double rough = 0, flat = 0;
  for (std::size_t i = 1; i < fr.v.size(); ++i) {
    if (fr.samples().pathId[i] != fr.samples().pathId[i - 1]) continue;
    rough += (fr.v[i] - fr.v[i - 1]) * (fr.v[i] - fr.v[i - 1]);
    flat += (smooth[i] - smooth[i - 1]) * (smooth[i] - smooth[i - 1]);
  }
  EXPECT_LT(flat, 0.5 * rough);
  const double m0 = std::accumulate(fr.v.begin(), fr.v.end(), 0.0), m1 = std::accumulate(smooth.begin(), smooth.end(), 0.0);
  EXPECT_NEAR(m1 / m0, 1.0, 0.05);
}

TEST(PriorityBuffer, ALineHistoryLimitsHowFastAPathFades) {
  // The field drawn 1 px wide (every path v = 1), then 8 px wide: without a history v drops at
  // once; with the caller's LineHistory each path's v falls by at most maxStep per frame.
  Frames f(field(4.f));
  const frame::LineResult wide = f.render(constantWidth(8.f));
  frame::LineHistory h;
  (void)f.render(constantWidth(1.f), kFocusLeft, &h);
  ASSERT_EQ(h.hysteresis.state.size(), f.paths().pathCount());
  for (float st : h.hysteresis.state) EXPECT_NEAR(st, 1.f, 1e-6f);
  const frame::LineResult eased = f.render(constantWidth(8.f), kFocusLeft, &h);
  for (float st : h.hysteresis.state) EXPECT_GE(st, 1.f - h.hysteresis.maxStep - 1e-6f);
  const double vWide = std::accumulate(wide.v.begin(), wide.v.end(), 0.0) / static_cast<double>(wide.v.size());
  const double vEased = std::accumulate(eased.v.begin(), eased.v.end(), 0.0) / static_cast<double>(eased.v.size());
  EXPECT_LT(vWide, 0.6);
  EXPECT_GT(vEased, vWide + 0.1) << "the history did not hold the paths back";
}

}  // namespace
}  // namespace sf::lines
