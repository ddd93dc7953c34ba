// A composition file (image mode's document saved on its own): what the studio saves reads back
// as the same document, wherever the file and its photo are moved together; a hand-written one
// may leave out what the studio's defaults give; bad ones are errors naming the file's line.
#include "sf/studio/composition_file.h"

#include <fstream>

#include <gtest/gtest.h>

#include "model_test_util.h"
#include "test_support.h"

namespace sf::studio {
namespace {

namespace fs = std::filesystem;
using test::act;
using test::applied;

// An image document with every kind of field changed from its default.
ImageDoc editedDoc(const fs::path& photo) {
  Document d = applied(test::startDoc(), act("open_image", {{"path", photo.string()}}));
  d = applied(d, act("add_importance", {{"source", "radial:0.45,0.45,0.95,0.5"}}));
  d = applied(d, act("add_style", {{"name", "quantize"}, {"at", 1}}));
  d = applied(d, act("set_level", {{"index", 1}, {"value", 0.7}}));
  d = applied(d, act("add_stroke", {{"points", {{10.5, 20.25}, {40, 22}}}, {"radius_px", 12.5}, {"style", 2}}));
  d = applied(d, act("set_param", {{"key", "desaturate.amount"}, {"value", 0.4}}));
  d = applied(d, act("set_importance_options", {{"combine", "max"}, {"refine", "cbf"}, {"centre_prior", 0.1}}));
  return d.image;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(CompositionFile, WhatIsSavedReadsBackAsTheSameDocumentWithItsPhotoBeside) {
  const fs::path dir = sf::test::freshDir("composition_round_trip");
  fs::create_directories(dir / "photos");
  write(dir / "photos" / "tree.jpg", "x");
  const ImageDoc doc = editedDoc(dir / "photos" / "tree.jpg");
  ASSERT_TRUE(saveCompositionFile(dir / "look.json", doc).ok());
  EXPECT_TRUE(isCompositionFile(dir / "look.json"));
  const std::string text = readAll(dir / "look.json");
  EXPECT_NE(text.find("\"input\": \"photos/tree.jpg\""), std::string::npos) << text;  // relative to the file

  auto back = loadCompositionFile(dir / "look.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, doc);

  // The folder moved elsewhere, file and photo together: the same document, at its new place.
  fs::rename(dir / "photos", dir / "moved_photos");
  fs::create_directories(dir / "elsewhere" / "photos");
  fs::rename(dir / "look.json", dir / "elsewhere" / "look.json");
  auto moved = loadCompositionFile(dir / "elsewhere" / "look.json");
  ASSERT_TRUE(moved.ok()) << moved.error().message;
  EXPECT_EQ(moved->input, (dir / "elsewhere" / "photos" / "tree.jpg").string());
  ImageDoc expected = doc;
  expected.input = moved->input;
  EXPECT_EQ(*moved, expected);
}

TEST(CompositionFile, AHandWrittenOneTakesTheStudiosDefaultsForWhatItLeavesOut) {
  auto d = parseCompositionFile(R"({"format": "stylefocus-composition", "version": 1, "input": "a/photo.png",
                                   "styles": ["original", "lines"]})",
                                "look.json", "/work");
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->input, "/work/a/photo.png");
  EXPECT_EQ(d->styles, (std::vector<std::string>{"original", "lines"}));
  const ImageDoc defaults;
  EXPECT_EQ(d->importance, defaults.importance);
  EXPECT_EQ(d->combine, defaults.combine);
  EXPECT_TRUE(d->levels.empty());
  EXPECT_TRUE(d->strokes.empty());
  // An absolute input stays as it is; a scene file is not a composition.
  auto abs = parseCompositionFile(R"({"format": "stylefocus-composition", "version": 1, "input": "/p/q.jpg"})", "x.json", "/work");
  ASSERT_TRUE(abs.ok()) << abs.error().message;
  EXPECT_EQ(abs->input, "/p/q.jpg");
  const fs::path dir = sf::test::freshDir("composition_kind");
  write(dir / "scene.json", R"({"format": "stylefocus-scene", "version": 1, "model": "m.obj"})");
  EXPECT_FALSE(isCompositionFile(dir / "scene.json"));
  EXPECT_FALSE(isCompositionFile(dir / "absent.json"));
  // Image mode with nothing opened saves nothing.
  const Status empty = saveCompositionFile(dir / "empty.json", ImageDoc{});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("no photo or video is open"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "empty.json"));
  // Its photo: readable, or an error naming the composition and the photo.
  write(dir / "photo.png", "x");
  ImageDoc look;
  look.input = (dir / "photo.png").string();
  EXPECT_TRUE(checkCompositionInput(dir / "look.json", look).ok());
  look.input = (dir / "gone.png").string();
  const Status gone = checkCompositionInput(dir / "look.json", look);
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.error().message, (dir / "look.json").string() + ": input \"" + look.input + "\": no such file");
}

TEST(CompositionFile, BadFieldsAreErrorsNamingTheFileLineAndField) {
  struct Case {
    std::string body, line, needle;
  };
  // Each body follows two lines of header ("format", "version" on lines 2 and 3); its first line is 4.
  const std::vector<Case> cases{
      {R"("input": "p.jpg",
  "styles": ["original", "blurr"])", ":5:", "styles[1]"},
      {R"("input": "p.jpg",
  "styles": ["original", "lines"],
  "levels": [0.2, 0.9])", ":6:", "levels"},
      {R"("input": "p.jpg",
  "levles": [1, 0])", ":5:", "unknown field \"levles\""},
      {R"("input": "p.jpg",
  "importance": ["radial:1,2"])", ":5:", "importance[0]"},
      {R"("input": "p.jpg",
  "strokes": [{"points": [[1, 2]], "radius_px": 4, "style": 7}])", ":5:", "strokes[0]"},
      {R"("input": "p.jpg",
  "set": {"desaturate.amount": 7})", ":5:", "set"},
      {R"("input": "p.jpg",
  "centre_prior": 2)", ":5:", "centre_prior"},
      {R"("input": 3)", ":4:", "\"input\""},
  };
  for (const auto& c : cases) {
    const std::string text = "{\n  \"format\": \"stylefocus-composition\",\n  \"version\": 1,\n  " + c.body + "\n}\n";
    auto d = parseCompositionFile(text, "look.json", "/work");
    ASSERT_FALSE(d.ok()) << c.body;
    const std::string& m = d.error().message;
    EXPECT_EQ(m.rfind("look.json" + c.line, 0), 0u) << m;
    EXPECT_NE(m.find(c.needle), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  // Not a composition at all, a later version, no input, broken JSON.
  auto scene = parseCompositionFile(R"({"format": "stylefocus-scene", "version": 1, "model": "m.obj"})", "s.json", "/");
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.error().message.find("\"format\" must be \"stylefocus-composition\""), std::string::npos);
  auto later = parseCompositionFile("{\"format\": \"stylefocus-composition\",\n\"version\": 2, \"input\": \"p.jpg\"}", "v.json", "/");
  ASSERT_FALSE(later.ok());
  EXPECT_EQ(later.error().message, "v.json:2: \"version\" must be 1");
  auto noInput = parseCompositionFile(R"({"format": "stylefocus-composition", "version": 1})", "n.json", "/");
  ASSERT_FALSE(noInput.ok());
  EXPECT_NE(noInput.error().message.find("\"input\""), std::string::npos);
  auto broken = parseCompositionFile("{\"format\": \"stylefocus-composition\",\n", "b.json", "/");
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error().message.rfind("b.json:", 0), 0u) << broken.error().message;
}

}  // namespace sf::studio
