// Parameter tables and strings against hostile values: non-finite numbers, wrapping integers,
// invalid UTF-8, deep nesting.
#include <gtest/gtest.h>

#include "sf/base/params.h"
#include "sf/base/strings.h"

using namespace sf;

namespace {
struct HOpts {
  float radius = 2.f;
  int levels = 4;
  std::string mode = "a";
  glm::vec3 colour{0.5f};
};
constexpr ParamMeta kG{"Test"};
const ParamTable<HOpts>& htable() {
  static ParamTable<HOpts> t = [] {
    ParamTable<HOpts> tab;
    tab.add(&HOpts::radius, "blur.radius_px", 2.f, 0, 8, "px", kG, "radius");
    tab.add(&HOpts::levels, "quant.levels", 4, 0, 16, "", kG, "levels");
    tab.add(&HOpts::mode, "mode", "a", "", 0, "", kG, "mode");
    tab.add(&HOpts::colour, "background", glm::vec3(0.5f), 0, 0, "", kG, "bg");
    return tab;
  }();
  return t;
}
}  // namespace

TEST(HostileParams, NonFiniteFloatsAreRefused) {
  HOpts o;
  for (const char* v : {"1e999", "-1e999", "nan", "inf"}) {
    Status st = htable().setFromString(o, "blur.radius_px", v);
    EXPECT_FALSE(st.ok()) << v;
  }
  EXPECT_NE(htable().setFromString(o, "blur.radius_px", "1e999").error().message.find("finite"), std::string::npos);
  EXPECT_FALSE(htable().setFromString(o, "background", "nan,0,0").ok());
  EXPECT_FALSE(htable().setFromString(o, "background", "#zzzzzz").ok());
  EXPECT_EQ(o.radius, 2.f);
}

TEST(HostileParams, HugeIntegersDoNotWrapIntoRange) {
  HOpts o;
  EXPECT_FALSE(htable().setFromString(o, "quant.levels", "18446744073709551615").ok());
  EXPECT_FALSE(htable().setFromString(o, "quant.levels", "4294967300").ok());
  EXPECT_EQ(o.levels, 4);
}

TEST(HostileParams, InvalidUtf8IsRefusedNotThrown) {
  HOpts o;
  Status st = htable().setFromString(o, "mode", "\xff\xfe");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("not valid UTF-8"), std::string::npos) << st.error().message;
  st = htable().setFromString(o, "blur.radius_px", "\"\xc3\x28\"");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("UTF-8"), std::string::npos) << st.error().message;
}

TEST(HostileParams, DeepValuesAreRefused) {
  HOpts o;
  Status st = htable().setFromString(o, "background", std::string(100000, '['));
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("nested deeper"), std::string::npos) << st.error().message;
}

TEST(HostileParams, FlatteningIsBoundedAndIterative) {
  nlohmann::json j = 1;
  for (int i = 0; i < 20; ++i) j = nlohmann::json{{"a", j}};
  std::vector<std::pair<std::string, const nlohmann::json*>> leaves;
  EXPECT_FALSE(detail::flattenJson(j, "", leaves, 8).ok());
  HOpts o;
  Status st = htable().fromJson(o, j, "style.json", "{\"a\":");
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message.rfind("style.json", 0), 0u) << st.error().message;
  EXPECT_NE(st.error().message.find("nest"), std::string::npos) << st.error().message;
  // Leaves come out in document order.
  nlohmann::json k = nlohmann::json::parse(R"({"blur": {"radius_px": 3}, "quant": {"levels": 5}})");
  leaves.clear();
  ASSERT_TRUE(detail::flattenJson(k, "", leaves).ok());
  ASSERT_EQ(leaves.size(), 2u);
  EXPECT_EQ(leaves[0].first, "blur.radius_px");
  EXPECT_EQ(leaves[1].first, "quant.levels");
}

TEST(HostileParams, ShortDumpNeverThrows) {
  nlohmann::json s = std::string("\xff\xfe");
  EXPECT_NO_THROW(detail::shortDump(s));
  EXPECT_LE(detail::shortDump(nlohmann::json(std::string(1000, 'a'))).size(), 70u);
}

TEST(Strings, Utf8Validation) {
  EXPECT_TRUE(isValidUtf8("plain ascii"));
  EXPECT_TRUE(isValidUtf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"));
  EXPECT_FALSE(isValidUtf8("\xff"));
  EXPECT_FALSE(isValidUtf8("\xc0\xaf"));          // overlong
  EXPECT_FALSE(isValidUtf8("\xed\xa0\x80"));      // surrogate
  EXPECT_FALSE(isValidUtf8("\xf4\x90\x80\x80"));  // past U+10FFFF
  EXPECT_FALSE(isValidUtf8("\xe2\x82"));          // cut short
}

TEST(Strings, ParseDoubleReadsNonFiniteAndCallersCheck) {
  // strtod syntax: these parse, and allFinite tells the callers.
  ASSERT_TRUE(parseDouble("nan"));
  ASSERT_TRUE(parseDouble("1e999"));
  EXPECT_FALSE(allFinite({1.0, *parseDouble("1e999")}));
  EXPECT_FALSE(allFinite({*parseDouble("nan")}));
  EXPECT_TRUE(allFinite({0.0, -1e300}));
}
