// The studio renders on a worker, never on the UI thread (issue 14): the UI submits the newest
// request and shows the newest finished frame; a request not yet started when a newer one
// arrives is dropped (stale). The worker owns the live renderer (sf/frame/renderer.h) — made once
// with the backend chosen once (sf/backends/open_backend.h) — so every frame is the one the
// command line would render, and its caches make a focus drag cheap.
//   Interactive requests (a drag) are drawn at one sample with FXAA; once the worker has had
// nothing newer for a moment, it draws the last of them again at full quality (the command
// line's still default), so the picture that stays is the still's. A request may also carry the
// document instead of a resolved spec: the worker resolves it (view.h's ViewResolver, on the
// worker), so that the UI thread never frames the model.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <opencv2/core.hpp>

#include "sf/base/result.h"
#include "sf/frame/renderer.h"
#include "sf/studio/document.h"

namespace sf::studio {

// The samples of full quality: `stylefocus render`'s default for stills (--msaa 4).
constexpr int kStillMsaa = 4;

// The document at a time, for the worker to resolve (ViewResolver::frameSpecAt) at the request's
// spec.width × spec.height; the spec's camera, focus, style and size are replaced by the
// resolved ones, its other fields (msaa, lines, readEmphasis, ...) kept.
struct ViewOfDocument {
  Document document;
  double time = 0;
};

struct FrameRequest {
  std::uint64_t id = 0;           // the UI's counter; the result carries it back
  frame::FrameSpec spec;
  // Set: the request also picks the model point under this pixel (a click), before rendering.
  std::optional<glm::ivec2> pickAt;
  // Drawn at msaa 1 + FXAA (a drag); the worker refines the newest such frame once idle.
  bool interactive = false;
  // Set: the worker resolves the spec from the document (see ViewOfDocument).
  std::optional<ViewOfDocument> view;
  // The display tinted by the emphasis bands of Figure 2 (sf/studio/bands.h; the spec's E is
  // read for it), while d0 or d1 is dragged.
  bool bands = false;
  // The display overlaid with a proxy viewer's predicted fixation density (sf/eval/proxy_viewer.h,
  // BMS; a prediction, not gaze: Cole et al. 2006 §5.1's "no feedback"), on frames drawn at full
  // quality only, so that a drag stays as fast; the bands take precedence.
  bool predictedGaze = false;
};

struct FinishedFrame {
  std::uint64_t id = 0;
  cv::Mat image;                  // CV_8UC3 BGR, spec.width × spec.height
  cv::Mat emphasis;               // CV_32F when the spec asked for it (or the request's bands)
  // What a viewport shows, made on the worker so the UI thread only uploads it: the image as
  // BGRA (CV_8UC4), tinted by the emphasis bands where the request asked for them.
  cv::Mat display;
  bool bands = false;             // the display is tinted by the bands
  bool predictedGaze = false;     // the display shows the predicted fixation density
  double predictedE = 0, meanE = 0;  // then: E under the predicted density (E_s), and E's mean
  std::optional<frame::Pick> pick;  // for a request with pickAt, on the model
  double milliseconds = 0;        // render time on the worker (with resolving a document)
  // The renderer's parts of it (frame::Frame's colourMs, linesMs, compositeMs).
  double colourMs = 0, linesMs = 0, compositeMs = 0;
  std::string error;              // non-empty: the render failed (shown as a notification)
  // The full-quality frame of an interactive request (the same id, the same spec at
  // max(msaa, kStillMsaa)); false: the request as asked (interactive: msaa 1 + FXAA).
  bool refined = false;
  frame::FrameSpec spec;          // what was drawn (a document's resolved camera, focus, style)
};

struct WorkerStats {
  std::uint64_t rendered = 0, dropped = 0;  // requests drawn (refinements not counted) and dropped
  std::uint64_t refined = 0;                // full-quality frames drawn after interactive ones
  double lastMs = 0;
};

class RenderWorker {
 public:
  // `backend` is made by the caller (openBackend), once. The worker thread starts here.
  explicit RenderWorker(std::unique_ptr<frame::Backend> backend);
  // The backend made on the worker thread, by `make` (e.g. openBackend): a GL backend's context
  // is then current on the thread that draws with it. A failure is every frame's error.
  using BackendFactory = std::function<Result<std::unique_ptr<frame::Backend>>()>;
  explicit RenderWorker(BackendFactory make);
  // Below the UI (the studio, on a shared machine): the worker thread, and TBB's threads with it
  // (sf/base/thread_priority.h), run `nice` steps lower, so the UI thread is never kept waiting
  // by a render. Called before the worker thread starts its backend.
  struct Options {
    int backgroundNice = 0;
  };
  RenderWorker(BackendFactory make, Options options);
  ~RenderWorker();  // finishes the frame in progress, drops the rest, joins
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  // A new scene for the following requests (runs on the worker, before the next request).
  void setScene(std::shared_ptr<const scene::Scene> s, frame::SceneOptions o = {});
  // Never blocks: replaces a pending request (counted as dropped).
  void submit(FrameRequest r);
  // The newest finished frame since the last call, if any. Never blocks.
  std::optional<FinishedFrame> takeFinished();
  // Blocks until everything submitted so far is finished, the refinement of an interactive
  // frame included, which it starts at once (scripts' wait_idle; tests).
  void waitIdle();
  // How long the worker waits, idle, after an interactive frame before refining it (default
  // 250 ms: a drag's next request usually comes sooner, and a refinement cannot be stopped).
  void setRefineDelay(std::chrono::milliseconds d);
  // Called on the worker thread each time a frame is finished, without the worker's lock (e.g.
  // to wake a UI waiting on its events: glfwPostEmptyEvent). Set it before submitting.
  void setOnFinished(std::function<void()> f);
  bool busy() const;
  WorkerStats stats() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Background work that may take long (an export of a pull, a video, a 4K still): runs on its own
// thread, reports progress, can be cancelled; one job at a time per BackgroundJob. With
// `backgroundNice`, the job's thread runs that many steps below the caller's (as RenderWorker's:
// the composition of a photo, which calls TBB from that thread, would otherwise take a core from
// the UI at its own priority).
class BackgroundJob {
 public:
  struct Progress {
    int done = 0, total = 0;
    std::string what;  // "frame 12/120"
  };
  // `work` calls report() as it goes and returns early when cancelled() turns true.
  using Work = std::function<Status(const std::function<void(Progress)>& report,
                                    const std::function<bool()>& cancelled)>;
  explicit BackgroundJob(int backgroundNice = 0) : nice_(backgroundNice) {}
  ~BackgroundJob();  // cancels and joins
  // Refused (false) while a job runs.
  bool start(Work work);
  void cancel();
  bool running() const;
  Progress progress() const;
  // Once finished: its status (cancelled work returns an error "cancelled").
  std::optional<Status> result() const;

 private:
  std::thread thread_;
  mutable std::mutex mutex_;
  Progress progress_;
  std::optional<Status> result_;
  std::atomic<bool> cancel_{false}, running_{false};
  int nice_ = 0;
};

}  // namespace sf::studio
