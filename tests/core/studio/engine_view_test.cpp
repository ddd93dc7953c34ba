// The studio's viewport (issue 14): Scene mode's frame at the playhead is the pull's frame, sized
// to the viewport; the orbit camera round-trips a camera, never flips at the poles, pans with the
// cursor, zooms and frames the model as `render` does; its JSON is the scene file's camera.
#include <gtest/gtest.h>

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
  for (const auto& [t, frame] : std::vector<std::pair<double, int>>{{0.0, 0}, {1.0, 10}, {2.0, 19}, {0.42, 4}}) {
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
