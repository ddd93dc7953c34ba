#include "sf/base/params.h"

#include <gtest/gtest.h>

using namespace sf;

namespace {
struct Opts {
  float radius = 2.f;
  int levels = 4;
  bool flat = true;
  glm::vec3 colour{0.5f, 0.5f, 0.5f};
  std::string mode = "a";
  Transfer blur{0.2f, 0.8f, 8.f, 0.f};
};
const ParamTable<Opts>& table() {
  static ParamTable<Opts> t = [] {
    ParamTable<Opts> tab;
    tab.add(&Opts::radius, "blur.radius_px", 2.f, 0, 8, "px", "radius");
    tab.add(&Opts::levels, "quant.levels", 4, 0, 16, "", "levels");
    tab.add(&Opts::flat, "shading.flat", true, 0, 0, "", "flat");
    tab.add(&Opts::colour, "background", glm::vec3(0.5f), 0, 0, "", "bg");
    tab.add(&Opts::mode, "mode", "a", "a|b", 0, "", "mode");
    tab.add(&Opts::blur, "blur", Transfer(0.2f, 0.8f, 8.f, 0.f), 0, 8, "px", "blur");
    return tab;
  }();
  return t;
}
}  // namespace

TEST(Params, TransferIsPiecewiseLinearBetweenBreakpoints) {
  Transfer t(0.2f, 0.8f, 8.f, 0.f);
  EXPECT_FLOAT_EQ(t(0.f), 8.f);
  EXPECT_FLOAT_EQ(t(0.2f), 8.f);
  EXPECT_FLOAT_EQ(t(0.5f), 4.f);
  EXPECT_FLOAT_EQ(t(1.f), 0.f);
}

TEST(Params, JsonRoundTripsEveryField) {
  Opts a;
  a.radius = 3.5f; a.levels = 7; a.flat = false; a.colour = {0.1f, 0.2f, 0.3f}; a.mode = "b";
  a.blur = Transfer(0.1f, 0.9f, 5.f, 1.f);
  nlohmann::json j = table().toJson(a);
  Opts b;
  ASSERT_TRUE(table().fromJson(b, j, "x.json", j.dump(2)).ok());
  EXPECT_EQ(table().toJson(b), j);
  EXPECT_EQ(b.blur, a.blur);
  EXPECT_EQ(b.mode, "b");
}

TEST(Params, UnknownKeyNamesFileLineAndNearestKey) {
  std::string text = "{\n  \"blur\": {\n    \"radius_pz\": 3\n  }\n}\n";
  Opts o;
  Status st = table().fromJson(o, nlohmann::json::parse(text), "style.json", text);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("style.json:3"), std::string::npos) << st.error().message;
  EXPECT_NE(st.error().message.find("blur.radius_px"), std::string::npos) << st.error().message;
}

TEST(Params, OutOfRangeAndWrongTypeAreRejected) {
  Opts o;
  EXPECT_FALSE(table().setFromString(o, "blur.radius_px", "9").ok());
  EXPECT_FALSE(table().setFromString(o, "quant.levels", "2.5").ok());
  EXPECT_FALSE(table().setFromString(o, "mode", "c").ok());
  EXPECT_FALSE(table().setFromString(o, "background", "1.5,0,0").ok());
  EXPECT_FLOAT_EQ(o.radius, 2.f) << "a rejected value must not change the field";
  EXPECT_TRUE(table().setFromString(o, "background", "#ff8000").ok());
  EXPECT_NEAR(o.colour.g, 128 / 255.f, 1e-6);
  EXPECT_TRUE(table().setFromString(o, "blur.at_lo", "6").ok());
  EXPECT_FLOAT_EQ(o.blur.atLo, 6.f);
}
