// --importance specs: parsed once (errors name the spec), then made into one frame's map —
// each source at the frame's size, combined in order, refined.
#include "sf/importance/importance_spec.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "test_support.h"

using namespace sf::importance;

namespace {
cv::Mat photo(int w, int h) {
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(120, 128, 125));
  cv::circle(img, {w / 3, h / 2}, h / 5, cv::Scalar(30, 40, 220), cv::FILLED);
  return img;
}

std::string errorOf(const std::string& text) {
  auto s = parseImportanceSpec(text);
  return s.ok() ? "(parsed)" : s.error().message;
}

ImportanceSpec spec(const std::string& text) {
  auto s = parseImportanceSpec(text);
  EXPECT_TRUE(s.ok()) << text << ": " << s.error().message;
  return s.ok() ? *s : ImportanceSpec{};
}

ImportanceContext context() {
  ImportanceContext c;
  c.styleNames = {"original", "desaturate", "lines"};
  c.levels = {1.f, 0.5f, 0.f};
  return c;
}
}  // namespace

TEST(ImportanceSpec, ParsesEachKindCaseInsensitively) {
  EXPECT_EQ(spec("saliency").kind, SourceKind::Saliency);
  EXPECT_EQ(spec("saliency").saliency, SaliencyModel::BooleanMap);
  EXPECT_EQ(spec("Saliency:spectral").saliency, SaliencyModel::SpectralResidual);
  EXPECT_EQ(spec("saliency:BMS").saliency, SaliencyModel::BooleanMap);
  for (const char* g : {"radial:1,2,3,4", "LINEAR:1,2,3,4", "symmetric:1,2,3,4", "symmetrical:1,2,3,4"})
    EXPECT_EQ(spec(g).kind, SourceKind::Gradient) << g;
  EXPECT_EQ(spec("symmetrical:1,2,3,4").gradient.kind, GradientKind::Symmetric);
  const ImportanceSpec s = spec("strokes:dir/a:b.json");
  EXPECT_EQ(s.kind, SourceKind::Strokes);
  EXPECT_EQ(s.file, "dir/a:b.json") << "only the first colon separates the kind";
  EXPECT_EQ(spec("MAP:m.png").kind, SourceKind::Map);
  EXPECT_EQ(spec("map:m.png").text, "map:m.png");
}

TEST(ImportanceSpec, ErrorsNameTheSpecAsGiven) {
  EXPECT_EQ(errorOf("radial:1,2"), "--importance radial:1,2: expected four numbers X0,Y0,X1,Y1");
  EXPECT_EQ(errorOf("radial:nan,0,1,1"), "--importance radial:nan,0,1,1: the coordinates must be finite numbers");
  EXPECT_EQ(errorOf("linear:3,3,3,3"), "--importance linear:3,3,3,3: the two points coincide");
  EXPECT_EQ(errorOf("radial"), "--importance radial: expected radial:X0,Y0,X1,Y1 (or linear:, symmetric:)");
  EXPECT_EQ(errorOf("saliency:judd"), "--importance saliency:judd: unknown saliency model \"judd\" (bms or spectral)");
  EXPECT_EQ(errorOf("Glow:1"), "--importance Glow:1: unknown importance \"glow\" "
                               "(saliency, radial:, linear:, symmetric:, strokes:FILE, map:FILE)");
  EXPECT_EQ(errorOf(""), "--importance : unknown importance \"\" "
                         "(saliency, radial:, linear:, symmetric:, strokes:FILE, map:FILE)");
  auto all = parseImportanceSpecs({"saliency", "radial:0,0,1", "bogus"});
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.error().message, "--importance radial:0,0,1: expected four numbers X0,Y0,X1,Y1")
      << "the first bad spec is reported";
  auto good = parseImportanceSpecs({"saliency", "radial:0,0,1,1"});
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good->size(), 2u);
}

TEST(ImportanceSpec, OneParsedGradientIsPlacedOnEachFramesSize) {
  const ImportanceSpec g = spec("radial:0.5,0.5,1,1");
  for (cv::Size size : {cv::Size(40, 30), cv::Size(81, 21)}) {
    auto I = frameImportance({g}, photo(size.width, size.height), context());
    ASSERT_TRUE(I.ok()) << I.error().message;
    auto expected = makeGradient(*parseGradient("radial:0.5,0.5,1,1", size), size);
    ASSERT_TRUE(expected.ok());
    EXPECT_EQ(cv::norm(*I, *expected, cv::NORM_INF), 0.0) << size;
  }
}

TEST(ImportanceSpec, SaliencyTakesTheCentrePrior) {
  const cv::Mat img = photo(96, 64);
  ImportanceContext c = context();
  c.centrePrior = 0.9f;
  auto I = frameImportance({spec("saliency:spectral")}, img, c);
  ASSERT_TRUE(I.ok()) << I.error().message;
  SaliencyOptions o;
  o.model = SaliencyModel::SpectralResidual;
  o.centrePrior = 0.9f;
  auto expected = computeSaliency(img, o);
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(cv::norm(*I, *expected, cv::NORM_INF), 0.0);
  c.centrePrior = 0.f;
  auto without = frameImportance({spec("saliency:spectral")}, img, c);
  ASSERT_TRUE(without.ok());
  EXPECT_GT(cv::norm(*I, *without, cv::NORM_INF), 0.01) << "the centre prior changes the map";
  c.centrePrior = 2.f;
  auto bad = frameImportance({spec("saliency")}, img, c);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("--importance saliency: ", 0), 0u) << bad.error().message;
}

TEST(ImportanceSpec, CombinesInOrderThenRefines) {
  const cv::Mat img = photo(64, 48);
  const cv::Size size = img.size();
  const cv::Mat a = *makeGradient(*parseGradient("radial:0.2,0.5,0.9,0.9", size), size);
  const cv::Mat b = *makeGradient(*parseGradient("linear:0,0,1,0", size), size);
  const std::vector<ImportanceSpec> specs{spec("radial:0.2,0.5,0.9,0.9"), spec("linear:0,0,1,0")};
  ImportanceContext c = context();
  for (CombineOp op : {CombineOp::Multiply, CombineOp::Min, CombineOp::Max, CombineOp::Mean}) {
    c.combine = op;
    auto I = frameImportance(specs, img, c);
    ASSERT_TRUE(I.ok()) << I.error().message;
    EXPECT_EQ(cv::norm(*I, *combineMaps(a, b, op), cv::NORM_INF), 0.0) << static_cast<int>(op);
  }
  c.combine = CombineOp::Min;
  c.refine = RefineKind::CrossBilateral;
  auto refined = frameImportance(specs, img, c);
  ASSERT_TRUE(refined.ok()) << refined.error().message;
  auto expected = refine(RefineKind::CrossBilateral, *combineMaps(a, b, CombineOp::Min), img);
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(cv::norm(*refined, *expected, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(*refined, *combineMaps(a, b, CombineOp::Min), cv::NORM_INF), 1e-3) << "the refinement ran";
}

TEST(ImportanceSpec, StrokesAndMapsAreReadFromTheirFiles) {
  const cv::Mat img = photo(60, 40);
  const auto strokes = sf::test::writeFile(
      "importance_spec", "strokes.json",
      R"({"strokes": [{"style": "lines", "circles": [[10, 10, 4]]}, {"style": 0, "circles": [[50, 30, 4]]}]})");
  auto S = frameImportance({spec("strokes:" + strokes.string())}, img, context());
  ASSERT_TRUE(S.ok()) << S.error().message;
  EXPECT_FLOAT_EQ(S->at<float>(10, 10), 0.f) << "inside a stroke of \"lines\": its level";
  EXPECT_FLOAT_EQ(S->at<float>(30, 50), 1.f) << "inside a stroke of style 0";

  const auto mapPath = sf::test::outputDir() / "importance_spec_map.pfm";
  ASSERT_TRUE(saveImportanceMap(mapPath, *S).ok());
  auto M = frameImportance({spec("map:" + mapPath.string())}, img, context());
  ASSERT_TRUE(M.ok()) << M.error().message;
  EXPECT_LT(cv::norm(*M, *S, cv::NORM_INF), 1e-6);

  auto wrongSize = frameImportance({spec("map:" + mapPath.string())}, photo(30, 20), context());
  ASSERT_FALSE(wrongSize.ok());
  EXPECT_NE(wrongSize.error().message.find("importance_spec_map.pfm"), std::string::npos) << wrongSize.error().message;
  auto missing = frameImportance({spec("strokes:" + (sf::test::outputDir() / "none.json").string())}, img, context());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("none.json"), std::string::npos) << missing.error().message;
}

TEST(ImportanceSpec, NoSourceIsAnError) {
  auto I = frameImportance({}, photo(20, 10), context());
  ASSERT_FALSE(I.ok());
  EXPECT_NE(I.error().message.find("--importance"), std::string::npos) << I.error().message;
}
