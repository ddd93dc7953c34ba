#include "sf/base/params.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "sf/base/params_doc.h"

using namespace sf;

namespace {
enum class Mode { Fast, Exact, Careful };
constexpr const char* enumChoices(Mode) { return "fast|exact|careful"; }

struct Opts {
  float radius = 2.f;
  int levels = 4;
  bool flat = true;
  glm::vec3 colour{0.5f, 0.5f, 0.5f};
  std::string mode = "a";
  Transfer blur{0.2f, 0.8f, 8.f, 0.f};
  Mode kind = Mode::Exact;
  std::string name = "not a parameter";
};
constexpr ParamMeta kLook{"Look", Invalidates::Emphasis};
constexpr ParamMeta kShape{"Shape", Invalidates::Shading};
const ParamTable<Opts>& table() {
  static ParamTable<Opts> t = [] {
    ParamTable<Opts> tab;
    tab.add(&Opts::radius, "blur.radius_px", 2.f, 0, 8, "px", kLook.soft(0.5, 4).log(), "radius");
    tab.add(&Opts::levels, "quant.levels", 4, 0, 16, "", kShape, "levels");
    tab.add(&Opts::flat, "shading.flat", true, 0, 0, "", kShape, "flat");
    tab.add(&Opts::colour, "background", glm::vec3(0.5f), 0, 0, "", kLook, "bg");
    tab.add(&Opts::mode, "mode", "a", "a|b", 0, "", kLook, "mode");
    tab.add(&Opts::blur, "blur", Transfer(0.2f, 0.8f, 8.f, 0.f), 0, 8, "px",
            kLook.soft(0, 6).redoes(Invalidates::FeatureLines), "blur");
    tab.add(&Opts::kind, "kind", Mode::Exact, 0, 0, "", kShape, "which | way");
    return tab;
  }();
  return t;
}
const ParamInfo& info(const std::string& key) {
  static const ParamInfo missing;
  const auto* e = table().find(key);
  EXPECT_NE(e, nullptr) << key;
  return e ? e->info : missing;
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
  a.blur = Transfer(0.1f, 0.9f, 5.f, 1.f); a.kind = Mode::Careful;
  nlohmann::json j = table().toJson(a);
  EXPECT_EQ(j["kind"], "careful") << "an enum is its name in JSON";
  Opts b;
  ASSERT_TRUE(table().fromJson(b, j, "x.json", j.dump(2)).ok());
  EXPECT_EQ(table().toJson(b), j);
  EXPECT_EQ(b.blur, a.blur);
  EXPECT_EQ(b.mode, "b");
  EXPECT_EQ(b.kind, Mode::Careful);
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

TEST(Params, MetadataComesFromTheDeclaration) {
  const ParamInfo& r = info("blur.radius_px");
  EXPECT_EQ(r.group, "Look");
  EXPECT_EQ(r.scale, ParamScale::Log);
  EXPECT_EQ(r.softLo, 0.5);
  EXPECT_EQ(r.softHi, 4);
  EXPECT_EQ(r.invalidates, Invalidates::Emphasis);
  // Without soft(), the slider spans the hard range.
  const ParamInfo& q = info("quant.levels");
  EXPECT_EQ(q.softLo, 0);
  EXPECT_EQ(q.softHi, 16);
  EXPECT_EQ(q.scale, ParamScale::Linear);
  EXPECT_EQ(q.invalidates, Invalidates::Shading);
  // A transfer function's four keys share group and invalidation; the breakpoints slide over
  // 0..1, linearly; the outputs take the declared slider.
  for (const char* k : {"blur.lo", "blur.hi", "blur.at_lo", "blur.at_hi"}) {
    EXPECT_EQ(info(k).group, "Look") << k;
    EXPECT_EQ(info(k).invalidates, Invalidates::FeatureLines) << k;
  }
  EXPECT_EQ(info("blur.lo").softLo, 0);
  EXPECT_EQ(info("blur.hi").softHi, 1);
  EXPECT_EQ(info("blur.at_lo").softHi, 6);
  EXPECT_EQ(info("blur.at_hi").hi, 8);
}

TEST(Params, EnumFieldsUseTheirNames) {
  EXPECT_EQ(enumName(Mode::Careful), "careful");
  EXPECT_EQ(enumFromName<Mode>("fast"), Mode::Fast);
  EXPECT_FALSE(enumFromName<Mode>("slow").has_value());
  EXPECT_EQ(enumName(static_cast<Mode>(7)), "?");
  const ParamInfo& k = info("kind");
  EXPECT_EQ(k.type, ParamType::Enum);
  EXPECT_EQ(k.choices, (std::vector<std::string>{"fast", "exact", "careful"}));
  EXPECT_EQ(k.defaultValue, "exact");
  Opts o;
  EXPECT_EQ(table().get(o, *table().find("kind")), "exact");
  ASSERT_TRUE(table().setFromString(o, "kind", "careful").ok());
  EXPECT_EQ(o.kind, Mode::Careful);
  // A bad choice: the error lists every choice and the nearest one; the field is unchanged.
  Status st = table().setFromString(o, "kind", "carefull");
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("fast, exact, careful"), std::string::npos) << st.error().message;
  EXPECT_NE(st.error().message.find("did you mean \"careful\""), std::string::npos) << st.error().message;
  EXPECT_EQ(o.kind, Mode::Careful);
  EXPECT_FALSE(table().set(o, *table().find("kind"), 1).ok()) << "an index is not a name";
  // A located error from a file.
  std::string text = "{\n  \"kind\": \"quick\"\n}\n";
  st = table().fromJson(o, nlohmann::json::parse(text), "o.json", text);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().message.rfind("o.json:2: \"kind\": ", 0), 0u) << st.error().message;
}

TEST(Params, InterpolationIsLinearForNumbersAndStepsOtherwise) {
  Opts a, b;
  a.radius = 1.f; b.radius = 3.f;
  a.levels = 4; b.levels = 7;
  a.colour = {0.f, 0.2f, 1.f}; b.colour = {1.f, 0.4f, 0.f};
  a.blur = Transfer(0.f, 1.f, 8.f, 0.f); b.blur = Transfer(0.5f, 0.5f, 0.f, 4.f);
  a.flat = true; b.flat = false;
  a.mode = "a"; b.mode = "b";
  a.kind = Mode::Fast; b.kind = Mode::Careful;
  b.name = "b";
  const Opts m = table().interpolate(a, b, 0.5f);
  EXPECT_FLOAT_EQ(m.radius, 2.f);
  EXPECT_EQ(m.levels, 6) << "5.5 rounds half away from zero";
  EXPECT_FLOAT_EQ(m.colour.r, 0.5f);
  EXPECT_FLOAT_EQ(m.colour.g, 0.3f);
  EXPECT_FLOAT_EQ(m.colour.b, 0.5f);
  EXPECT_EQ(m.blur, Transfer(0.25f, 0.75f, 4.f, 2.f)) << "each component of a transfer function";
  EXPECT_TRUE(m.flat);
  EXPECT_EQ(m.mode, "a");
  EXPECT_EQ(m.kind, Mode::Fast);
  EXPECT_EQ(m.name, "not a parameter") << "fields that are not parameters are a's";
  // Steps hold a until t = 1.
  const Opts late = table().interpolate(a, b, 0.999f);
  EXPECT_TRUE(late.flat);
  EXPECT_EQ(late.kind, Mode::Fast);
  const Opts end = table().interpolate(a, b, 1.f);
  EXPECT_FALSE(end.flat);
  EXPECT_EQ(end.mode, "b");
  EXPECT_EQ(end.kind, Mode::Careful);
  EXPECT_FLOAT_EQ(end.radius, 3.f);
  // Extrapolation stays inside the hard range.
  b.radius = 8.f;
  const Opts over = table().interpolate(a, b, 2.f);
  EXPECT_FLOAT_EQ(over.radius, 8.f);
  EXPECT_EQ(over.levels, 10);
  EXPECT_FLOAT_EQ(over.colour.r, 1.f);
  EXPECT_FLOAT_EQ(over.colour.b, 0.f);
  const Opts under = table().interpolate(a, b, -1.f);
  EXPECT_FLOAT_EQ(under.radius, 0.f);
  EXPECT_EQ(under.levels, 1);
  // A non-finite t counts as 0.
  EXPECT_FLOAT_EQ(table().interpolate(a, b, std::nanf("")).radius, 1.f);
}

TEST(Params, InterpolationOfJsonValuesChecksThem) {
  auto at = [](const char* key, const nlohmann::json& a, const nlohmann::json& b, float t) {
    auto r = interpolateParam(info(key), a, b, t);
    EXPECT_TRUE(r.ok()) << key << ": " << r.error().message;
    return r.ok() ? *r : nlohmann::json();
  };
  EXPECT_FLOAT_EQ(at("blur.radius_px", 1, 3, 0.25f).get<float>(), 1.5f);
  EXPECT_FLOAT_EQ(at("blur.at_lo", 0, 8, 3.f).get<float>(), 8.f) << "clamped to the hard range";
  EXPECT_EQ(at("quant.levels", 4, 7, 0.5f), 6);
  EXPECT_EQ(at("background", nlohmann::json::array({0, 0, 0}), nlohmann::json::array({1, 0.5, 0}), 0.5f),
            nlohmann::json::array({0.5f, 0.25f, 0.f}));
  EXPECT_EQ(at("shading.flat", true, false, 0.5f), true);
  EXPECT_EQ(at("shading.flat", true, false, 1.f), false);
  EXPECT_EQ(at("mode", "a", "b", 0.9f), "a");
  EXPECT_EQ(at("kind", "fast", "careful", 1.f), "careful");
  auto bad = interpolateParam(info("kind"), "fast", "slow", 0.5f);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("to-value"), std::string::npos) << bad.error().message;
  EXPECT_NE(bad.error().message.find("fast, exact, careful"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(interpolateParam(info("blur.radius_px"), 9, 1, 0.5f).ok()) << "out of range";
}

TEST(ParamsDoc, ShortestFloatReadsBackTheSame) {
  EXPECT_EQ(shortestFloat(0.05f), "0.05");
  EXPECT_EQ(shortestFloat(1.f), "1");
  EXPECT_EQ(shortestFloat(0.f), "0");
  EXPECT_EQ(shortestFloat(-0.008f), "-0.008");
  EXPECT_EQ(shortestFloat(0.45f), "0.45");
  for (float v : {0.1f + 0.2f, 1.f / 3.f, 0.97f, 1e-7f, 3.4e38f, -35.f, 0.35f}) {
    const std::string s = shortestFloat(v);
    EXPECT_EQ(std::strtof(s.c_str(), nullptr), v) << s;
    EXPECT_LE(s.size(), 14u) << s;
  }
}

TEST(ParamsDoc, MarkdownIsGroupedWithRangesSlidersAndInvalidation) {
  const std::string md = paramsMarkdown(table().infos());
  EXPECT_EQ(md.rfind("### Look\n\n| key | type | default | range | slider | unit | redoes | meaning |\n", 0), 0u) << md;
  const auto shape = md.find("### Shape");
  ASSERT_NE(shape, std::string::npos) << md;
  EXPECT_EQ(md.find("### Look", 1), std::string::npos) << "one heading per group";
  // Each key under its group, in table order within it.
  EXPECT_LT(md.find("`blur.at_hi`"), shape);
  EXPECT_GT(md.find("`quant.levels`"), shape);
  EXPECT_NE(md.find("| `blur.radius_px` | float | `2` | 0 … 8 | 0.5 … 4 (log) | px | emphasis | radius |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| `shading.flat` | bool | `true` | true / false |  |  | shading | flat |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `background` | colour | `[0.5, 0.5, 0.5]` | [r, g, b] in 0 … 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `mode` | string | `\"a\"` | a / b |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `kind` | enum | `\"exact\"` | fast / exact / careful |  |  | shading | which \\| way |"),
            std::string::npos) << "a '|' in the help is escaped\n" << md;
  EXPECT_NE(md.find("| `blur.lo` | float | `0.2` | 0 … 1 | 0 … 1 | E | feature lines |"), std::string::npos) << md;
  // Without the invalidation column.
  ParamDocOptions o;
  o.invalidates = false;
  o.headingLevel = 2;
  const std::string plain = paramsMarkdown(table().infos(), o);
  EXPECT_EQ(plain.rfind("## Look\n\n| key | type | default | range | slider | unit | meaning |\n|---|---|---|---|---|---|---|\n", 0), 0u) << plain;
  EXPECT_EQ(plain.find("| emphasis |"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("| feature lines |"), std::string::npos) << plain;
  // Plain text carries the same facts.
  const std::string text = paramsText(table().infos());
  EXPECT_NE(text.find("blur.radius_px  (float, default 2, 0 … 8 px, slider 0.5 … 4 (log), redoes emphasis)"),
            std::string::npos) << text;
}

TEST(ParamTable, FloatsAreWrittenInTheShortestFormThatReadsBackTheSame) {
  for (float v : {0.05f, 0.1f, 0.35f, 1.f / 3.f, 1e-7f, 12345.678f, -0.8f}) {
    const nlohmann::json j = detail::floatJson(v);
    EXPECT_EQ(static_cast<float>(j.get<double>()), v) << j.dump();
    EXPECT_LE(j.dump().size(), 12u) << "not the shortest form: " << j.dump();
  }
  EXPECT_EQ(detail::floatJson(0.05f).dump(), "0.05");
}
