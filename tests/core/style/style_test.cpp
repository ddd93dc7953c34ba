#include "sf/style/style.h"

#include <gtest/gtest.h>

#include "sf/colour/paper.h"

using namespace sf;

TEST(Style, JsonRoundTripsEveryParameter) {
  // Move every parameter off its default (to a value inside its range), save, load, compare.
  style::Style s;
  const auto& table = style::styleParams();
  for (const auto& e : table.entries()) {
    nlohmann::json v;
    switch (e.info.type) {
      case ParamType::Float: v = e.info.lo + 0.37 * (e.info.hi - e.info.lo); break;
      case ParamType::Int: v = static_cast<int>(e.info.lo + 1); break;
      case ParamType::Bool: v = !e.info.defaultValue.get<bool>(); break;
      case ParamType::Colour: v = nlohmann::json::array({0.25, 0.5, 0.75}); break;
      case ParamType::String:
      case ParamType::Enum: v = e.info.choices.back(); break;
    }
    ASSERT_TRUE(table.set(s, e, v).ok()) << e.info.key;
  }
  s.d1 = std::max(s.d1, s.d0);
  s.name = "roundtrip";
  std::string text = style::styleToJson(s);
  auto back = style::parseStyle(text, "mem.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(style::styleToJson(*back), text);
  for (const auto& e : table.entries()) EXPECT_EQ(table.get(*back, e), table.get(s, e)) << e.info.key;
}

TEST(Style, UnknownKeyNamesFileLineKeyAndSuggestion) {
  std::string text = "{\n  \"format\": \"stylefocus-style\",\n  \"version\": 1,\n  \"params\": {\n    \"blur\": {\"at_loo\": 2}\n  }\n}\n";
  auto s = style::parseStyle(text, "my.json");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("my.json:5"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("blur.at_lo"), std::string::npos) << s.error().message;
}

TEST(Style, OutOfRangeValueIsRejected) {
  auto s = style::parseStyle(R"({"params": {"fade": {"at_lo": 1.5}}})", "x.json");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("fade.at_lo"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("out of range"), std::string::npos) << s.error().message;
}

TEST(Style, BuiltinStylesAllLoad) {
  auto names = style::builtinStyleNames();
  ASSERT_GE(names.size(), 3u);
  for (const auto& n : names) {
    auto s = style::resolveStyle(n);
    EXPECT_TRUE(s.ok()) << n << ": " << (s.ok() ? "" : s.error().message);
  }
  EXPECT_TRUE(style::isUniform(*style::resolveStyle("uniform")));
  EXPECT_FALSE(style::isUniform(*style::resolveStyle("watercolor")));
}

TEST(Style, UnknownBuiltinSuggestsNearest) {
  auto s = style::resolveStyle("watercolour");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("watercolor"), std::string::npos) << s.error().message;
}

TEST(Paper, TextureIsTileableAndMidGrey) {
  cv::Mat p = colour::makePaperTexture(style::PaperTexture::ColdPress, 128);
  ASSERT_EQ(p.rows, 128);
  double m = cv::mean(p)[0];
  EXPECT_GT(m, 80);
  EXPECT_LT(m, 180);
  // Seamless: the jump across the wrap is no larger than a typical neighbour step.
  double wrap = cv::norm(p.col(0), p.col(127), cv::NORM_L1) / 128.0;
  double inner = cv::norm(p.col(63), p.col(64), cv::NORM_L1) / 128.0;
  EXPECT_LT(wrap, inner * 3 + 4);
}
