// The studio's viewport (issue 14): Scene mode's frame at the playhead is the pull's frame, sized
// to the viewport; the orbit camera round-trips a camera, never flips at the poles, pans with the
// cursor, zooms and frames the model as `render` does; its JSON is the scene file's camera.
#include <gtest/gtest.h>

#include <limits>
#include <tuple>

#include "sf/anim/timeline.h"
#include "sf/scene/primitives.h"
#include "sf/style/style.h"
#include "sf/studio/view.h"

namespace sf::studio {
namespace {

scene::Scene houseLike() {
  scene::Scene s;
  scene::addBox(s, {-2.f, 0.f, -1.f}, {2.f, 1.5f, 1.f}, "body");
  scene::addCylinder(s, {2.5f, 0.f, 0.f}, 0.4f, 3.f, 16, "tower");
  scene::addGrid(s, {-4.f, 0.f, -3.f}, {4.f, 0.f, 3.f}, 4, 3, "ground");
  scene::finalizeScene(s);
  return s;
}

focus::Focus at(glm::vec3 p) {
  focus::Focus f;
  f.model = focus::FocusModel::Point3D;
  f.point = p;
  return f;
}

Document animatedDocument() {
  Document d;
  d.mode = Mode::Scene;
  d.scene.style = "ink-wash";
  d.scene.focus = at({0.f, 1.f, 0.f});
  io::Animation anim;
  anim.fps = 10;
  io::Keyframe k0, k1, k2;
  k0.time = 0;
  k0.easing = io::Easing::Smooth;
  k0.focus = at({-2.f, 0.5f, 1.f});
  k0.set = {{"focus.d1", 0.3}};
  k1.time = 1.0;
  k1.focus = at({2.5f, 2.f, 0.f});
  k1.set = {{"focus.d1", 0.6}};
  k2.time = 2.0;
  k2.focus = at({0.f, 0.f, 0.f});
  k2.camera = io::CameraKey{{6.f, 4.f, 9.f}, {0.f, 0.5f, 0.f}, std::nullopt, std::nullopt};
  anim.keys = {k0, k1, k2};
  d.scene.animation = anim;
  return d;
}

void expectSameSetup(const frame::RenderSetup& a, const frame::RenderSetup& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
  EXPECT_EQ(a.camera.target, b.camera.target);
  EXPECT_EQ(a.camera.fovYDeg, b.camera.fovYDeg);
  EXPECT_EQ(a.focus, b.focus);
  EXPECT_EQ(a.focusFrame.point, b.focusFrame.point);
  EXPECT_EQ(a.focusFrame.pointPx, b.focusFrame.pointPx);
  EXPECT_EQ(style::styleToJson(a.style), style::styleToJson(b.style));
}

TEST(View, FrameSpecAtAKeyframesTimeIsThePullsFrame) {
  const scene::Scene s = houseLike();
  const Document d = animatedDocument();
  const int W = 320, H = 200;
  frame::Overrides o;
  o.width = W;
  o.height = H;
  auto base = frame::resolveSetup(d.scene, s, o);
  ASSERT_TRUE(base.ok()) << base.error().message;
  const anim::Timeline timeline(*d.scene.animation, *base, s);
  ASSERT_EQ(timeline.frameCount(), 20);
  for (int frame : {0, 4, 10, 19}) {
    const double t = timeline.timeOf(frame);
    SCOPED_TRACE(t);
    auto expected = timeline.setupAt(frame);
    ASSERT_TRUE(expected.ok()) << expected.error().message;
    auto got = setupAt(d, s, t, W, H);
    ASSERT_TRUE(got.ok()) << got.error().message;
    expectSameSetup(*got, *expected);
    auto spec = frameSpecAt(d, s, t, W, H);
    ASSERT_TRUE(spec.ok());
    const frame::FrameSpec want = frame::frameSpecFor(*expected);
    EXPECT_EQ(spec->width, W);
    EXPECT_EQ(spec->height, H);
    EXPECT_EQ(spec->camera.eye, want.camera.eye);
    EXPECT_EQ(spec->focus.point, want.focus.point);
    EXPECT_EQ(style::styleToJson(spec->style), style::styleToJson(want.style));
  }
  // The keys' own values at their times.
  auto first = setupAt(d, s, 0.0, W, H);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(first->focus.point, glm::vec3(-2.f, 0.5f, 1.f));
  EXPECT_FLOAT_EQ(first->style.d1, 0.3f);
  auto last = setupAt(d, s, 5.0, W, H);  // after the last key: its values
  ASSERT_TRUE(last.ok());
  EXPECT_EQ(last->focus.point, glm::vec3(0.f));
  EXPECT_FLOAT_EQ(last->style.d1, 0.6f);
  EXPECT_LT(glm::distance(last->camera.eye, glm::vec3(6.f, 4.f, 9.f)), 1e-4f);
}

TEST(View, WithoutKeysTheSetupIsRendersAtTheViewportsSize) {
  const scene::Scene s = houseLike();
  Document d = animatedDocument();
  d.scene.animation.reset();
  frame::Overrides o;
  o.width = 640;
  o.height = 360;
  auto expected = frame::resolveSetup(d.scene, s, o);
  ASSERT_TRUE(expected.ok());
  auto got = setupAt(d, s, 3.0, 640, 360);
  ASSERT_TRUE(got.ok());
  expectSameSetup(*got, *expected);
  // A bad size is an error, not a crash.
  EXPECT_FALSE(setupAt(d, s, 0.0, 0, 360).ok());
}

TEST(Timeline, AFramesSetupIsTheSetupAtItsTimeAndTimesBetweenFramesInterpolate) {
  const scene::Scene s = houseLike();
  const Document d = animatedDocument();
  frame::Overrides o;
  o.width = 320;
  o.height = 200;
  auto base = frame::resolveSetup(d.scene, s, o);
  ASSERT_TRUE(base.ok()) << base.error().message;
  const anim::Timeline timeline(*d.scene.animation, *base, s);
  for (int f = 0; f < timeline.frameCount(); ++f) {
    SCOPED_TRACE(f);
    auto a = timeline.setupAt(f);
    auto b = timeline.setupAtTime(timeline.timeOf(f));
    ASSERT_TRUE(a.ok() && b.ok());
    expectSameSetup(*a, *b);
  }
  // Halfway between frames 2 and 3 (both between the first two keys, linear in the eased u):
  // d1 lies strictly between theirs, and the focus point on the segment between the keys.
  auto f2 = timeline.setupAt(2), f3 = timeline.setupAt(3);
  auto mid = timeline.setupAtTime(0.5 * (timeline.timeOf(2) + timeline.timeOf(3)));
  ASSERT_TRUE(f2.ok() && f3.ok() && mid.ok());
  EXPECT_GT(mid->style.d1, f2->style.d1);
  EXPECT_LT(mid->style.d1, f3->style.d1);
  const glm::vec3 p0(-2.f, 0.5f, 1.f), p1(2.5f, 2.f, 0.f);
  const float u = glm::dot(mid->focus.point - p0, p1 - p0) / glm::dot(p1 - p0, p1 - p0);
  EXPECT_GT(u, glm::dot(f2->focus.point - p0, p1 - p0) / glm::dot(p1 - p0, p1 - p0));
  EXPECT_LT(u, glm::dot(f3->focus.point - p0, p1 - p0) / glm::dot(p1 - p0, p1 - p0));
  EXPECT_LT(glm::length(glm::cross(mid->focus.point - p0, p1 - p0)), 1e-4f);
  // The studio's setup at that time is it.
  auto view = setupAt(d, s, 0.5 * (timeline.timeOf(2) + timeline.timeOf(3)), 320, 200);
  ASSERT_TRUE(view.ok());
  expectSameSetup(*view, *mid);
  // Outside the keys: the first's and the last's values; not a number: an error.
  auto before = timeline.setupAtTime(-3.0), after = timeline.setupAtTime(99.0);
  ASSERT_TRUE(before.ok() && after.ok());
  expectSameSetup(*before, *timeline.setupAt(0));
  expectSameSetup(*after, *timeline.setupAt(timeline.frameCount() - 1));
  EXPECT_FALSE(timeline.setupAtTime(std::numeric_limits<double>::quiet_NaN()).ok());
}

// Everything a camera, a focus frame, a setup and a spec hold, compared exactly.
void expectIdentical(const scene::Camera& a, const scene::Camera& b) {
  EXPECT_TRUE(std::tie(a.eye, a.target, a.up, a.fovYDeg, a.nearPlane, a.farPlane) ==
              std::tie(b.eye, b.target, b.up, b.fovYDeg, b.nearPlane, b.farPlane));
}

void expectIdentical(const focus::FocusFrame& a, const focus::FocusFrame& b) {
  EXPECT_TRUE(std::tie(a.model, a.point, a.pointPx, a.viewDir, a.modelDiameter, a.imageDiameterPx, a.componentFocus) ==
              std::tie(b.model, b.point, b.pointPx, b.viewDir, b.modelDiameter, b.imageDiameterPx, b.componentFocus));
}

void expectIdenticalSpec(const frame::FrameSpec& a, const frame::FrameSpec& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  expectIdentical(a.camera, b.camera);
  expectIdentical(a.focus, b.focus);
  EXPECT_EQ(style::styleToJson(a.style), style::styleToJson(b.style));
  EXPECT_EQ(a.componentColours, b.componentColours);
}

// The spec's parts (camera, focus frame, style, size), the focus and the colours.
void expectIdenticalSetup(const frame::RenderSetup& a, const frame::RenderSetup& b) {
  EXPECT_EQ(a.focus, b.focus);
  EXPECT_EQ(a.componentColours, b.componentColours);
  expectIdenticalSpec(frame::frameSpecFor(a), frame::frameSpecFor(b));
}

TEST(ViewResolver, EqualsFrameSpecAtOverASequenceOfEditsAndFramesOnlyWhenTheFramingChanges) {
  auto s = std::make_shared<const scene::Scene>(houseLike());
  ViewResolver resolver(s);
  Document d;
  d.mode = Mode::Scene;
  d.scene.style = "ink-wash";
  int W = 640, H = 360;
  auto same = [&](const char* step) {
    SCOPED_TRACE(step);
    auto want = setupAt(d, *s, d.time, W, H);
    auto got = resolver.setupAt(d, d.time, W, H);
    ASSERT_EQ(want.ok(), got.ok());
    if (!want.ok()) {
      EXPECT_EQ(want.error().message, got.error().message);
      return;
    }
    expectIdenticalSetup(*got, *want);
    auto wantSpec = frameSpecAt(d, *s, d.time, W, H);
    auto gotSpec = resolver.frameSpecAt(d, d.time, W, H);
    ASSERT_TRUE(wantSpec.ok() && gotSpec.ok());
    expectIdenticalSpec(*gotSpec, *wantSpec);
  };
  same("the default");
  EXPECT_EQ(resolver.counts().framings, 1);
  EXPECT_EQ(resolver.counts().colourings, 1);
  // Edits of the focus, the emphasis and the lines: nothing framed or coloured again.
  d.scene.focus = at({1.f, 0.5f, 0.f});
  same("focus");
  d.scene.styleOverrides["focus.d1"] = 0.45;
  same("d1");
  d.scene.styleOverrides["focus.d0"] = 0.1;
  d.scene.styleOverrides["lines.outline_width"] = 2.5;
  same("d0 and the line width");
  focus::Focus plane;
  plane.model = focus::FocusModel::FocalPlane;
  plane.point = {0.f, 1.f, 0.5f};
  d.scene.focus = plane;
  same("the focal plane");
  EXPECT_EQ(resolver.counts().framings, 1);
  EXPECT_EQ(resolver.counts().colourings, 1);
  // A style switch (another palette: coloured again), a segmentation focus.
  d.scene.style = "blueprint";
  same("blueprint");
  auto seg = focus::parseFocus("segment:tower=1,*=0.2");
  ASSERT_TRUE(seg.ok());
  d.scene.focus = *seg;
  same("segmentation");
  d.scene.styleOverrides["colour.palette"] = "earth";
  same("the palette");
  d.scene.colourRules = {{"tow*", {0.9f, 0.2f, 0.1f}}};
  same("a colour rule");
  const int colourings = resolver.counts().colourings;
  EXPECT_GE(colourings, 2);
  EXPECT_EQ(resolver.counts().framings, 1);
  // The size and the framing: framed again; an explicit camera: no framing.
  W = 500;
  H = 500;
  same("a square viewport");
  d.scene.camera.framing.azimuthDeg = -50.f;
  same("another framing direction");
  EXPECT_EQ(resolver.counts().framings, 3);
  d.scene.camera.automatic = false;
  d.scene.camera.camera.eye = {5.f, 3.f, 7.f};
  d.scene.camera.camera.target = {0.f, 0.5f, 0.f};
  same("an explicit camera");
  d.scene.camera.automatic = true;
  same("automatic again");
  EXPECT_EQ(resolver.counts().framings, 3);
  EXPECT_EQ(resolver.counts().colourings, colourings);
  // Keys and the playhead; errors in the same words.
  Document a = animatedDocument();
  a.scene.colourRules = d.scene.colourRules;
  d.scene.animation = a.scene.animation;
  for (double t : {0.0, 0.37, 1.0, 1.61, 9.0}) {
    d.time = t;
    same("the playhead");
  }
  d.scene.styleOverrides["focus.d1"] = 0.05;  // below d0 = 0.1
  d.scene.animation.reset();
  same("d1 below d0");
  d.scene.styleOverrides["focus.d1"] = 0.45;
  d.scene.focus = *focus::parseFocus("segment:nothing=1");
  same("a segment pattern that matches nothing");
  W = 0;
  same("a bad size");
}

void expectSameCamera(const scene::Camera& a, const scene::Camera& b, float tol) {
  EXPECT_LT(glm::distance(a.eye, b.eye), tol);
  EXPECT_LT(glm::distance(a.target, b.target), tol);
  EXPECT_LT(glm::distance(a.up, b.up), tol);
  EXPECT_NEAR(a.fovYDeg, b.fovYDeg, tol);
}

TEST(OrbitCamera, FromACameraAndBackIsTheSameCamera) {
  const scene::Scene s = houseLike();
  std::vector<scene::Camera> cams;
  cams.push_back(scene::frameScene(s, 16.f / 9.f));
  scene::Camera c;
  c.eye = {-7.f, 3.f, -2.f};
  c.target = {0.5f, 0.2f, -0.3f};
  c.fovYDeg = 52.f;
  cams.push_back(c);
  c.eye = {1.f, -4.f, 0.5f};  // from below
  cams.push_back(c);
  c.up = {0.f, 0.f, 1.f};     // another up axis
  c.eye = {3.f, -5.f, 2.f};
  cams.push_back(c);
  for (std::size_t i = 0; i < cams.size(); ++i) {
    SCOPED_TRACE(i);
    const OrbitCamera o = OrbitCamera::from(cams[i]);
    expectSameCamera(o.camera(s), cams[i], 1e-4f);
    EXPECT_LT(std::fabs(o.elevationDeg), 89.f);
  }
  // The automatic framing's angles are the orbit's.
  const OrbitCamera o = OrbitCamera::from(scene::frameScene(s, 1.5f));
  EXPECT_NEAR(o.azimuthDeg, 35.f, 1e-3f);
  EXPECT_NEAR(o.elevationDeg, 28.f, 1e-3f);
}

TEST(OrbitCamera, NeverFlipsAtThePoles) {
  const scene::Scene s = houseLike();
  OrbitCamera o = OrbitCamera::from(scene::frameScene(s, 16.f / 9.f));
  const glm::vec3 up0 = o.camera(s).up;
  for (float dy : {40.f, 400.f, 4000.f, -9000.f, 9000.f}) {
    const scene::Camera before = o.camera(s);
    o.orbit(13.f, dy, 720);
    const scene::Camera after = o.camera(s);
    EXPECT_LE(std::fabs(o.elevationDeg), 89.f);
    // The view's right vector keeps its side (no roll by 180 degrees) and up stays up.
    const glm::vec3 rb = glm::cross(before.viewDir(), before.up), ra = glm::cross(after.viewDir(), after.up);
    EXPECT_GT(glm::dot(glm::normalize(rb), glm::normalize(ra)), 0.5f) << dy;
    EXPECT_EQ(after.up, up0);
    EXPECT_GT(glm::length(glm::cross(after.viewDir(), glm::normalize(after.up))), 0.01f) << "not looking along up";
  }
  o.elevationDeg = 0.f;
  o.orbit(0.f, 720.f, 720);  // a full viewport's height down: half a turn, stopped at the top
  EXPECT_FLOAT_EQ(o.elevationDeg, 89.f);
}

TEST(OrbitCamera, PanKeepsThePointUnderTheCursorAndZoomKeepsTheTarget) {
  const scene::Scene s = houseLike();
  const int W = 800, H = 450;
  OrbitCamera o = OrbitCamera::from(scene::frameScene(s, static_cast<float>(W) / H));
  const glm::vec3 p = o.target;
  const glm::vec3 before = scene::projectToPixel(o.camera(s), W, H, p);
  o.pan(37.f, -21.f, H);
  const glm::vec3 after = scene::projectToPixel(o.camera(s), W, H, p);
  EXPECT_NEAR(after.x - before.x, 37.f, 0.01f);
  EXPECT_NEAR(after.y - before.y, -21.f, 0.01f);
  // Twice the drag, twice the offset (proportional).
  o.pan(37.f, -21.f, H);
  const glm::vec3 twice = scene::projectToPixel(o.camera(s), W, H, p);
  EXPECT_NEAR(twice.x - before.x, 74.f, 0.02f);
  EXPECT_NEAR(twice.y - before.y, -42.f, 0.02f);
  const float d = o.distance;
  const glm::vec3 t = o.target;
  o.zoom(2.f);
  EXPECT_FLOAT_EQ(o.distance, d / 2.f);
  EXPECT_EQ(o.target, t);
  o.zoom(0.f);  // ignored
  o.zoom(-1.f);
  EXPECT_FLOAT_EQ(o.distance, d / 2.f);
}

TEST(OrbitCamera, FrameAllIsTheAutomaticFraming) {
  const scene::Scene s = houseLike();
  OrbitCamera o;
  o.azimuthDeg = -60.f;
  o.elevationDeg = 15.f;
  o.target = {100.f, 0.f, 0.f};
  o.frameAll(s, 1.6f);
  scene::FramingOptions fo;
  fo.azimuthDeg = -60.f;
  fo.elevationDeg = 15.f;
  fo.fovYDeg = o.fovYDeg;
  expectSameCamera(o.camera(s), scene::frameScene(s, 1.6f, fo), 1e-3f);
  // Every vertex in view.
  const scene::Camera c = o.camera(s);
  for (const auto& v : s.mesh.positions) {
    const glm::vec3 px = scene::projectToPixel(c, 1600, 1000, v);
    EXPECT_GE(px.x, 0.f);
    EXPECT_LE(px.x, 1600.f);
    EXPECT_GE(px.y, 0.f);
    EXPECT_LE(px.y, 1000.f);
  }
}

TEST(CameraJson, IsTheSceneFilesCameraForm) {
  scene::Camera c;
  c.eye = {1.5f, 2.f, -3.25f};
  c.target = {0.f, 0.5f, 0.f};
  c.fovYDeg = 42.f;
  const nlohmann::json j = cameraJson(c);
  const std::string text = R"({"format": "stylefocus-scene", "version": 1, "model": "m.obj", "camera": )" + j.dump() + "}";
  auto sf = io::parseSceneFile(text, "camera.json", ".");
  ASSERT_TRUE(sf.ok()) << sf.error().message;
  EXPECT_FALSE(sf->camera.automatic);
  expectSameCamera(sf->camera.camera, c, 1e-6f);
}

}  // namespace
}  // namespace sf::studio
