// The studio's render worker and background jobs (issue 14; beyond the paper: the paper's
// interactive rates, §4, kept by never rendering on the UI thread). One thread owns the live
// renderer; the UI submits the newest request, a request not yet started when a newer one comes
// is dropped, and every failure comes back as text. Interactive frames are drawn at one sample
// and refined at full quality once the worker is idle; documents are resolved here.
#include "sf/studio/render_worker.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <string_view>

#include <opencv2/imgproc.hpp>

#include "sf/base/thread_priority.h"
#include "sf/eval/proxy_viewer.h"
#include "sf/eval/scan_paths.h"
#include "sf/studio/bands.h"
#include "sf/studio/view.h"

namespace sf::studio {

struct RenderWorker::State {
  // Made on the worker thread when `make` is given, used there only, and destroyed there.
  std::unique_ptr<frame::Renderer> renderer;
  BackendFactory make;
  std::string backendError;
  mutable std::mutex mutex;
  std::condition_variable wake, idle;
  std::optional<FrameRequest> pending;
  struct NewScene {
    std::shared_ptr<const scene::Scene> scene;
    frame::SceneOptions options;
  };
  std::optional<NewScene> pendingScene;
  std::optional<FinishedFrame> finished;
  // The newest interactive request, resolved, to draw again at full quality once idle.
  std::optional<FrameRequest> refine;
  bool refineNow = false;  // waitIdle: no delay
  std::chrono::milliseconds refineDelay{250};
  // The worker's resolver of document requests, for the scene it renders.
  std::unique_ptr<ViewResolver> resolver;
  // Refinements draw on a renderer of their own where the live one is the CPU's (no context to
  // share a thread with), so that the live renderer keeps its one-sample view — the next drag
  // frame then redraws no visibility and takes no line samples. A GL backend's context is current
  // on this thread: there the live renderer refines.
  std::unique_ptr<frame::Renderer> refiner;
  std::shared_ptr<const scene::Scene> scene;
  frame::SceneOptions sceneOptions;
  bool refinerScene = false;  // the refiner has `scene`
  frame::Renderer* rendererFor(bool full);
  bool working = false, stop = false;
  bool notifying = false;  // onFinished runs (without the lock)
  std::string sceneError;  // a scene that failed to load (reported by the next frame)
  WorkerStats stats;
  Options options;
  std::unique_ptr<BackgroundTbbThreads> backgroundTbb;
  std::function<void()> onFinished;  // under `mutex`
  std::thread thread;

  void loop();
  // Draws r (its document resolved when it has one); `full`: at full quality (a refinement).
  FinishedFrame run(const FrameRequest& r, bool full);
  bool idleNow() const { return !working && !notifying && !pending && !pendingScene && !refine; }
};

namespace {

std::string describe(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return std::string("render failed: ") + x.what();
  } catch (...) {
    return "render failed: unknown error";
  }
}

}  // namespace

frame::Renderer* RenderWorker::State::rendererFor(bool full) {
  if (!full || !renderer || std::string_view(renderer->backend().name()) != "cpu" || !scene) return renderer.get();
  if (!refiner) refiner = std::make_unique<frame::Renderer>(frame::makeCpuBackend());
  if (!refinerScene) {
    refiner->setScene(*scene, sceneOptions);
    refinerScene = true;
  }
  return refiner.get();
}

FinishedFrame RenderWorker::State::run(const FrameRequest& r, bool full) {
  FinishedFrame f;
  f.id = r.id;
  f.refined = full;
  f.spec = r.spec;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (r.view) {
      if (!resolver) {
        f.error = "no scene to render";
        return f;
      }
      auto resolved = resolver->frameSpecAt(r.view->document, r.view->time, r.spec.width, r.spec.height);
      if (!resolved) {
        f.error = resolved.error().message;
        return f;
      }
      f.spec.camera = resolved->camera;
      f.spec.focus = std::move(resolved->focus);
      f.spec.style = std::move(resolved->style);
      f.spec.width = resolved->width;
      f.spec.height = resolved->height;
    }
    if (r.bands || r.predictedGaze) f.spec.readEmphasis = true;
    if (full) f.spec.msaa = std::max(f.spec.msaa, kStillMsaa);
    else if (r.interactive) {
      f.spec.msaa = 1;
      f.spec.fxaa = true;
    }
    if (!renderer) {
      f.error = backendError.empty() ? "no renderer" : backendError;
      return f;
    }
    frame::Renderer* const drawer = rendererFor(full);
    if (!drawer->hasScene()) {
      f.error = "no scene to render";
      return f;
    }
    if (r.pickAt) {
      auto p = drawer->pick(f.spec, r.pickAt->x, r.pickAt->y);
      if (!p) {
        f.error = p.error().message;
        return f;
      }
      f.pick = *p;
    }
    auto frame = drawer->render(f.spec);
    if (!frame) {
      f.error = frame.error().message;
      return f;
    }
    // Copies: the renderer may draw its next frame into the buffers it keeps.
    f.image = frame->image.clone();
    f.colourMs = frame->colourMs;
    f.linesMs = frame->linesMs;
    f.compositeMs = frame->compositeMs;
    if (!frame->emphasis.empty()) f.emphasis = frame->emphasis.clone();
    f.bands = r.bands;
    cv::Mat gaze;
    if (r.predictedGaze && !r.bands && (full || !r.interactive)) {
      auto density = eval::predictedFixationDensity(f.image, importance::SaliencyModel::BooleanMap);
      if (density) {
        gaze = eval::drawDensity(f.image, *density);
        f.predictedGaze = true;
        f.predictedE = density->dot(f.emphasis);
        f.meanE = cv::mean(f.emphasis)[0];
      }
    }
    if (r.bands) f.display = tintByEmphasisBands(f.image, f.emphasis, f.spec.style.e0, f.spec.style.e1);
    else cv::cvtColor(f.predictedGaze ? gaze : f.image, f.display, cv::COLOR_BGR2BGRA);
  } catch (...) {
    f.error = describe(std::current_exception());
  }
  f.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

void RenderWorker::State::loop() {
  std::unique_lock lock(mutex, std::defer_lock);
  // The wake-up after a finished frame, called without the lock (it may ask the worker anything).
  // Idle (waitIdle) only once it has returned.
  auto notifyFinished = [&] {
    if (!onFinished) return;
    const std::function<void()> f = onFinished;
    notifying = true;
    lock.unlock();
    f();
    lock.lock();
    notifying = false;
    if (idleNow()) idle.notify_all();
  };
  // Before the backend: the threads it starts (a GL driver's) inherit this thread's priority.
  if (options.backgroundNice > 0) lowerThisThreadPriority(options.backgroundNice);
  if (make) {
    try {
      auto b = make();
      if (b) renderer = std::make_unique<frame::Renderer>(std::move(*b));
      else backendError = "no renderer: " + b.error().message;
    } catch (...) {
      backendError = "no renderer: " + describe(std::current_exception());
    }
  }
  lock.lock();
  for (;;) {
    wake.wait(lock, [&] { return stop || pending || pendingScene || refine; });
    if (stop) break;
    if (!pending && !pendingScene) {
      // Only a refinement waits: after a moment without a newer request (at once for waitIdle).
      if (!refineNow) wake.wait_for(lock, refineDelay, [&] { return stop || pending || pendingScene || refineNow; });
      if (stop) break;
      if (pending || pendingScene || !refine) continue;
      FrameRequest q = std::move(*refine);
      refine.reset();
      working = true;
      lock.unlock();
      FinishedFrame f = run(q, true);
      lock.lock();
      ++stats.refined;
      finished = std::move(f);
      working = false;
      if (idleNow()) idle.notify_all();
      notifyFinished();
      continue;
    }
    working = true;
    refine.reset();  // a newer request, or a new scene: the last frame's refinement is stale
    if (pendingScene) {
      NewScene ns = std::move(*pendingScene);
      pendingScene.reset();
      lock.unlock();
      try {
        scene = ns.scene;
        sceneOptions = ns.options;
        refinerScene = false;
        if (ns.scene && renderer) renderer->setScene(*ns.scene, std::move(ns.options));
        resolver = ns.scene ? std::make_unique<ViewResolver>(ns.scene) : nullptr;
      } catch (...) {
        std::lock_guard g(mutex);
        sceneError = describe(std::current_exception());
      }
      lock.lock();
      // A request submitted with the scene is taken next, so the scene applies before it.
      if (!pending) {
        working = false;
        if (idleNow()) idle.notify_all();
        continue;
      }
    }
    if (!pending) {
      working = false;
      if (idleNow()) idle.notify_all();
      continue;
    }
    FrameRequest r = std::move(*pending);
    pending.reset();
    lock.unlock();
    FinishedFrame f = run(r, false);
    lock.lock();
    if (f.error.empty() && !sceneError.empty()) f.error = sceneError;
    ++stats.rendered;
    stats.lastMs = f.milliseconds;
    if (r.interactive && f.error.empty() && !pending && !pendingScene) {
      // Its refinement: the spec as drawn (resolved), without the pick.
      FrameRequest q;
      q.id = f.id;
      q.spec = f.spec;
      q.bands = r.bands;
      q.predictedGaze = r.predictedGaze;
      refine = std::move(q);
    }
    finished = std::move(f);
    working = false;
    if (idleNow()) idle.notify_all();
    notifyFinished();
  }
  lock.unlock();
  refiner.reset();
  renderer.reset();  // on the thread that drew with it
  lock.lock();
  working = false;
  idle.notify_all();
}

RenderWorker::RenderWorker(std::unique_ptr<frame::Backend> backend) : state_(std::make_unique<State>()) {
  state_->renderer = std::make_unique<frame::Renderer>(std::move(backend));
  state_->thread = std::thread([s = state_.get()] { s->loop(); });
}

RenderWorker::RenderWorker(BackendFactory make) : RenderWorker(std::move(make), Options{}) {}

RenderWorker::RenderWorker(BackendFactory make, Options options) : state_(std::make_unique<State>()) {
  state_->make = std::move(make);
  state_->options = options;
  if (options.backgroundNice > 0) state_->backgroundTbb = std::make_unique<BackgroundTbbThreads>(options.backgroundNice);
  state_->thread = std::thread([s = state_.get()] { s->loop(); });
}

void RenderWorker::setOnFinished(std::function<void()> f) {
  std::lock_guard g(state_->mutex);
  state_->onFinished = std::move(f);
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard g(state_->mutex);
    state_->stop = true;
    if (state_->pending) ++state_->stats.dropped;
    state_->pending.reset();
    state_->refine.reset();
  }
  state_->wake.notify_all();
  if (state_->thread.joinable()) state_->thread.join();
}

void RenderWorker::setScene(std::shared_ptr<const scene::Scene> s, frame::SceneOptions o) {
  {
    std::lock_guard g(state_->mutex);
    state_->pendingScene = State::NewScene{std::move(s), std::move(o)};
    state_->sceneError.clear();
  }
  state_->wake.notify_all();
}

void RenderWorker::submit(FrameRequest r) {
  {
    std::lock_guard g(state_->mutex);
    if (state_->pending) ++state_->stats.dropped;
    state_->pending = std::move(r);
  }
  state_->wake.notify_all();
}

std::optional<FinishedFrame> RenderWorker::takeFinished() {
  std::lock_guard g(state_->mutex);
  std::optional<FinishedFrame> f = std::move(state_->finished);
  state_->finished.reset();
  return f;
}

void RenderWorker::waitIdle() {
  std::unique_lock lock(state_->mutex);
  state_->refineNow = true;
  state_->wake.notify_all();
  state_->idle.wait(lock, [&] { return state_->stop || state_->idleNow(); });
  state_->refineNow = false;
}

void RenderWorker::setRefineDelay(std::chrono::milliseconds d) {
  {
    std::lock_guard g(state_->mutex);
    state_->refineDelay = std::max(d, std::chrono::milliseconds(0));
  }
  state_->wake.notify_all();
}

bool RenderWorker::busy() const {
  std::lock_guard g(state_->mutex);
  return !state_->idleNow();
}

WorkerStats RenderWorker::stats() const {
  std::lock_guard g(state_->mutex);
  return state_->stats;
}

// --- BackgroundJob ---------------------------------------------------------------------------

BackgroundJob::~BackgroundJob() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool BackgroundJob::start(Work work) {
  if (running_) return false;
  if (thread_.joinable()) thread_.join();
  {
    std::lock_guard g(mutex_);
    progress_ = {};
    result_.reset();
  }
  cancel_ = false;
  running_ = true;
  thread_ = std::thread([this, work = std::move(work)] {
    if (nice_ > 0) lowerThisThreadPriority(nice_);
    auto report = [this](Progress p) {
      std::lock_guard g(mutex_);
      progress_ = std::move(p);
    };
    auto cancelled = [this] { return cancel_.load(); };
    Status st = okStatus();
    try {
      st = work(report, cancelled);
    } catch (const std::exception& e) {
      st = Error{std::string("failed: ") + e.what()};
    } catch (...) {
      st = Error{"failed: unknown error"};
    }
    if (cancel_) st = Error{"cancelled"};
    {
      std::lock_guard g(mutex_);
      result_ = std::move(st);
    }
    running_ = false;
  });
  return true;
}

void BackgroundJob::cancel() { cancel_ = true; }

bool BackgroundJob::running() const { return running_; }

BackgroundJob::Progress BackgroundJob::progress() const {
  std::lock_guard g(mutex_);
  return progress_;
}

std::optional<Status> BackgroundJob::result() const {
  std::lock_guard g(mutex_);
  return result_;
}

}  // namespace sf::studio
