// The GLSL emphasis (gl/shaders/emphasis.glsl) agrees with the CPU reference (core/focus) per
// pixel, for all four focus models. Tolerance: 1e-4 absolute — both are float32 evaluations of
// the same formula; the GPU interpolates the world position, which we read back and feed to the
// CPU side, so only rounding differs.
#include <cmath>

#include "gl_fixture.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"

using namespace sf;

namespace {

struct Agreement {
  double maxErr = 0, meanErr = 0;
  int pixels = 0;
};

Agreement compare(const frame::AuxLayers& f, const focus::FocusFrame& ff, const focus::EmphasisParams& ep) {
  Agreement a;
  double sum = 0;
  for (int y = 0; y < f.ids.rows; ++y)
    for (int x = 0; x < f.ids.cols; ++x) {
      int id = f.ids.at<int>(y, x);
      if (id == 0) continue;
      cv::Vec3f p = f.positions.at<cv::Vec3f>(y, x);
      float fv = focus::focusValue(ff, glm::vec3(p[0], p[1], p[2]), glm::vec2(x + 0.5f, y + 0.5f),
                                   static_cast<std::uint32_t>(id - 1));
      double err = std::abs(focus::emphasis(fv, ep) - f.exactEmphasis.at<float>(y, x));
      a.maxErr = std::max(a.maxErr, err);
      sum += err;
      ++a.pixels;
    }
  a.meanErr = a.pixels ? sum / a.pixels : 0;
  return a;
}

class EmphasisAgreement : public test::GlTest, public ::testing::WithParamInterface<const char*> {};

}  // namespace

TEST_P(EmphasisAgreement, GlslMatchesCpuReferencePerPixel) {
  scene::Scene s = test::rowOfBoxes();
  const int W = 320, H = 180;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  auto focusSpec = focus::parseFocus(GetParam());
  ASSERT_TRUE(focusSpec.ok()) << focusSpec.error().message;
  auto ff = focus::makeFocusFrame(*focusSpec, s, cam, W, H);
  ASSERT_TRUE(ff.ok()) << ff.error().message;
  // The GLSL side: the GL backend's auxiliary pass (the CPU backend's has its own agreement test).
  frame::Renderer& r = renderer(test::Backend::Gl, s);
  auto spec = specFor(s, cam, W, H);
  spec.focus = *ff;
  spec.style.d0 = 0.05f;
  spec.style.d1 = 0.35f;
  spec.style.e0 = 0.9f;
  spec.style.e1 = 0.1f;
  auto frame = test::renderWithAux(r, spec);
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  const frame::AuxLayers& aux = frame->aux;
  focus::EmphasisParams ep{spec.style.d0, spec.style.d1, spec.style.e0, spec.style.e1};
  Agreement a = compare(aux, *ff, ep);
  EXPECT_GT(a.pixels, W * H / 10) << "the model should cover a good part of the frame";
  EXPECT_LT(a.maxErr, 1e-4) << "max |E_gl - E_cpu| for " << GetParam();
  EXPECT_LT(a.meanErr, 1e-5) << "mean |E_gl - E_cpu| for " << GetParam();
  // And the field is not trivially constant: the test would pass for any shader otherwise.
  double mn, mx;
  cv::minMaxLoc(aux.exactEmphasis, &mn, &mx, nullptr, nullptr, aux.ids > 0);
  EXPECT_GT(mx - mn, 0.5) << "emphasis should vary across the model for " << GetParam();
}

INSTANTIATE_TEST_SUITE_P(FocusModels, EmphasisAgreement,
                         ::testing::Values("3d:1,0.5,0", "plane:4,0,0", "2d:0.3,0.4",
                                           "segment:box_b=1,box_d=0.5,*=0"),
                         [](const auto& param) {
                           std::string n = param.param;
                           return n.substr(0, n.find(':')) == "3d" ? std::string("Point3D")
                                  : n.rfind("plane", 0) == 0       ? std::string("FocalPlane")
                                  : n.rfind("2d", 0) == 0          ? std::string("Point2D")
                                                                   : std::string("Segmentation");
                         });
