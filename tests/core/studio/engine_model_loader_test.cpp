// A model loaded off the UI thread (sf/studio/model_loader.h): the scene arrives once, an error
// names the file, and the newest load wins over one started before it.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "sf/studio/document.h"
#include "sf/studio/model_loader.h"
#include "test_support.h"

namespace sf::studio {
namespace {

const char* kTetrahedron =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

std::optional<Result<ModelLoader::Loaded>> waitFor(ModelLoader& l) {
  for (int i = 0; i < 600; ++i) {
    if (auto r = l.take()) return r;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return std::nullopt;
}

scene::LoadOptions uncached() {
  scene::LoadOptions o;
  o.useCache = false;
  return o;
}

TEST(ModelLoader, TheSceneArrivesOnceAndTheLoaderIsIdleAfter) {
  const auto obj = test::writeFile("model_loader", "tetra.obj", kTetrahedron);
  ModelLoader l;
  EXPECT_FALSE(l.loading());
  l.start(obj.string(), uncached());
  EXPECT_EQ(l.loadingPath(), obj.string());
  auto r = waitFor(l);
  ASSERT_TRUE(r.has_value()) << "the load did not finish";
  ASSERT_TRUE(r->ok()) << r->error().message;
  EXPECT_EQ((*r)->path, obj.string());
  ASSERT_TRUE((*r)->scene);
  EXPECT_EQ((*r)->scene->mesh.triangleCount(), 4u);
  EXPECT_FALSE(l.loading());
  EXPECT_FALSE(l.take().has_value()) << "a result is taken once";
}

TEST(ModelLoader, AnErrorNamesTheFile) {
  ModelLoader l;
  const std::string missing = (test::outputDir() / "no_such_model.obj").string();
  l.start(missing, uncached());
  auto r = waitFor(l);
  ASSERT_TRUE(r.has_value());
  ASSERT_FALSE(r->ok());
  EXPECT_NE(r->error().message.find("no_such_model.obj"), std::string::npos) << r->error().message;
  EXPECT_FALSE(l.loading());
}

TEST(ModelLoader, TheNewestLoadWins) {
  const auto a = test::writeFile("model_loader", "a.obj", kTetrahedron);
  const auto b = test::writeFile("model_loader", "b.obj", std::string(kTetrahedron) + "v 2 2 2\nf 2 3 5\n");
  ModelLoader l;
  l.start(a.string(), uncached());
  l.start(b.string(), uncached());
  auto r = waitFor(l);
  ASSERT_TRUE(r.has_value());
  ASSERT_TRUE(r->ok()) << r->error().message;
  EXPECT_EQ((*r)->path, b.string());
  EXPECT_EQ((*r)->scene->mesh.triangleCount(), 5u);
  // The first load's result, whenever it finishes, is dropped.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(l.take().has_value());
  // A loader destroyed while a load runs waits for it: nothing is left running.
  {
    ModelLoader gone;
    gone.start(a.string(), uncached());
  }
}

TEST(ModelLoader, ALoadComesWithTheViewportsFramingAndAResolverThatAdoptsItFramesNothing) {
  const auto obj = test::writeFile("model_loader", "framed.obj", std::string(kTetrahedron) + "v 3 0 1\nf 2 5 4\n");
  scene::FramingOptions options;
  options.azimuthDeg = 20.f;
  ModelLoader l;
  l.frameFor(options, 1.0f);
  l.start(obj.string(), uncached());
  l.frameFor(options, 934.f / 546.f);  // the newest counts (the viewport laid out meanwhile)
  auto r = waitFor(l);
  ASSERT_TRUE(r.has_value() && r->ok());
  ASSERT_TRUE((*r)->framing.has_value());
  EXPECT_EQ((*r)->framing->aspect, 934.f / 546.f);
  Document d;
  d.mode = Mode::Scene;
  d.scene.model = obj.string();
  d.scene.camera.framing = options;
  // The same spec as a resolver that frames it itself, and no framing of its own.
  ViewResolver adopted((*r)->scene), own((*r)->scene);
  adopted.adopt(*(*r)->framing);
  auto a = adopted.frameSpecAt(d, 0, 934, 546);
  auto b = own.frameSpecAt(d, 0, 934, 546);
  ASSERT_TRUE(a.ok() && b.ok()) << (a.ok() ? b.error().message : a.error().message);
  EXPECT_EQ(adopted.counts().framings, 0);
  EXPECT_EQ(own.counts().framings, 1);
  EXPECT_EQ(a->camera.eye, b->camera.eye);
  EXPECT_EQ(a->camera.target, b->camera.target);
  // Another aspect ratio is framed anew.
  ASSERT_TRUE(adopted.frameSpecAt(d, 0, 500, 500).ok());
  EXPECT_EQ(adopted.counts().framings, 1);
}

// loading() turns false on the load's thread, before anyone has taken the outcome; pending() stays
// true until take(), so a waiter (a script's "open" step) cannot see a failed load as done.
TEST(ModelLoader, ALoadIsPendingUntilItsOutcomeIsTaken) {
  ModelLoader l;
  EXPECT_FALSE(l.pending());
  l.start((test::outputDir() / "no_such_model_pending.obj").string(), uncached());
  EXPECT_TRUE(l.pending());
  for (int i = 0; i < 2000 && l.loading(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_FALSE(l.loading());
  EXPECT_TRUE(l.pending()) << "finished, but its error not taken yet";
  auto r = l.take();
  ASSERT_TRUE(r.has_value());
  EXPECT_FALSE(r->ok());
  EXPECT_FALSE(l.pending());
}

}  // namespace
}  // namespace sf::studio
