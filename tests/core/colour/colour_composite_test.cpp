// The CPU blur pyramid + composite (sf/colour/colour_composite.h) without GL: its level plan
// is GL's, flat images stay flat, odd sizes work, a refocused run that keeps the colour levels
// equals a full one (the agreement with the GL passes is tests/gl/cpu_composite_test.cpp; its
// speed is sf_bench's colour_composite_720p).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sf/colour/blur_levels.h"
#include "sf/colour/colour_composite.h"

using namespace sf;

namespace {

// Boxes of several colours with hard and partial-coverage edges on an empty background, E a
// ramp from the left (1) to the right (0).
void syntheticLayers(int W, int H, cv::Mat& sharp, cv::Mat& ec) {
  sharp.create(H, W, CV_8UC4);
  sharp.setTo(cv::Scalar::all(0));
  ec.create(H, W, CV_32F);
  const cv::Scalar colours[] = {
      {230, 50, 50, 255}, {50, 180, 50, 255}, {50, 80, 230, 255}, {230, 200, 30, 255}};
  for (int i = 0; i < 12; ++i) {
    const int x = (i * W) / 12 + W / 48, y = H / 5 + (i % 3) * H / 7;
    cv::rectangle(sharp, cv::Rect(x, y, W / 16, H / 3), colours[i % 4], cv::FILLED);
  }
  cv::line(sharp, {0, H - 1}, {W - 1, H / 2}, cv::Scalar(120, 120, 120, 255), 3, cv::LINE_AA);
  // premultiply by the alpha the anti-aliased line left
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      cv::Vec4b& p = sharp.at<cv::Vec4b>(y, x);
      const float a = p[3] / 255.f;
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(p[c] * a);
      ec.at<float>(y, x) = (1.f - static_cast<float>(x) / static_cast<float>(W - 1)) * a;
    }
}

}  // namespace

TEST(BlurLevels, PlanMatchesTheGlPyramidAt720Lines) {
  const colour::BlurLevelPlan p = colour::planBlurLevels(720);
  EXPECT_EQ(p.level[1].factor, 2);
  EXPECT_TRUE(p.level[1].cubic);
  EXPECT_EQ(p.level[1].downsamples, 1);
  EXPECT_EQ(p.level[1].sigmaTexels, 0.f);  // the downsample holds level 1's blur
  EXPECT_EQ(p.level[2].factor, 4);
  EXPECT_FALSE(p.level[2].cubic);
  EXPECT_EQ(p.level[2].downsamples, 1);
  EXPECT_NEAR(p.level[2].sigmaTexels, 0.447f, 0.01f);
  EXPECT_EQ(p.level[3].factor, 4);
  EXPECT_EQ(p.level[3].downsamples, 0);
  EXPECT_NEAR(p.level[3].sigmaTexels, 0.745f, 0.01f);
}

TEST(BlurLevels, PlanEqualsTheGlRenderersOwnRulesAtEveryHeight) {
  // the GL backend's targetsFor (gl/src/backend_gl.cpp) and stage 2 as they were written before they called
  // planBlurLevels (a transcription): the shared plan must not change what GL renders.
  for (int h = 1; h <= 2200; ++h) {
    const float scale = static_cast<float>(h) / 720.f;
    auto sigmaFull = [&](int k) { return static_cast<float>(k) * 8.f / 3 * scale * 0.5f; };
    int factor[4] = {1, 1, 1, 1}, cubic[4] = {0, 0, 0, 0};
    for (int k = 1; k <= 3; ++k) {
      float sigma = static_cast<float>(k) * 8.f / 3 * scale * 0.5f;
      int f = 4;
      while (f > 1 && 0.577f * static_cast<float>(f) > 0.9f * sigma) f /= 2;
      if (k > 1) f = std::max(f, factor[k - 1]);
      factor[k] = f;
      cubic[k] = f > 1 && k == 1;
    }
    auto missing = [](float want, float have) {
      return std::sqrt(std::max(want * want - have * have, 0.f));
    };
    int downs[4] = {0, 0, 0, 0};
    float sigmaTexels[4] = {0, 0, 0, 0};
    bool srcIsSharp = true;
    int srcFactor = 1;
    float have = 0.f;
    for (int k = 1; k <= 3; ++k) {
      const int f = factor[k];
      while (srcFactor < f) {
        ++downs[k];
        have = std::sqrt(have * have + 0.25f * static_cast<float>(srcFactor * srcFactor));
        srcIsSharp = false;
        srcFactor *= 2;
      }
      const float bs = f == 1 ? 0.f : (cubic[k] ? 0.577f : 0.408f) * static_cast<float>(f);
      const float pre = std::sqrt(std::max(sigmaFull(k) * sigmaFull(k) - bs * bs, have * have));
      if (pre <= have + 1e-3f && !srcIsSharp) continue;
      const float st = missing(pre, have) / static_cast<float>(f);
      if (st < 0.35f && !srcIsSharp) continue;
      sigmaTexels[k] = std::max(st, 0.3f);
      have = std::max(pre, have);
      srcIsSharp = false;
    }
    const colour::BlurLevelPlan p = colour::planBlurLevels(h);
    for (int k = 1; k <= 3; ++k) {
      ASSERT_EQ(p.level[k].factor, factor[k]) << "h " << h << " level " << k;
      ASSERT_EQ(p.level[k].cubic, cubic[k] != 0) << "h " << h << " level " << k;
      ASSERT_EQ(p.level[k].downsamples, downs[k]) << "h " << h << " level " << k;
      ASSERT_EQ(p.level[k].sigmaTexels, sigmaTexels[k]) << "h " << h << " level " << k;
    }
  }
}

TEST(BlurLevels, TransferCoefficientsAreCommonGlslsTransferFn) {
  for (const Transfer& t : {Transfer(0.f, 1.f, 8.f, 0.f), Transfer(0.2f, 0.7f, 0.f, 1.f),
                            Transfer(0.5f, 0.5f, 0.3f, 0.9f)})
    for (float E : {0.f, 0.1f, 0.2f, 0.45f, 0.5f, 0.69f, 0.7f, 1.f})
      EXPECT_NEAR(colour::evalTransfer(colour::transferCoeffs(t), E), t(E), 1e-4f) << E;
}

TEST(BlurLevels, SmallImagesBlurEveryLevelAtFullResolution) {
  const colour::BlurLevelPlan p = colour::planBlurLevels(180);
  for (int k = 1; k <= colour::kBlurLevels; ++k) {
    EXPECT_EQ(p.level[k].factor, 1) << k;
    EXPECT_EQ(p.level[k].downsamples, 0) << k;
    EXPECT_GE(p.level[k].sigmaTexels, 0.3f) << k;
  }
}

TEST(ColourComposite, FlatImageStaysFlatUnderEveryEffect) {
  // Uniform colour and emphasis: blur, desaturation and fade change it by the same amount
  // everywhere, so the output is one colour (paper off).
  for (int H : {180, 480, 720}) {
    const int W = H * 16 / 9;
    cv::Mat sharp(H, W, CV_8UC4, cv::Scalar(200, 120, 40, 255)), ec(H, W, CV_32F, cv::Scalar(0.3f));
    style::Style st;
    st.paperTexture = style::PaperTexture::None;
    st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
    colour::ColourComposite cc;
    for (bool fxaa : {false, true}) {
      colour::CompositeOptions o;
      o.fxaa = fxaa;
      cv::Mat out = cc.run(sharp, ec, st, o);
      ASSERT_EQ(out.type(), CV_8UC3);
      double lo[3], hi[3];
      std::vector<cv::Mat> ch;
      cv::split(out, ch);
      for (int c = 0; c < 3; ++c) {
        cv::minMaxLoc(ch[static_cast<std::size_t>(c)], &lo[c], &hi[c]);
        EXPECT_EQ(lo[c], hi[c]) << "H " << H << " channel " << c;
      }
    }
  }
}

TEST(ColourComposite, TinyAndOddSizesWork) {
  // Levels of one texel, odd downsamples, rows shorter than the blur kernel.
  style::Style st;
  st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
  colour::ColourComposite cc;
  for (const auto& s :
       std::vector<std::pair<int, int>>{{1, 1}, {3, 2}, {5, 7}, {17, 701}, {701, 3}, {1283, 723}}) {
    cv::Mat sharp(s.second, s.first, CV_8UC4, cv::Scalar(90, 160, 30, 255)),
        ec(s.second, s.first, CV_32F, cv::Scalar(0.5f));
    st.paperTexture = style::PaperTexture::None;
    cv::Mat out = cc.run(sharp, ec, st);
    ASSERT_EQ(out.size(), sharp.size());
    std::vector<cv::Mat> ch;
    cv::split(out, ch);
    for (const cv::Mat& c : ch) {
      double lo, hi;
      cv::minMaxLoc(c, &lo, &hi);
      EXPECT_EQ(lo, hi) << s.first << "x" << s.second;
    }
    st.paperTexture = style::PaperTexture::ColdPress;
    cc.run(sharp, ec, st, {}, out);
    EXPECT_EQ(out.size(), sharp.size());
  }
}

TEST(ColourComposite, SharpOnlyStyleReturnsTheSharpColour) {
  // No effects, full emphasis: the output is the un-premultiplied sharp colour over the
  // background, exactly.
  cv::Mat sharp, ec;
  syntheticLayers(320, 180, sharp, ec);
  style::Style st;
  st.paperTexture = style::PaperTexture::None;
  st.blur = Transfer(0, 1, 0, 0);
  st.desaturation = Transfer(0, 1, 0, 0);
  st.fade = Transfer(0, 1, 0, 0);
  st.background = glm::vec3(1.f, 1.f, 1.f);
  colour::CompositeOptions o;
  o.fxaa = false;
  colour::ColourComposite cc;
  cv::Mat out = cc.run(sharp, ec, st, o);
  int worst = 0;
  for (int y = 0; y < sharp.rows; ++y)
    for (int x = 0; x < sharp.cols; ++x) {
      const cv::Vec4b s = sharp.at<cv::Vec4b>(y, x);
      const cv::Vec3b d = out.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) {
        // premultiplied colour over white: c + (1 - a)
        const int want = std::min(255, static_cast<int>(s[c]) + 255 - static_cast<int>(s[3]));
        worst = std::max(worst, std::abs(want - static_cast<int>(d[2 - c])));
      }
    }
  EXPECT_LE(worst, 1);
}

TEST(ColourComposite, EmphasisWithCoverageChannelEqualsCoverageFromAlpha) {
  cv::Mat sharp, ec;
  syntheticLayers(640, 360, sharp, ec);
  cv::Mat alpha, cov, e2;
  cv::extractChannel(sharp, alpha, 3);
  alpha.convertTo(cov, CV_32F, 1.0 / 255.0);
  cv::Mat ch[2] = {ec, cov};
  cv::merge(ch, 2, e2);
  style::Style st;
  colour::ColourComposite cc;
  cv::Mat a = cc.run(sharp, ec, st), b = cc.run(sharp, e2, st);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(ColourComposite, SameColourKeepsTheColourLevelsAndFxaaAndGivesAFullRunsOutput) {
  // A focus change: one sharp image, the emphasis of another focus (E falls off from focusX).
  auto refocus = [](const cv::Mat& sharp, float focusX, bool coverageChannel) {
    cv::Mat ec(sharp.size(), CV_32F), cov(sharp.size(), CV_32F);
    for (int y = 0; y < sharp.rows; ++y)
      for (int x = 0; x < sharp.cols; ++x) {
        const float a = sharp.at<cv::Vec4b>(y, x)[3] / 255.f;
        const float u = static_cast<float>(x) / static_cast<float>(sharp.cols);
        ec.at<float>(y, x) = std::clamp(1.f - 2.f * std::abs(u - focusX), 0.f, 1.f) * a;
        cov.at<float>(y, x) = a;
      }
    if (!coverageChannel) return ec;
    cv::Mat ch[2] = {ec, cov}, e2;
    cv::merge(ch, 2, e2);
    return e2;
  };
  auto layers = [](int W, int H, bool flipped) {
    cv::Mat sharp, ec;
    syntheticLayers(W, H, sharp, ec);
    if (flipped) cv::flip(sharp, sharp, 1);
    return sharp;
  };
  struct Step {
    int W, H;
    bool flipped;  // another sharp image
    float focusX;
    bool blur, fxaa, sameColour;
    bool kept;      // the colour levels are expected to be kept
    bool fxaaKept;  // FXAA's output is expected to be the last run's
  };
  const Step steps[] = {
      {1280, 720, false, 0.2f, true, true, true, false, false},   // the first run: nothing to keep
      {1280, 720, false, 0.5f, true, true, true, true, true},     // refocused
      {1280, 720, false, 0.8f, true, false, true, true, false},   // without FXAA
      {640, 360, false, 0.1f, true, true, true, false, false},    // a new size
      {640, 360, false, 0.3f, true, true, true, true, true},
      {640, 360, false, 0.9f, false, true, true, false, true},    // no blur: no levels, FXAA kept
      {640, 360, false, 0.4f, true, true, true, true, true},      // the same colour since the levels
      {640, 360, true, 0.4f, false, true, false, false, false},   // another image, without blur
      {640, 360, true, 0.6f, true, false, true, false, false},    // the levels are the first image's
      {640, 360, true, 0.7f, true, false, true, true, false},
      {1280, 720, false, 0.5f, true, true, true, false, false},   // the 720p levels were replaced
      {1283, 723, false, 0.3f, true, false, false, false, false}, // odd sizes: no 2x2 boxes
      {1283, 723, false, 0.6f, true, true, true, true, false},    // FXAA: none since the last size
      {1283, 723, false, 0.2f, true, true, true, true, true},
      {360, 180, true, 0.2f, true, true, false, false, false},    // every level at full resolution
      {360, 180, true, 0.7f, true, true, true, true, true},
  };
  colour::ColourComposite live;
  int i = 0;
  for (const Step& s : steps) {
    const cv::Mat sharp = layers(s.W, s.H, s.flipped);
    const cv::Mat emphasis = refocus(sharp, s.focusX, i % 2 == 1);
    style::Style st;
    st.paperTexture = i % 3 == 0 ? style::PaperTexture::None : style::PaperTexture::ColdPress;
    st.blur = s.blur ? Transfer(0.f, 1.f, 8.f, 0.f) : Transfer(0, 1, 0, 0);
    st.desaturation = Transfer(0.f, 1.f, 0.6f, 0.f);
    colour::CompositeOptions o;
    o.fxaa = s.fxaa;
    o.sameColour = s.sameColour;
    cv::Mat out;
    live.run(sharp, emphasis, st, o, out);
    EXPECT_EQ(live.timings().colourLevelsKept, s.kept) << "step " << i;
    EXPECT_EQ(live.timings().fxaaKept, s.fxaaKept) << "step " << i;
    o.sameColour = false;
    const cv::Mat full = colour::ColourComposite().run(sharp, emphasis, st, o);
    EXPECT_EQ(cv::norm(out, full, cv::NORM_INF), 0.0) << "step " << i;
    ++i;
  }
}
