// A model loaded off the UI thread (issue 14: the UI never waits on long work). Loading the city
// uncached (247k triangles: the isolated import, the up-axis inference, the processed-scene
// cache) takes seconds; the studio starts the load here and keeps drawing, showing "loading ..."
// until the scene arrives (its feature lines are then the render worker's work). The newest load
// wins: a result for a path no longer wanted is dropped when it finishes.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "sf/base/result.h"
#include "sf/scene/load_model.h"
#include "sf/scene/scene.h"
#include "sf/studio/view.h"

namespace sf::studio {

class ModelLoader {
 public:
  struct Loaded {
    std::string path;
    std::shared_ptr<const scene::Scene> scene;
    std::optional<ViewResolver::Framing> framing;  // frameFor's, made after the load
  };
  ModelLoader() = default;
  ~ModelLoader();  // waits for the loads still running (an import cannot be stopped midway)
  ModelLoader(const ModelLoader&) = delete;
  ModelLoader& operator=(const ModelLoader&) = delete;

  // Starts loading `path` on a thread of its own; a load started earlier is superseded.
  void start(const std::string& path, const scene::LoadOptions& options = {});
  // The path of the newest load while it runs, else empty.
  std::string loadingPath() const;
  bool loading() const { return !loadingPath().empty(); }
  // A load runs, or has finished with its outcome not yet taken: what waits for a load must wait
  // for this, since loading() turns false on the load's thread, before the UI has taken the
  // outcome (a script's "open" step saw a failed load as done, missed its error and hung).
  bool pending() const;
  // The newest load's outcome, once, when it has finished (an error names the file). Never blocks.
  std::optional<Result<Loaded>> take();
  // The automatic framing a load should come with (the viewport's options and aspect ratio, as
  // they stand when the model has loaded): made on the load's thread. May be called at any time;
  // the newest call counts.
  void frameFor(const scene::FramingOptions& options, float aspect);

 private:
  struct Shared {
    std::mutex mutex;
    std::uint64_t newest = 0;
    std::string loadingPath;
    std::optional<Result<Loaded>> done;
    std::optional<std::pair<scene::FramingOptions, float>> framing;  // frameFor's
  };
  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
  struct Job {
    std::thread thread;
    std::shared_ptr<std::atomic<bool>> finished;
  };
  std::vector<Job> jobs_;
};

}  // namespace sf::studio
