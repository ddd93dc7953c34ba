// --focus-at-pixel X,Y: a pixel of the image, or an error naming the flag (and the image's size
// when the point lies outside it).
#include <gtest/gtest.h>

#include "sf/io/view_text.h"

using namespace sf;

TEST(ParsePixel, GivesThePixelHoldingThePoint) {
  auto p = io::parsePixel("400,300", 1920, 1080);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(*p, (io::Pixel{400, 300}));
  EXPECT_EQ(*io::parsePixel("0,0", 1, 1), (io::Pixel{0, 0}));
  EXPECT_EQ(*io::parsePixel(" 639.9 , 479.5 ", 640, 480), (io::Pixel{639, 479})) << "fractions are cut to the pixel";
}

TEST(ParsePixel, RefusesWhatIsNotTwoFiniteNumbers) {
  for (const char* s : {"", "3", "1,2,3", "a,b", "nan,3", "3,inf", "1e999,0", "2e6,1", "1,-2e6", "1;2"}) {
    auto p = io::parsePixel(s, 100, 100);
    ASSERT_FALSE(p.ok()) << s;
    EXPECT_EQ(p.error().message, "--focus-at-pixel \"" + std::string(s) + "\": expected X,Y in pixels");
  }
}

TEST(ParsePixel, RefusesAPointOutsideTheImageAndSaysItsSize) {
  for (const char* s : {"640,0", "0,480", "-1,5", "-0.5,5", "5,-0.25", "1000000,1"}) {
    auto p = io::parsePixel(s, 640, 480);
    ASSERT_FALSE(p.ok()) << s;
    EXPECT_EQ(p.error().message, "--focus-at-pixel " + std::string(s) + ": outside the 640x480 image");
  }
}
