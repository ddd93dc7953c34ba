// Assimp in a child process: the backstop for importer bugs no pre-check foresees. The child
// (fork, no exec) runs under RLIMIT_AS = its current address space plus sf::memoryLimitBytes()
// plus headroom, imports and converts (single-threaded: no TBB, no OpenCV), and sends the Scene
// back through a pipe as a scene record (scene_cache.h). The parent waits with a time limit and
// turns a signal, a timeout or an allocation failure into one Error:
//   "model.ply: the importer crashed (signal 11) reading this file"
//   "model.ply: the importer did not finish within 300 s"
//   "model.ply: the importer ran out of memory (limit 6.0 GB) reading this file"
#pragma once

#include <filesystem>
#include <functional>

#include "sf/base/result.h"
#include "sf/scene/load_model.h"
#include "sf/scene/scene.h"

namespace sf::scene {

// importWithAssimp in a child process; textures are left pending (the caller decodes them).
Result<Scene> importIsolated(const std::filesystem::path& path, const LoadOptions& opt);

// Tests only: run `hook` in the child before the import (raise a signal, sleep, allocate).
// An empty function removes it.
void setIsolatedImportHookForTesting(std::function<void()> hook);

}  // namespace sf::scene
