// Fixation logs and E_f (Cole et al. 2006, §4.1): the CSV read with located errors, and the mean
// emphasis under a path weighted by time, off-image time left out.
#include <gtest/gtest.h>

#include "sf/eval/fixations.h"

namespace sf::eval {
namespace {

TEST(FixationLog, ColumnsInAnyOrderGroupedIntoPathsInTimeOrder) {
  const std::string text =
      "# exported by a tracker\r\n"
      "x,Y,image,viewer,t,pupil\r\n"
      "10,20,a.png,v1,0.5,3\r\n"
      "11,21,a.png,v1,0.0,3\r\n"
      "\r\n"
      "12,22,\"b, the second.png\",v1,0,3\r\n"
      "13,23,a.png,v2,0,3\r\n";
  auto p = parseFixationCsv(text, "log.csv");
  ASSERT_TRUE(p.ok()) << p.error().message;
  ASSERT_EQ(p->size(), 3u);
  EXPECT_EQ((*p)[0].viewer, "v1");
  EXPECT_EQ((*p)[0].image, "a.png");
  ASSERT_EQ((*p)[0].fixations.size(), 2u);
  EXPECT_EQ((*p)[0].fixations[0].t, 0.0);  // sorted by time
  EXPECT_EQ((*p)[0].fixations[0].x, 11.0);
  EXPECT_EQ((*p)[0].fixations[0].line, 4);
  EXPECT_EQ((*p)[1].image, "b, the second.png");
  EXPECT_EQ((*p)[2].viewer, "v2");
  EXPECT_LT((*p)[0].fixations[0].duration, 0) << "no duration column";
}

void expectError(const std::string& text, const std::string& part) {
  auto p = parseFixationCsv(text, "log.csv");
  ASSERT_FALSE(p.ok()) << "accepted: " << text;
  EXPECT_NE(p.error().message.find(part), std::string::npos) << p.error().message;
}

TEST(FixationLog, BadLogsAreErrorsNamingTheLine) {
  expectError("", "log.csv: empty");
  expectError("viewer,image,t,x\n", "log.csv:1: the header has no \"y\" column");
  expectError("viewer,image,t,x,y\nv,a.png,0,1\n", "log.csv:2: 4 fields, the header has 5");
  expectError("viewer,image,t,x,y\nv,a.png,0,1,2\nv,a.png,zero,1,2\n", "log.csv:3: column \"t\": \"zero\" is not a finite number");
  expectError("viewer,image,t,x,y\nv,a.png,0,nan,2\n", "log.csv:2: column \"x\"");
  expectError("viewer,image,t,x,y\nv,a.png,-1,1,2\n", "log.csv:2: column \"t\": must not be negative");
  expectError("viewer,image,t,x,y,duration\nv,a.png,0,1,2,-0.1\n", "log.csv:2: column \"duration\"");
  expectError("viewer,image,t,x,y\nv,a.png,0,1,2\nw,a.png,0,1,2\nv,a.png,0,3,4\n",
              "log.csv:4: viewer \"v\" has two fixations at t = 0 on \"a.png\" (lines 2 and 4)");
  expectError("viewer,image,t,x,y\n,a.png,0,1,2\n", "log.csv:2: the viewer and the image must be named");
  expectError("viewer,image,t,x,y\nv,\"a.png,0,1,2\n", "log.csv:2: a quoted field is not closed");
  expectError("viewer,image,t,x,y\nv,a\xff.png,0,1,2\n", "not UTF-8");
}

// E = 1 on the left half of a 100 x 50 map, 0 on the right.
cv::Mat halves() {
  cv::Mat e(50, 100, CV_32F, cv::Scalar(0));
  e(cv::Rect(0, 0, 50, 50)).setTo(1);
  return e;
}

FixationPath path(std::initializer_list<Fixation> f) {
  FixationPath p;
  p.viewer = "v";
  p.image = "a.png";
  p.fixations = f;
  return p;
}

TEST(EmphasisUnderFixations, IsTheTimeWeightedMeanOfE) {
  const cv::Mat e = halves();
  // Without durations each fixation lasts until the next; the last marks the end: 3 s on the
  // left, 1 s on the right.
  auto ef = emphasisUnderFixations(path({{0, 10, 10}, {3, 90, 10}, {4, 20, 20}}), e);
  ASSERT_TRUE(ef.ok()) << ef.error().message;
  EXPECT_DOUBLE_EQ(*ef, 0.75);
  // With durations each counts for its own (saccades between are left out).
  ef = emphasisUnderFixations(path({{0, 10, 10, 0.2}, {1, 90, 10, 0.6}}), e);
  ASSERT_TRUE(ef.ok());
  EXPECT_DOUBLE_EQ(*ef, 0.25);
  // Time off the image is no time on the picture: left out of the integral and of t1 - t0.
  ef = emphasisUnderFixations(path({{0, 10, 10, 1}, {1, -5, 10, 5}, {6, 10, 80, 5}, {11, 90, 10, 1}}), e);
  ASSERT_TRUE(ef.ok());
  EXPECT_DOUBLE_EQ(*ef, 0.5);
  // Between pixel centres E is bilinear: at the edge of the halves (x = 50, between the centres
  // 49.5 and 50.5) it is 0.5.
  ef = emphasisUnderFixations(path({{0, 50, 10, 1}}), e);
  ASSERT_TRUE(ef.ok());
  EXPECT_NEAR(*ef, 0.5, 1e-6);
}

TEST(EmphasisUnderFixations, NoTimeOnTheImageIsAnError) {
  const cv::Mat e = halves();
  auto ef = emphasisUnderFixations(path({{0, 10, 10}}), e);
  ASSERT_FALSE(ef.ok());
  EXPECT_NE(ef.error().message.find("no time on the image (1 fixation, and the log has no duration)"), std::string::npos)
      << ef.error().message;
  ef = emphasisUnderFixations(path({{0, 200, 10, 1}, {1, 10, 60, 1}}), e);
  ASSERT_FALSE(ef.ok());
  EXPECT_NE(ef.error().message.find("viewer \"v\" on \"a.png\""), std::string::npos) << ef.error().message;
}

}  // namespace
}  // namespace sf::eval
