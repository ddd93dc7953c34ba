#include "sf/base/strings.h"

#include <gtest/gtest.h>

using namespace sf;

TEST(Strings, GlobMatchesStarsAndQuestionMarks) {
  EXPECT_TRUE(globMatch("IfcWindow*", "IfcWindow_12"));
  EXPECT_TRUE(globMatch("*roof*", "main_roof_02"));
  EXPECT_TRUE(globMatch("a?c", "abc"));
  EXPECT_FALSE(globMatch("IfcWindow*", "IfcDoor_1"));
  EXPECT_FALSE(globMatch("a?c", "ac"));
  EXPECT_TRUE(globMatch("*", ""));
}

TEST(Strings, NearestWordSuggestsCloseKeysOnly) {
  std::vector<std::string> keys{"lines.width_px", "blur.at_lo", "fade.at_hi"};
  EXPECT_EQ(nearestWord("lines.widht_px", keys).value_or(""), "lines.width_px");
  EXPECT_FALSE(nearestWord("completely_different_thing", keys).has_value());
}

TEST(Strings, ParseNumberListIsStrict) {
  EXPECT_EQ(parseNumberList("1,2.5,-3", 3)->at(1), 2.5);
  EXPECT_FALSE(parseNumberList("1,x,3", 3).has_value());
  EXPECT_FALSE(parseNumberList("1,2", 3).has_value());
  EXPECT_FALSE(parseInt("12abc").has_value());
}
