// The CPU backend's blur pyramid + composite (core/src/colour/colour_composite.cpp) against the
// GL backend's (gl/src/backend_gl.cpp stage 3), given the same layers — the GL backend's sharp
// layers read back (Backend::readSharpLayers): the two run one algorithm (down to llvmpipe's
// 8-bit texture filtering), so they agree to within one step of 8 bits, and mostly exactly.
#include <algorithm>
#include <cstdio>

#include <epoxy/gl.h>
#include <opencv2/imgproc.hpp>

#include "gl_fixture.h"
#include "sf/colour/colour_composite.h"
#include "sf/gl/framebuffer.h"
#include "sf/gl/shader.h"
#include "sf/scene/camera.h"
#include "test_support.h"

using namespace sf;

namespace {

using Diff = test::ImageDiff;
Diff diffOf(const cv::Mat& a, const cv::Mat& b) { return test::imageDiff(a, b); }

// The largest differences, for a person reading a failure.
void printWorst(const cv::Mat& gl, const cv::Mat& cpu, const cv::Mat& sharp) {
  struct P {
    int d, x, y;
  };
  std::vector<P> v;
  for (int y = 0; y < gl.rows; ++y)
    for (int x = 0; x < gl.cols; ++x) {
      const cv::Vec3b a = gl.at<cv::Vec3b>(y, x), b = cpu.at<cv::Vec3b>(y, x);
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
      if (d > 2) v.push_back({d, x, y});
    }
  std::sort(v.begin(), v.end(), [](const P& a, const P& b) { return a.d > b.d; });
  std::printf("  %zu pixels differ by > 2\n", v.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(v.size(), 8); ++i) {
    const P& p = v[i];
    const cv::Vec3b a = gl.at<cv::Vec3b>(p.y, p.x), b = cpu.at<cv::Vec3b>(p.y, p.x);
    const cv::Vec4b s = sharp.at<cv::Vec4b>(p.y, p.x);
    std::printf("  (%d, %d): GL %d %d %d, CPU %d %d %d, sharp RGBA %d %d %d %d\n", p.x, p.y, a[2],
                a[1], a[0], b[2], b[1], b[0], s[0], s[1], s[2], s[3]);
  }
}

struct Layers {
  cv::Mat glImage;   // CV_8UC3 BGR
  cv::Mat sharp;     // CV_8UC4 RGBA premultiplied
  cv::Mat emphasis;  // CV_32FC2 (E * coverage, coverage), GL's RG16F target
};

class CpuComposite : public test::GlTest {
 protected:
  Layers render(const style::Style& st, int W, int H, int msaa, bool fxaa, const char* focusText) {
    scene::Scene s = test::rowOfBoxes();
    scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(W) / static_cast<float>(H));
    auto spec = specFor(s, cam, W, H, focusText);
    for (std::size_t i = 0; i < s.components.size(); ++i)
      spec.componentColours[i] = s.components[i].materialColour;
    spec.style = st;
    spec.msaa = msaa;
    spec.fxaa = fxaa;
    spec.readLayers = true;  // the GL sharp layers: RGBA8, and the RG16F emphasis target as floats
    auto fr = renderer(test::Backend::Gl, s).render(spec);
    EXPECT_TRUE(fr.ok());
    Layers L;
    if (!fr.ok()) return L;
    L.glImage = fr->image;
    L.sharp = fr->sharp.colour;
    L.emphasis = fr->sharp.emphasis;
    return L;
  }

  Diff compare(const std::string& name, const style::Style& st, int W, int H, int msaa, bool fxaa,
               const char* focusText = "2d:0.25,0.5") {
    Layers L = render(st, W, H, msaa, fxaa, focusText);
    colour::CompositeOptions o;
    o.fxaa = fxaa && msaa == 1;
    cv::Mat cpu = composite_.run(L.sharp, L.emphasis, st, o);
    Diff d = diffOf(L.glImage, cpu);
    std::printf(
        "%-28s %4dx%-4d msaa %d fxaa %d paper %-10s: mean %.3f p99 %.0f p99.9 %.0f max %.0f\n",
        name.c_str(), W, H, msaa, o.fxaa ? 1 : 0, enumName(st.paperTexture).c_str(), d.mean, d.p99, d.p999,
        d.max);
    if (d.max > 2) {
      test::dumpImages("cpu_composite_" + name + "_" + std::to_string(W) + "x" + std::to_string(H),
                       cpu, L.glImage);
      printWorst(L.glImage, cpu, L.sharp);
    }
    return d;
  }

  colour::ColourComposite composite_;
};

style::Style noPaper(style::Style st) {
  st.paperTexture = style::PaperTexture::None;
  return st;
}

}  // namespace

// Thresholds: the CPU side computes GL's sums in GL's order and replicates llvmpipe's 8-bit
// texture filtering, so most pixels agree exactly. What remains: the B-spline level's four fetches
// are float on the CPU (llvmpipe rounds each to 8 bits), and float rounding next to a .5.
void expectClose(const Diff& d, double maxSteps, double meanSteps) {
  EXPECT_LE(d.max, maxSteps);
  EXPECT_LE(d.p999, 1.0);
  EXPECT_LT(d.mean, meanSteps);
}

TEST_F(CpuComposite, WithoutBlurMatchesGl) {
  style::Style st;
  st.blur = Transfer(0, 1, 0, 0);
  for (int msaa : {1, 4})
    expectClose(compare("no_blur", noPaper(st), 360, 180, msaa, true), 1.0, 0.005);
  expectClose(compare("no_blur_paper", st, 640, 360, 1, true), 1.0,
              0.005);  // paper tile 256 px: filtered
  expectClose(compare("no_blur_paper", st, 1280, 720, 4, false), 1.0, 0.005);
}

TEST_F(CpuComposite, StrongBlurMatchesGlAtEveryPyramidLayout) {
  style::Style st;
  st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
  // 180 lines: every level blurred at full resolution; 480: full, 1/2, 1/4; 363: full, 1/2, 1/2;
  // 720: 1/2 (the B-spline, no blur pass), 1/4, 1/4. Odd sizes: the downsample is no 2x2 box.
  const int sizes[][2] = {{360, 180}, {640, 480}, {641, 363}, {1280, 720}};
  for (const auto& s : sizes)
    expectClose(compare("strong_blur", st, s[0], s[1], 1, true), 2.0, 0.02);
}

TEST_F(CpuComposite, EachLevelAloneMatchesGl) {
  // A constant radius of k * 8/3 px reads level k alone (4 px: levels 1 and 2 half each).
  for (float r : {8.f / 3.f, 4.f, 16.f / 3.f, 8.f}) {
    style::Style st;
    st.blur = Transfer(0.f, 1.f, r, r);
    st.desaturation = Transfer(0, 1, 0, 0);
    st.fade = Transfer(0, 1, 0, 0);
    char name[32];
    std::snprintf(name, sizeof name, "level_radius_%.2f", static_cast<double>(r));
    expectClose(compare(name, noPaper(st), 1280, 720, 1, false), 2.0, 0.02);
  }
}

TEST_F(CpuComposite, MidBlurWithMsaaAnd3DFocusMatchesGl) {
  style::Style st;
  st.blur = Transfer(0.2f, 0.9f, 3.f, 0.5f);
  st.desaturation = Transfer(0.f, 1.f, 0.5f, 0.f);
  st.fade = Transfer(0.f, 0.6f, 0.4f, 0.f);
  for (const char* focusText : {"2d:0.7,0.4", "3d:3.0,0.6,0"}) {
    const std::string tag = focusText[0] == '2' ? "2d" : "3d";
    expectClose(compare("mid_blur_" + tag, st, 1280, 720, 4, false, focusText), 2.0, 0.02);
    expectClose(compare("mid_blur_nopaper_" + tag, noPaper(st), 640, 480, 1, true, focusText), 2.0,
                0.02);
  }
}

TEST_F(CpuComposite, CoverageFromAlphaIsCloseToGlsCoverageChannel) {
  // The production input: E * coverage alone, the coverage taken from the sharp alpha (8 bits:
  // with MSAA, 64/255 for GL's 0.25 and so on).
  style::Style st;
  st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
  Layers L = render(st, 640, 480, 4, false, "2d:0.25,0.5");
  cv::Mat ec;
  cv::extractChannel(L.emphasis, ec, 0);
  colour::CompositeOptions o;
  o.fxaa = false;
  cv::Mat cpu = composite_.run(L.sharp, ec, st, o);
  Diff d = diffOf(L.glImage, cpu);
  std::printf("coverage from alpha: mean %.3f p99 %.0f p99.9 %.0f max %.0f\n", d.mean, d.p99,
              d.p999, d.max);
  expectClose(d, 2.0, 0.02);
}

// The single passes against downsample.frag and blur.frag run on GL textures of the same formats.
class CpuCompositePasses : public test::GlTest {
 protected:
  // Runs `program` over (colour RGBA8, emphasis RG8 or RG16F) into RGBA8 + RG8 targets of w x h.
  std::pair<cv::Mat, cv::Mat> glPass(const gl::Program& program, const cv::Mat& colour,
                                     const cv::Mat& emphasis, int w, int h) {
    const bool floatE = emphasis.depth() == CV_32F;
    gl::Framebuffer src(colour.cols, colour.rows,
                        {GL_RGBA8, floatE ? GLenum(GL_RG16F) : GLenum(GL_RG8)}, false, 1);
    gl::Framebuffer dst(w, h, {GL_RGBA8, GL_RG8}, false, 1);
    cv::Mat cUp, eUp;
    cv::flip(colour, cUp, 0);
    cv::flip(emphasis, eUp, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(src.colour(0).id(), 0, 0, 0, colour.cols, colour.rows, GL_RGBA,
                        GL_UNSIGNED_BYTE, cUp.data);
    glTextureSubImage2D(src.colour(1).id(), 0, 0, 0, colour.cols, colour.rows, GL_RG,
                        floatE ? GLenum(GL_FLOAT) : GLenum(GL_UNSIGNED_BYTE), eUp.data);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDisable(GL_DEPTH_TEST);
    dst.bind();
    program.use();
    glBindTextureUnit(0, src.colour(0).id());
    glBindTextureUnit(1, src.colour(1).id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    cv::Mat c(h, w, CV_8UC4), e(h, w, CV_8UC2);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, dst.id());
    glNamedFramebufferReadBuffer(dst.id(), GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, c.data);
    glNamedFramebufferReadBuffer(dst.id(), GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, w, h, GL_RG, GL_UNSIGNED_BYTE, e.data);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteVertexArrays(1, &vao);
    cv::flip(c, c, 0);
    cv::flip(e, e, 0);
    return {c, e};
  }

  // A premultiplied test image with hard edges, ramps and noise, and its E * coverage.
  static void testLayers(int w, int h, cv::Mat& colour, cv::Mat& e8, cv::Mat& e32) {
    colour.create(h, w, CV_8UC4);
    e8.create(h, w, CV_8UC2);
    e32.create(h, w, CV_32FC2);
    cv::RNG rng(3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const int a = (x / 7 + y / 5) % 3 == 0 ? 0 : ((x * 3 + y) % 11 == 0 ? 128 : 255);
        cv::Vec4b& c = colour.at<cv::Vec4b>(y, x);
        for (int ch = 0; ch < 3; ++ch)
          c[ch] =
              static_cast<uchar>(((x * (ch + 1) * 7 + y * 3 + rng.uniform(0, 40)) % 256) * a / 255);
        c[3] = static_cast<uchar>(a);
        const float E = static_cast<float>(x) / static_cast<float>(w);
        e32.at<cv::Vec2f>(y, x) =
            cv::Vec2f(E * static_cast<float>(a) / 255.f, static_cast<float>(a) / 255.f);
        e8.at<cv::Vec2b>(y, x) =
            cv::Vec2b(cv::saturate_cast<uchar>(E * static_cast<float>(a)), static_cast<uchar>(a));
      }
    // GL's RG16F target holds halves: give the CPU the same values.
    cv::Mat half;
    e32.convertTo(half, CV_16F);
    half.convertTo(e32, CV_32F);
  }

  static void report(const char* what, const cv::Mat& gl, const cv::Mat& cpu, double maxAllowed,
                     double meanAllowed) {
    Diff d = diffOf(gl, cpu);
    cv::Mat g32, c32;
    gl.convertTo(g32, CV_32F);
    cpu.convertTo(c32, CV_32F);
    cv::Scalar sm = cv::mean(g32 - c32);
    std::printf("%-40s mean %.4f p99 %.0f max %.0f (signed GL - CPU %.4f)\n", what, d.mean, d.p99,
                d.max, sm[0]);
    EXPECT_LE(d.max, maxAllowed) << what;
    EXPECT_LE(d.mean, meanAllowed) << what;
  }
};

TEST_F(CpuCompositePasses, DownsampleAndBlurMatchTheShaders) {
  auto down = gl::Program::build("fullscreen.vert", "downsample.frag");
  ASSERT_TRUE(down.ok()) << down.error().message;
  auto blur = gl::Program::build("fullscreen.vert", "blur.frag");
  ASSERT_TRUE(blur.ok()) << blur.error().message;
  for (int w : {160, 97}) {
    const int h = w == 160 ? 90 : 61;
    cv::Mat colour, e8, e32;
    testLayers(w, h, colour, e8, e32);
    for (bool floatE : {false, true}) {
      const cv::Mat& e = floatE ? e32 : e8;
      auto [glC, glE] = glPass(*down, colour, e, (w + 1) / 2, (h + 1) / 2);
      cv::Mat cpuC, cpuE;
      colour::detail::downsample(colour, e, cpuC, cpuE);
      const std::string tag =
          std::to_string(w) + "x" + std::to_string(h) + (floatE ? " E16F" : " E8");
      report(("downsample colour " + tag).c_str(), glC, cpuC, 0, 0);  // the same 8-bit lerps
      // The float emphasis: a 2x2 mean is often a tie (coverage 1, 1, 0, 0: 127.5), which GL breaks
      // by the last bits of its interpolated texture coordinate.
      report(("downsample emphasis " + tag).c_str(), glE, cpuE, floatE ? 1 : 0, floatE ? 0.03 : 0);
      for (float sigma : {0.3f, 0.45f, 0.75f, 1.6f}) {
        for (bool horizontal : {true, false}) {
          blur->set("uSigma", sigma);
          blur->set("uDirection", horizontal ? glm::vec2(1.f / static_cast<float>(w), 0.f)
                                             : glm::vec2(0.f, 1.f / static_cast<float>(h)));
          auto [gbC, gbE] = glPass(*blur, colour, e, w, h);
          cv::Mat cbC, cbE;
          colour::detail::blur(colour, e, sigma, horizontal, cbC, cbE);
          char what[96];
          std::snprintf(what, sizeof what, "blur %s sigma %.2f %s", horizontal ? "H" : "V",
                        static_cast<double>(sigma), tag.c_str());
          report((std::string(what) + " colour").c_str(), gbC, cbC, 1, 0.001);
          report((std::string(what) + " emphasis").c_str(), gbE, cbE, 1, floatE ? 0.01 : 0.001);
        }
      }
    }
  }
}
