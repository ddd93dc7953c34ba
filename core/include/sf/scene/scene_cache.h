// A binary cache of processed scenes: importing a 250K-triangle OBJ through Assimp takes
// seconds, reading the processed arrays back takes milliseconds. The same record carries a
// scene from the isolated import's child process back to its parent.
//
// A record is: magic, format version, key, payload length, XXH3 checksum of the payload, payload.
// Reading checks the checksum and then every array and range (indices against the vertex count,
// component ranges against the index array, per-vertex arrays against the vertex count, textures
// against their size), so a damaged or tampered record never reaches the renderer.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "sf/base/result.h"
#include "sf/scene/scene.h"

namespace sf::scene {

// The whole record for `s` under `key`.
std::string serializeScene(const Scene& s, std::uint64_t key);
// The scene a record holds, or an error saying what is wrong with it (no file name: the caller
// adds where the record came from). `pendingTextures` also accepts textures not yet decoded
// (width == height == 0, as the isolated import's child sends them).
Result<Scene> deserializeScene(std::string_view record, std::uint64_t key, bool pendingTextures = false);

Status writeSceneCache(const std::filesystem::path& file, const Scene& s, std::uint64_t key);
// nullopt when the file is missing, stale (key differs), damaged or inconsistent: the caller
// re-imports. A file that is present but not a valid record for `key` is removed.
std::optional<Scene> readSceneCache(const std::filesystem::path& file, std::uint64_t key);

}  // namespace sf::scene
