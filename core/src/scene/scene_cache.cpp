#include "sf/scene/scene_cache.h"

#include <vector>

#include "sf/base/atomic_file.h"
#include "sf/base/binary_io.h"

namespace sf::scene {
namespace {

constexpr std::uint32_t kMagic = 0x53465343;  // "SFSC"
constexpr std::uint32_t kVersion = 2;

}  // namespace

Status writeSceneCache(const std::filesystem::path& file, const Scene& s, std::uint64_t key) {
  BinaryWriter w;
  w.pod(kMagic);
  w.pod(kVersion);
  w.pod(key);
  w.str(s.sourcePath);
  w.vec(s.mesh.positions);
  w.vec(s.mesh.normals);
  w.vec(s.mesh.uvs);
  w.vec(s.mesh.componentOfVertex);
  w.vec(s.mesh.indices);
  w.vec(s.lines.points);
  w.vec(s.lines.segments);
  w.vec(s.lines.componentOfSegment);
  w.pod<std::uint64_t>(s.components.size());
  for (const auto& c : s.components) {
    w.str(c.name);
    w.str(c.meshName);
    w.str(c.materialName);
    w.pod(c.materialColour);
    w.pod(static_cast<std::uint8_t>(c.hasMaterialColour));
    w.pod(c.textureIndex);
    w.pod(c.firstIndex);
    w.pod(c.indexCount);
  }
  w.pod<std::uint64_t>(s.textures.size());
  for (const auto& t : s.textures) {
    w.str(t.name);
    w.pod(t.width);
    w.pod(t.height);
    w.vec(t.rgba);
  }
  w.pod(s.bounds);
  w.pod(static_cast<std::int32_t>(s.sourceUp));
  w.pod(s.unitScale);
  return writeFileAtomic(file, w.bytes());
}

std::optional<Scene> readSceneCache(const std::filesystem::path& file, std::uint64_t key) {
  auto data = readFileText(file);
  if (!data.ok()) return std::nullopt;
  BinaryReader r(*data);
  std::uint32_t magic = 0, version = 0;
  std::uint64_t k = 0;
  if (!r.pod(magic) || magic != kMagic || !r.pod(version) || version != kVersion || !r.pod(k) ||
      k != key)
    return std::nullopt;
  Scene s;
  bool ok = r.str(s.sourcePath) && r.vec(s.mesh.positions) && r.vec(s.mesh.normals) &&
            r.vec(s.mesh.uvs) && r.vec(s.mesh.componentOfVertex) && r.vec(s.mesh.indices) &&
            r.vec(s.lines.points) && r.vec(s.lines.segments) && r.vec(s.lines.componentOfSegment);
  std::uint64_t n = 0;
  ok = ok && r.pod(n) && n < (1u << 24);
  if (!ok) return std::nullopt;
  s.components.resize(n);
  for (auto& c : s.components) {
    std::uint8_t has = 0;
    ok = ok && r.str(c.name) && r.str(c.meshName) && r.str(c.materialName) &&
         r.pod(c.materialColour) && r.pod(has) && r.pod(c.textureIndex) && r.pod(c.firstIndex) &&
         r.pod(c.indexCount);
    c.hasMaterialColour = has != 0;
  }
  ok = ok && r.pod(n) && n < (1u << 16);
  if (!ok) return std::nullopt;
  s.textures.resize(n);
  for (auto& t : s.textures) ok = ok && r.str(t.name) && r.pod(t.width) && r.pod(t.height) && r.vec(t.rgba);
  std::int32_t up = 0;
  ok = ok && r.pod(s.bounds) && r.pod(up) && r.pod(s.unitScale);
  if (!ok) return std::nullopt;
  s.sourceUp = static_cast<UpAxis>(up);
  // Structural sanity: a corrupt cache must never reach the renderer.
  for (auto i : s.mesh.indices)
    if (i >= s.mesh.positions.size()) return std::nullopt;
  if (s.mesh.normals.size() != s.mesh.positions.size() ||
      s.mesh.componentOfVertex.size() != s.mesh.positions.size())
    return std::nullopt;
  return s;
}

}  // namespace sf::scene
