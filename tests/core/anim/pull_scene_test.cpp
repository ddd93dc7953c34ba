// What a pull animates (issue 13; sf/anim/pull_scene.h): the quick form's at:X,Y foci, picked
// through the command's renderer at the first frame, and checked before the model's load.
#include "sf/anim/pull_scene.h"

#include <gtest/gtest.h>

#include <fstream>

#include "sf/base/paths.h"

using namespace sf;

namespace {

std::filesystem::path houseModel() { return assetDir() / "models" / "fzk_haus.obj"; }

// A one-second quick pull at 4 fps.
anim::QuickPull quick(const std::string& from, const std::string& to) {
  anim::QuickPull q;
  q.from = from;
  q.to = to;
  q.seconds = 1;
  q.fps = 4;
  return q;
}

frame::Overrides small() {
  frame::Overrides o;
  o.width = 64;
  o.height = 36;
  return o;
}

}  // namespace

TEST(PullScene, AtXYFociAreThePointsUnderThosePixelsOfTheFirstFrame) {
  const anim::QuickPull q = quick("at:10,20", "3d:1,2,3");
  std::vector<std::pair<int, int>> asked;
  anim::PickFn pick = [&](const scene::Scene&, const frame::RenderSetup& setup, int x, int y) -> Result<std::optional<glm::vec3>> {
    EXPECT_EQ(setup.width, 64);
    asked.emplace_back(x, y);
    return std::optional<glm::vec3>{glm::vec3(4.f, 5.f, 6.f)};
  };
  auto p = anim::loadPull(houseModel(), std::nullopt, q, small(), pick);
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(asked, (std::vector<std::pair<int, int>>{{10, 20}}));
  auto first = p->timeline->setupAt(0), last = p->timeline->setupAt(3);
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_EQ(first->focus.model, focus::FocusModel::Point3D);
  EXPECT_EQ(first->focus.point, glm::vec3(4.f, 5.f, 6.f));
  EXPECT_EQ(last->focus.point, glm::vec3(1.f, 2.f, 3.f));
  EXPECT_EQ(p->note, "--from at:10,20 is 3d:4,5,6");
  // Saved as a scene file, the pull holds its two keys, the picked point among them, and the size.
  const io::SceneFile saved = anim::pullSceneFile(*p);
  ASSERT_TRUE(saved.animation);
  ASSERT_EQ(saved.animation->keys.size(), 2u);
  EXPECT_EQ(saved.animation->keys[0].focus->point, glm::vec3(4.f, 5.f, 6.f));
  EXPECT_EQ(saved.animation->frameCount(), 4);
  EXPECT_EQ(saved.width, 64);
  auto back = io::parseSceneFile(io::sceneFileToJson(saved), "p.json", "");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->animation->keys[1].focus->point, glm::vec3(1.f, 2.f, 3.f));
}

TEST(PullScene, AtXYOnTheBackgroundOrOutsideTheFrameOrMalformedIsAClearError) {
  anim::QuickPull q = quick("3d:0,0,0", "");
  anim::PickFn none = [](const scene::Scene&, const frame::RenderSetup&, int, int) -> Result<std::optional<glm::vec3>> {
    return std::optional<glm::vec3>{};
  };
  auto errorOf = [&](const std::string& to, const std::filesystem::path& model) {
    q.to = to;
    auto p = anim::loadPull(model, std::nullopt, q, small(), none);
    return p.ok() ? std::string("(accepted)") : p.error().message;
  };
  EXPECT_EQ(errorOf("at:3,4", houseModel()), "--to at:3,4: no model under that pixel of the 64x36 first frame (background)");
  EXPECT_EQ(errorOf("at:64,4", houseModel()), "--to at:64,4: outside the 64x36 image");
  // Malformed numbers are refused before the model is read: this one is no model.
  const std::filesystem::path junk = std::filesystem::temp_directory_path() / "sf_pull_scene_junk.obj";
  { std::ofstream(junk) << "not a model\n"; }
  EXPECT_NE(errorOf("at:3,4", junk), "(accepted)");  // it fails to load...
  EXPECT_EQ(errorOf("at:3,x", junk), "--to at:3,x: expected X,Y in pixels");  // ...after the numbers' check
  std::filesystem::remove(junk);
  // Without a renderer to pick with.
  q.to = "at:3,4";
  auto p = anim::loadPull(houseModel(), std::nullopt, q, small());
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().message, "--to at:3,4: picking a point needs a renderer");
}

TEST(PullScene, FociOfTwoModelsAreSaidToSwitchNotMove) {
  anim::QuickPull q = quick("2d:0.2,0.5", "3d:1,2,3");
  auto p = anim::loadPull(houseModel(), std::nullopt, q, small());
  ASSERT_TRUE(p.ok()) << p.error().message;
  EXPECT_EQ(p->note, "--from is a 2d focus and --to a 3d one: the focus does not move between them, it switches at the last frame");
  q.from = "3d:0,0,0";
  auto same = anim::loadPull(houseModel(), std::nullopt, q, small());
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->note, "");
}
