#include "sf/base/strings.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sf/base/json_input.h"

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

TEST(Strings, FormatNumberIsIostreamsShortForm) {
  EXPECT_EQ(sf::formatNumber(0.5), "0.5");
  EXPECT_EQ(sf::formatNumber(12), "12");
  EXPECT_EQ(sf::formatNumber(-3.25), "-3.25");
  EXPECT_EQ(sf::formatNumber(1e18), "1e+18");
  EXPECT_EQ(sf::formatNumber(1.0 / 3.0), "0.333333");
}

TEST(JsonInput, KindsAndFiniteNumbersForMessages) {
  using nlohmann::json;
  EXPECT_EQ(sf::jsonKind(json("x")), "a string");
  EXPECT_EQ(sf::jsonKind(json(3)), "a number");
  EXPECT_EQ(sf::jsonKind(json(2.5)), "a number");
  EXPECT_EQ(sf::jsonKind(json::array()), "a list");
  EXPECT_EQ(sf::jsonKind(json::object()), "an object");
  EXPECT_EQ(sf::jsonKind(json(true)), "true/false");
  EXPECT_EQ(sf::jsonKind(json()), "null");
  EXPECT_TRUE(sf::isFiniteNumber(json(1.5)));
  EXPECT_TRUE(sf::isFiniteNumber(json(-7)));
  EXPECT_FALSE(sf::isFiniteNumber(json(std::nan(""))));
  EXPECT_FALSE(sf::isFiniteNumber(json(HUGE_VAL)));
  EXPECT_FALSE(sf::isFiniteNumber(json("1")));
}
