// Style files against hostile input: 1e999, deep nesting, wrong types — one located error each.
#include <gtest/gtest.h>

#include "sf/style/style.h"

using namespace sf;

namespace {
std::string errorOf(const std::string& text) {
  auto s = style::parseStyle(text, "s.json");
  return s.ok() ? std::string("(accepted)") : s.error().message;
}
}  // namespace

TEST(HostileStyle, InfiniteValueIsRefusedNamingKeyAndLine) {
  const std::string e = errorOf("{\n\"format\": \"stylefocus-style\",\n\"params\": {\n  \"blur\": {\"at_lo\": 1e999}\n}\n}\n");
  EXPECT_EQ(e.rfind("s.json:4:", 0), 0u) << e;
  EXPECT_NE(e.find("at_lo"), std::string::npos) << e;
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
  // A number finite as a double but not in range: the key's full name.
  const std::string f = errorOf("{\n\"params\": {\n  \"blur\": {\"at_lo\": 1e300}\n}\n}\n");
  EXPECT_EQ(f.rfind("s.json:3:", 0), 0u) << f;
  EXPECT_NE(f.find("blur.at_lo"), std::string::npos) << f;
}

TEST(HostileStyle, DeepNestingIsRefused) {
  std::string deep = "{\"params\": ";
  for (int i = 0; i < 50000; ++i) deep += "{\"blur\":";
  deep += "1";
  deep += std::string(50000, '}') + "}";
  EXPECT_NE(errorOf(deep).find("nested deeper"), std::string::npos);
  // Within the JSON limit but deeper than any parameter key.
  std::string mid = "{\"params\": ";
  for (int i = 0; i < 30; ++i) mid += "{\"blur\":";
  mid += "1" + std::string(30, '}') + "}";
  const std::string e = errorOf(mid);
  EXPECT_NE(e.find("nest"), std::string::npos) << e;
}

TEST(HostileStyle, WrongTypesAreRefused) {
  EXPECT_NE(errorOf("{\"format\": 3}").find("\"format\""), std::string::npos);
  EXPECT_NE(errorOf("{\"version\": \"1\"}").find("version"), std::string::npos);
  EXPECT_NE(errorOf("{\"version\": 18446744073709551617}").find("version"), std::string::npos);
  EXPECT_NE(errorOf("{\"name\": 5}").find("\"name\""), std::string::npos);
  EXPECT_NE(errorOf("{\"params\": 5}").find("object"), std::string::npos);
  EXPECT_NE(errorOf("{\"params\": {\"blur\": {\"at_lo\": [1]}}}").find("blur.at_lo"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
  EXPECT_NE(errorOf("{\"name\": \"a\",}").find("s.json:1"), std::string::npos);
}
