// The CPU backend's colour pass (core/colour: visibility buffer, then per-pixel shading, blur
// pyramid and composite) against the GL backend's (scene.vert + scene_colour.frag, then the GL
// pyramid and composite) for the same frame: the images, the auxiliary layers (component, world
// position, exact E) and the depth the item buffer reuses (Backend::depth).
// They differ only where a pixel centre lies within rounding of an edge (fill-rule ties, 8 vs
// GL's sub-pixel snapping) and by float rounding elsewhere.
#include <cmath>
#include <utility>

#include "gl_fixture.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/scene/primitives.h"
#include "test_support.h"

using namespace sf;

namespace {

struct Case {
  const char* focus;
  style::Shading shading;
  bool fxaa;
};
const char* shadingName(style::Shading s) { return s == style::Shading::Flat ? "Flat" : s == style::Shading::Smooth ? "Smooth" : "Auto"; }

class GlAndCpu : public test::GlTest {
 protected:
  // The same frame on the GL backend and on the CPU one, each with its auxiliary layers: {GL, CPU}.
  // The CPU is asked for the samples GL gives this msaa (llvmpipe has 4 only, the CPU 1, 2 and 4).
  std::pair<test::AuxFrame, test::AuxFrame> glAndCpu(const scene::Scene& s, const frame::FrameSpec& spec) {
    test::AuxFrame out[2];
    frame::FrameSpec cpuSpec = spec;
    cpuSpec.msaa = renderer(test::Backend::Gl, s).backend().samplesFor(spec.msaa);
    for (int k = 0; k < 2; ++k) {
      frame::Renderer& r = renderer(k ? test::Backend::Cpu : test::Backend::Gl, s);
      EXPECT_STREQ(r.backend().name(), k ? "cpu" : "gl");
      if (k) {
        EXPECT_EQ(r.backend().samplesFor(cpuSpec.msaa), cpuSpec.msaa) << "the CPU has no " << cpuSpec.msaa << "x";
      }
      auto fr = test::renderWithAux(r, k ? cpuSpec : spec);
      EXPECT_TRUE(fr.ok()) << fr.error().message;
      if (!fr.ok()) return {};
      out[k] = std::move(*fr);
    }
    return {std::move(out[0]), std::move(out[1])};
  }
};

class CpuGeometry : public GlAndCpu, public ::testing::WithParamInterface<Case> {};

double fractionAbove(const cv::Mat& a, const cv::Mat& b, int threshold) {
  cv::Mat d;
  cv::absdiff(a, b, d);
  d = d.reshape(1);
  return static_cast<double>(cv::countNonZero(d > threshold)) / static_cast<double>(d.total());
}

}  // namespace

TEST_P(CpuGeometry, MatchesTheGlPass) {
  const Case c = GetParam();
  scene::Scene s = test::rowOfBoxes();
  // A curved part too: auto shades its side smooth and the boxes flat.
  scene::addCylinder(s, {5.4f, 0.f, 1.1f}, 0.35f, 1.4f, 24, "post", {0.7f, 0.6f, 0.9f});
  scene::finalizeScene(s);
  const int W = 400, H = 220;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  auto spec = specFor(s, cam, W, H, c.focus);
  for (std::size_t i = 0; i < s.components.size(); ++i) spec.componentColours[i] = s.components[i].materialColour;
  spec.style.shading = c.shading;
  spec.style.quantize = 0;
  spec.style.desaturation = Transfer(0.f, 1.f, 0.f, 0.9f);
  spec.style.blur = Transfer(0.f, 1.f, 0.f, 6.f);
  spec.fxaa = c.fxaa;
  spec.readEmphasis = true;
  const auto [gf, pf] = glAndCpu(s, spec);
  const frame::AuxLayers &g = gf.aux, &p = pf.aux;

  // Images: the blur spreads a differing edge pixel over its neighbourhood, hence the 8-step slack.
  cv::Mat d;
  cv::absdiff(gf.frame.image, pf.frame.image, d);
  const double mean = cv::mean(d.reshape(1))[0];
  const double off8 = fractionAbove(gf.frame.image, pf.frame.image, 8);
  EXPECT_LT(mean, 0.5) << c.focus;
  EXPECT_LT(off8, 0.005) << c.focus;
  std::printf("%s %s fxaa=%d: mean |d| %.3f, %.3f%% of values off by > 8\n", c.focus, shadingName(c.shading), c.fxaa, mean, 100 * off8);

  // Components: the same at all but edge pixels.
  const double idsOff = static_cast<double>(cv::countNonZero(g.ids != p.ids)) / static_cast<double>(W * H);
  EXPECT_LT(idsOff, 0.003);
  // Where both see the same component: the same world point and the same E.
  double worstPos = 0, worstE = 0;
  int same = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      if (g.ids.at<int>(y, x) == 0 || g.ids.at<int>(y, x) != p.ids.at<int>(y, x)) continue;
      ++same;
      const cv::Vec3f a = g.positions.at<cv::Vec3f>(y, x), b = p.positions.at<cv::Vec3f>(y, x);
      worstPos = std::max(worstPos, static_cast<double>(cv::norm(a - b)));
      worstE = std::max(worstE, static_cast<double>(std::abs(g.exactEmphasis.at<float>(y, x) - p.exactEmphasis.at<float>(y, x))));
    }
  EXPECT_GT(same, W * H / 5);
  // Per pixel the two can lie on either side of a crease seen edge-on: compare where the point
  // is on the same triangle's plane, i.e. all but a handful; 1e-3 of the model's diameter.
  EXPECT_LT(worstPos, 1e-3 * s.diameter()) << c.focus;
  EXPECT_LT(worstE, 2e-3) << c.focus;
}

INSTANTIATE_TEST_SUITE_P(FocusModelsAndShading, CpuGeometry,
                         ::testing::Values(Case{"2d:0.3,0.5", style::Shading::Flat, true}, Case{"3d:4,0.5,0", style::Shading::Flat, false},
                                           Case{"plane:6,0,0", style::Shading::Smooth, true}, Case{"segment:box_b=1,*=0", style::Shading::Flat, true},
                                           Case{"3d:2,0.5,0", style::Shading::Smooth, false}, Case{"2d:0.5,0.5", style::Shading::Auto, true},
                                           Case{"3d:5,0.5,1", style::Shading::Auto, false}),
                         [](const auto& param) {
                           const std::string f = param.param.focus;
                           return f.substr(0, f.find(':')) + shadingName(param.param.shading) + (param.param.fxaa ? "Fxaa" : "");
                         });

class CpuDepth : public GlAndCpu {};

TEST_F(CpuDepth, IsTheGlPassDepthTheItemBufferReuses) {
  scene::Scene s = test::rowOfBoxes();
  const int W = 320, H = 180;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  auto spec = specFor(s, cam, W, H);
  // The polygons' window depth each backend hands the item buffer after a one-sample frame: GL's
  // colour pass depth (copied), and the CPU's visibility buffer.
  cv::Mat depth[2];
  for (int k = 0; k < 2; ++k) {
    frame::Renderer& r = renderer(k ? test::Backend::Cpu : test::Backend::Gl, s);
    ASSERT_TRUE(r.render(spec).ok());
    depth[k] = r.backend().depth().clone();
    ASSERT_EQ(depth[k].type(), CV_32F);
    ASSERT_EQ(depth[k].size(), cv::Size(W, H));
  }
  int compared = 0, off = 0;
  double worst = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float zg = depth[0].at<float>(y, x), zc = depth[1].at<float>(y, x);
      if (zg >= 1.f || zc >= 1.f) {
        off += (zg >= 1.f) != (zc >= 1.f);
        continue;
      }
      ++compared;
      worst = std::max(worst, static_cast<double>(std::abs(zg - zc)));
    }
  EXPECT_GT(compared, W * H / 4);
  EXPECT_LT(off, W * H / 200) << "coverage differs beyond edge pixels";
  // The line passes' depth tolerances are relative (1e-3 of view depth, far above this).
  std::printf("CPU vs GL window depth: worst %.2e over %d pixels\n", worst, compared);
  EXPECT_LT(worst, 1e-4);
}

namespace {
// A ground grid and a box, both textured with a smooth 64x64 pattern (stripes, a gradient and a
// soft checker), planar-mapped so that the ground recedes through several mip levels.
scene::Scene texturedScene() {
  scene::Scene s;
  scene::addGrid(s, {0.f, 0.f, 0.f}, {10.f, 0.f, 10.f}, 8, 8, "ground");
  scene::addBox(s, {3.f, 0.f, 3.f}, {6.f, 2.f, 6.f}, "box", glm::vec3(0.8f));
  s.mesh.uvs.resize(s.mesh.positions.size());
  for (std::size_t i = 0; i < s.mesh.positions.size(); ++i) {
    const glm::vec3 p = s.mesh.positions[i];
    s.mesh.uvs[i] = glm::vec2(p.x * 0.4f, p.z * 0.4f + p.y * 0.3f);
  }
  scene::Texture t;
  t.name = "pattern";
  t.width = t.height = 64;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const float stripes = 0.5f + 0.4f * std::sin(6.2831853f * static_cast<float>(x) / 16.f);
      const float checker = 0.5f + 0.35f * std::sin(6.2831853f * static_cast<float>(x) / 32.f) * std::sin(6.2831853f * static_cast<float>(y) / 32.f);
      t.rgba.push_back(static_cast<std::uint8_t>(255.f * stripes));
      t.rgba.push_back(static_cast<std::uint8_t>(60 + 3 * y));
      t.rgba.push_back(static_cast<std::uint8_t>(255.f * checker));
      t.rgba.push_back(255);
    }
  s.textures.push_back(std::move(t));
  for (auto& c : s.components) c.textureIndex = 0;
  scene::finalizeScene(s);
  return s;
}
}  // namespace

class CpuTextures : public GlAndCpu {};

TEST_F(CpuTextures, MatchTheGlPassThroughTheMipLevels) {
  scene::Scene s = texturedScene();
  const int W = 400, H = 240;
  scene::FramingOptions fo;
  fo.elevationDeg = 18.f;  // grazing: the far ground samples coarse mip levels
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H, fo);
  auto spec = specFor(s, cam, W, H);
  spec.fxaa = false;
  spec.style.blur = Transfer(0.f, 1.f, 0.f, 0.f);
  spec.style.desaturation = Transfer(0.f, 1.f, 0.f, 0.f);
  spec.style.fade = Transfer(0.f, 1.f, 0.f, 0.f);
  const auto [gf, pf] = glAndCpu(s, spec);
  const cv::Mat &g = gf.frame.image, &p = pf.frame.image;
  ASSERT_FALSE(p.empty());
  const test::ImageDiff d = test::imageDiff(g, p);
  const double off8 = fractionAbove(g, p, 8);
  std::printf("textured: mean |d| %.3f, p99 %.0f, max %.0f, %.3f%% of values off by > 8\n", d.mean, d.p99, d.max, 100 * off8);
  // Mip selection differs slightly (GL takes derivatives per 2x2 quad; measured mean 0.10, p99 2,
  // max 4 steps).
  EXPECT_LT(d.mean, 0.5);
  EXPECT_LE(d.p99, 3.0);
  EXPECT_LE(d.max, 12.0);
  EXPECT_LT(off8, 0.001);
  if (HasFailure()) test::dumpImages("textured", p, g);
  // The texture is really applied: without it the image is far from GL's.
  scene::Scene plain = s;
  for (auto& c : plain.components) c.textureIndex = -1;
  auto u = renderer(test::Backend::Cpu, plain).render(spec);
  ASSERT_TRUE(u.ok());
  EXPECT_GT(test::imageDiff(g, u->image).mean, 5.0) << "the texture should change the image";
}

class CpuMultisample : public GlAndCpu {};

TEST_F(CpuMultisample, FramesMatchGlsMsaaResolve) {
  scene::Scene s = test::rowOfBoxes();
  const int W = 400, H = 220;
  scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / H);
  auto spec = specFor(s, cam, W, H, "3d:4,0.5,0");
  for (std::size_t i = 0; i < s.components.size(); ++i) spec.componentColours[i] = s.components[i].materialColour;
  spec.style.blur = Transfer(0.f, 1.f, 0.f, 6.f);
  spec.readEmphasis = true;
  for (int msaa : {2, 4}) {
    spec.msaa = msaa;
    const auto [gf, pf] = glAndCpu(s, spec);
    const frame::Frame &g = gf.frame, &p = pf.frame;
    ASSERT_FALSE(p.image.empty());
    spec.msaa = 1;
    auto one = renderer(test::Backend::Cpu, s).render(spec);
    ASSERT_TRUE(one.ok());
    const test::ImageDiff d = test::imageDiff(g.image, p.image), d1 = test::imageDiff(g.image, one->image);
    std::printf("%dx: CPU vs GL MSAA mean %.3f p99 %.0f max %.0f; one sample vs GL MSAA mean %.3f\n", msaa, d.mean, d.p99, d.max, d1.mean);
    // The same sample positions as GL's (llvmpipe gives 4 samples for a request of 2, and the CPU
    // is asked for what GL gives): measured
    // mean 0.014, p99 0; a few pixels where an edge passes within rounding of a sample differ more.
    EXPECT_LT(d.mean, 0.1);
    EXPECT_LE(d.p99, 1.0);
    // The samples really anti-alias: the one-sample frame is further from GL's MSAA at the edges.
    EXPECT_LT(d.mean, 0.5 * d1.mean);
    // Coverage is fractional at silhouettes, as after GL's resolve.
    cv::Mat partial = (p.coverage > 0.1f) & (p.coverage < 0.9f);
    EXPECT_GT(cv::countNonZero(partial), 200);
  }
}
