// Importance maps from hostile files: NaN values, wrong sizes, bomb headers, non-regular files.
#include <gtest/gtest.h>

#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "sf/importance/map_io.h"
#include "sf/io/image_io.h"
#include "test_support.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {
fs::path out(const std::string& name) {
  fs::path p = test::outputDir() / name;
  fs::create_directories(p.parent_path());
  return p;
}
std::string errorOf(const fs::path& p, cv::Size expected = {}) {
  auto m = importance::loadImportanceMap(p, expected);
  return m.ok() ? std::string("(accepted)") : m.error().message;
}
}  // namespace

TEST(HostileMaps, NaNInAFloatMapIsAnError) {
  cv::Mat m(4, 4, CV_32F, cv::Scalar(0.5));
  m.at<float>(2, 1) = std::numeric_limits<float>::quiet_NaN();
  const fs::path p = out("nan.pfm");
  ASSERT_TRUE(io::writeFloatImage(p, m).ok());
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("not a finite number"), std::string::npos) << e;
  EXPECT_NE(e.find("(1, 2)"), std::string::npos) << e;
  m.at<float>(2, 1) = std::numeric_limits<float>::infinity();
  ASSERT_TRUE(io::writeFloatImage(p, m).ok());
  EXPECT_NE(errorOf(p).find("not a finite number"), std::string::npos);
}

TEST(HostileMaps, WrongSizeNamesBothSizes) {
  const fs::path p = out("small.png");
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(3, 2, CV_8U, cv::Scalar(9))));
  const std::string e = errorOf(p, cv::Size(5, 5));
  EXPECT_NE(e.find("2x3"), std::string::npos) << e;
  EXPECT_NE(e.find("5x5"), std::string::npos) << e;
}

TEST(HostileMaps, ColourAndAlphaMapsAreGrey) {
  const fs::path p = out("rgba.png");
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(2, 2, CV_8UC4, cv::Scalar(51, 51, 51, 255))));
  auto m = importance::loadImportanceMap(p);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_NEAR(m->at<float>(0, 0), 0.2f, 1e-6);
}

TEST(HostileMaps, BombHeaderIsRefusedBeforeDecoding) {
  // A PNG signature and IHDR declaring 100000 x 100000 pixels, and nothing else.
  const unsigned char png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                               0, 1, 0x86, 0xa0, 0, 1, 0x86, 0xa0, 8, 2, 0, 0, 0, 0, 0, 0, 0};
  const fs::path p = out("bomb.png");
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
  const std::string e = errorOf(p);
  EXPECT_NE(e.find("100000x100000"), std::string::npos) << e;
  EXPECT_NE(e.find("importance map"), std::string::npos) << e;
}

TEST(HostileMaps, FoldersAndMissingFilesAreRefused) {
  EXPECT_NE(errorOf(test::outputDir()).find("not a regular file"), std::string::npos);
  EXPECT_NE(errorOf(test::outputDir() / "none.png").find("no such file"), std::string::npos);
  EXPECT_NE(errorOf(test::outputDir() / "none.pfm").find("no such file"), std::string::npos);
  const fs::path junk = out("junk.png");
  std::ofstream(junk) << "not an image";
  EXPECT_NE(errorOf(junk).find("cannot read"), std::string::npos);
}
