// Cole et al. 2006, §3.2: the colour effects place emphasis where the focus is.
#include <opencv2/imgproc.hpp>

#include "gl_fixture.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/style/style.h"
#include "test_support.h"

using namespace sf;

namespace {

struct ThirdStats {
  double saturation = 0;  // mean HSV saturation over model pixels
  double contrast = 0;    // std-dev of luminance over model pixels
};

ThirdStats statsOf(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat hsv, grey;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Mat ch[3];
  cv::split(hsv, ch);
  ThirdStats s;
  s.saturation = cv::mean(ch[1], mask)[0];
  cv::Scalar mean, sd;
  cv::meanStdDev(grey, mean, sd, mask);
  s.contrast = sd[0];
  return s;
}

// Every property holds on both backends: GL's passes and the CPU's.
class ColourEffects : public test::GlTest, public ::testing::WithParamInterface<test::Backend> {
 protected:
  test::AuxFrame renderWith(const scene::Scene& s, const scene::Camera& cam, const std::string& focusText,
                            const style::Style& st, int W, int H, std::vector<glm::vec3> colours = {}) {
    frame::Renderer& r = renderer(GetParam(), s);
    EXPECT_STREQ(r.backend().name(), test::backendName(GetParam())) << "the frame ran elsewhere than asked";
    auto spec = specFor(s, cam, W, H, focusText);
    spec.style = st;
    spec.style.paperTexture = style::PaperTexture::None;
    if (!colours.empty()) spec.componentColours = colours;
    else for (std::size_t i = 0; i < s.components.size(); ++i) spec.componentColours[i] = s.components[i].materialColour;
    spec.readEmphasis = true;
    auto fr = test::renderWithAux(r, spec);
    EXPECT_TRUE(fr.ok()) << fr.error().message;
    return fr.ok() ? std::move(fr.value()) : test::AuxFrame{};
  }
};

}  // namespace

TEST_P(ColourEffects, FocusOnLeftThirdRaisesSaturationAndContrastThereAndSwapsWhenMoved) {
  scene::Scene s = test::rowOfBoxes();
  const int W = 480, H = 200;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  style::Style st;  // defaults: desaturation, fade and blur all on
  for (const char* focusText : {"2d:0.1667,0.5", "2d:0.8333,0.5"}) {
    test::AuxFrame f = renderWith(s, cam, focusText, st, W, H);
    cv::Mat model = f.aux.ids > 0;
    cv::Rect left(0, 0, W / 3, H), right(2 * W / 3, 0, W / 3, H);
    ThirdStats l = statsOf(f.frame.image(left), model(left)), r = statsOf(f.frame.image(right), model(right));
    bool focusLeft = std::string(focusText) == "2d:0.1667,0.5";
    const ThirdStats& nearS = focusLeft ? l : r;
    const ThirdStats& farS = focusLeft ? r : l;
    EXPECT_GT(nearS.saturation, farS.saturation * 1.5) << focusText;
    EXPECT_GT(nearS.contrast, farS.contrast * 1.2) << focusText;
    if (HasFailure()) test::dumpImages(std::string("focus_") + (focusLeft ? "left" : "right"), f.frame.image);
  }
}

TEST_P(ColourEffects, BlurGrowsMonotonicallyWithDistanceFromA3DFocus) {
  // A black-and-white checkerboard seen from straight above; focus at its left edge; only blur.
  scene::Scene s = test::checkerboard(40);
  const int W = 640, H = 640;
  scene::Camera cam;
  cam.eye = {5.f, 12.f, 5.001f};
  cam.target = {5.f, 0.f, 5.f};
  cam.up = {0.f, 0.f, -1.f};
  cam.fovYDeg = 45.f;
  scene::fitClipPlanes(cam, s.bounds);
  std::vector<glm::vec3> colours;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) colours.push_back(glm::vec3(((i + j) % 2) ? 0.95f : 0.05f));
  style::Style st;
  st.desaturation = Transfer(0, 1, 0, 0);
  st.fade = Transfer(0, 1, 0, 0);
  st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
  st.d0 = 0.f;
  st.d1 = 1.f;
  st.ambient = 1.f;
  st.keyIntensity = 0.f;
  test::AuxFrame f = renderWith(s, cam, "3d:0,0,5", st, W, H, colours);
  cv::Mat grey, lap;
  cv::cvtColor(f.frame.image, grey, cv::COLOR_BGR2GRAY);
  cv::Laplacian(grey, lap, CV_32F);
  lap = cv::abs(lap);
  // Sharpness per vertical band, left (near the focus) to right.
  std::vector<double> sharp;
  const cv::Mat model = f.aux.ids > 0;
  for (int b = 0; b < 6; ++b) {
    cv::Rect band(W / 8 + b * (W * 3 / 4) / 6, H / 8, (W * 3 / 4) / 6, H * 3 / 4);
    sharp.push_back(cv::mean(lap(band), model(band))[0]);
  }
  for (std::size_t b = 1; b < sharp.size(); ++b)
    EXPECT_LT(sharp[b], sharp[b - 1]) << "band " << b << " should be blurrier than band " << b - 1;
  EXPECT_GT(sharp.front(), 2.0 * sharp.back());
  if (HasFailure()) test::dumpImages("blur", f.frame.image);
}

TEST_P(ColourEffects, SegmentationFocusEmphasisesExactlyTheNamedComponents) {
  scene::Scene s = test::rowOfBoxes();
  const int W = 400, H = 200;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  style::Style st;
  const frame::AuxLayers f = renderWith(s, cam, "segment:box_b=1,box_d=1,*=0", st, W, H).aux;
  int named = 0, others = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int id = f.ids.at<int>(y, x);
      if (id == 0) continue;
      const std::string& name = s.components[static_cast<std::size_t>(id - 1)].name;
      float E = f.exactEmphasis.at<float>(y, x);
      if (name == "box_b" || name == "box_d") {
        ++named;
        ASSERT_EQ(E, st.e0) << name << " at " << x << "," << y;
      } else {
        ++others;
        ASSERT_EQ(E, st.e1) << name << " at " << x << "," << y;
      }
    }
  EXPECT_GT(named, 500);
  EXPECT_GT(others, 500);
}

TEST(ColourEffectsFocus, UnknownSegmentIsAnErrorNamingIt) {
  scene::Scene s = test::rowOfBoxes();
  scene::Camera cam = scene::frameBounds(s.bounds, 2.f);
  auto f = focus::parseFocus("segment:box_zz=1");
  ASSERT_TRUE(f.ok());
  auto ff = focus::makeFocusFrame(*f, s, cam, 200, 100);
  ASSERT_FALSE(ff.ok());
  EXPECT_NE(ff.error().message.find("box_zz"), std::string::npos);
}

TEST_P(ColourEffects, UniformStyleRendersNoEmphasisVariation) {
  scene::Scene s = test::rowOfBoxes();
  const int W = 400, H = 200;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  auto uniform = style::resolveStyle("uniform");
  ASSERT_TRUE(uniform.ok()) << uniform.error().message;
  ASSERT_TRUE(style::isUniform(*uniform));
  test::AuxFrame a = renderWith(s, cam, "2d:0.1,0.5", *uniform, W, H);
  test::AuxFrame b = renderWith(s, cam, "2d:0.9,0.5", *uniform, W, H);
  double mn, mx;
  cv::minMaxLoc(a.aux.exactEmphasis, &mn, &mx, nullptr, nullptr, a.aux.ids > 0);
  EXPECT_NEAR(mn, mx, 1e-6) << "E must be constant under the uniform style";
  EXPECT_NEAR(mn, uniform->e0, 1e-6);
  cv::Mat diff;
  cv::absdiff(a.frame.image, b.frame.image, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "moving the focus must change nothing";
}

INSTANTIATE_TEST_SUITE_P(Backend, ColourEffects, ::testing::Values(test::Backend::Gl, test::Backend::Cpu),
                         test::backendParamName);
