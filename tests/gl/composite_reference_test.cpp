// The GL backend's composite (gl/shaders/composite.frag) against its CPU reference
// (core/src/colour/colour_effects.cpp), given the same input layers (the GL sharp layers read
// back: Backend::readSharpLayers).
#include <opencv2/imgproc.hpp>

#include "gl_fixture.h"
#include "sf/colour/colour_effects.h"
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
    auto spec = specFor(s, cam, W, H, "2d:0.25,0.5");
    for (std::size_t i = 0; i < s.components.size(); ++i) spec.componentColours[i] = s.components[i].materialColour;
    spec.style = st;
    spec.style.paperTexture = style::PaperTexture::None;
    spec.msaa = 4;  // real coverage at silhouettes
    spec.readLayers = true;
    // The GL composite (the CPU one has its own agreement test).
    auto fr = renderer(test::Backend::Gl, s).render(spec);
    EXPECT_TRUE(fr.ok());
    if (!fr.ok()) return {};
    colour::ColourLayers layers;
    fr->sharp.colour.convertTo(layers.premultiplied, CV_32FC4, 1.0 / 255.0);
    cv::extractChannel(fr->sharp.emphasis, layers.emphasisTimesCoverage, 0);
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
