// A model loaded off the UI thread (sf/studio/model_loader.h).
#include "sf/studio/model_loader.h"

#include <exception>

namespace sf::studio {

ModelLoader::~ModelLoader() {
  for (auto& j : jobs_)
    if (j.thread.joinable()) j.thread.join();
}

void ModelLoader::start(const std::string& path, const scene::LoadOptions& options) {
  // The threads of loads that have finished are joined here (at once: they have returned).
  std::erase_if(jobs_, [](Job& j) {
    if (!j.finished->load()) return false;
    j.thread.join();
    return true;
  });
  std::uint64_t id = 0;
  {
    std::lock_guard g(shared_->mutex);
    id = ++shared_->newest;
    shared_->loadingPath = path;
    shared_->done.reset();
  }
  auto finished = std::make_shared<std::atomic<bool>>(false);
  std::thread t([s = shared_, finished, id, path, options] {
    Result<Loaded> r = Error{path + ": not loaded"};
    try {
      auto model = scene::loadModel(path, options);
      if (model) {
        Loaded l{path, std::make_shared<const scene::Scene>(std::move(*model)), std::nullopt};
        std::optional<std::pair<scene::FramingOptions, float>> want;
        {
          std::lock_guard g(s->mutex);
          want = s->framing;
        }
        if (want && want->second > 0.f) l.framing = ViewResolver::frame(*l.scene, want->first, want->second);
        r = std::move(l);
      } else {
        r = model.error();
      }
    } catch (const std::exception& e) {
      r = Error::at(path, std::string("cannot load: ") + e.what());
    } catch (...) {
      r = Error::at(path, "cannot load");
    }
    {
      std::lock_guard g(s->mutex);
      if (id == s->newest) {  // else superseded: dropped
        s->done = std::move(r);
        s->loadingPath.clear();
      }
    }
    *finished = true;
  });
  jobs_.push_back({std::move(t), std::move(finished)});
}

void ModelLoader::frameFor(const scene::FramingOptions& options, float aspect) {
  std::lock_guard g(shared_->mutex);
  shared_->framing = std::pair(options, aspect);
}

std::string ModelLoader::loadingPath() const {
  std::lock_guard g(shared_->mutex);
  return shared_->loadingPath;
}

bool ModelLoader::pending() const {
  std::lock_guard g(shared_->mutex);
  return !shared_->loadingPath.empty() || shared_->done.has_value();
}

std::optional<Result<ModelLoader::Loaded>> ModelLoader::take() {
  std::optional<Result<Loaded>> r;
  {
    std::lock_guard g(shared_->mutex);
    r = std::move(shared_->done);
    shared_->done.reset();
  }
  return r;
}

}  // namespace sf::studio
