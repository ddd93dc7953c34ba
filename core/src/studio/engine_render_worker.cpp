// The studio's render worker and background jobs (issue 14; beyond the paper: the paper's
// interactive rates, §4, kept by never rendering on the UI thread). One thread owns the live
// renderer; the UI submits the newest request, a request not yet started when a newer one comes
// is dropped, and every failure comes back as text.
#include "sf/studio/render_worker.h"

#include <chrono>
#include <exception>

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
  bool working = false, stop = false;
  std::string sceneError;  // a scene that failed to load (reported by the next frame)
  WorkerStats stats;
  std::thread thread;

  void loop();
  FinishedFrame run(const FrameRequest& r);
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

FinishedFrame RenderWorker::State::run(const FrameRequest& r) {
  FinishedFrame f;
  f.id = r.id;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (!renderer) {
      f.error = backendError.empty() ? "no renderer" : backendError;
      return f;
    }
    if (!renderer->hasScene()) {
      f.error = "no scene to render";
      return f;
    }
    if (r.pickAt) {
      auto p = renderer->pick(r.spec, r.pickAt->x, r.pickAt->y);
      if (!p) {
        f.error = p.error().message;
        return f;
      }
      f.pick = *p;
    }
    auto frame = renderer->render(r.spec);
    if (!frame) {
      f.error = frame.error().message;
      return f;
    }
    // Copies: the renderer may draw its next frame into the buffers it keeps.
    f.image = frame->image.clone();
    if (!frame->emphasis.empty()) f.emphasis = frame->emphasis.clone();
  } catch (...) {
    f.error = describe(std::current_exception());
  }
  f.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

void RenderWorker::State::loop() {
  if (make) {
    try {
      auto b = make();
      if (b) renderer = std::make_unique<frame::Renderer>(std::move(*b));
      else backendError = "no renderer: " + b.error().message;
    } catch (...) {
      backendError = "no renderer: " + describe(std::current_exception());
    }
  }
  std::unique_lock lock(mutex);
  for (;;) {
    wake.wait(lock, [&] { return stop || pending || pendingScene; });
    if (stop) break;
    working = true;
    if (pendingScene) {
      NewScene ns = std::move(*pendingScene);
      pendingScene.reset();
      lock.unlock();
      try {
        if (ns.scene && renderer) renderer->setScene(*ns.scene, std::move(ns.options));
      } catch (...) {
        std::lock_guard g(mutex);
        sceneError = describe(std::current_exception());
      }
      lock.lock();
      // A request submitted with the scene is taken next, so the scene applies before it.
      if (!pending) {
        working = false;
        idle.notify_all();
        continue;
      }
    }
    if (!pending) {
      working = false;
      idle.notify_all();
      continue;
    }
    FrameRequest r = std::move(*pending);
    pending.reset();
    lock.unlock();
    FinishedFrame f = run(r);
    lock.lock();
    if (f.error.empty() && !sceneError.empty()) f.error = sceneError;
    ++stats.rendered;
    stats.lastMs = f.milliseconds;
    finished = std::move(f);
    working = false;
    if (!pending && !pendingScene) idle.notify_all();
  }
  lock.unlock();
  renderer.reset();  // on the thread that drew with it
  lock.lock();
  working = false;
  idle.notify_all();
}

RenderWorker::RenderWorker(std::unique_ptr<frame::Backend> backend) : state_(std::make_unique<State>()) {
  state_->renderer = std::make_unique<frame::Renderer>(std::move(backend));
  state_->thread = std::thread([s = state_.get()] { s->loop(); });
}

RenderWorker::RenderWorker(BackendFactory make) : state_(std::make_unique<State>()) {
  state_->make = std::move(make);
  state_->thread = std::thread([s = state_.get()] { s->loop(); });
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard g(state_->mutex);
    state_->stop = true;
    if (state_->pending) ++state_->stats.dropped;
    state_->pending.reset();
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
  state_->idle.wait(lock, [&] {
    return state_->stop || (!state_->working && !state_->pending && !state_->pendingScene);
  });
}

bool RenderWorker::busy() const {
  std::lock_guard g(state_->mutex);
  return state_->working || state_->pending || state_->pendingScene;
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
