// Issue 13: keyframes in the scene file (version 2) and the timeline that evaluates them —
// easings, the focus, typed style interpolation, the camera orbit — and the bad keyframes of
// point 4, each a clear error naming the keyframe and its line.
#include "sf/anim/timeline.h"

#include <gtest/gtest.h>

#include "sf/base/paths.h"
#include "sf/io/scene_file.h"
#include "sf/scene/load_model.h"
#include "test_support.h"

using namespace sf;

namespace {

using test::house;

std::string sceneWith(const std::string& keys, int version = 2) {
  return "{\n"
         "  \"format\": \"stylefocus-scene\",\n"
         "  \"version\": " + std::to_string(version) + ",\n"
         "  \"model\": \"m.obj\",\n"
         "  \"animation\": {\n"
         "    \"fps\": 10,\n"
         "    \"keys\": [\n" + keys + "\n    ]\n"
         "  }\n"
         "}\n";
}

const char* kTwoKeys =
    "      {\"time\": 0, \"easing\": \"linear\", \"focus\": {\"model\": \"3d\", \"point\": [0, 0, 0]},\n"
    "       \"set\": {\"focus.d1\": 0.2, \"lines.density_window_px\": 3}},\n"
    "      {\"time\": 1, \"focus\": {\"model\": \"3d\", \"point\": [10, 0, 0]},\n"
    "       \"set\": {\"focus.d1\": 0.6, \"lines.density_window_px\": 6}}";

// The error of a scene file text, or "" when it parses.
std::string errorOf(const std::string& keys) {
  auto r = io::parseSceneFile(sceneWith(keys), "s.json", "");
  return r.ok() ? std::string() : r.error().message;
}

anim::Timeline timelineOf(const std::string& keys) {
  auto sf = io::parseSceneFile(sceneWith(keys), "s.json", "");
  EXPECT_TRUE(sf.ok()) << (sf.ok() ? "" : sf.error().message);
  EXPECT_TRUE(sf->animation.has_value());
  io::SceneFile base = *sf;
  auto setup = frame::resolveSetup(base, house(), {});
  EXPECT_TRUE(setup.ok()) << (setup.ok() ? "" : setup.error().message);
  return anim::Timeline(*sf->animation, *setup, house());
}

}  // namespace

TEST(Easing, EachEasingGoesFromZeroToOneWithItsShape) {
  for (io::Easing e : {io::Easing::Linear, io::Easing::Smooth, io::Easing::EaseIn, io::Easing::EaseOut}) {
    EXPECT_EQ(anim::ease(e, 0.f), 0.f);
    EXPECT_EQ(anim::ease(e, 1.f), 1.f);
    float prev = 0.f;
    for (int i = 1; i <= 100; ++i) {
      const float v = anim::ease(e, static_cast<float>(i) / 100.f);
      EXPECT_GE(v, prev) << io::easingName(e);
      prev = v;
    }
  }
  EXPECT_FLOAT_EQ(anim::ease(io::Easing::Linear, 0.3f), 0.3f);
  EXPECT_FLOAT_EQ(anim::ease(io::Easing::Smooth, 0.5f), 0.5f);
  EXPECT_FLOAT_EQ(anim::ease(io::Easing::Smooth, 0.25f), 0.15625f);
  EXPECT_FLOAT_EQ(anim::ease(io::Easing::EaseIn, 0.5f), 0.25f);
  EXPECT_FLOAT_EQ(anim::ease(io::Easing::EaseOut, 0.5f), 0.75f);
  for (const char* n : {"linear", "smooth", "ease-in", "ease-out"}) EXPECT_TRUE(io::easingFromName(n)) << n;
}

TEST(SceneKeyframes, VersionTwoSavesAndLoadsLosslesslyAndVersionOneIsStillRead) {
  auto s = io::parseSceneFile(sceneWith(kTwoKeys), "s.json", "");
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_TRUE(s->animation);
  EXPECT_EQ(s->animation->keys.size(), 2u);
  EXPECT_EQ(s->animation->frameCount(), 10);  // 1 s at 10 fps
  EXPECT_EQ(s->animation->keys[0].line, 8);
  const std::string text = io::sceneFileToJson(*s);
  EXPECT_NE(text.find("\"version\": 2"), std::string::npos);
  auto back = io::parseSceneFile(text, "t.json", "");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(io::sceneFileToJson(*back), text);

  // Every focus model a key may hold reads back as it was written.
  const char* models =
      "{\"time\": 0, \"focus\": {\"model\": \"plane\", \"point\": [1, 2, 3]}},\n"
      "{\"time\": 1, \"focus\": {\"model\": \"2d\", \"point\": [0.25, 0.75]}},\n"
      "{\"time\": 2, \"focus\": {\"model\": \"segment\", \"values\": [{\"pattern\": \"IfcDoor*\", \"value\": 0.5}], \"default\": 0.25}}";
  auto m = io::parseSceneFile(sceneWith(models), "m.json", "");
  ASSERT_TRUE(m.ok()) << m.error().message;
  auto mb = io::parseSceneFile(io::sceneFileToJson(*m), "mb.json", "");
  ASSERT_TRUE(mb.ok()) << mb.error().message;
  ASSERT_EQ(mb->animation->keys.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(mb->animation->keys[k].focus, m->animation->keys[k].focus) << k;
  EXPECT_EQ(mb->animation->keys[2].focus->segments, (std::vector<focus::SegmentRule>{{"IfcDoor*", 0.5f}}));

  auto v1 = io::parseSceneFile("{\"format\": \"stylefocus-scene\", \"version\": 1, \"model\": \"m.obj\"}", "v1.json", "");
  ASSERT_TRUE(v1.ok()) << v1.error().message;
  EXPECT_FALSE(v1->animation);
  EXPECT_NE(io::sceneFileToJson(*v1).find("\"version\": 1"), std::string::npos);
  auto r = io::parseSceneFile(sceneWith(kTwoKeys, 1), "s.json", "");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("needs \"version\": 2"), std::string::npos) << r.error().message;
}

// Point 4: unsorted times, unknown parameter, NaN, a value outside its range, an unknown easing,
// a camera key with eye = target: one clear error naming the keyframe and the file line.
TEST(SceneKeyframes, BadKeyframesNameTheKeyframeAndTheLine) {
  struct Case {
    const char* what;
    std::string keys;
    const char* expect;
  } cases[] = {
      {"unsorted", "{\"time\": 0},\n{\"time\": 2},\n{\"time\": 1}", "s.json:10: keyframe 2 (animation.keys[2]): time 1 is not after keyframe 1's time 2"},
      {"unknown parameter", "{\"time\": 0},\n{\"time\": 1, \"set\": {\"focus.dd1\": 0.3}}", "s.json:9: keyframe 1 (animation.keys[1]): \"set\": unknown"},
      {"NaN time", "{\"time\": 0},\n{\"time\": \"NaN\"}", "s.json:9: keyframe 1 (animation.keys[1]): \"time\" must be a finite number"},
      {"infinite value", "{\"time\": 0, \"set\": {\"focus.d1\": 1e999}}", "s.json:8: \"focus.d1\": the number 1e999 is out of range (numbers must be finite)"},  // the JSON reader's
      {"out of range", "{\"time\": 0},\n{\"time\": 1,\n \"set\": {\"lines.density_window_px\": 99}}", "s.json:10: keyframe 1 (animation.keys[1]): \"set\": \"lines.density_window_px\""},
      {"unknown easing", "{\"time\": 0, \"easing\": \"bouncy\"}", "s.json:8: keyframe 0 (animation.keys[0]): unknown easing \"bouncy\""},
      {"eye = target", "{\"time\": 0},\n{\"time\": 1, \"camera\": {\"eye\": [1, 2, 3], \"target\": [1, 2, 3]}}", "s.json:9: keyframe 1 (animation.keys[1]): camera eye and target coincide"},
      {"unknown key", "{\"time\": 0, \"focsu\": {}}", "s.json:8: keyframe 0 (animation.keys[0]): unknown key \"focsu\""},
      {"segment value out of range", "{\"time\": 0},\n{\"time\": 1, \"focus\": {\"model\": \"segment\",\n \"values\": [{\"pattern\": \"*Door*\", \"value\": 1.5}]}}",
       "s.json:10: keyframe 1 (animation.keys[1]): \"focus.values\" = 1.5 is out of range [0, 1]"},
      {"unknown focus key", "{\"time\": 0, \"focus\": {\"model\": \"3d\", \"point\": [0, 0, 0], \"piont\": 1}}",
       "s.json:8: keyframe 0 (animation.keys[0]): unknown key \"focus.piont\" (did you mean \"focus.point\"?)"},
  };
  for (const auto& c : cases) {
    const std::string e = errorOf(c.keys);
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.what << ": got \"" << e << "\"";
  }
}

TEST(Timeline, FocusAndStyleParametersFollowTheirKeysWithTheTypedInterpolation) {
  const anim::Timeline tl = timelineOf(kTwoKeys);
  ASSERT_EQ(tl.frameCount(), 10);
  EXPECT_DOUBLE_EQ(tl.timeOf(0), 0.0);
  EXPECT_DOUBLE_EQ(tl.timeOf(9), 1.0);
  auto first = tl.setupAt(0), last = tl.setupAt(9);
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_EQ(first->focus.point, glm::vec3(0.f));
  EXPECT_EQ(last->focus.point, glm::vec3(10.f, 0.f, 0.f));
  EXPECT_FLOAT_EQ(first->style.d1, 0.2f);
  EXPECT_FLOAT_EQ(last->style.d1, 0.6f);
  for (int f = 0; f < 10; ++f) {
    auto s = tl.setupAt(f);
    ASSERT_TRUE(s.ok());
    const float u = static_cast<float>(f) / 9.f;  // linear easing
    EXPECT_NEAR(s->focus.point.x, 10.f * u, 1e-4f) << f;
    EXPECT_NEAR(s->style.d1, 0.2f + 0.4f * u, 1e-5f) << f;
    EXPECT_EQ(s->style.densityWindowPx, static_cast<int>(std::lround(3.0 + 3.0 * u))) << f;  // ints round
  }
  EXPECT_FALSE(tl.setupAt(10).ok());
  EXPECT_FALSE(tl.setupAt(-1).ok());
}

TEST(Timeline, EasingShapesTheSegmentAndAModelChangeSwitchesAtTheLaterKey) {
  const anim::Timeline tl = timelineOf(
      "{\"time\": 0, \"easing\": \"ease-in\", \"focus\": {\"model\": \"3d\", \"point\": [0, 0, 0]}},\n"
      "{\"time\": 1, \"focus\": {\"model\": \"3d\", \"point\": [9, 0, 0]}},\n"
      "{\"time\": 2, \"focus\": {\"model\": \"2d\", \"point\": [0.25, 0.5]}}");
  ASSERT_EQ(tl.frameCount(), 20);
  // Frame f is at time 2 f / 19; in the first second x = 9 u^2.
  for (int f = 0; f * 2 < 19; ++f) {
    const double u = 2.0 * f / 19.0;
    EXPECT_NEAR(tl.setupAt(f)->focus.point.x, 9.0 * u * u, 1e-3) << f;
  }
  EXPECT_EQ(tl.setupAt(18)->focus.model, focus::FocusModel::Point3D);
  EXPECT_EQ(tl.setupAt(19)->focus.model, focus::FocusModel::Point2D);
}

TEST(Timeline, BetweenTwoSegmentationKeysEachComponentCrossFades) {
  // From the front door in focus to the terrace door: each component's emphasis goes linearly
  // from one key's to the other's, so that it moves across the pull instead of jumping at its
  // end; a component no rule names keeps the default's emphasis throughout.
  const anim::Timeline tl = timelineOf(
      "{\"time\": 0, \"easing\": \"linear\", \"focus\": {\"model\": \"segment\", \"values\": [{\"pattern\": \"IfcDoor_Haustuer*\", \"value\": 1}], \"default\": 0.2}},\n"
      "{\"time\": 1, \"focus\": {\"model\": \"segment\", \"values\": [{\"pattern\": \"IfcDoor_Terrassentuer*\", \"value\": 0.8}], \"default\": 0.2}}");
  const scene::Scene& s = house();
  auto indexOf = [&](const std::string& prefix) {
    for (std::size_t i = 0; i < s.components.size(); ++i)
      if (s.components[i].name.rfind(prefix, 0) == 0) return i;
    ADD_FAILURE() << prefix;
    return std::size_t{0};
  };
  const std::size_t front = indexOf("IfcDoor_Haustuer"), terrace = indexOf("IfcDoor_Terrassentuer"),
                    wall = indexOf("IfcWallStandardCase");
  ASSERT_EQ(tl.frameCount(), 10);
  auto first = tl.setupAt(0);
  ASSERT_TRUE(first.ok());
  const auto& st = first->style;
  const focus::EmphasisParams ep{st.d0, st.d1, st.e0, st.e1};
  ASSERT_GT(st.e0 - st.e1, 0.5f);
  auto emphasisOf = [&](const frame::RenderSetup& r, std::size_t c) {
    return focus::emphasis(focus::focusValue(r.focusFrame, {}, {}, static_cast<std::uint32_t>(c)), ep);
  };
  const float frontFrom = focus::emphasis(0.f, ep), frontTo = focus::emphasis(0.8f, ep);
  const float terraceFrom = focus::emphasis(0.8f, ep), terraceTo = focus::emphasis(0.2f, ep);
  EXPECT_GT(frontFrom - frontTo, 0.5f);
  for (int f = 0; f < tl.frameCount(); ++f) {
    auto r = tl.setupAt(f);
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->focusFrame.componentFocus.size(), s.components.size());
    const float u = static_cast<float>(f) / 9.f;
    EXPECT_NEAR(emphasisOf(*r, front), frontFrom + u * (frontTo - frontFrom), 1e-4f) << f;
    EXPECT_NEAR(emphasisOf(*r, terrace), terraceFrom + u * (terraceTo - terraceFrom), 1e-4f) << f;
    EXPECT_NEAR(r->focusFrame.componentFocus[wall], 0.2f, 1e-6f) << f;
  }
  EXPECT_FLOAT_EQ(tl.setupAt(0)->focusFrame.componentFocus[front], 1.f);
  EXPECT_FLOAT_EQ(tl.setupAt(9)->focusFrame.componentFocus[terrace], 0.8f);
}

TEST(Timeline, TheCameraOrbitsAboutItsTargetWithoutFlipping) {
  // A half turn about the target at one distance, up +Y: each frame stays on the circle, at the
  // same height, its up never flips, and the ends are the keys.
  const anim::Timeline tl = timelineOf(
      "{\"time\": 0, \"camera\": {\"eye\": [10, 2, 0], \"target\": [0, 2, 0], \"fov_deg\": 30}},\n"
      "{\"time\": 1, \"camera\": {\"eye\": [0, 2, -10], \"target\": [0, 2, 0], \"fov_deg\": 50}}");
  float prevAngle = 0.f;
  for (int f = 0; f < tl.frameCount(); ++f) {
    auto s = tl.setupAt(f);
    ASSERT_TRUE(s.ok());
    const glm::vec3 o = s->camera.eye - s->camera.target;
    EXPECT_NEAR(glm::length(o), 10.f, 1e-3f) << f;
    EXPECT_NEAR(o.y, 0.f, 1e-3f) << f;
    EXPECT_GT(glm::dot(s->camera.up, glm::vec3(0, 1, 0)), 0.99f) << f;
    const float angle = std::atan2(-o.z, o.x);  // from +X towards -Z: 0 .. pi/2
    EXPECT_GE(angle, prevAngle - 1e-5f) << f;
    prevAngle = angle;
  }
  EXPECT_NEAR(tl.setupAt(0)->camera.eye.x, 10.f, 1e-5f);
  EXPECT_NEAR(tl.setupAt(9)->camera.eye.z, -10.f, 1e-5f);
  EXPECT_NEAR(tl.setupAt(9)->camera.fovYDeg, 50.f, 1e-5f);
  // The orbit itself: distance interpolated geometrically, the shorter way round.
  scene::Camera a, b;
  a.eye = {4, 0, 0};
  b.eye = {0, 0, 16};
  const scene::Camera m = anim::orbitBetween(a, b, 0.5f);
  EXPECT_NEAR(glm::length(m.eye - m.target), 8.f, 1e-4f);
  EXPECT_NEAR(m.eye.x, m.eye.z, 1e-4f);
  EXPECT_GT(m.eye.x, 0.f);
}

TEST(Timeline, TheQuickFormIsTwoSmoothKeys) {
  focus::Focus a, b;
  a.point = {0, 0, 0};
  b.point = {1, 2, 3};
  const io::Animation an = anim::quickPull(a, b, 5.0, 24.0);
  EXPECT_EQ(an.frameCount(), 120);
  ASSERT_EQ(an.keys.size(), 2u);
  EXPECT_EQ(an.keys[0].easing, io::Easing::Smooth);
  EXPECT_DOUBLE_EQ(an.keys[1].time, 5.0);
}

TEST(Timeline, AModelWithoutKeysIsPulledAcrossItsWiderHorizontalAxis) {
  const scene::Scene& s = house();
  const glm::vec3 lo = s.bounds.lo, hi = s.bounds.hi, c = s.bounds.centre();
  const anim::FocusPair p = anim::acrossModel(s);
  EXPECT_EQ(p.from.model, focus::FocusModel::Point3D);
  EXPECT_EQ(p.to.model, focus::FocusModel::Point3D);
  const int axis = hi.x - lo.x >= hi.z - lo.z ? 0 : 2, other = 2 - axis;
  EXPECT_NEAR(p.from.point[axis], lo[axis] + 0.1f * (hi[axis] - lo[axis]), 1e-4f);
  EXPECT_NEAR(p.to.point[axis], hi[axis] - 0.1f * (hi[axis] - lo[axis]), 1e-4f);
  for (const auto& f : {p.from, p.to}) {
    EXPECT_FLOAT_EQ(f.point.y, c.y);
    EXPECT_FLOAT_EQ(f.point[other], c[other]);
  }
  // A model deeper than it is wide is pulled along Z.
  scene::Scene deep;
  deep.bounds.lo = {-1, 0, -10};
  deep.bounds.hi = {1, 2, 10};
  const anim::FocusPair q = anim::acrossModel(deep);
  EXPECT_FLOAT_EQ(q.from.point.z, -8.f);
  EXPECT_FLOAT_EQ(q.to.point.z, 8.f);
  EXPECT_FLOAT_EQ(q.from.point.x, 0.f);
  EXPECT_FLOAT_EQ(q.to.point.y, 1.f);
}

TEST(SceneKeyframes, AKeyIsFoundByItsTimeWithinTheSameTimeTolerance) {
  io::Animation a;
  for (double t : {0.0, 1.5, 4.0}) {
    io::Keyframe k;
    k.time = t;
    a.keys.push_back(k);
  }
  EXPECT_EQ(a.keyAt(1.5), std::optional<std::size_t>(1));
  EXPECT_EQ(a.keyAt(1.5 + io::kSameKeyTime / 2), std::optional<std::size_t>(1));
  EXPECT_EQ(a.keyAt(1.5 + io::kSameKeyTime * 2), std::nullopt);
  EXPECT_EQ(a.keyAt(4.0), std::optional<std::size_t>(2));
  EXPECT_EQ(io::Animation{}.keyAt(0.0), std::nullopt);
}
