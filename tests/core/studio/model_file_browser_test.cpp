// The studio's file dialog without its widgets: what a folder lists for Open and for Save, where a
// save goes, and clear errors.
#include "sf/studio/file_browser.h"

#include <fstream>

#include <gtest/gtest.h>

#include "test_support.h"

namespace sf::studio {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p, const std::string& text = "x") {
  std::ofstream(p) << text;
}

std::vector<std::string> names(const std::vector<BrowserEntry>& es) {
  std::vector<std::string> n;
  for (const auto& e : es) n.push_back((e.folder ? "/" : "") + e.name);
  return n;
}

}  // namespace

TEST(FileBrowser, OpenListsFoldersThenWhatTheStudioOpens) {
  const fs::path d = test::freshDir("file_browser_open");
  fs::create_directories(d / "models");
  fs::create_directories(d / "Assets");
  fs::create_directories(d / ".cache");
  for (const char* f : {"house.obj", "Scene.json", "b_photo.JPG", "clip.mp4", "notes.txt", "a.gltf", ".hidden.obj", "mesh.ply", "x.pdf"})
    touch(d / f);
  auto l = listFolder(d, BrowseFor::Open);
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_EQ(names(*l), (std::vector<std::string>{"/Assets", "/models", "a.gltf", "b_photo.JPG", "clip.mp4", "house.obj", "mesh.ply",
                                                 "Scene.json"}));
  EXPECT_EQ((*l)[2].bytes, 1u);
  auto s = listFolder(d, BrowseFor::Save);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(names(*s), (std::vector<std::string>{"/Assets", "/models", "Scene.json"}));
}

TEST(FileBrowser, WhatTheStudioOpens) {
  for (const char* yes : {"a.json", "a.obj", "a.OBJ", "a.dae", "a.glb", "a.fbx", "a.3ds", "a.ifc", "a.png", "a.jpg", "a.webp", "a.avi", "a.mkv"})
    EXPECT_TRUE(studioCanOpen(yes)) << yes;
  for (const char* no : {"a.txt", "a.pdf", "a", "a.", "a.docx"}) EXPECT_FALSE(studioCanOpen(no)) << no;
}

TEST(FileBrowser, ASaveGoesToTheFolderAsJson) {
  const fs::path d = test::freshDir("file_browser_save");
  fs::create_directories(d / "sub.json");
  auto a = savePath(d, "  pull ");
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(*a, d / "pull.json");
  auto b = savePath(d, "shot.JSON");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(*b, d / "shot.JSON");
  for (const char* bad : {"", "   ", "a/b.json", "..", "frame.png"}) {
    auto r = savePath(d, bad);
    EXPECT_FALSE(r.ok()) << bad;
  }
  auto folder = savePath(d, "sub.json");
  ASSERT_FALSE(folder.ok());
  EXPECT_NE(folder.error().message.find("is a folder"), std::string::npos) << folder.error().message;
}

TEST(FileBrowser, AFolderThatCannotBeListedIsAnErrorNamingIt) {
  auto l = listFolder(test::outputDir() / "no-such-folder", BrowseFor::Open);
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message.find("no-such-folder"), std::string::npos) << l.error().message;
}

TEST(FileBrowser, SizesReadAsPeopleWriteThem) {
  EXPECT_EQ(sizeText(812), "812 B");
  EXPECT_EQ(sizeText(14540), "14.2 KB");
  EXPECT_EQ(sizeText(3250586), "3.1 MB");
  EXPECT_EQ(sizeText(1288490189), "1.20 GB");
}

}  // namespace sf::studio

namespace sf::studio {

TEST(ExportPath, ANameTypedLandsBesideTheDocumentNotInTheCurrentFolder) {
  Document d;
  d.mode = Mode::Image;
  d.image.input = "/photos/trip/cat.jpg";
  EXPECT_EQ(defaultExportName(d), "cat_styled.png");
  EXPECT_EQ(besideDocument(d, "cat_styled.png"), fs::path("/photos/trip/cat_styled.png"));
  EXPECT_EQ(besideDocument(d, "out/a.png"), fs::path("/photos/trip/out/a.png"));
  EXPECT_EQ(besideDocument(d, "/tmp/a.png"), fs::path("/tmp/a.png"));
  // Saved as a composition: its name and folder.
  d.path = "/looks/warm.json";
  EXPECT_EQ(defaultExportName(d), "warm_styled.png");
  EXPECT_EQ(besideDocument(d, "warm_styled.png"), fs::path("/looks/warm_styled.png"));
  // A video exports to a video by default.
  d.path.clear();
  d.image.input = "/clips/run.mp4";
  EXPECT_EQ(defaultExportName(d), "run_styled.mp4");
  // Scene mode: the scene file's, else the model's.
  Document s;
  s.scene.model = "/models/house.obj";
  EXPECT_EQ(defaultExportName(s), "house_pull.mp4");
  EXPECT_EQ(besideDocument(s, "house_pull.mp4"), fs::path("/models/house_pull.mp4"));
  s.path = "/scenes/shot.json";
  EXPECT_EQ(defaultExportName(s), "shot_pull.mp4");
  EXPECT_EQ(besideDocument(s, "shot_pull.mp4"), fs::path("/scenes/shot_pull.mp4"));
}

TEST(ExportPath, TheEmbeddedDefaultScenesExportsGoToTheCurrentFolder) {
  auto d = defaultDocument();
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(defaultExportName(*d), d->scene.modelPath().stem().string() + "_pull.mp4");
  EXPECT_EQ(besideDocument(*d, "pull.mp4"), fs::current_path() / "pull.mp4");
}

}  // namespace sf::studio
