// The style table's metadata (groups, sliders, what a change redoes), its enum parameters, a
// focus pull's interpolation and the parameter reference printed from both tables.
#include <map>

#include <gtest/gtest.h>

#include "sf/compose/styles.h"
#include "sf/frame/params_reference.h"
#include "sf/style/line_textures.h"
#include "sf/style/style.h"

using namespace sf;

namespace {
const ParamInfo& info(const std::string& key) {
  static const ParamInfo missing;
  const auto* e = style::styleParams().find(key);
  EXPECT_NE(e, nullptr) << key;
  return e ? e->info : missing;
}
// What a change to each key redoes (docs: sf::Invalidates). A key matches its exact name or,
// written with a trailing '.', every key under that prefix.
Invalidates expectedInvalidation(const std::string& key) {
  static const std::vector<std::pair<std::string, Invalidates>> rules{
      {"light.", Invalidates::Shading},
      {"shading.normals", Invalidates::Shading},
      {"colour.quantize", Invalidates::Shading},
      {"lines.creases", Invalidates::LineSelection},
      {"lines.boundaries", Invalidates::LineSelection},
      {"lines.borders", Invalidates::LineSelection},
      {"lines.authored", Invalidates::LineSelection},
      {"lines.silhouettes", Invalidates::LineSelection},
      {"lines.sample_spacing_px", Invalidates::LineSelection},
      {"colour.source", Invalidates::SceneColours},
      {"colour.palette", Invalidates::SceneColours},
      {"colour.variation", Invalidates::SceneColours},
      {"lines.crease_angle_deg", Invalidates::FeatureLines},
      {"lines.mesh_defects", Invalidates::FeatureLines},
  };
  for (const auto& [k, inv] : rules)
    if (key == k || (k.back() == '.' && key.rfind(k, 0) == 0)) return inv;
  // Everything else only changes how E maps to the picture: focus.*, the transfer functions,
  // background, paper.*, lines.colour / enabled / priority / hysteresis / density_window_px,
  // lines.texture_*.
  return Invalidates::Emphasis;
}
}  // namespace

TEST(StyleParams, EveryKeyHasAGroupAndASliderInsideItsRange) {
  for (const auto& e : style::styleParams().entries()) {
    const ParamInfo& i = e.info;
    EXPECT_FALSE(i.group.empty()) << i.key;
    EXPECT_LE(i.lo, i.softLo) << i.key;
    EXPECT_LT(i.softLo, i.softHi + (i.type == ParamType::Float || i.type == ParamType::Int ? 0 : 1)) << i.key;
    EXPECT_LE(i.softHi, i.hi) << i.key;
    if (i.scale == ParamScale::Log) {
      EXPECT_GT(i.softLo, 0) << i.key << ": a log slider starts above 0";
    }
  }
  for (const auto& i : compose::allStyleParams()) {
    EXPECT_EQ(i.group, i.key.substr(0, i.key.find('.'))) << "a composition style's group is its name";
    EXPECT_LE(i.lo, i.softLo) << i.key;
    EXPECT_LE(i.softHi, i.hi) << i.key;
  }
  EXPECT_EQ(info("focus.d0").group, "Focus");
  EXPECT_EQ(info("line_width.at_hi").group, "Line effects");
  EXPECT_EQ(info("line_width.at_hi").scale, ParamScale::Log);
  EXPECT_EQ(info("line_width.lo").scale, ParamScale::Linear) << "breakpoints slide linearly";
  EXPECT_EQ(info("line_width.lo").softHi, 1);
}

TEST(StyleParams, EachKeyInvalidatesItsStage) {
  for (const auto& e : style::styleParams().entries())
    EXPECT_EQ(invalidatesName(e.info.invalidates), std::string(invalidatesName(expectedInvalidation(e.info.key))))
        << e.info.key;
  EXPECT_EQ(info("lines.crease_angle_deg").invalidates, Invalidates::FeatureLines);
  EXPECT_EQ(info("colour.palette").invalidates, Invalidates::SceneColours);
  EXPECT_EQ(info("shading.normals").invalidates, Invalidates::Shading);
  EXPECT_EQ(info("focus.d0").invalidates, Invalidates::Emphasis);
  EXPECT_EQ(info("line_width.at_hi").invalidates, Invalidates::Emphasis);
  EXPECT_EQ(info("lines.silhouettes").invalidates, Invalidates::LineSelection);
}

TEST(StyleParams, EnumsListTheirChoicesInEnumOrder) {
  EXPECT_EQ(info("lines.texture_strong").choices, style::lineTextureNames());
  EXPECT_EQ(style::lineTextureNames(),
            (std::vector<std::string>{"solid", "ink", "pencil", "chalk", "charcoal", "dashed"}));
  EXPECT_EQ(enumName(style::LineTexture::Dashed), "dashed");
  EXPECT_EQ(enumName(style::LinePriority::SilhouettesFirst), "silhouettes-first");
  EXPECT_EQ(enumName(style::Palette::Earth), "earth");
  EXPECT_EQ(enumName(style::ColourSource::White), "white");
  EXPECT_EQ(enumName(style::PaperTexture::ColdPress), "cold-press");
  EXPECT_EQ(enumName(style::PaperTexture::Smooth), "smooth");
  for (const char* k : {"lines.priority", "lines.texture_strong", "lines.texture_weak", "colour.palette",
                        "colour.source", "paper.texture"})
    EXPECT_EQ(info(k).type, ParamType::Enum) << k;
  const style::Style d;
  EXPECT_EQ(d.paperTexture, style::PaperTexture::ColdPress);
  EXPECT_EQ(d.lineTextureStrong, style::LineTexture::Ink);
  EXPECT_EQ(d.lineTextureWeak, style::LineTexture::Pencil);
}

TEST(StyleParams, EnumValuesRoundTripThroughJsonAndSet) {
  auto s = style::parseStyle(R"({"params": {"lines": {"priority": "silhouettes-first", "texture_weak": "chalk"},
                                 "colour": {"source": "palette", "palette": "earth"},
                                 "paper": {"texture": "rough"}}})",
                             "e.json");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->linePriority, style::LinePriority::SilhouettesFirst);
  EXPECT_EQ(s->lineTextureWeak, style::LineTexture::Chalk);
  EXPECT_EQ(s->colourSource, style::ColourSource::Palette);
  EXPECT_EQ(s->palette, style::Palette::Earth);
  EXPECT_EQ(s->paperTexture, style::PaperTexture::Rough);
  const std::string text = style::styleToJson(*s);
  EXPECT_NE(text.find("\"silhouettes-first\""), std::string::npos) << text;
  auto back = style::parseStyle(text, "back.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(style::styleToJson(*back), text);

  style::Style st;
  ASSERT_TRUE(style::styleParams().setFromString(st, "lines.texture_strong", "charcoal").ok());
  EXPECT_EQ(st.lineTextureStrong, style::LineTexture::Charcoal);
  Status bad = style::styleParams().setFromString(st, "lines.texture_strong", "crayon");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("\"lines.texture_strong\": \"crayon\" is not one of: solid, ink, pencil, "
                                     "chalk, charcoal, dashed"),
            std::string::npos)
      << bad.error().message;
  EXPECT_EQ(st.lineTextureStrong, style::LineTexture::Charcoal);
  // In a file: file, line, key and the nearest choice.
  const std::string file = "{\n  \"params\": {\n    \"paper\": {\"texture\": \"cold-pres\"}\n  }\n}\n";
  auto f = style::parseStyle(file, "p.json");
  ASSERT_FALSE(f.ok());
  EXPECT_EQ(f.error().message.rfind("p.json:3: \"paper.texture\": ", 0), 0u) << f.error().message;
  EXPECT_NE(f.error().message.find("none, cold-press, rough, smooth (did you mean \"cold-press\"?)"),
            std::string::npos)
      << f.error().message;
}

TEST(StyleParams, AFocusPullInterpolatesBetweenTwoStyles) {
  auto a = style::resolveStyle("watercolor");
  auto b = style::resolveStyle("blueprint");
  ASSERT_TRUE(a.ok() && b.ok());
  const auto& t = style::styleParams();
  const style::Style mid = t.interpolate(*a, *b, 0.5f);
  EXPECT_FLOAT_EQ(mid.d1, 0.5f * (a->d1 + b->d1));
  EXPECT_FLOAT_EQ(mid.fade.atLo, 0.5f * (a->fade.atLo + b->fade.atLo));
  EXPECT_FLOAT_EQ(mid.background.b, 0.5f * (a->background.b + b->background.b));
  EXPECT_EQ(mid.colourSource, a->colourSource) << "enums step at t = 1";
  EXPECT_EQ(mid.paperTexture, a->paperTexture);
  EXPECT_EQ(mid.name, a->name);
  const style::Style end = t.interpolate(*a, *b, 1.f);
  for (const auto& e : t.entries()) EXPECT_EQ(t.get(end, e), t.get(*b, e)) << e.info.key;
  const style::Style start = t.interpolate(*a, *b, 0.f);
  for (const auto& e : t.entries()) EXPECT_EQ(t.get(start, e), t.get(*a, e)) << e.info.key;
}

TEST(StyleParams, ReferenceDocumentsBothTables) {
  const std::string md = frame::paramsReferenceMarkdown();
  EXPECT_EQ(md.rfind("# Style parameters\n", 0), 0u);
  for (const char* g : {"### Focus", "### Colour effects", "### Model colours", "### Lighting", "### Paper",
                        "### Lines", "### Line effects", "### desaturate", "### bilateral", "### quantize"})
    EXPECT_NE(md.find(std::string("\n") + g + "\n"), std::string::npos) << g;
  // The shortest defaults, ranges, sliders and what a change redoes.
  EXPECT_NE(md.find("| `focus.d0` | float | `0.05` | 0 … 2 | 0 … 1 |  | emphasis | "), std::string::npos);
  EXPECT_NE(md.find("| `lines.crease_angle_deg` | float | `35` | 1 … 179 | 10 … 90 | deg | feature lines | "),
            std::string::npos);
  EXPECT_NE(md.find("| `paper.texture` | enum | `\"cold-press\"` | none / cold-press / rough / smooth |  |  | "
                    "emphasis | "),
            std::string::npos);
  EXPECT_NE(md.find("| `shading.normals` | enum | `\"auto\"` | auto / flat / smooth |  |  | shading | "), std::string::npos);
  EXPECT_NE(md.find("| `background` | colour | `[0.97, 0.96, 0.93]` | "), std::string::npos);
  EXPECT_EQ(md.find("0000000"), std::string::npos) << "no float printed as its double";
  // The composition styles: the same columns but "redoes".
  const auto compose = md.find("## Composition styles");
  ASSERT_NE(compose, std::string::npos);
  EXPECT_NE(md.find("| key | type | default | range | slider | unit | meaning |", compose), std::string::npos);
  EXPECT_EQ(md.find("| redoes |", compose), std::string::npos);
  EXPECT_NE(md.find("| `bilateral.sigma_color` | float | `35` | 1 … 255 | 5 … 120 (log) | 8-bit levels | ", compose),
            std::string::npos);
  EXPECT_NE(md.find("| `lines.source` | string | `\"image\"` | image / geometry / both |", compose),
            std::string::npos);
  EXPECT_NE(md.find("Built-in styles: `blueprint`"), std::string::npos);
  const std::string text = frame::paramsReferenceText();
  EXPECT_NE(text.find("focus.d0  (float, default 0.05, 0 … 2, slider 0 … 1, redoes emphasis)"), std::string::npos);
  EXPECT_NE(text.find("lines.k  (float, default 1.6, 1.1 … 5, slider 1.1 … 3)"), std::string::npos) << text;
}
