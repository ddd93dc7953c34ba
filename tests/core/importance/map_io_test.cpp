// Importance maps from and to files, and their combination.
#include "sf/importance/map_io.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "test_support.h"

using namespace sf::importance;

namespace {
cv::Mat ramp(int w = 64, int h = 32) {
  cv::Mat I(h, w, CV_32F);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) I.at<float>(y, x) = static_cast<float>(x) / static_cast<float>(w - 1);
  return I;
}
}  // namespace

TEST(ImportanceMapIo, RoundTripsPng16ExrAndPfm) {
  const cv::Mat I = ramp();
  for (const char* ext : {".png", ".exr", ".pfm"}) {
    const auto path = sf::test::outputDir() / (std::string("map") + ext);
    ASSERT_TRUE(saveImportanceMap(path, I).ok()) << ext;
    auto back = loadImportanceMap(path, I.size());
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_LT(cv::norm(*back, I, cv::NORM_INF), ext == std::string(".png") ? 1e-4 : 1e-6) << ext;
  }
}

TEST(ImportanceMapIo, Reads8BitPngAsFractions) {
  cv::Mat m(8, 8, CV_8U, cv::Scalar(51));
  const auto path = sf::test::outputDir() / "m8.png";
  ASSERT_TRUE(cv::imwrite(path.string(), m));
  auto I = loadImportanceMap(path);
  ASSERT_TRUE(I.ok());
  EXPECT_FLOAT_EQ(I->at<float>(3, 3), 0.2f);
}

TEST(ImportanceMapIo, MismatchedSizeNamesBothSizes) {
  const auto path = sf::test::outputDir() / "small.png";
  ASSERT_TRUE(saveImportanceMap(path, ramp(16, 8)).ok());
  auto r = loadImportanceMap(path, cv::Size(64, 32));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("16x8"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("64x32"), std::string::npos) << r.error().message;
}

TEST(ImportanceMapIo, UnreadableFileIsAnErrorNamingIt) {
  const auto path = sf::test::outputDir() / "junk.png";
  {
    std::FILE* f = std::fopen(path.string().c_str(), "wb");
    std::fputs("not an image", f);
    std::fclose(f);
  }
  auto r = loadImportanceMap(path);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("junk.png"), std::string::npos);
  EXPECT_FALSE(loadImportanceMap(sf::test::outputDir() / "missing.png").ok());
}

TEST(ImportanceMapIo, CombineMultipliesMaps) {
  const cv::Mat a = ramp(), b(a.size(), CV_32F, cv::Scalar(0.5f));
  auto m = combineMaps(a, b, CombineOp::Multiply);
  ASSERT_TRUE(m.ok());
  EXPECT_FLOAT_EQ(m->at<float>(0, 63), 0.5f);
  auto mn = combineMaps(a, b, CombineOp::Min);
  ASSERT_TRUE(mn.ok());
  EXPECT_FLOAT_EQ(mn->at<float>(0, 0), 0.f);
  EXPECT_FALSE(combineMaps(a, cv::Mat(3, 3, CV_32F), CombineOp::Max).ok());
}
