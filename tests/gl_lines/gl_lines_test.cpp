// Issues 3 and 11 on both backends (Cole et al. 2006, §3.2–3.3): the line samples' depth test
// hides lines behind walls, and on models whose visible lines are known draws every visible line
// whole and no hidden one; the priority buffer makes density follow emphasis and keeps the longer
// paths, each of the five line effects changes what it should and nothing else, the priority
// buffer and v agree with a CPU reference drawn from the frame's own visibility, and the GL
// backend's line passes agree with the CPU backend's. Every frame is frame::Renderer's, the lines given
// (Renderer::setFeatureLines) or extracted from the scene.
#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>

#include "../gl/gl_fixture.h"
#include "sf/base/paths.h"
#include "sf/base/pixel_scale.h"
#include "sf/io/svg_lines.h"
#include "sf/lines/id_image.h"
#include "sf/lines/priority.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/scene/primitives.h"
#include "sf/style/style.h"
#include "test_support.h"

using namespace sf;

namespace {

// 720 lines: the scale at which pixel-sized style parameters are defined.
constexpr int W = 480, H = 720;

// Every property on both backends.
class GlLines : public test::GlTest, public ::testing::WithParamInterface<test::Backend> {
 protected:
  // The renderer of this backend with scene s, its feature lines extracted by the first frame.
  frame::Renderer& lr(const scene::Scene& s, frame::SceneOptions o = {}) {
    frame::Renderer& r = renderer(GetParam(), s, std::move(o));
    EXPECT_STREQ(r.backend().name(), test::backendName(GetParam()));
    return r;
  }
  // The same with feature lines given (synthetic paths over the scene's polygons).
  frame::Renderer& lr(const scene::Scene& s, lines::FeatureLines fl) {
    frame::Renderer& r = lr(s);
    r.setFeatureLines(std::move(fl));
    return r;
  }
};

// A camera looking down -z at the plane z = 0, `unitsPerPx` world units per pixel at that plane,
// the image centre at (cx, cy).
scene::Camera planeCamera(float cx, float cy, float unitsPerPx) {
  scene::Camera c;
  c.fovYDeg = 30.f;
  const float halfH = 0.5f * static_cast<float>(H) * unitsPerPx;
  const float d = halfH / std::tan(glm::radians(c.fovYDeg * 0.5f));
  c.eye = {cx, cy, d};
  c.target = {cx, cy, 0.f};
  c.up = {0, 1, 0};
  c.nearPlane = d * 0.05f;
  c.farPlane = d * 4.f;
  return c;
}
// Pixel (top-left origin) -> point on the plane z for planeCamera(0, 0, 0.01).
constexpr float kUpp = 0.01f;
glm::vec3 at(float px, float py, float z = 0.f) {
  return {(px - 0.5f * W) * kUpp, (0.5f * H - py) * kUpp, z};
}

// A slab whose front face is the plane z = 0 (occluder and background for lines on it).
scene::Scene slab() {
  scene::Scene s;
  scene::addBox(s, {-10.f, -10.f, -0.5f}, {10.f, 10.f, 0.f}, "slab");
  scene::finalizeScene(s);
  return s;
}

lines::FeatureLines pathsOf(const std::vector<std::vector<glm::vec3>>& polylines) {
  lines::FeatureLines fl;
  for (const auto& p : polylines) fl.paths.addPath(p, lines::kAuthored, lines::kNoComponent, false);
  return fl;
}

// The base style of the effect tests: every effect constant, solid texture, no hysteresis.
style::Style plainStyle() {
  style::Style st;
  st.lineWidth = Transfer(0, 1, 2.f, 2.f);
  st.lineOpacity = Transfer(0, 1, 1.f, 1.f);
  st.lineTexture = Transfer(0, 1, 0.f, 0.f);
  st.lineTextureStrong = style::LineTexture::Solid;
  st.lineTextureWeak = style::LineTexture::Dashed;
  st.lineDensity = Transfer(0, 1, 1.f, 1.f);
  st.lineOvershoot = Transfer(0, 1, 0.f, 0.f);
  st.lineHysteresis = false;
  st.drawSilhouettes = false;
  return st;
}

// A W x H frame (no LineHistory passed: no hysteresis from frame to frame).
frame::FrameSpec specOf(const scene::Camera& cam, const style::Style& st, const std::string& focusText,
                        const scene::Scene& s) {
  frame::FrameSpec spec;
  spec.camera = cam;
  spec.style = st;
  spec.width = W;
  spec.height = H;
  auto f = focus::parseFocus(focusText);
  EXPECT_TRUE(f.ok());
  auto ff = focus::makeFocusFrame(*f, s, cam, W, H);
  EXPECT_TRUE(ff.ok()) << ff.error().message;
  spec.focus = *ff;
  return spec;
}

// The line passes' result of one frame.
frame::LineResult linesOf(frame::Renderer& r, const frame::FrameSpec& spec) {
  auto f = r.render(spec);
  EXPECT_TRUE(f.ok()) << f.error().message;
  EXPECT_TRUE(!f.ok() || f->drewLines);
  return f.ok() ? std::move(f->lines) : frame::LineResult{};
}

double visibleFraction(const frame::LineResult& r, std::uint32_t id) {
  std::size_t n = 0, v = 0;
  for (std::uint32_t i = r.samples().begin(id); i < r.samples().end(id); ++i, ++n) v += r.visible[i];
  return n ? static_cast<double>(v) / static_cast<double>(n) : 0.0;
}

double inkIn(const cv::Mat& coverage, const cv::Rect& r) { return cv::sum(coverage(r))[0] / 255.0 / r.area(); }

}  // namespace

// --- 1. visibility --------------------------------------------------------------------------

TEST_P(GlLines, LineBehindAWallIsInvisibleAndHalfBehindIsHalfVisible) {
  // A wall covering the right half of the image at z = 0.5, in front of lines at z = 0.
  scene::Scene s;
  const glm::vec3 a = at(200, -50, 0.5f), b = at(500, 800, 0.6f);
  scene::addBox(s, glm::min(a, b), glm::max(a, b), "wall");
  scene::finalizeScene(s);
  frame::Renderer& fr = lr(s, pathsOf({{at(260, 60), at(380, 60)},     // 1: entirely behind the wall
                                       {at(100, 150), at(300, 150)},    // 2: half behind (x = 200 is the edge)
                                       {at(20, 240), at(180, 240)},     // 3: beside the wall: visible
                                       {at(260, 200, 0.6f), at(380, 200, 0.6f)}}));  // 4: on the wall's face
  // Both backends' polygon depth (GL's, the CPU's rasteriser) must give these results.
  const frame::LineResult r = linesOf(fr, specOf(planeCamera(0, 0, kUpp), plainStyle(), "2d:0.5,0.5", s));
  EXPECT_EQ(visibleFraction(r, 1), 0.0);
  EXPECT_NEAR(visibleFraction(r, 2), 0.5, 0.03);
  EXPECT_EQ(visibleFraction(r, 3), 1.0);
  EXPECT_GE(visibleFraction(r, 4), 0.97) << "a line on its own face must survive the depth offset";
  // The split lies at the wall's edge: visible samples left of it (within the 2x2 footprint).
  for (std::uint32_t i = r.samples().begin(2); i < r.samples().end(2); ++i) {
    const float x = r.samples().pixel[i].x;
    if (x < 198.f) {
      EXPECT_TRUE(r.visible[i]) << x;
    } else if (x > 202.f) {
      EXPECT_FALSE(r.visible[i]) << x;
    }
  }
  // Nothing drawn where the hidden line lies; the visible one is drawn.
  EXPECT_EQ(cv::countNonZero(r.coverage(cv::Rect(255, 50, 130, 20))), 0);
  EXPECT_GT(cv::countNonZero(r.coverage(cv::Rect(30, 235, 140, 10))), 200);
}

TEST_P(GlLines, BoxCreasesBehindTheBoxAreHidden) {
  scene::Scene s;
  scene::addBox(s, {-1, -1, -1}, {1, 1, 1}, "box");
  scene::finalizeScene(s);
  frame::Renderer& fr = lr(s);
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  style::Style st = plainStyle();
  ASSERT_EQ(st.creaseAngleDeg, 35.f);
  const frame::LineResult r = linesOf(fr, specOf(cam, st, "2d:0.5,0.5", s));
  EXPECT_EQ(fr.featureLines().paths.pathCount(), 12u);
  // From a 3/4 view above: 9 edges visible, 3 hidden (those meeting at the far bottom corner).
  int visiblePaths = 0, hiddenPaths = 0;
  for (std::uint32_t id = 1; id <= 12; ++id) {
    const double f = visibleFraction(r, id);
    if (f > 0.9) ++visiblePaths;
    if (f < 0.1) ++hiddenPaths;
  }
  EXPECT_EQ(visiblePaths, 9);
  EXPECT_EQ(hiddenPaths, 3);
}

TEST_P(GlLines, ModelWithoutLinesRendersNothing) {
  scene::Scene s = slab();
  const frame::LineResult r = linesOf(lr(s, lines::FeatureLines{}), specOf(planeCamera(0, 0, kUpp), plainStyle(), "2d:0.5,0.5", s));
  EXPECT_EQ(r.samples().size(), 0u);
  ASSERT_EQ(r.coverage.size(), cv::Size(W, H));
  EXPECT_EQ(cv::countNonZero(r.coverage), 0);
}

// --- 2. density follows emphasis ------------------------------------------------------------

namespace {
// Vertical lines 3 px apart across the image, lying on the slab's face.
lines::FeatureLines parallelField(float spacing = 3.f, float top = 20.f, float bottom = 280.f) {
  std::vector<std::vector<glm::vec3>> p;
  for (float x = 10.5f; x < static_cast<float>(W) - 10.f; x += spacing) p.push_back({at(x, top), at(x, bottom)});
  return pathsOf(p);
}
}  // namespace

TEST_P(GlLines, DensityFollowsEmphasisOnAFieldOfParallelLinesAndFlipsWithTheFocus) {
  scene::Scene s = slab();
  frame::Renderer& fr = lr(s, parallelField());
  style::Style st = plainStyle();
  st.lineWidth = Transfer(0, 1, 1.5f, 1.5f);
  st.lineDensity = Transfer(0, 1, 9.f, 1.f);  // wide (thinning) where E is weak
  const cv::Rect left(10, 20, W / 4, 260), right(W - 10 - W / 4, 20, W / 4, 260);
  for (bool focusLeft : {true, false}) {
    const frame::LineResult r = linesOf(fr, specOf(planeCamera(0, 0, kUpp), st, focusLeft ? "2d:0.1,0.5" : "2d:0.9,0.5", s));
    const double l = inkIn(r.coverage, left), rr = inkIn(r.coverage, right);
    const double nearInk = focusLeft ? l : rr, farInk = focusLeft ? rr : l;
    EXPECT_GE(nearInk, 2.0 * farInk) << "near " << nearInk << " far " << farInk;
    if (HasFailure()) test::dumpImages(focusLeft ? "field_left" : "field_right", r.coverage);
  }
  // The uniform control: E constant, no difference.
  style::Style u = st;
  u.e0 = u.e1 = 0.6f;
  const frame::LineResult r = linesOf(fr, specOf(planeCamera(0, 0, kUpp), u, "2d:0.1,0.5", s));
  const double l = inkIn(r.coverage, left), rr = inkIn(r.coverage, right);
  EXPECT_NEAR(l / rr, 1.0, 0.1) << l << " " << rr;
}

TEST_P(GlLines, DensityFollowsEmphasisOnTheCity) {
  SF_REQUIRE_SHARED_ASSET(path, "models/architecture/0ad_napata_city_247k.obj");
  auto s = scene::loadModel(path);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto styleR = style::resolveStyle("ink-wash");
  ASSERT_TRUE(styleR.ok()) << styleR.error().message;
  style::Style st = *styleR;
  st.lineHysteresis = false;
  frame::Renderer& fr = lr(*s, frame::SceneOptions{{}, cacheDir()});
  const int w3 = W / 3;
  const cv::Rect left(0, 0, w3, H), right(W - w3, 0, w3, H);
  scene::Camera cam = scene::frameBounds(s->bounds, static_cast<float>(W) / H);
  double ratio[2];
  for (int k = 0; k < 2; ++k) {
    const frame::LineResult r = linesOf(fr, specOf(cam, st, k == 0 ? "2d:0.15,0.5" : "2d:0.85,0.5", *s));
    ratio[k] = inkIn(r.coverage, left) / inkIn(r.coverage, right);
    if (k == 0) test::dumpImages("city_lines_focus_left", r.coverage);
  }
  EXPECT_GE(ratio[0], 2.0) << "left / right ink with the focus on the left";
  EXPECT_LE(ratio[1], 0.5) << "left / right ink with the focus on the right";
  style::Style u = st;
  u.e0 = u.e1 = 0.6f;
  double ur[2];
  for (int k = 0; k < 2; ++k) {
    const frame::LineResult r = linesOf(fr, specOf(cam, u, k == 0 ? "2d:0.15,0.5" : "2d:0.85,0.5", *s));
    ur[k] = inkIn(r.coverage, left) / inkIn(r.coverage, right);
  }
  EXPECT_NEAR(ur[0], ur[1], 1e-3 * ur[0]) << "uniform: the focus changes nothing";
  EXPECT_GT(ur[0], 0.5);
  EXPECT_LT(ur[0], 2.0);
}

// --- 3. longer paths survive ----------------------------------------------------------------

TEST_P(GlLines, LongerPathsSurviveWhereShorterOnesAreThinned) {
  scene::Scene s = slab();
  // Alternating long (260 px) and short (200 px) vertical lines 4 px apart, overlapping in y.
  std::vector<std::vector<glm::vec3>> p;
  for (int i = 0; i < 60; ++i) {
    const float x = 60.5f + 4.f * static_cast<float>(i);
    if (i % 2 == 0) p.push_back({at(x, 20), at(x, 280)});
    else p.push_back({at(x, 50), at(x, 250)});
  }
  frame::Renderer& fr = lr(s, pathsOf(p));
  style::Style st = plainStyle();
  st.lineDensity = Transfer(0, 1, 8.f, 8.f);
  const frame::LineResult r = linesOf(fr, specOf(planeCamera(0, 0, kUpp), st, "2d:0.5,0.5", s));
  double vLong = 0, vShort = 0;
  std::size_t nLong = 0, nShort = 0;
  for (std::uint32_t id = 2; id < 60; ++id) {  // skip the outermost lines
    for (std::uint32_t i = r.samples().begin(id); i < r.samples().end(id); ++i) {
      if (r.samples().pixel[i].y < 60 || r.samples().pixel[i].y > 240) continue;
      ((id - 1) % 2 == 0 ? vLong : vShort) += r.v[i];
      ++((id - 1) % 2 == 0 ? nLong : nShort);
    }
  }
  EXPECT_GE(vLong / static_cast<double>(nLong), 0.9);
  EXPECT_LE(vShort / static_cast<double>(nShort), 0.1);
}

// --- 4. each effect changes its measure, and only its own -----------------------------------

namespace {
struct Measures {
  double widthPx = 0;     // across an isolated horizontal line: pixels >= half the column's peak
  double opacity = 0;     // its peak coverage
  double gaps = 0;        // fraction of its centre row below 30 % of the peak (texture)
  double density = 0;     // mean v over the field of parallel lines
  double overshootPx = 0; // how far ink (>= half the peak) reaches past the line's right end
};
// The isolated line lies off pixel centres (250.3): on them (250.5), the rows beside it sit at
// exactly half coverage, where float noise in the strip decides the width measure.
constexpr float kIsoY = 250.3f, kIsoX0 = 60.f, kIsoX1 = 300.f;

Measures measure(const frame::LineResult& r, std::uint32_t isolatedId) {
  Measures m;
  const cv::Mat& c = r.coverage;
  const int y = static_cast<int>(kIsoY);
  double peak = 0;
  cv::minMaxLoc(c(cv::Rect(static_cast<int>(kIsoX0) + 10, y - 8, static_cast<int>(kIsoX1 - kIsoX0) - 20, 17)), nullptr, &peak);
  m.opacity = peak / 255.0;
  int best = 0, gaps = 0, n = 0;
  for (int x = static_cast<int>(kIsoX0) + 10; x < static_cast<int>(kIsoX1) - 10; ++x) {
    int colPeak = 0;
    for (int yy = y - 8; yy <= y + 8; ++yy) colPeak = std::max<int>(colPeak, c.at<std::uint8_t>(yy, x));
    int count = 0;
    for (int yy = y - 8; yy <= y + 8; ++yy) count += colPeak > 0 && c.at<std::uint8_t>(yy, x) * 2 >= colPeak;
    best = std::max(best, count);
    gaps += c.at<std::uint8_t>(y, x) < 0.3 * peak;
    ++n;
  }
  m.widthPx = best;
  m.gaps = static_cast<double>(gaps) / n;
  int reach = static_cast<int>(kIsoX1);
  for (int x = static_cast<int>(kIsoX1); x < W; ++x)
    for (int yy = y - 8; yy <= y + 8; ++yy)
      if (c.at<std::uint8_t>(yy, x) * 2 >= peak) reach = x;
  m.overshootPx = reach - kIsoX1;
  double sv = 0;
  std::size_t nv = 0;
  for (std::uint32_t i = 0; i < r.samples().size(); ++i) {
    if (r.samples().pathId[i] == isolatedId) continue;
    sv += r.v[i];
    nv += r.visible[i];
  }
  m.density = nv ? sv / static_cast<double>(nv) : 0;
  return m;
}
}  // namespace

TEST_P(GlLines, EachOfTheFiveEffectsChangesItsMeasureAndOnlyItsOwn) {
  scene::Scene s = slab();
  // A field of parallel lines in the upper part, an isolated horizontal line below.
  lines::FeatureLines fl = parallelField(3.f, 20.f, 200.f);
  fl.paths.addPath(std::vector<glm::vec3>{at(kIsoX0, kIsoY), at(kIsoX1, kIsoY)}, lines::kAuthored, lines::kNoComponent, false);
  const auto isoId = static_cast<std::uint32_t>(fl.paths.pathCount());
  frame::Renderer& fr = lr(s, std::move(fl));
  const style::Style base = plainStyle();
  auto run = [&](const style::Style& st) { return measure(linesOf(fr, specOf(planeCamera(0, 0, kUpp), st, "2d:0.5,0.5", s)), isoId); };
  const Measures m0 = run(base);
  EXPECT_NEAR(m0.opacity, 1.0, 0.02);
  EXPECT_LT(m0.gaps, 0.02);
  EXPECT_NEAR(m0.density, 1.0, 0.05);
  EXPECT_LE(m0.overshootPx, 2.0);

  struct Case {
    const char* name;
    void (*edit)(style::Style&);
  };
  const Case cases[] = {
      {"width", [](style::Style& st) { st.lineWidth = Transfer(0, 1, 5.f, 5.f); }},
      {"opacity", [](style::Style& st) { st.lineOpacity = Transfer(0, 1, 0.5f, 0.5f); }},
      {"texture", [](style::Style& st) { st.lineTexture = Transfer(0, 1, 1.f, 1.f); }},
      {"density", [](style::Style& st) { st.lineDensity = Transfer(0, 1, 9.f, 9.f); }},
      {"overshoot", [](style::Style& st) { st.lineOvershoot = Transfer(0, 1, 15.f, 15.f); }},
  };
  for (int k = 0; k < 5; ++k) {
    style::Style st = base;
    cases[k].edit(st);
    const Measures m = run(st);
    const bool changed[5] = {std::abs(m.widthPx - m0.widthPx) >= 2.0, std::abs(m.opacity - m0.opacity) >= 0.2,
                             std::abs(m.gaps - m0.gaps) >= 0.15, std::abs(m.density - m0.density) >= 0.2,
                             std::abs(m.overshootPx - m0.overshootPx) >= 8.0};
    const bool same[5] = {std::abs(m.widthPx - m0.widthPx) <= 0.5, std::abs(m.opacity - m0.opacity) <= 0.02,
                          std::abs(m.gaps - m0.gaps) <= 0.03, std::abs(m.density - m0.density) <= 0.02,
                          std::abs(m.overshootPx - m0.overshootPx) <= 3.0};
    const char* names[5] = {"width", "opacity", "gaps", "density", "overshoot"};
    for (int j = 0; j < 5; ++j) {
      if (j == k) EXPECT_TRUE(changed[j]) << cases[k].name << " must change " << names[j];
      else EXPECT_TRUE(same[j]) << cases[k].name << " must not change " << names[j] << ": " << m.widthPx << " "
                                << m.opacity << " " << m.gaps << " " << m.density << " " << m.overshootPx;
    }
  }
}

TEST_P(GlLines, TextureFollowsArcLengthSoAStillLineDoesNotChange) {
  scene::Scene s = slab();
  frame::Renderer& fr = lr(s, pathsOf({{at(40, 150), at(360, 150)}}));
  style::Style st = plainStyle();
  st.lineTexture = Transfer(0, 1, 1.f, 1.f);
  st.lineTextureWeak = style::LineTexture::Dashed;
  const frame::LineResult a = linesOf(fr, specOf(planeCamera(0, 0, kUpp), st, "2d:0.5,0.5", s));
  // Moving the camera along the line by 10 px: the dash pattern moves with the line.
  const frame::LineResult b = linesOf(fr, specOf(planeCamera(10 * kUpp, 0, kUpp), st, "2d:0.5,0.5", s));
  ASSERT_FALSE(a.coverage.empty() || b.coverage.empty());
  cv::Mat ra = a.coverage(cv::Rect(100, 145, 200, 11)), rb = b.coverage(cv::Rect(90, 145, 200, 11));
  cv::Mat diff;
  cv::absdiff(ra, rb, diff);
  EXPECT_LT(cv::mean(diff)[0], 3.0);
  EXPECT_GT(cv::countNonZero(ra < 40), 300) << "the dashes have gaps";
}

// --- 5. the priority buffer agrees with the CPU reference -----------------------------------

namespace {
// The CPU reference of the priority pass (Cole et al. 2006, §3.3) on a frame's own visibility:
// E per sample from the focus, the priority buffer drawn by the reference
// rasteriser (lines::drawPathsIntoIdImage: capsules between samples, lowest priority first, the
// visible segments only) and v in the w x w window.
struct PriorityReference {
  std::vector<std::uint8_t> visible;
  std::vector<float> v;
  cv::Mat priorityIds;  // CV_32S, top row first
};
PriorityReference priorityReference(const frame::LineResult& r, const frame::FrameSpec& spec) {
  const style::Style& st = spec.style;
  const lines::ScreenSamples& smp = r.samples();
  PriorityReference ref;
  ref.visible = r.visible;
  const focus::EmphasisParams ep{st.d0, st.d1, st.e0, st.e1};
  std::vector<float> widths(smp.size());
  for (std::size_t i = 0; i < smp.size(); ++i)
    widths[i] = st.lineDensity(focus::emphasis(focus::focusValue(spec.focus, smp.world[i], smp.pixel[i], 0), ep)) *
                pixelScale(spec.height);
  lines::DensityOptions density;
  density.windowPx = st.densityWindowPx;
  lines::RasterOptions raster;
  raster.minWidthPx = density.minWidthPx;
  ref.priorityIds = cv::Mat(spec.height, spec.width, CV_32SC1, cv::Scalar(0));
  lines::drawPathsIntoIdImage(ref.priorityIds, smp, widths, lines::drawOrderLowToHigh(r.priority), ref.visible,
                              nullptr, raster);
  ref.v = lines::degreeOfVisibility(smp, ref.visible, widths, lines::viewOf(ref.priorityIds), density);
  return ref;
}
}  // namespace

TEST_P(GlLines, PriorityBufferAndVAgreeWithTheCpuReference) {
  scene::Scene s = test::rowOfBoxes();
  frame::Renderer& fr = lr(s);
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  style::Style st;  // default density transfer: 9 px far from the focus, 1.5 px at it
  st.lineHysteresis = false;
  for (const char* f : {"2d:0.2,0.5", "3d:5,0.5,0"}) {
    frame::FrameSpec spec = specOf(cam, st, f, s);
    spec.keepLineBuffers = true;
    const frame::LineResult r = linesOf(fr, spec);
    ASSERT_GT(r.prioritySegments, 50u);
    ASSERT_EQ(r.priorityIds.size(), cv::Size(W, H));
    const PriorityReference ref = priorityReference(r, spec);
    ASSERT_EQ(ref.v.size(), r.v.size());
    const double differing = cv::countNonZero(ref.priorityIds != r.priorityIds) / static_cast<double>(W * H);
    // Merged capsules (collinear runs, linear widths within 0.05 px) flip a few edge pixels.
    EXPECT_LE(differing, 0.001) << f << ": priority buffer pixels differing";
    double maxD = 0, sumD = 0;
    std::size_t n = 0;
    std::vector<double> ds;
    for (std::size_t i = 0; i < ref.v.size(); ++i) {
      if (!ref.visible[i]) continue;
      const double d = std::abs(ref.v[i] - r.v[i]);
      maxD = std::max(maxD, d);
      sumD += d;
      ds.push_back(d);
      ++n;
    }
    std::sort(ds.begin(), ds.end());
    const double p99 = ds.empty() ? 0.0 : ds[ds.size() * 99 / 100];
    ASSERT_GT(n, 100u);
    std::printf("%s: %.4f %% priority pixels differ, |v - v_ref| max %.3f p99 %.3f mean %.5f over %zu samples\n", f,
                differing * 100, maxD, p99, sumD / static_cast<double>(n), n);
    // v counts a sample's own id in a 5x5 window over what a full line gives (>= 6 px for the
    // narrowest lines), so each window pixel that a merged capsule flips moves v by up to ~1/6:
    // allow two such pixels at the worst sample, and require nearly all samples to agree.
    EXPECT_LE(maxD, 0.34) << f << ": max |v - v_ref|";
    EXPECT_LE(p99, 0.07) << f << ": 99th percentile of |v - v_ref|";
    EXPECT_LE(sumD / static_cast<double>(n), 0.005) << f << ": mean |v - v_ref|";
  }
}

// --- the whole frame ------------------------------------------------------------------------

namespace {
// A frame of the row of boxes, white components, with the default (emphasised) style.
frame::FrameSpec boxFrameSpec(const scene::Scene& s) {
  frame::FrameSpec spec;
  spec.camera = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  spec.width = W;
  spec.height = H;
  spec.componentColours.assign(s.components.size(), glm::vec3(0.9f));
  spec.focus.modelDiameter = s.diameter();
  spec.focus.imageDiameterPx = 500.f;
  return spec;
}
}  // namespace

TEST_P(GlLines, FrameCompositesLinesOverColourAndExportsLayersAndSvg) {
  scene::Scene s = test::rowOfBoxes();
  frame::Renderer& fr = lr(s);
  frame::FrameSpec spec = boxFrameSpec(s);
  spec.style.paperTexture = style::PaperTexture::None;
  spec.style.lineTextureStrong = spec.style.lineTextureWeak = style::LineTexture::Solid;
  spec.style.lineOpacity = Transfer(0, 1, 1.f, 1.f);
  spec.style.lineWidth = Transfer(0, 1, 3.f, 3.f);
  spec.wantLayers = true;
  spec.wantStrokes = true;
  auto f = fr.render(spec);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->image.type(), CV_8UC3);
  ASSERT_EQ(f->linesRgba.type(), CV_8UC4);
  // Where the line layer is opaque, the frame has the line colour; where it is empty, the colour pass.
  int opaque = 0, checked = 0;
  const cv::Vec3b lc(static_cast<std::uint8_t>(std::lround(spec.style.lineColour.b * 255)),
                     static_cast<std::uint8_t>(std::lround(spec.style.lineColour.g * 255)),
                     static_cast<std::uint8_t>(std::lround(spec.style.lineColour.r * 255)));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const cv::Vec4b l = f->linesRgba.at<cv::Vec4b>(y, x);
      if (l[3] == 255) {
        ++opaque;
        EXPECT_EQ(f->image.at<cv::Vec3b>(y, x), lc);
      } else if (l[3] == 0 && ++checked % 97 == 0) {
        EXPECT_EQ(f->image.at<cv::Vec3b>(y, x), f->colourOnly.at<cv::Vec3b>(y, x));
      }
    }
  EXPECT_GT(opaque, 100);
  ASSERT_FALSE(f->lines.strokes.empty());
  io::SvgLinesOptions so;
  so.width = W;
  so.height = H;
  std::string svg = io::linesToSvg(f->lines.strokes, so);
  EXPECT_NE(svg.find("<path"), std::string::npos);
  EXPECT_NE(svg.find("stroke-width"), std::string::npos);
  // Lines off: the frame is the colour pass.
  spec.lines = false;
  auto g = fr.render(spec);
  ASSERT_TRUE(g.ok());
  EXPECT_FALSE(g->drewLines);
  EXPECT_EQ(cv::norm(g->image, f->colourOnly, cv::NORM_INF), 0.0);
}

TEST_P(GlLines, LineSamplingBesideTheColourPassGivesTheSameFrame) {
  scene::Scene s = test::rowOfBoxes();
  frame::FrameSpec spec = boxFrameSpec(s);
  spec.overlapLineSampling = true;
  auto beside = lr(s).render(spec);
  // The scene set again: nothing kept, the samples taken anew, now after the colour pass.
  frame::Renderer& fr = lr(s);
  const long samplings = fr.work().lineSamplings;
  spec.overlapLineSampling = false;
  auto after = fr.render(spec);
  ASSERT_TRUE(beside.ok() && after.ok());
  EXPECT_EQ(fr.work().lineSamplings, samplings + 1);
  EXPECT_FALSE(after->lines.reusedView);
  EXPECT_GT(cv::countNonZero(after->lines.coverage), 1000);
  cv::Mat diff;
  cv::absdiff(beside->image, after->image, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "the overlapped frame must equal the sequential one";
}

// --- 6. continuous visibility on models whose visible lines are known ---------------------

namespace {
// One component of `s` under construction, made of subdivided quads and triangles; its range is
// closed when it goes out of scope.
class Part {
 public:
  Part(scene::Scene& s, const std::string& name) : s_(s), id_(static_cast<std::uint32_t>(s.components.size())) {
    scene::Component c;
    c.name = c.meshName = name;
    c.materialName = name + "_material";
    c.firstIndex = static_cast<std::uint32_t>(s.mesh.indices.size());
    s.components.push_back(c);
  }
  ~Part() {
    scene::Component& c = s_.components[id_];
    c.indexCount = static_cast<std::uint32_t>(s_.mesh.indices.size()) - c.firstIndex;
  }
  Part(const Part&) = delete;
  Part& operator=(const Part&) = delete;
  std::uint32_t vertex(const glm::vec3& p) {
    s_.mesh.positions.push_back(p);
    s_.mesh.normals.emplace_back(0.f);
    s_.mesh.componentOfVertex.push_back(id_);
    return static_cast<std::uint32_t>(s_.mesh.positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    for (std::uint32_t v : {a, b, c}) s_.mesh.indices.push_back(v);
  }
  // The planar quad a b c d (counter-clockwise seen from outside) as nu x nv cells of two
  // coplanar triangles each.
  void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, int nu, int nv) {
    const auto base = static_cast<std::uint32_t>(s_.mesh.positions.size());
    for (int j = 0; j <= nv; ++j)
      for (int i = 0; i <= nu; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(nu), v = static_cast<float>(j) / static_cast<float>(nv);
        vertex(glm::mix(glm::mix(a, b, u), glm::mix(d, c, u), v));
      }
    auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (nu + 1) + i); };
    for (int j = 0; j < nv; ++j)
      for (int i = 0; i < nu; ++i) {
        triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }

 private:
  scene::Scene& s_;
  std::uint32_t id_;
};

using Segment = std::pair<glm::vec3, glm::vec3>;

// A box whose every face is n x n cells of coplanar triangles; its 12 edges appended to `truth`.
void addSubdividedBox(scene::Scene& s, glm::vec3 lo, glm::vec3 hi, int n, const std::string& name,
                      std::vector<Segment>& truth) {
  auto corner = [&](int i) { return glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
  Part part(s, name);
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) part.quad(corner(q[0]), corner(q[1]), corner(q[2]), corner(q[3]), n, n);
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) truth.push_back({corner(i), corner(i | bit)});
}

// An L-shaped prism (profile (0,0) (3,0) (3,1) (1,1) (1,3) (0,3) times `unit`, extruded over
// z in [z0, z1]), every face cells of `unit / 4` — a concave crease along its inner corner; its 18
// edges appended to `truth`.
void addLPrism(scene::Scene& s, float unit, float z0, float z1, std::vector<Segment>& truth) {
  const glm::vec2 P[6] = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  const float h = 0.25f * unit;
  auto cells = [&](float len) { return std::max(1, static_cast<int>(std::lround(len / h))); };
  Part part(s, "L");
  for (int k = 0; k < 6; ++k) {
    const glm::vec2 a = P[k] * unit, b = P[(k + 1) % 6] * unit;
    part.quad({a, z0}, {b, z0}, {b, z1}, {a, z1}, cells(glm::distance(a, b)), cells(z1 - z0));
    truth.push_back({{a, z0}, {b, z0}});
    truth.push_back({{a, z1}, {b, z1}});
    truth.push_back({{a, z0}, {a, z1}});
  }
  // The caps as three rectangles whose cells meet edge to edge (no T-junctions).
  const glm::vec4 rects[3] = {{0, 0, 1, 1}, {1, 0, 3, 1}, {0, 1, 1, 3}};
  for (glm::vec4 r : rects) {
    r *= unit;
    const int nu = cells(r.z - r.x), nv = cells(r.w - r.y);
    part.quad({r.x, r.y, z1}, {r.z, r.y, z1}, {r.z, r.w, z1}, {r.x, r.w, z1}, nu, nv);
    part.quad({r.x, r.y, z0}, {r.x, r.w, z0}, {r.z, r.w, z0}, {r.z, r.y, z0}, nv, nu);
  }
}

// A cylinder about the y axis (radius r, y in [y0, y1]) of `around` side quads of `up` cells
// each, capped by fans. Its two rims, and the side edges on the silhouette seen from `eye`, are
// appended to `truth`.
void addCylinder(scene::Scene& s, float r, float y0, float y1, int around, int up, glm::vec3 eye,
                 std::vector<Segment>& truth) {
  auto at = [&](int j, float y) {
    const float t = 2.f * glm::pi<float>() * static_cast<float>(j % around) / static_cast<float>(around);
    return glm::vec3(r * std::cos(t), y, r * std::sin(t));
  };
  Part part(s, "cylinder");
  for (int j = 0; j < around; ++j) part.quad(at(j + 1, y0), at(j, y0), at(j, y1), at(j + 1, y1), 1, up);
  const std::uint32_t top = part.vertex({0, y1, 0}), bottom = part.vertex({0, y0, 0});
  std::vector<std::uint32_t> rimTop, rimBottom;
  for (int j = 0; j < around; ++j) {
    rimTop.push_back(part.vertex(at(j, y1)));
    rimBottom.push_back(part.vertex(at(j, y0)));
  }
  for (int j = 0; j < around; ++j) {
    const auto k = static_cast<std::size_t>(j), k1 = static_cast<std::size_t>((j + 1) % around);
    part.triangle(top, rimTop[k1], rimTop[k]);
    part.triangle(bottom, rimBottom[k], rimBottom[k1]);
    truth.push_back({at(j, y1), at(j + 1, y1)});
    truth.push_back({at(j, y0), at(j + 1, y0)});
  }
  // Side quad j spans angles j..j+1; the edge at j is on the silhouette where quads j-1 and j
  // face the eye differently.
  auto facing = [&](int j) {
    const glm::vec3 a = at(j, y0), b = at(j + 1, y0);
    const glm::vec3 n = glm::normalize(glm::vec3(a.x + b.x, 0.f, a.z + b.z));
    return glm::dot(n, eye - a) > 0.f;
  };
  for (int j = 0; j < around; ++j)
    if (facing((j + around - 1) % around) != facing(j)) truth.push_back({at(j, y0), at(j, y1)});
}

// Whether the segment from the eye to p crosses a triangle of `s` before p (by more than 1e-4 of
// the distance): a dense ray test, in double precision.
bool occluded(const scene::Scene& s, glm::dvec3 eye, glm::dvec3 p) {
  const glm::dvec3 d = p - eye;
  for (std::size_t t = 0; t + 2 < s.mesh.indices.size(); t += 3) {
    const glm::dvec3 a(s.mesh.positions[s.mesh.indices[t]]), b(s.mesh.positions[s.mesh.indices[t + 1]]),
        c(s.mesh.positions[s.mesh.indices[t + 2]]);
    const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(d, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-14) continue;
    const glm::dvec3 o = eye - a;
    const double u = glm::dot(o, q) / det;
    if (u < 0.0 || u > 1.0) continue;
    const glm::dvec3 w = glm::cross(o, e1);
    const double v = glm::dot(d, w) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double tt = glm::dot(e2, w) / det;
    if (tt > 1e-6 && tt < 1.0 - 1e-4) return true;
  }
  return false;
}

// The true lines against what a frame drew, in projected length: the visible parts covered by
// ink (>= 1/4) within a pixel, and the hidden parts (farther than 3 px from any visible part, so
// that a line's width and its ends at an occluder's edge do not count) inked at all (>= 1/4).
struct LineCoverage {
  double visiblePx = 0, coveredPx = 0, hiddenPx = 0, drawnHiddenPx = 0;
  double covered() const { return visiblePx > 0 ? coveredPx / visiblePx : 0.0; }
  double drawnHidden() const { return hiddenPx > 0 ? drawnHiddenPx / hiddenPx : 0.0; }
};
LineCoverage measureCoverage(const scene::Scene& s, const scene::Camera& cam, const std::vector<Segment>& truth,
                             const cv::Mat& coverage) {
  struct Pt {
    glm::vec2 px;
    double len;
    bool visible;
  };
  std::vector<Pt> pts;
  for (const Segment& seg : truth) {
    const glm::vec3 a = scene::projectToPixel(cam, W, H, seg.first), b = scene::projectToPixel(cam, W, H, seg.second);
    const float len = glm::distance(glm::vec2(a), glm::vec2(b));
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.5f)));
    for (int k = 0; k < steps; ++k) {
      const glm::vec3 p = glm::mix(seg.first, seg.second, (static_cast<float>(k) + 0.5f) / static_cast<float>(steps));
      const glm::vec3 q = scene::projectToPixel(cam, W, H, p);
      if (q.z <= 0.f || q.x < 2.f || q.y < 2.f || q.x > W - 2.f || q.y > H - 2.f) continue;
      pts.push_back({glm::vec2(q), len / steps, !occluded(s, glm::dvec3(cam.eye), glm::dvec3(p))});
    }
  }
  cv::Mat nearVisible = cv::Mat::zeros(H, W, CV_8U);
  for (const Pt& p : pts)
    if (p.visible) nearVisible.at<std::uint8_t>(static_cast<int>(p.px.y), static_cast<int>(p.px.x)) = 255;
  cv::dilate(nearVisible, nearVisible, cv::Mat::ones(7, 7, CV_8U));
  LineCoverage c;
  for (const Pt& p : pts) {
    const int x = static_cast<int>(p.px.x), y = static_cast<int>(p.px.y);
    if (p.visible) {
      double ink = 0;
      cv::minMaxLoc(coverage(cv::Rect(x - 1, y - 1, 3, 3)), nullptr, &ink);
      c.visiblePx += p.len;
      c.coveredPx += ink >= 64 ? p.len : 0.0;
    } else if (!nearVisible.at<std::uint8_t>(y, x)) {
      c.hiddenPx += p.len;
      c.drawnHiddenPx += coverage.at<std::uint8_t>(y, x) >= 64 ? p.len : 0.0;
    }
  }
  return c;
}

// Density control off (1-px priority lines, constant), 2-px solid strokes, no overshoot.
style::Style continuityStyle(bool silhouettes) {
  style::Style st = plainStyle();
  st.drawSilhouettes = silhouettes;
  return st;
}

scene::Camera viewFrom(const scene::Scene& s, glm::vec3 dir, float distance) {
  scene::Camera c;
  c.fovYDeg = 30.f;
  c.target = s.bounds.centre();
  c.eye = c.target + glm::normalize(dir) * distance;
  c.up = {0, 1, 0};
  scene::fitClipPlanes(c, s.bounds);
  return c;
}

void expectContinuous(const char* what, const LineCoverage& c, const frame::LineResult& r, double minHiddenPx) {
  std::printf("%s: %.1f of %.1f visible px covered (%.2f %%), %.1f of %.1f hidden px drawn (%.2f %%), %zu runs\n", what,
              c.coveredPx, c.visiblePx, 100.0 * c.covered(), c.drawnHiddenPx, c.hiddenPx, 100.0 * c.drawnHidden(),
              r.runs.size());
  EXPECT_GT(c.visiblePx, 500.0) << what;
  EXPECT_GE(c.covered(), 0.99) << what << ": visible lines must be drawn whole";
  EXPECT_GE(c.hiddenPx, minHiddenPx) << what << ": the view must hide some lines";
  EXPECT_LT(c.drawnHidden(), 0.01) << what << ": hidden lines must not be drawn";
  if (::testing::Test::HasFailure()) test::dumpImages(std::string("continuity_") + what, r.coverage);
}
}  // namespace

TEST_P(GlLines, EveryVisibleCreaseOfASubdividedCubeIsDrawnWhole) {
  scene::Scene s;
  std::vector<Segment> truth;
  addSubdividedBox(s, {-1, -1, -1}, {1, 1, 1}, 16, "cube", truth);
  scene::finalizeScene(s);
  frame::Renderer& fr = lr(s);
  for (glm::vec3 dir : {glm::vec3(1.0f, 0.8f, 1.4f), glm::vec3(-0.4f, 0.25f, 1.f), glm::vec3(2.f, -0.3f, 0.5f)}) {
    const scene::Camera cam = viewFrom(s, dir, 7.f);
    const frame::LineResult r = linesOf(fr, specOf(cam, continuityStyle(false), "2d:0.5,0.5", s));
    ASSERT_EQ(fr.featureLines().paths.pathCount(), 12u) << "the coplanar triangles make no lines";
    expectContinuous("cube", measureCoverage(s, cam, truth, r.coverage), r, 100.0);
    // Each edge is one run or none: no dashes.
    for (std::uint32_t id = 1; id <= 12; ++id) {
      const auto runs = std::count_if(r.runs.begin(), r.runs.end(), [&](const lines::SampleRun& k) { return k.pathId == id; });
      EXPECT_LE(runs, 1) << "edge " << id << " is drawn in pieces";
    }
  }
}

TEST_P(GlLines, SilhouettesOfAFinelyTessellatedCylinderAreDrawnWhole) {
  const glm::vec3 dir(0.7f, 0.9f, 1.2f);
  scene::Scene probe;
  std::vector<Segment> unused;
  addCylinder(probe, 1.f, -1.5f, 1.5f, 256, 8, glm::vec3(0.f), unused);
  scene::finalizeScene(probe);
  const scene::Camera cam = viewFrom(probe, dir, 9.f);
  scene::Scene s;
  std::vector<Segment> truth;
  addCylinder(s, 1.f, -1.5f, 1.5f, 256, 8, cam.eye, truth);
  scene::finalizeScene(s);
  frame::Renderer& fr = lr(s);
  const frame::LineResult r = linesOf(fr, specOf(cam, continuityStyle(true), "2d:0.5,0.5", s));
  EXPECT_GE(r.silhouettePaths, 2u);
  expectContinuous("cylinder", measureCoverage(s, cam, truth, r.coverage), r, 300.0);
}

TEST_P(GlLines, AnLShapeInFrontOfAWallHidesExactlyWhatItCovers) {
  scene::Scene s;
  std::vector<Segment> truth;
  addSubdividedBox(s, {-1.f, -1.f, -1.f}, {2.f, 2.f, -0.6f}, 12, "wall", truth);
  addLPrism(s, 1.f, 0.f, 1.f, truth);
  scene::finalizeScene(s);
  frame::Renderer& fr = lr(s);
  for (glm::vec3 dir : {glm::vec3(0.35f, 0.45f, 1.f), glm::vec3(-0.5f, -0.3f, 1.f)}) {
    const scene::Camera cam = viewFrom(s, dir, 14.f);
    const frame::LineResult r = linesOf(fr, specOf(cam, continuityStyle(false), "2d:0.5,0.5", s));
    expectContinuous("l_shape", measureCoverage(s, cam, truth, r.coverage), r, 100.0);
  }
}

TEST_P(GlLines, SeamsOfThinBattensLessThanAPixelApartAreDrawnWhole) {
  // The default house's standing roof seams: battens so thin that their four long edges lie within
  // a pixel of each other on screen. Lines do not hide lines, so each visible edge is one run.
  scene::Scene s;
  std::vector<Segment> truth, slabEdges;
  addSubdividedBox(s, {-3.f, -0.2f, -2.f}, {3.f, 0.f, 2.f}, 12, "slab", slabEdges);
  constexpr int kBattens = 8;
  constexpr float kThin = 0.008f;
  for (int k = 0; k < kBattens; ++k) {
    const float x = -2.4f + 0.6f * static_cast<float>(k);  // running away from the eye, as up a roof
    addSubdividedBox(s, {x, 0.f, -1.8f}, {x + kThin, kThin, 1.8f}, 4, "batten" + std::to_string(k), truth);
  }
  truth.insert(truth.end(), slabEdges.begin(), slabEdges.end());
  scene::finalizeScene(s);
  frame::Renderer& fr = lr(s);
  const scene::Camera cam = viewFrom(s, {0.3f, 1.f, 1.1f}, 12.f);
  const frame::LineResult r = linesOf(fr, specOf(cam, continuityStyle(false), "2d:0.5,0.5", s));
  const lines::ScreenSamples& smp = r.samples();
  // On screen the batten is under a pixel wide.
  const glm::vec3 a = scene::projectToPixel(cam, W, H, {0.f, kThin, 0.f}), b = scene::projectToPixel(cam, W, H, {kThin, kThin, 0.f});
  ASSERT_LT(glm::distance(glm::vec2(a), glm::vec2(b)), 1.f);
  expectContinuous("battens", measureCoverage(s, cam, truth, r.coverage), r, 0.0);
  // The long edges of every batten that the eye sees (both top edges and the bottom one on the
  // eye's side, a concave crease against the slab) are visible as one run each. The paper's item
  // buffer cut those bottom edges into 7 to 30 pieces here, as it did the house's seams. (What is
  // drawn of them is then the priority buffer's business: lines within a pixel of each other thin
  // each other even at 1 px — the ink, measured above, stays whole.)
  const std::vector<lines::SampleRun> visibleRuns = lines::visibleRuns(smp, r.visible, 2);
  int seen = 0;
  for (std::uint32_t id = 1; id <= r.staticPaths; ++id) {
    const std::uint32_t i0 = smp.begin(id), i1 = smp.end(id);
    const glm::vec3 p0 = smp.world[i0], p1 = smp.world[i1 - 1];
    if (i1 - i0 < 20 || p0.y < -1e-4f || std::abs(p0.y - p1.y) > 1e-4f || std::abs(p0.x - p1.x) > 1e-4f) continue;
    if (occluded(s, glm::dvec3(cam.eye), glm::dvec3(smp.world[(i0 + i1) / 2]))) continue;
    ++seen;
    const auto runs = std::count_if(visibleRuns.begin(), visibleRuns.end(), [&](const lines::SampleRun& k) { return k.pathId == id; });
    EXPECT_EQ(runs, 1) << "edge " << id << " at x = " << p0.x << ", y = " << p0.y;
  }
  EXPECT_GE(seen, 3 * kBattens);
}

INSTANTIATE_TEST_SUITE_P(Backend, GlLines, ::testing::Values(test::Backend::Gl, test::Backend::Cpu),
                         test::backendParamName);

// --- the GL backend against the CPU backend -------------------------------------------------

class GlAndCpuLines : public test::GlTest {};

TEST_F(GlAndCpuLines, LinePassesAgree) {
  // The CPU backend's depth, priority buffer and strokes stand in for GL's wherever the GL
  // backend is not used; they must not change what is drawn. The line samples are tested in core
  // against either backend's polygon depth (within 4e-5 of each other), so a sample may flip only
  // where it lies within that of the bias — none does here.
  scene::Scene s = test::rowOfBoxes();
  frame::Renderer& gr = renderer(test::Backend::Gl, s);
  frame::Renderer& cr = renderer(test::Backend::Cpu, s);
  ASSERT_STREQ(gr.backend().name(), "gl");
  ASSERT_STREQ(cr.backend().name(), "cpu");
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  style::Style st;
  st.lineHysteresis = false;
  for (const char* f : {"2d:0.2,0.5", "3d:5,0.5,0"}) {
    const frame::FrameSpec spec = specOf(cam, st, f, s);
    const frame::LineResult g = linesOf(gr, spec), c = linesOf(cr, spec);
    ASSERT_EQ(g.visible.size(), c.visible.size());
    std::size_t visible = 0, flipped = 0;
    double dv = 0;
    for (std::size_t i = 0; i < g.visible.size(); ++i) {
      visible += g.visible[i];
      flipped += g.visible[i] != c.visible[i];
      dv += std::abs(g.v[i] - c.v[i]);
    }
    ASSERT_GT(visible, 500u) << f;
    EXPECT_LE(static_cast<double>(flipped) / static_cast<double>(visible), 0.005) << f << ": visibility flipped";
    EXPECT_LE(dv / static_cast<double>(visible), 0.01) << f << ": mean |v_gl - v_cpu|";
    cv::Mat diff;
    cv::absdiff(g.coverage, c.coverage, diff);
    const double inked = cv::countNonZero(g.coverage > 32);
    ASSERT_GT(inked, 1000.0);
    EXPECT_LE(cv::countNonZero(diff > 64) / inked, 0.01) << f << ": stroke pixels differing";
    // The strokes themselves (GL strips with mitred joins, CPU capsules with round ones): the
    // same coverage up to a few levels, the joins aside.
    const cv::Mat inkedEither = (g.coverage > 0) | (c.coverage > 0);
    const double meanDiff = cv::mean(diff, inkedEither)[0];
    const double over16 = cv::countNonZero(diff > 16) / static_cast<double>(cv::countNonZero(inkedEither));
    EXPECT_LE(meanDiff, 1.5) << f << ": mean |coverage_gl - coverage_cpu| (of 255) where inked";
    EXPECT_LE(over16, 0.01) << f << ": pixels whose coverage differs by more than 16 of 255";
    std::printf("%s: %zu of %zu visible samples flip, %.2f %% of inked pixels differ by > 64, %.2f %% by > 16, mean %.2f\n", f,
                flipped, visible, 100.0 * cv::countNonZero(diff > 64) / inked, 100.0 * over16, meanDiff);
  }
}

TEST_F(GlAndCpuLines, SharedColourDepthGivesTheSameVisibilityAsDrawingThePolygons) {
  // The line test takes the polygons' depth from the colour pass — GL's one-sample depth
  // (blitted), or the CPU backend's visibility buffer — instead of drawing the polygons a second
  // time; the visibility must be what drawing them gives. The reference draws them: the GL
  // backend after a multisampled colour pass, whose depth it cannot share.
  scene::Scene s = test::rowOfBoxes();
  frame::FrameSpec spec = boxFrameSpec(s);
  frame::Renderer& gr = renderer(test::Backend::Gl, s);
  spec.msaa = 4;
  ASSERT_GT(gr.backend().samplesFor(spec.msaa), 1);
  auto own = gr.render(spec);
  ASSERT_TRUE(own.ok()) << own.error().message;
  spec.msaa = 1;
  for (test::Backend b : {test::Backend::Gl, test::Backend::Cpu}) {
    auto shared = renderer(b, s).render(spec);
    ASSERT_TRUE(shared.ok()) << shared.error().message;
    const std::vector<std::uint8_t>& ownVisible = own->lines.visible;
    ASSERT_EQ(ownVisible.size(), shared->lines.visible.size());
    std::size_t differ = 0, visible = 0;
    for (std::size_t i = 0; i < ownVisible.size(); ++i) {
      differ += ownVisible[i] != shared->lines.visible[i];
      visible += ownVisible[i];
    }
    EXPECT_GT(visible, 100u);
    EXPECT_EQ(differ, 0u) << "of " << ownVisible.size() << " samples, the colour pass's depth from "
                          << test::backendName(b);
  }
}
