// Images as read, brought to what the styles take: 8-bit BGR colour and 3-channel normals, from
// 8/16-bit and float inputs of 1, 3 or 4 channels.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "sf/io/image_io.h"
#include "test_support.h"

using namespace sf;

namespace {
// A 3x2 image of one colour: 8-bit levels (b, g, r) at `depth`, with alpha 0 when 4 channels.
cv::Mat filled(int depth, int channels, cv::Scalar bgr8) {
  const double scale = depth == CV_16U ? 257.0 : depth == CV_32F ? 1.0 / 255.0 : 1.0;
  cv::Scalar v = bgr8 * scale;
  if (channels == 1) v = cv::Scalar(v[0]);
  if (channels == 4) v[3] = 0;
  return cv::Mat(2, 3, CV_MAKETYPE(depth, channels), v);
}
}  // namespace

TEST(ToBgr8, EveryDepthAndChannelCountBecomesEightBitBgr) {
  for (int depth : {CV_8U, CV_16U, CV_32F})
    for (int channels : {1, 3, 4}) {
      const cv::Scalar bgr(10, 128, 250);
      auto m = io::toBgr8(filled(depth, channels, bgr));
      ASSERT_TRUE(m.ok()) << depth << " " << channels << ": " << m.error().message;
      EXPECT_EQ(m->type(), CV_8UC3) << depth << " " << channels;
      EXPECT_EQ(m->size(), cv::Size(3, 2));
      const cv::Vec3b px = m->at<cv::Vec3b>(1, 2);
      const cv::Vec3b want = channels == 1 ? cv::Vec3b(10, 10, 10) : cv::Vec3b(10, 128, 250);
      EXPECT_EQ(px, want) << "depth " << depth << ", " << channels << " channels";
    }
}

TEST(ToBgr8, FloatSaturatesAndEightBitBgrIsKeptAsIs) {
  cv::Mat f(1, 2, CV_32FC3, cv::Scalar(-0.5, 0.5, 2.0));
  auto m = io::toBgr8(f);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->at<cv::Vec3b>(0, 1), cv::Vec3b(0, 128, 255));
  cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(1, 2, 3));
  auto same = io::toBgr8(bgr);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->data, bgr.data) << "nothing to convert, nothing copied";
}

TEST(ToBgr8, RefusesOtherChannelCountsAndEmpty) {
  auto two = io::toBgr8(cv::Mat(2, 2, CV_8UC2, cv::Scalar(1, 2)));
  ASSERT_FALSE(two.ok());
  EXPECT_NE(two.error().message.find("got 2 channels"), std::string::npos) << two.error().message;
  EXPECT_FALSE(io::toBgr8(cv::Mat()).ok());
}

TEST(ToNormalLayer, DropsAlphaScalesSixteenBitKeepsFloat) {
  auto n8 = io::toNormalLayer(filled(CV_8U, 4, {10, 128, 250}));
  ASSERT_TRUE(n8.ok());
  EXPECT_EQ(n8->type(), CV_8UC3);
  EXPECT_EQ(n8->at<cv::Vec3b>(0, 0), cv::Vec3b(10, 128, 250));
  for (int channels : {3, 4}) {
    auto n16 = io::toNormalLayer(filled(CV_16U, channels, {10, 128, 250}));
    ASSERT_TRUE(n16.ok());
    EXPECT_EQ(n16->type(), CV_8UC3) << channels;
    EXPECT_EQ(n16->at<cv::Vec3b>(1, 1), cv::Vec3b(10, 128, 250)) << channels;
  }
  cv::Mat f(2, 2, CV_32FC4, cv::Scalar(-1.f, 0.f, 1.f, 1.f));
  auto nf = io::toNormalLayer(f);
  ASSERT_TRUE(nf.ok());
  EXPECT_EQ(nf->type(), CV_32FC3) << "float normals stay in [-1, 1]";
  EXPECT_EQ(nf->at<cv::Vec3f>(1, 0), cv::Vec3f(-1.f, 0.f, 1.f));
  auto nd = io::toNormalLayer(cv::Mat(2, 2, CV_64FC3, cv::Scalar(0.5, 0, -0.5)));
  ASSERT_TRUE(nd.ok());
  EXPECT_EQ(nd->type(), CV_32FC3);
}

TEST(ToNormalLayer, RefusesGreyAndNamesTheFileWhenRead) {
  auto grey = io::toNormalLayer(cv::Mat(2, 2, CV_8UC1, cv::Scalar(7)));
  ASSERT_FALSE(grey.ok());
  EXPECT_NE(grey.error().message.find("3 channels"), std::string::npos) << grey.error().message;
  const auto path = test::outputDir() / "grey_normals.png";
  ASSERT_TRUE(cv::imwrite(path.string(), cv::Mat(4, 4, CV_8UC1, cv::Scalar(7))));
  auto read = io::readNormalLayer(path, "--normals");
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().message.rfind(path.string() + ": --normals: ", 0), 0u) << read.error().message;
  auto colour = io::readBgr8(path, "input");
  ASSERT_TRUE(colour.ok()) << colour.error().message;
  EXPECT_EQ(colour->type(), CV_8UC3);
  EXPECT_EQ(colour->at<cv::Vec3b>(3, 3), cv::Vec3b(7, 7, 7));
}

TEST(ReadBgr8, SixteenBitPngWithAlphaBecomesEightBitBgr) {
  const auto path = test::outputDir() / "rgba16.png";
  ASSERT_TRUE(cv::imwrite(path.string(), filled(CV_16U, 4, {10, 128, 250}) + cv::Scalar(0, 0, 0, 65535)));
  auto m = io::readBgr8(path, "input");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->type(), CV_8UC3);
  EXPECT_EQ(m->at<cv::Vec3b>(0, 0), cv::Vec3b(10, 128, 250));
  auto missing = io::readBgr8(test::outputDir() / "no_such.png", "input");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("no_such.png"), std::string::npos) << missing.error().message;
}
