// Tiny images (1x1, 1xN, Nx1, 2x2) compose with every style and every importance kind, and
// hostile level lists get clear errors.
#include <gtest/gtest.h>

#include <fstream>

#include "sf/compose/compose.h"
#include "sf/importance/gradients.h"
#include "sf/importance/refine.h"
#include "sf/importance/saliency.h"
#include "test_support.h"

using namespace sf;

namespace {
cv::Mat tinyImage(int w, int h) {
  cv::Mat m(h, w, CV_8UC3);
  cv::RNG rng(3);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}
const std::vector<cv::Size> kSizes = {{1, 1}, {1, 3}, {3, 1}, {2, 2}, {1, 300}, {300, 1}, {5, 2}};
}  // namespace

TEST(TinyImages, EveryStyleComposes) {
  for (const auto& sz : kSizes) {
    const cv::Mat img = tinyImage(sz.width, sz.height);
    for (compose::StyleKind k : {compose::StyleKind::Original, compose::StyleKind::Desaturate,
                                 compose::StyleKind::Enhance, compose::StyleKind::Smooth,
                                 compose::StyleKind::Bilateral, compose::StyleKind::Lines,
                                 compose::StyleKind::Quantize}) {
      for (int passes : {1, 2}) {
        compose::ComposeOptions o;
        o.styles = {compose::StyleKind::Original, k};
        o.settings.bilateral.passes = passes;
        for (float v : {0.f, 0.3f, 1.f}) {
          cv::Mat I(img.size(), CV_32F, cv::Scalar(v));
          auto out = compose::compose(img, I, o);
          ASSERT_TRUE(out.ok()) << sz << " " << compose::styleName(k) << ": " << out.error().message;
          EXPECT_EQ(out->size(), img.size());
          compose::StyleInput in;
          in.image = img;
          auto layer = compose::renderStyle(k, in, I, o.settings);
          ASSERT_TRUE(layer.ok()) << layer.error().message;
        }
      }
    }
  }
}

TEST(TinyImages, EveryImportanceKindWorks) {
  for (const auto& sz : kSizes) {
    const cv::Mat img = tinyImage(sz.width, sz.height);
    for (auto model : {importance::SaliencyModel::BooleanMap, importance::SaliencyModel::SpectralResidual}) {
      importance::SaliencyOptions so;
      so.model = model;
      auto s = importance::computeSaliency(img, so);
      ASSERT_TRUE(s.ok()) << sz << ": " << s.error().message;
      EXPECT_EQ(s->size(), img.size());
      for (auto r : {importance::RefineKind::CrossBilateral, importance::RefineKind::Segments}) {
        auto ref = importance::refine(r, *s, img);
        ASSERT_TRUE(ref.ok()) << sz << ": " << ref.error().message;
        EXPECT_EQ(ref->size(), img.size());
      }
    }
    for (const char* spec : {"radial:0.5,0.5,1,1", "linear:0,0,1,1", "symmetric:0,0,1,0", "radial:0,0,3,3"}) {
      auto g = importance::parseGradient(spec, img.size());
      ASSERT_TRUE(g.ok()) << sz << " " << spec << ": " << g.error().message;
      auto m = importance::makeGradient(*g, img.size());
      ASSERT_TRUE(m.ok()) << sz << " " << spec << ": " << m.error().message;
    }
    auto strokes = importance::parseStrokes(R"({"strokes": [{"style": 0, "circles": [[0.5, 0.5, 0.1]]},
                                                           {"style": 1, "circles": [[0, 0, 0.2]]}]})",
                                            "s.json", {"original", "smooth"}, img.size());
    ASSERT_TRUE(strokes.ok()) << strokes.error().message;
    auto sm = importance::makeStrokeMap(*strokes, {1.f, 0.f}, img.size());
    ASSERT_TRUE(sm.ok()) << sm.error().message;
  }
}

TEST(HostileImportance, GradientNumbersMustBeFinite) {
  for (const char* spec : {"radial:nan,0,1,1", "linear:0,inf,1,1", "symmetric:0,0,1e999,1", "radial:0,0,1e30,1"}) {
    auto g = importance::parseGradient(spec, cv::Size(10, 10));
    ASSERT_FALSE(g.ok()) << spec;
    EXPECT_EQ(g.error().message.find("coincide"), std::string::npos) << g.error().message;
  }
  EXPECT_NE(importance::parseGradient("radial:nan,0,1,1", cv::Size(10, 10)).error().message.find("finite"),
            std::string::npos);
}

TEST(HostileImportance, StrokesAreChecked) {
  const std::vector<std::string> names{"original", "smooth"};
  auto err = [&](const std::string& t) {
    auto s = importance::parseStrokes(t, "s.json", names, cv::Size(10, 10));
    return s.ok() ? std::string("(accepted)") : s.error().message;
  };
  EXPECT_NE(err(R"({"strokes": [{"style": 0, "circles": [[1e999, 0, 1]]}]})").find("finite"), std::string::npos);
  EXPECT_NE(err(R"({"strokes": [{"style": 0, "circles": [[1e30, 0, 1]]}]})").find("must be finite"), std::string::npos);
  EXPECT_NE(err(R"({"strokes": [{"style": 4294967296, "circles": [[1, 0, 1]]}]})").find("out of range"), std::string::npos);
  EXPECT_NE(err(R"({"strokes": [{"style": -1, "circles": [[1, 0, 1]]}]})").find("out of range"), std::string::npos);
  EXPECT_NE(err(R"({"strokes": [5]})").find("stroke 0"), std::string::npos);
  EXPECT_NE(err(R"({"strokes": [{"style": 0, "circles": [[1, 0, -1]]}]})").find("negative"), std::string::npos);
  EXPECT_NE(err(std::string(100000, '[')).find("nested deeper"), std::string::npos);
  EXPECT_NE(err("{\"strokes\": [\n{\"style\": 0, \"circles\": [[1, 0, 1]]},\n{\"style\": 9, \"circles\": []}]}").find("s.json:3"),
            std::string::npos);
}

TEST(HostileImportance, SaliencyOptionsMustBeFinite) {
  const cv::Mat img = tinyImage(20, 20);
  importance::SaliencyOptions o;
  o.centrePrior = std::numeric_limits<float>::quiet_NaN();
  auto s = importance::computeSaliency(img, o);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("centre prior"), std::string::npos);
}

TEST(HostileLevels, BadListsAreRefusedClearly) {
  auto err = [](const std::string& t, std::size_t n) {
    auto l = compose::parseLevels(t, n);
    return l.ok() ? std::string("(accepted)") : l.error().message;
  };
  EXPECT_NE(err("1,nan,0", 3).find("finite"), std::string::npos);
  EXPECT_NE(err("1,inf,0", 3).find("finite"), std::string::npos);
  EXPECT_NE(err("1,1e999,0", 3).find("finite"), std::string::npos);
  EXPECT_NE(err("1,a,0", 3).find("not a comma-separated list"), std::string::npos);
  EXPECT_NE(err("1,,0", 3).find("not a comma-separated list"), std::string::npos);
  EXPECT_NE(err("0,0.5,1", 3).find("decrease"), std::string::npos);
  EXPECT_NE(err("1,0", 3).find("one level per style"), std::string::npos);
  EXPECT_NE(err("2,1,0", 3).find("[0, 1]"), std::string::npos);
  EXPECT_EQ(err("1,0.5,0", 3), "(accepted)");
  for (const char* t : {"1,nan,0", "0,0.5,1"}) EXPECT_EQ(err(t, 3).rfind("--levels", 0), 0u);
}

TEST(HostileStyleParams, SetStyleParamRefusesBadValues) {
  compose::StyleSettings s;
  EXPECT_FALSE(compose::setStyleParam(s, "smooth.sigma_px=nan").ok());
  EXPECT_FALSE(compose::setStyleParam(s, "smooth.sigma_px=1e999").ok());
  auto st = compose::setStyleParam(s, std::string("smooth.sigma_px=\xff"));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("not valid UTF-8"), std::string::npos);
}

TEST(TinyImages, SaliencyMapsComposeWithManyStyles) {
  for (const auto& sz : kSizes) {
    const cv::Mat img = tinyImage(sz.width, sz.height);
    auto s = importance::computeSaliency(img);
    ASSERT_TRUE(s.ok()) << s.error().message;
    EXPECT_TRUE(cv::checkRange(*s, true, nullptr, 0.0, 1.0 + 1e-6)) << sz << " " << *s;
    compose::ComposeOptions o;
    o.styles = {compose::StyleKind::Original, compose::StyleKind::Desaturate, compose::StyleKind::Enhance,
                compose::StyleKind::Smooth, compose::StyleKind::Bilateral, compose::StyleKind::Lines,
                compose::StyleKind::Quantize};
    auto out = compose::compose(img, *s, o);
    ASSERT_TRUE(out.ok()) << out.error().message;
  }
}

TEST(TinyImages, NaNImportanceIsRefused) {
  const cv::Mat img = tinyImage(4, 4);
  cv::Mat I(img.size(), CV_32F, cv::Scalar(0.5));
  I.at<float>(1, 1) = std::numeric_limits<float>::quiet_NaN();
  compose::ComposeOptions o;
  o.styles = {compose::StyleKind::Original, compose::StyleKind::Desaturate, compose::StyleKind::Smooth,
              compose::StyleKind::Lines};
  auto out = compose::compose(img, I, o);
  ASSERT_FALSE(out.ok());
  EXPECT_NE(out.error().message.find("finite"), std::string::npos) << out.error().message;
}
