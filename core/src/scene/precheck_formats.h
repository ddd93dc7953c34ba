// Internal to the model pre-check (model_precheck.h): one check per format, and the helpers
// they share. Each takes the model's path (for messages) and its whole content.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "sf/base/result.h"

namespace sf::scene::precheck {

Status ply(const std::filesystem::path& path, std::string_view bytes);
Status off(const std::filesystem::path& path, std::string_view bytes);
Status stl(const std::filesystem::path& path, std::string_view bytes);
Status obj(const std::filesystem::path& path, std::string_view bytes);
Status gltf(const std::filesystem::path& path, std::string_view bytes, bool binary);
Status collada(const std::filesystem::path& path, std::string_view bytes);

// A .glb split into its JSON chunk and (when present) its BIN chunk.
struct GlbParts {
  std::string_view json;
  std::string_view bin;
  bool hasBin = false;
};
Result<GlbParts> splitGlb(const std::filesystem::path& path, std::string_view bytes);

// The 1-based line holding byte `offset`.
int lineAt(std::string_view bytes, std::size_t offset);
// "the file" -> "x.ply: ..." with the file name as the user gave it.
inline Error at(const std::filesystem::path& path, const std::string& what) { return Error::at(path.string(), what); }
inline Error at(const std::filesystem::path& path, int line, const std::string& what) {
  return Error::at(path.string(), line, what);
}
std::string plural(std::uint64_t n, const char* one, const char* many);

}  // namespace sf::scene::precheck
