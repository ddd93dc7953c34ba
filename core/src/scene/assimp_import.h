// Internal: the Assimp import and its conversion to a Scene, without textures decoded (they are
// decoded by resolveTextures in the caller's process, so the isolated child runs no OpenCV and
// no thread pool). A texture still to decode has width == height == 0 and holds either the
// embedded file's bytes in rgba or nothing (then `name` is the file the material names).
#pragma once

#include <filesystem>

#include "sf/base/result.h"
#include "sf/scene/load_model.h"
#include "sf/scene/scene.h"

namespace sf::scene {

// Runs Assimp and converts; single-threaded, plain C++ (safe in a freshly forked child).
Result<Scene> importWithAssimp(const std::filesystem::path& path, const LoadOptions& opt);

// Decodes the textures importWithAssimp left pending: missing files are tolerated (the
// component goes untextured), files that escape the model's folder or are not regular files,
// or declare a size over the limit, are errors.
Status resolveTextures(Scene& s, const std::filesystem::path& modelPath);

}  // namespace sf::scene
