// A binary cache of processed scenes: importing a 250K-triangle OBJ through Assimp takes
// seconds, reading the processed arrays back takes milliseconds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "sf/base/result.h"
#include "sf/scene/scene.h"

namespace sf::scene {

Status writeSceneCache(const std::filesystem::path& file, const Scene& s, std::uint64_t key);
// nullopt when the file is missing, stale (key differs) or unreadable: the caller re-imports.
std::optional<Scene> readSceneCache(const std::filesystem::path& file, std::uint64_t key);

}  // namespace sf::scene
