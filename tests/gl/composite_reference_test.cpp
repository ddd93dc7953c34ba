// The GPU composite (gl/shaders/composite.frag) against its CPU reference
// (core/src/filters/colour_effects.cpp), given the same input layers.
#include <opencv2/imgproc.hpp>

#include "gl_fixture.h"
#include "sf/colour/colour_effects.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "test_support.h"

using namespace sf;

namespace {
using Diff = test::ImageDiff;
Diff diffOf(const cv::Mat& a, const cv::Mat& b) { return test::imageDiff(a, b); }

class CompositeReference : public test::GlTest {
 protected:
  std::pair<cv::Mat, cv::Mat> renderBoth(const style::Style& st) {
    scene::Scene s = test::rowOfBoxes();
    const int W = 360, H = 180;
    scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
    auto f = focus::parseFocus("2d:0.25,0.5");
    auto ff = focus::makeFocusFrame(*f, s, cam, W, H);
    renderer().setScene(s);
    auto spec = specFor(s, cam, W, H);
    for (std::size_t i = 0; i < s.components.size(); ++i) spec.componentColours[i] = s.components[i].materialColour;
    spec.focus = *ff;
    spec.style = st;
    spec.style.paperTexture = style::PaperTexture::None;
    spec.msaa = 4;  // real coverage at silhouettes
    spec.raster = gl::Raster::Gl;  // the GL composite (the CPU one has its own agreement test)
    spec.readLayers = true;
    auto fr = renderer().render(spec);
    EXPECT_TRUE(fr.ok());
    colour::ColourLayers layers{fr->sharpPremultiplied, fr->emphasisTimesCoverage};
    return {fr->image, colour::applyColourEffects(layers, spec.style)};
  }
};
}  // namespace

TEST_F(CompositeReference, DesaturationAndFadeMatchExactly) {
  style::Style st;
  st.blur = Transfer(0, 1, 0, 0);
  auto [gpu, cpu] = renderBoth(st);
  Diff d = diffOf(gpu, cpu);
  // 8-bit inputs, float maths on both sides: within one 8-bit step of rounding everywhere.
  EXPECT_LE(d.max, 1.0);
  EXPECT_LT(d.mean, 0.75);
  if (HasFailure()) test::dumpImages("no_blur", gpu, cpu);
}

TEST_F(CompositeReference, BlurMatchesCloselyDespiteLowResolutionLevels) {
  style::Style st;
  st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
  auto [gpu, cpu] = renderBoth(st);
  Diff d = diffOf(gpu, cpu);
  // The GPU's levels are half/quarter resolution with a box downsample and B-spline upsample;
  // the reference blurs at full resolution. Mean within 2 steps, 99th percentile within 12.
  EXPECT_LT(d.mean, 2.0);
  EXPECT_LE(d.p99, 12.0);
  std::printf("composite vs reference with blur: mean %.2f, p99 %.0f, max %.0f (8-bit steps)\n", d.mean, d.p99, d.max);
  if (HasFailure()) test::dumpImages("blur", gpu, cpu);
}
