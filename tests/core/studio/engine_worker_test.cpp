// The studio's render worker (issue 14): stale requests are dropped, its frame is the renderer's
// frame byte for byte, a click picks the point on the model, failures come back as text, and it
// stops cleanly mid-render; background jobs report progress, cancel and give their result.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>

#include <opencv2/imgproc.hpp>

#include "sf/base/thread_priority.h"
#include "sf/scene/camera.h"
#include "sf/scene/primitives.h"
#include "sf/studio/bands.h"
#include "sf/studio/render_worker.h"
#include "sf/studio/view.h"

namespace sf::studio {
namespace {

// A box from -1 to 1 (on a ground grid), and a view of it.
std::shared_ptr<const scene::Scene> boxScene(bool ground = true) {
  auto s = std::make_shared<scene::Scene>();
  scene::addBox(*s, {-1.f, -1.f, -1.f}, {1.f, 1.f, 1.f}, "box");
  if (ground) scene::addGrid(*s, {-3.f, -1.f, -3.f}, {3.f, -1.f, 3.f}, 4, 4, "ground");
  scene::finalizeScene(*s);
  return s;
}

frame::FrameSpec specOf(const scene::Scene& s, int w, int h) {
  frame::FrameSpec spec;
  spec.width = w;
  spec.height = h;
  spec.camera = scene::frameBounds(s.bounds, static_cast<float>(w) / static_cast<float>(h));
  spec.focus = *focus::makeFocusFrame(focus::Focus{}, s, spec.camera, w, h);
  return spec;
}

FrameRequest request(std::uint64_t id, frame::FrameSpec spec, std::optional<glm::ivec2> pickAt) {
  FrameRequest r;
  r.id = id;
  r.spec = std::move(spec);
  r.pickAt = pickAt;
  return r;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

TEST(RenderWorker, ItsFrameIsTheRenderersFrameByteForByte) {
  auto s = boxScene();
  frame::FrameSpec spec = specOf(*s, 160, 90);
  spec.readEmphasis = true;
  frame::Renderer direct(frame::makeCpuBackend());
  direct.setScene(*s);
  auto expected = direct.render(spec);
  ASSERT_TRUE(expected.ok()) << expected.error().message;

  RenderWorker w(frame::makeCpuBackend());
  w.setScene(s);
  w.submit(request(7, spec, std::nullopt));
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 7u);
  EXPECT_TRUE(f->error.empty()) << f->error;
  EXPECT_TRUE(sameBytes(f->image, expected->image));
  EXPECT_TRUE(sameBytes(f->emphasis, expected->emphasis));
  EXPECT_FALSE(w.takeFinished().has_value()) << "a frame is taken once";
  EXPECT_EQ(w.stats().rendered, 1u);
}

TEST(RenderWorker, DropsStaleRequestsAndReturnsTheNewest) {
  auto s = boxScene();
  RenderWorker w(frame::makeCpuBackend());
  w.setScene(s);
  const frame::FrameSpec spec = specOf(*s, 640, 360);
  w.submit(request(1, spec, std::nullopt));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // let the first start (not asserted)
  for (std::uint64_t id = 2; id <= 21; ++id) w.submit(request(id, spec, std::nullopt));
  w.waitIdle();
  const WorkerStats st = w.stats();
  EXPECT_LE(st.rendered, 3u) << "the first and at most two after it";
  EXPECT_GE(st.dropped, 18u);
  EXPECT_EQ(st.rendered + st.dropped, 21u);
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 21u);
  EXPECT_FALSE(w.busy());
}

TEST(RenderWorker, APickReturnsThePointOnTheBox) {
  auto s = boxScene(false);
  RenderWorker w(frame::makeCpuBackend());
  w.setScene(s);
  const int W = 200, H = 120;
  const frame::FrameSpec spec = specOf(*s, W, H);
  const glm::ivec2 px{W / 2 + 7, H / 2 - 5};
  w.submit(request(3, spec, px));
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  ASSERT_TRUE(f->error.empty()) << f->error;
  ASSERT_TRUE(f->pick.has_value()) << "the pixel lies on the box";
  EXPECT_EQ(f->pick->component, 0);
  EXPECT_EQ(f->image.cols, W);
  // The ray through the pixel's centre meets the box [-1, 1]^3 at its slab entry.
  const glm::mat4 inv = glm::inverse(spec.camera.projection(static_cast<float>(W) / H) * spec.camera.view());
  const float nx = (px.x + 0.5f) / W * 2.f - 1.f, ny = 1.f - (px.y + 0.5f) / H * 2.f;
  glm::vec4 far = inv * glm::vec4(nx, ny, 1.f, 1.f);
  const glm::vec3 o = spec.camera.eye, dir = glm::normalize(glm::vec3(far) / far.w - o);
  float tEnter = -std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    const float t0 = (-1.f - o[a]) / dir[a], t1 = (1.f - o[a]) / dir[a];
    tEnter = std::max(tEnter, std::min(t0, t1));
  }
  const glm::vec3 hit = o + tEnter * dir;
  EXPECT_LT(glm::distance(f->pick->position, hit), 0.03f)
      << "pick " << f->pick->position.x << "," << f->pick->position.y << "," << f->pick->position.z << " hit " << hit.x
      << "," << hit.y << "," << hit.z;
  // The background: no pick, and the frame still comes.
  w.submit(request(4, spec, glm::ivec2{0, 0}));
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->error.empty()) << f->error;
  EXPECT_FALSE(f->pick.has_value());
  EXPECT_FALSE(f->image.empty());
}

TEST(RenderWorker, ErrorsComeBackAsText) {
  RenderWorker w(frame::makeCpuBackend());
  frame::FrameSpec spec;
  w.submit(request(1, spec, std::nullopt));  // no scene yet
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->error.empty());
  auto s = boxScene();
  w.setScene(s);
  spec = specOf(*s, 64, 64);
  spec.width = 0;  // refused by the renderer
  w.submit(request(2, spec, std::nullopt));
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 2u);
  EXPECT_NE(f->error.find("image size"), std::string::npos) << f->error;
  EXPECT_TRUE(f->image.empty());
  // And the next good request renders.
  spec.width = 64;
  w.submit(request(3, spec, glm::ivec2{5000, 5000}));  // a pick outside the image
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  if (f->error.empty()) {
    EXPECT_FALSE(f->image.empty());
  }
}

TEST(RenderWorker, ABackendMadeOnTheWorkerThreadDrawsTheSameFrame) {
  auto s = boxScene();
  const frame::FrameSpec spec = specOf(*s, 120, 80);
  frame::Renderer direct(frame::makeCpuBackend());
  direct.setScene(*s);
  auto expected = direct.render(spec);
  ASSERT_TRUE(expected.ok());
  std::thread::id madeOn;
  RenderWorker w(RenderWorker::BackendFactory([&]() -> Result<std::unique_ptr<frame::Backend>> {
    madeOn = std::this_thread::get_id();
    return frame::makeCpuBackend();
  }));
  w.setScene(s);
  w.submit(request(1, spec, std::nullopt));
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->error.empty()) << f->error;
  EXPECT_TRUE(sameBytes(f->image, expected->image));
  EXPECT_NE(madeOn, std::this_thread::get_id());
  // A backend that cannot be made: every frame says why.
  RenderWorker none(RenderWorker::BackendFactory([]() -> Result<std::unique_ptr<frame::Backend>> {
    return Error{"no GL context"};
  }));
  none.setScene(s);
  none.submit(request(2, spec, std::nullopt));
  none.waitIdle();
  f = none.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_NE(f->error.find("no GL context"), std::string::npos) << f->error;
}

// The display a viewport uploads is made on the worker: the image as BGRA, or — asked with the
// bands — its tint by the emphasis bands of the frame's own E; each finished frame calls the
// wake-up; a background worker (the studio's) runs below the caller's priority, on the thread its
// backend is made on.
TEST(RenderWorker, MakesTheDisplayWithOrWithoutTheBandsAndWakesTheCallerPerFrame) {
  auto s = boxScene();
  frame::FrameSpec spec = specOf(*s, 120, 80);
  spec.style.d0 = 0.2f;
  spec.style.d1 = 0.6f;
  std::atomic<int> woken{0}, niceness{-100};
  const int mine = thisThreadNiceness();
  RenderWorker w(RenderWorker::BackendFactory([&]() -> Result<std::unique_ptr<frame::Backend>> {
                   niceness = thisThreadNiceness();
                   return frame::makeCpuBackend();
                 }),
                 RenderWorker::Options{3});
  w.setOnFinished([&] { ++woken; });
  w.setScene(s);
  w.submit(request(1, spec, std::nullopt));
  w.waitIdle();
  auto plain = w.takeFinished();
  ASSERT_TRUE(plain.has_value());
  ASSERT_TRUE(plain->error.empty()) << plain->error;
  EXPECT_FALSE(plain->bands);
  cv::Mat bgra;
  cv::cvtColor(plain->image, bgra, cv::COLOR_BGR2BGRA);
  EXPECT_TRUE(sameBytes(plain->display, bgra));
  EXPECT_TRUE(plain->emphasis.empty()) << "E is read only when asked for";

  FrameRequest banded = request(2, spec, std::nullopt);
  banded.bands = true;
  w.submit(banded);
  w.waitIdle();
  auto tinted = w.takeFinished();
  ASSERT_TRUE(tinted.has_value());
  EXPECT_TRUE(tinted->bands);
  ASSERT_FALSE(tinted->emphasis.empty()) << "the bands read the frame's E";
  EXPECT_TRUE(sameBytes(tinted->image, plain->image)) << "the image itself stays untinted";
  EXPECT_TRUE(sameBytes(tinted->display, tintByEmphasisBands(tinted->image, tinted->emphasis, spec.style.e0, spec.style.e1)));
  EXPECT_FALSE(sameBytes(tinted->display, plain->display));
  EXPECT_EQ(woken.load(), 2);
#if defined(__linux__)
  EXPECT_EQ(niceness.load(), std::min(19, mine + 3)) << "the backend is made after the worker lowered itself";
  EXPECT_EQ(thisThreadNiceness(), mine);
#endif
}

TEST(RenderWorker, SetSceneTakesEffectBeforeTheNextRequest) {
  auto box = boxScene();
  auto other = std::make_shared<scene::Scene>();
  scene::addCylinder(*other, {0.f, -1.f, 0.f}, 1.f, 2.f, 24, "cylinder");
  scene::finalizeScene(*other);
  const frame::FrameSpec spec = specOf(*box, 96, 64);
  frame::Renderer direct(frame::makeCpuBackend());
  direct.setScene(*other);
  auto expected = direct.render(spec);
  ASSERT_TRUE(expected.ok());
  RenderWorker w(frame::makeCpuBackend());
  w.setScene(box);
  w.submit(request(1, spec, std::nullopt));
  w.setScene(other);
  w.submit(request(2, spec, std::nullopt));
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 2u);
  EXPECT_TRUE(sameBytes(f->image, expected->image));
}

cv::Mat renderedAt(const scene::Scene& s, frame::FrameSpec spec, int msaa, bool fxaa) {
  spec.msaa = msaa;
  spec.fxaa = fxaa;
  frame::Renderer r(frame::makeCpuBackend());
  r.setScene(s);
  auto f = r.render(spec);
  EXPECT_TRUE(f.ok()) << f.error().message;
  return f.ok() ? f->image.clone() : cv::Mat();
}

// Polls (the refinement waits far longer than this takes) until a frame is finished.
std::optional<FinishedFrame> nextFinished(RenderWorker& w) {
  for (int i = 0; i < 20000; ++i) {
    if (auto f = w.takeFinished()) return f;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return std::nullopt;
}

TEST(RenderWorker, AnInteractiveFrameIsDrawnAtOneSampleThenRefinedToTheStill) {
  auto s = boxScene();
  frame::FrameSpec spec = specOf(*s, 240, 160);
  spec.msaa = 1;
  spec.fxaa = false;  // the interactive flag sets FXAA
  const cv::Mat quick = renderedAt(*s, spec, 1, true), still = renderedAt(*s, spec, kStillMsaa, false);
  ASSERT_FALSE(sameBytes(quick, still)) << "the test needs the two qualities to differ";
  RenderWorker w(frame::makeCpuBackend());
  w.setRefineDelay(std::chrono::seconds(60));  // refined only when waitIdle asks
  w.setScene(s);
  FrameRequest r = request(5, spec, std::nullopt);
  r.interactive = true;
  w.submit(r);
  auto f = nextFinished(w);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 5u);
  EXPECT_FALSE(f->refined);
  EXPECT_EQ(f->spec.msaa, 1);
  EXPECT_TRUE(sameBytes(f->image, quick));
  EXPECT_TRUE(w.busy()) << "its refinement is due";
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 5u);
  EXPECT_TRUE(f->refined);
  EXPECT_EQ(f->spec.msaa, kStillMsaa);
  EXPECT_TRUE(sameBytes(f->image, still));
  EXPECT_FALSE(w.busy());
  EXPECT_EQ(w.stats().rendered, 1u);
  EXPECT_EQ(w.stats().refined, 1u);
  // A request that is not interactive is drawn as asked and not refined.
  w.submit(request(6, spec, std::nullopt));
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->refined);
  EXPECT_TRUE(sameBytes(f->image, renderedAt(*s, spec, 1, false)));
  EXPECT_EQ(w.stats().refined, 1u);
}

TEST(RenderWorker, ThePredictedGazeIsShownOnTheFullQualityFrameAndAnInteractiveOneStaysPlain) {
  // The proxy viewer's density over the picture (Cole et al. 2006 §5.1's missing feedback): drawn
  // on the worker, on the refined frame of a drag, never on the drag's own frames.
  auto s = boxScene();
  frame::FrameSpec spec = specOf(*s, 240, 160);
  RenderWorker w(frame::makeCpuBackend());
  w.setRefineDelay(std::chrono::seconds(60));
  w.setScene(s);
  FrameRequest r = request(3, spec, std::nullopt);
  r.interactive = true;
  r.predictedGaze = true;
  w.submit(r);
  auto f = nextFinished(w);
  ASSERT_TRUE(f.has_value());
  EXPECT_FALSE(f->predictedGaze) << "a drag's frame is not slowed by the saliency model";
  cv::Mat plain;
  cv::cvtColor(f->image, plain, cv::COLOR_BGR2BGRA);
  EXPECT_TRUE(sameBytes(f->display, plain));
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  ASSERT_TRUE(f->refined);
  EXPECT_TRUE(f->predictedGaze);
  cv::cvtColor(f->image, plain, cv::COLOR_BGR2BGRA);
  EXPECT_GT(cv::norm(f->display, plain, cv::NORM_L1) / static_cast<double>(f->display.total()), 1.0)
      << "the density is drawn over the picture";
  EXPECT_GE(f->predictedE, 0.0);
  EXPECT_LE(f->predictedE, 1.0);
  EXPECT_NEAR(f->meanE, cv::mean(f->emphasis)[0], 1e-9);
  // The bands, while d0/d1 are dragged, take precedence.
  FrameRequest b = request(4, spec, std::nullopt);
  b.predictedGaze = true;
  b.bands = true;
  w.submit(b);
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_TRUE(f->bands);
  EXPECT_FALSE(f->predictedGaze);
}

TEST(RenderWorker, ANewerRequestSupersedesTheRefinementAndAShortDelayRefinesUnasked) {
  auto s = boxScene();
  const frame::FrameSpec spec = specOf(*s, 160, 90);
  RenderWorker w(frame::makeCpuBackend());
  w.setRefineDelay(std::chrono::seconds(60));
  w.setScene(s);
  FrameRequest r = request(1, spec, std::nullopt);
  r.interactive = true;
  w.submit(r);
  ASSERT_TRUE(nextFinished(w).has_value());
  w.submit(request(2, spec, std::nullopt));
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->id, 2u);
  EXPECT_FALSE(f->refined);
  EXPECT_EQ(w.stats().refined, 0u);
  // With no delay the worker refines by itself (nobody waits for it).
  w.setRefineDelay(std::chrono::milliseconds(0));
  r.id = 3;
  w.submit(r);
  std::optional<FinishedFrame> last;
  for (int i = 0; i < 20000 && !(last && last->refined); ++i) {
    if (auto g = w.takeFinished()) last = std::move(g);
    else std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_TRUE(last.has_value());
  EXPECT_TRUE(last->refined);
  EXPECT_EQ(last->id, 3u);
}

TEST(RenderWorker, ADocumentIsResolvedOnTheWorkerAsFrameSpecAtResolvesIt) {
  auto s = boxScene();
  Document d;
  d.mode = Mode::Scene;
  d.scene.style = "ink-wash";
  focus::Focus f0;
  f0.model = focus::FocusModel::Point3D;
  f0.point = {0.5f, 0.5f, 1.f};
  d.scene.focus = f0;
  d.scene.styleOverrides["focus.d1"] = 0.35;
  auto want = frameSpecAt(d, *s, 0, 200, 120);
  ASSERT_TRUE(want.ok()) << want.error().message;
  want->readEmphasis = true;
  RenderWorker w(frame::makeCpuBackend());
  w.setScene(s);
  FrameRequest r;
  r.id = 9;
  r.spec.width = 200;
  r.spec.height = 120;
  r.spec.readEmphasis = true;  // kept
  r.view = ViewOfDocument{d, 0.0};
  w.submit(r);
  w.waitIdle();
  auto f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  ASSERT_TRUE(f->error.empty()) << f->error;
  EXPECT_EQ(f->spec.camera.eye, want->camera.eye);
  EXPECT_EQ(f->spec.focus.point, want->focus.point);
  EXPECT_EQ(style::styleToJson(f->spec.style), style::styleToJson(want->style));
  frame::Renderer direct(frame::makeCpuBackend());
  direct.setScene(*s);
  auto expected = direct.render(*want);
  ASSERT_TRUE(expected.ok());
  EXPECT_TRUE(sameBytes(f->image, expected->image));
  EXPECT_TRUE(sameBytes(f->emphasis, expected->emphasis));
  // A document that does not resolve: its error as text.
  d.scene.styleOverrides["focus.d0"] = 0.5;
  r.id = 10;
  r.view = ViewOfDocument{d, 0.0};
  w.submit(r);
  w.waitIdle();
  f = w.takeFinished();
  ASSERT_TRUE(f.has_value());
  EXPECT_NE(f->error.find("focus.d1 must be >= focus.d0"), std::string::npos) << f->error;
}

TEST(RenderWorker, DestructionMidRenderIsClean) {
  auto s = boxScene();
  for (int k = 0; k < 3; ++k) {
    RenderWorker w(frame::makeCpuBackend());
    w.setScene(s);
    w.submit(request(1, specOf(*s, 960, 540), std::nullopt));
    w.submit(request(2, specOf(*s, 960, 540), std::nullopt));
    if (k == 1) std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }  // each destroyed while it works: joined, nothing leaked (the sanitizer build checks)
  SUCCEED();
}

// --- BackgroundJob ---------------------------------------------------------------------------

TEST(BackgroundJob, ReportsProgressAndCancels) {
  BackgroundJob job;
  std::atomic<bool> reported{false};
  ASSERT_TRUE(job.start([&](const auto& report, const auto& cancelled) -> Status {
    for (int i = 0; i < 1000000 && !cancelled(); ++i) {
      if (i == 3) {
        report({3, 10, "frame 3/10"});
        reported = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return okStatus();
  }));
  while (!reported) std::this_thread::yield();
  EXPECT_TRUE(job.running());
  EXPECT_FALSE(job.start([](const auto&, const auto&) { return okStatus(); })) << "one job at a time";
  const auto p = job.progress();
  EXPECT_EQ(p.done, 3);
  EXPECT_EQ(p.total, 10);
  EXPECT_EQ(p.what, "frame 3/10");
  EXPECT_FALSE(job.result().has_value());
  job.cancel();
  while (job.running()) std::this_thread::yield();
  ASSERT_TRUE(job.result().has_value());
  ASSERT_FALSE(job.result()->ok());
  EXPECT_EQ(job.result()->error().message, "cancelled");
}

TEST(BackgroundJob, GivesItsResultAndRunsAgain) {
  BackgroundJob job;
  ASSERT_TRUE(job.start([](const auto& report, const auto&) -> Status {
    report({1, 1, "done"});
    return Error{"disk full"};
  }));
  while (job.running()) std::this_thread::yield();
  ASSERT_TRUE(job.result().has_value());
  EXPECT_EQ(job.result()->error().message, "disk full");
  ASSERT_TRUE(job.start([](const auto&, const auto&) -> Status { throw std::runtime_error("boom"); }));
  while (job.running()) std::this_thread::yield();
  ASSERT_TRUE(job.result().has_value());
  EXPECT_NE(job.result()->error().message.find("boom"), std::string::npos);
  ASSERT_TRUE(job.start([](const auto&, const auto&) { return okStatus(); }));
  while (job.running()) std::this_thread::yield();
  ASSERT_TRUE(job.result().has_value());
  EXPECT_TRUE(job.result()->ok());
  EXPECT_EQ(job.progress().done, 0) << "progress starts afresh";
}

TEST(BackgroundJob, RunsBelowTheCallerWhenAsked) {
  const int mine = thisThreadNiceness();
  for (int steps : {0, 4}) {
    BackgroundJob job(steps);
    std::atomic<int> niceness{-100};
    ASSERT_TRUE(job.start([&](const auto&, const auto&) {
      niceness = thisThreadNiceness();
      return okStatus();
    }));
    while (job.running()) std::this_thread::yield();
#if defined(__linux__)
    EXPECT_EQ(niceness.load(), std::min(19, mine + steps)) << steps;
#endif
  }
  EXPECT_EQ(thisThreadNiceness(), mine) << "the caller keeps its own";
}

TEST(BackgroundJob, DestructionCancelsAndJoins) {
  std::atomic<bool> started{false}, sawCancel{false};
  {
    BackgroundJob job;
    job.start([&](const auto&, const auto& cancelled) -> Status {
      started = true;
      while (!cancelled()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      sawCancel = true;
      return okStatus();
    });
    while (!started) std::this_thread::yield();
  }
  EXPECT_TRUE(sawCancel);
}

}  // namespace
}  // namespace sf::studio
