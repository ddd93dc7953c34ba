// Image-mode actions: the input, importance, strokes, styles and levels, and how strokes and
// levels follow the styles.
#include <gtest/gtest.h>

#include "model_test_util.h"

using namespace sf;
using namespace sf::studio;
using namespace sf::studio::test;
using nlohmann::json;

namespace {
// A stroke for style `style` at x = `x`.
Action stroke(int style, float x) {
  return act("add_stroke", {{"points", {{x, 10}, {x + 5, 12}}}, {"radius_px", 8}, {"style", style}});
}
}  // namespace

TEST(StudioImageActions, OpenImageSwitchesToImageMode) {
  const Document d = imageDoc();
  EXPECT_EQ(d.mode, Mode::Image);
  EXPECT_EQ(d.image.input, "/photos/tree.jpg");
}

TEST(StudioImageActions, AVideoOpensAtItsFirstFrame) {
  // The playhead is a video's time in Image mode: a pull's playhead left at 2.5 s would open a
  // video at 2.5 s.
  const Document pulled = applied(startDoc(), act("set_time", {{"time", 2.5}}));
  ASSERT_EQ(pulled.time, 2.5);
  const Document d = applied(pulled, act("open_image", {{"path", "/videos/clip.mp4"}}));
  EXPECT_EQ(d.time, 0);
  EXPECT_EQ(applied(d, act("set_time", {{"time", 0.5}})).time, 0.5);
}

TEST(StudioImageActions, SetParamInImageModeUsesTheComposeTables) {
  const Document d = applied(imageDoc(), act("set_param", {{"key", "lines.sigma_px"}, {"value", 2}}));
  EXPECT_EQ(d.image.set.at("lines.sigma_px"), json(2.0));
  EXPECT_TRUE(d.scene.styleOverrides.empty());
  EXPECT_EQ(applied(d, act("set_param", {{"key", "lines.source"}, {"value", "both"}})).image.set.at("lines.source"), "both");
  EXPECT_FALSE(applied(d, act("reset_param", {{"key", "lines.sigma_px"}})).image.set.contains("lines.sigma_px"));
  // A scene style key is not a compose key.
  EXPECT_FALSE(applyAction(d, act("set_param", {{"key", "focus.d1"}, {"value", 0.2}})).ok());
}

TEST(StudioImageActions, ImportanceSourcesAndOptions) {
  Document d = applied(imageDoc(), act("add_importance", {{"source", "radial:0.5,0.5,0.9,0.5"}}));
  EXPECT_EQ(d.image.importance, (std::vector<std::string>{"saliency", "radial:0.5,0.5,0.9,0.5"}));
  d = applied(d, act("remove_importance", {{"index", 0}}));
  EXPECT_EQ(d.image.importance, (std::vector<std::string>{"radial:0.5,0.5,0.9,0.5"}));
  d = applied(d, act("set_importance_options", {{"combine", "max"}, {"centre_prior", 0.5}}));
  EXPECT_EQ(d.image.combine, "max");
  EXPECT_FLOAT_EQ(d.image.centrePrior, 0.5f);
  EXPECT_EQ(d.image.refine, "none");
  EXPECT_EQ(applied(d, act("set_importance_options", {{"refine", "cbf"}})).image.refine, "cbf");
}

TEST(StudioImageActions, StrokesAddAndRemove) {
  Document d = applied(imageDoc(), stroke(2, 100));
  ASSERT_EQ(d.image.strokes.size(), 1u);
  EXPECT_EQ(d.image.strokes[0].style, 2);
  EXPECT_FLOAT_EQ(d.image.strokes[0].radiusPx, 8.f);
  EXPECT_EQ(d.image.strokes[0].points[1], glm::vec2(105, 12));
  d = applied(d, stroke(0, 50));
  d = applied(d, act("remove_stroke", {{"index", 0}}));
  ASSERT_EQ(d.image.strokes.size(), 1u);
  EXPECT_EQ(d.image.strokes[0].style, 0);
}

TEST(StudioImageActions, StrokesFollowTheirStyles) {
  // styles: original(0) desaturate(1) lines(2); a stroke on each.
  Document d = imageDoc();
  for (int s : {0, 1, 2}) d = applied(d, stroke(s, 10.f * static_cast<float>(s)));
  auto styleOfStrokeAt = [](const Document& x, float px) {
    for (const auto& s : x.image.strokes)
      if (s.points[0].x == px) return x.image.styles[static_cast<std::size_t>(s.style)];
    return std::string("(gone)");
  };
  const Document added = applied(d, act("add_style", {{"name", "toon"}, {"at", 1}}));
  EXPECT_EQ(added.image.styles, (std::vector<std::string>{"original", "quantize", "desaturate", "lines"}));
  const Document moved = applied(added, act("move_style", {{"from", 3}, {"to", 0}}));
  EXPECT_EQ(moved.image.styles, (std::vector<std::string>{"lines", "original", "quantize", "desaturate"}));
  const Document removed = applied(moved, act("remove_style", {{"index", 1}}));
  EXPECT_EQ(removed.image.styles, (std::vector<std::string>{"lines", "quantize", "desaturate"}));
  for (const Document* x : {&added, &moved}) {
    EXPECT_EQ(styleOfStrokeAt(*x, 0), "original");
    EXPECT_EQ(styleOfStrokeAt(*x, 10), "desaturate");
    EXPECT_EQ(styleOfStrokeAt(*x, 20), "lines");
  }
  EXPECT_EQ(styleOfStrokeAt(removed, 0), "(gone)");  // its style went, so did it
  EXPECT_EQ(styleOfStrokeAt(removed, 10), "desaturate");
  EXPECT_EQ(styleOfStrokeAt(removed, 20), "lines");
}

TEST(StudioImageActions, LevelsSetOneOrAll) {
  Document d = applied(imageDoc(), act("set_level", {{"index", 1}, {"value", 0.7}}));
  EXPECT_EQ(d.image.levels, (std::vector<float>{1.f, 0.7f, 0.f}));  // from evenly spaced
  d = applied(d, act("set_levels", {{"levels", {0.9, 0.4, 0.1}}}));
  EXPECT_EQ(d.image.levels, (std::vector<float>{0.9f, 0.4f, 0.1f}));
  // A new style's level lies midway between its neighbours'.
  const Document a = applied(d, act("add_style", {{"name", "smooth"}, {"at", 2}}));
  ASSERT_EQ(a.image.levels.size(), 4u);
  EXPECT_NEAR(a.image.levels[2], 0.25f, 1e-6f);
  EXPECT_EQ(a.image.levels[3], 0.1f);
  // No room (E_last = 0 and a style appended): evenly spaced again.
  const Document b = applied(applied(d, act("set_levels", {{"levels", {1, 0.5, 0}}})), act("add_style", {{"name", "smooth"}}));
  EXPECT_TRUE(b.image.levels.empty());
  const Document r = applied(d, act("remove_style", {{"index", 0}}));
  EXPECT_EQ(r.image.levels, (std::vector<float>{0.4f, 0.1f}));
  EXPECT_TRUE(applied(d, act("set_levels", {{"levels", json::array()}})).image.levels.empty());
}
