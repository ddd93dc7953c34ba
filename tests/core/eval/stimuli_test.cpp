// The study's eight stimulus types (Cole et al. 2006, §4.1): each test type's control, and the
// styles: a uniform channel looks the same at every emphasis, an emphasised one as the artist's,
// an absent one is gone — and, rendered on the house, the controls do not depend on the focal
// point while the emphasised versions do.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "../../support/test_support.h"
#include "sf/eval/stimuli.h"
#include "sf/eval/study.h"
#include "sf/eval/study_render.h"
#include "sf/frame/frame_setup.h"
#include "sf/io/scene_file.h"

namespace sf::eval {
namespace {

TEST(Stimuli, TheEightTypesAndTheirControls) {
  ASSERT_EQ(stimulusTypes().size(), 8u);
  int controls = 0;
  for (const auto& t : stimulusTypes()) controls += isControl(t);
  EXPECT_EQ(controls, 3);
  // §4.1: tests 4-8 each against "a corresponding unemphasized image (types 1-3)".
  const int expected[] = {0, 0, 0, 0, 1, 1, 1, 2, 3};
  for (int n = 4; n <= 8; ++n) EXPECT_EQ(controlFor(*stimulusType(n)).number, expected[n]) << "type " << n;
  EXPECT_FALSE(stimulusType(0).ok());
  EXPECT_FALSE(stimulusType(9).ok());
}

// Every effect of a channel, as (name, transfer) pairs, read from the members themselves (not
// from the table the implementation walks).
std::vector<std::pair<const char*, Transfer>> colourEffects(const style::Style& s) {
  return {{"desaturation", s.desaturation}, {"fade", s.fade}, {"blur", s.blur}};
}
std::vector<std::pair<const char*, Transfer>> lineEffects(const style::Style& s) {
  return {{"line_density", s.lineDensity}, {"line_width", s.lineWidth}, {"line_opacity", s.lineOpacity},
          {"line_texture", s.lineTexture}, {"line_overshoot", s.lineOvershoot}};
}

void expectUniform(const std::vector<std::pair<const char*, Transfer>>& held,
                   const std::vector<std::pair<const char*, Transfer>>& original, float level) {
  for (std::size_t i = 0; i < held.size(); ++i)
    for (float e : {0.f, 0.3f, 0.7f, 1.f})
      EXPECT_FLOAT_EQ(held[i].second(e), original[i].second(level)) << held[i].first << " at E = " << e;
}

void expectSame(const std::vector<std::pair<const char*, Transfer>>& a, const std::vector<std::pair<const char*, Transfer>>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].second, b[i].second) << a[i].first;
}

TEST(Stimuli, AUniformChannelIsHeldAtItsLookAtTheLevelAndAnEmphasisedOneIsLeftAlone) {
  style::Style s;
  s.lineOvershoot = Transfer(0.2f, 0.9f, 12.f, 3.f);  // a non-trivial one, the blueprint look
  s.blur = Transfer(0.1f, 0.8f, 6.f, 0.5f);
  for (float level : {1.f, 0.5f}) {
    const style::Style t5 = stimulusStyle(s, *stimulusType(5), level);  // colour emphasised, lines uniform
    expectSame(colourEffects(t5), colourEffects(s));
    expectUniform(lineEffects(t5), lineEffects(s), level);
    EXPECT_TRUE(t5.linesEnabled);
    const style::Style t6 = stimulusStyle(s, *stimulusType(6), level);  // lines emphasised, colour uniform
    expectUniform(colourEffects(t6), colourEffects(s), level);
    expectSame(lineEffects(t6), lineEffects(s));
    const style::Style t1 = stimulusStyle(s, *stimulusType(1), level);
    expectUniform(colourEffects(t1), colourEffects(s), level);
    expectUniform(lineEffects(t1), lineEffects(s), level);
  }
  const style::Style t4 = stimulusStyle(s, *stimulusType(4), 1.f);
  expectSame(colourEffects(t4), colourEffects(s));
  expectSame(lineEffects(t4), lineEffects(s));
  // The focus is the artist's in every type: E(p) is the same map for all of a focal point.
  EXPECT_EQ(t4.d0, s.d0);
  EXPECT_EQ(t4.e1, s.e1);
}

TEST(Stimuli, AnAbsentChannelIsGone) {
  const style::Style s;
  const style::Style t7 = stimulusStyle(s, *stimulusType(7), 1.f);  // colour emphasised, no lines
  EXPECT_FALSE(t7.linesEnabled);
  const style::Style t3 = stimulusStyle(s, *stimulusType(3), 1.f);  // lines uniform, no colour
  EXPECT_TRUE(t3.linesEnabled);
  for (float e : {0.f, 0.5f, 1.f}) EXPECT_EQ(t3.fade(e), 1.f) << "the fill fades all the way to the paper";
}

// The house, 320 x 180 on the CPU backend, focal points at its left and right.
struct HouseStudy {
  StudyManifest plan;
  StudyImages images;
};

const HouseStudy& houseStudy() {
  static const HouseStudy study = [] {
    HouseStudy h;
    h.plan = *planStudy("house", {{"left", "2d:0.3,0.5", ""}, {"right", "2d:0.7,0.5", ""}});
    h.plan.width = 320;
    h.plan.height = 180;
    io::SceneFile sf;
    std::vector<frame::RenderSetup> setups;
    for (const char* f : {"2d:0.3,0.5", "2d:0.7,0.5"}) {
      frame::Overrides o;
      o.width = 320;
      o.height = 180;
      o.focus = *focus::parseFocus(f);
      setups.push_back(*frame::resolveSetup(sf, test::house(), o));
    }
    frame::Renderer r(frame::makeCpuBackend());
    r.setScene(test::house());
    StudyRenderOptions ro;
    ro.msaa = 1;
    h.images = *renderStudy(r, h.plan, setups, ro);
    return h;
  }();
  return study;
}

const cv::Mat& imageOf(const HouseStudy& h, int type, const std::string& fp = "") {
  for (std::size_t i = 0; i < h.plan.stimuli.size(); ++i)
    if (h.plan.stimuli[i].type == type && h.plan.stimuli[i].focalPoint == fp) return h.images.stimuli[i];
  ADD_FAILURE() << "no stimulus of type " << type << " at \"" << fp << "\"";
  static cv::Mat none;
  return none;
}

double meanDiff(const cv::Mat& a, const cv::Mat& b) { return cv::mean(cv::abs(a - b))[0] + cv::mean(cv::abs(b - a))[0]; }

TEST(Stimuli, RenderedTheControlsAreOneImageAndTheTestsFollowTheirFocalPoint) {
  const HouseStudy& h = houseStudy();
  ASSERT_EQ(h.images.stimuli.size(), 13u);
  ASSERT_EQ(h.images.emphasis.size(), 2u);
  // The two E maps differ (left against right focus), each high at its own side.
  const cv::Mat& eL = h.images.emphasis[0];
  const cv::Mat& eR = h.images.emphasis[1];
  const cv::Rect leftR(0, 0, 160, 180), rightR(160, 0, 160, 180);
  EXPECT_GT(cv::mean(eL(leftR))[0], cv::mean(eL(rightR))[0] + 0.1);
  EXPECT_GT(cv::mean(eR(rightR))[0], cv::mean(eR(leftR))[0] + 0.1);
  // A control is drawn once; had it followed the focus, the "uniform" image would be a test.
  // Re-rendered with the other focal point it is the same image, byte for byte.
  {
    io::SceneFile sf;
    frame::Overrides o;
    o.width = 320;
    o.height = 180;
    o.focus = *focus::parseFocus("2d:0.7,0.5");
    const auto setup = *frame::resolveSetup(sf, test::house(), o);
    frame::Renderer r(frame::makeCpuBackend());
    r.setScene(test::house());
    for (int type : {1, 2, 3}) {
      frame::FrameSpec spec = frame::frameSpecFor(setup);
      spec.style = stimulusStyle(setup.style, *stimulusType(type), h.plan.uniformLevel);
      spec.lines = spec.style.linesEnabled;
      auto f = r.render(spec);
      ASSERT_TRUE(f.ok()) << f.error().message;
      EXPECT_EQ(meanDiff(f->image, imageOf(h, type)), 0.0) << "control type " << type << " depends on the focal point";
    }
  }
  for (int type = 4; type <= 8; ++type)
    EXPECT_GT(meanDiff(imageOf(h, type, "left"), imageOf(h, type, "right")), 0.5) << "type " << type;
  // Emphasis changes the picture against its control.
  for (int type = 4; type <= 8; ++type)
    EXPECT_GT(meanDiff(imageOf(h, type, "left"), imageOf(h, controlFor(*stimulusType(type)).number)), 0.5) << "type " << type;
}

TEST(Stimuli, RenderedThePredictedViewerLooksMoreAtTheEmphasisThanInTheControl) {
  // The proxy viewer (a saliency model; a prediction, not gaze) on the house: for both focal
  // points, colour and lines emphasised (type 4) draw more predicted fixation density onto the
  // emphasised region than the uniform control does.
  const HouseStudy& h = houseStudy();
  LoadedStudy st{"", h.plan, h.images.emphasis};
  auto rows = analyseProxy(st, importance::SaliencyModel::SpectralResidual, h.images.stimuli);
  ASSERT_TRUE(rows.ok()) << rows.error().message;
  ASSERT_EQ(rows->size(), 10u);
  for (const auto& r : *rows)
    if (r.test.number == 4) {
      EXPECT_GT(r.testEs, r.controlEs) << "focal point " << r.focalPoint;
    }
}

}  // namespace
}  // namespace sf::eval
