// The processed-scene record (see scene_cache.h): writing, checksumming, and reading back with
// every array and range validated.
#include "sf/scene/scene_cache.h"

#include <cmath>
#include <system_error>
#include <vector>

#include <xxhash.h>

#include "sf/base/atomic_file.h"
#include "sf/base/binary_io.h"

namespace sf::scene {
namespace {

constexpr std::uint32_t kMagic = 0x53465343;  // "SFSC"
constexpr std::uint32_t kVersion = 4;
// magic, version, key, payload length, checksum
constexpr std::size_t kHeaderBytes = 4 + 4 + 8 + 8 + 8;
// The fewest bytes a component / texture takes in the payload (three empty strings + fields).
constexpr std::size_t kMinComponentBytes = 3 * 8 + sizeof(glm::vec3) + 1 + 4 + 4 + 4;
constexpr std::size_t kMinTextureBytes = 8 + 4 + 4 + 8;

// The record's payload, for a BinaryWriter or a ByteCounter.
template <class W>
void writePayload(W& w, const Scene& s) {
  w.str(s.sourcePath);
  w.vec(s.mesh.positions);
  w.vec(s.mesh.normals);
  w.vec(s.mesh.uvs);
  w.vec(s.mesh.componentOfVertex);
  w.vec(s.mesh.indices);
  w.vec(s.lines.points);
  w.vec(s.lines.segments);
  w.vec(s.lines.componentOfSegment);
  w.pod(static_cast<std::uint64_t>(s.components.size()));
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
  w.pod(static_cast<std::uint64_t>(s.textures.size()));
  for (const auto& t : s.textures) {
    w.str(t.name);
    w.pod(t.width);
    w.pod(t.height);
    w.vec(t.rgba);
  }
  w.pod(s.bounds);
  w.pod(static_cast<std::int32_t>(s.sourceUp));
  w.pod(static_cast<std::uint8_t>(s.upSource));
  w.str(s.upReason);
  w.pod(s.unitScale);
  w.pod(static_cast<std::uint8_t>(s.unitsSource));
  w.str(s.unitsReason);
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every range and cross-reference the renderer, the line extraction and the palette code rely on.
Status validate(const Scene& s, bool pendingTextures) {
  const std::size_t nv = s.mesh.positions.size();
  const std::size_t nc = s.components.size();
  if (s.mesh.normals.size() != nv || s.mesh.componentOfVertex.size() != nv)
    return Error{"per-vertex arrays disagree with the vertex count"};
  if (!s.mesh.uvs.empty() && s.mesh.uvs.size() != nv) return Error{"texture coordinates disagree with the vertex count"};
  if (s.mesh.indices.size() % 3 != 0) return Error{"the index count is not a multiple of 3"};
  for (auto i : s.mesh.indices)
    if (i >= nv) return Error{"an index names a vertex past the vertex count"};
  for (auto c : s.mesh.componentOfVertex)
    if (c >= nc) return Error{"a vertex names a component that does not exist"};
  for (const auto& c : s.components) {
    if (std::uint64_t{c.firstIndex} + c.indexCount > s.mesh.indices.size() || c.indexCount % 3 != 0)
      return Error{"a component's index range lies outside the index array"};
    if (c.textureIndex < -1 || c.textureIndex >= static_cast<std::int64_t>(s.textures.size()))
      return Error{"a component names a texture that does not exist"};
  }
  if (s.lines.segments.size() % 2 != 0 || s.lines.componentOfSegment.size() != s.lines.segments.size() / 2)
    return Error{"line segment arrays disagree"};
  for (auto i : s.lines.segments)
    if (i >= s.lines.points.size()) return Error{"a line segment names a point that does not exist"};
  for (auto c : s.lines.componentOfSegment)
    if (c >= nc) return Error{"a line segment names a component that does not exist"};
  for (const auto& t : s.textures)
    if (pendingTextures && t.width == 0 && t.height == 0) continue;
    else if (t.width <= 0 || t.height <= 0 || t.width > 65536 || t.height > 65536 ||
        std::uint64_t(t.width) * std::uint64_t(t.height) * 4 != t.rgba.size())
      return Error{"a texture's size disagrees with its pixels"};
  for (const auto& p : s.mesh.positions)
    if (!finite(p)) return Error{"a vertex position is not finite"};
  if (static_cast<int>(s.sourceUp) < 0 || static_cast<int>(s.sourceUp) > static_cast<int>(UpAxis::NegX))
    return Error{"bad up axis"};
  if (static_cast<int>(s.upSource) > static_cast<int>(UpSource::Inferred)) return Error{"bad up-axis source"};
  if (static_cast<int>(s.unitsSource) > static_cast<int>(UnitsSource::Unknown)) return Error{"bad units source"};
  if (!std::isfinite(s.unitScale) || s.unitScale <= 0) return Error{"bad unit scale"};
  return okStatus();
}

}  // namespace

std::string serializeScene(const Scene& s, std::uint64_t key) {
  ByteCounter count;
  writePayload(count, s);
  BinaryWriter w;
  w.reserve(kHeaderBytes + count.size());
  w.pod(kMagic);
  w.pod(kVersion);
  w.pod(key);
  w.pod<std::uint64_t>(count.size());
  w.pod<std::uint64_t>(0);  // the checksum, patched in below
  writePayload(w, s);
  const std::string_view payload = std::string_view(w.bytes()).substr(kHeaderBytes);
  w.patch(kHeaderBytes - sizeof(std::uint64_t), static_cast<std::uint64_t>(XXH3_64bits(payload.data(), payload.size())));
  return w.take();
}

Result<Scene> deserializeScene(std::string_view record, std::uint64_t key, bool pendingTextures) {
  BinaryReader h(record);
  std::uint32_t magic = 0, version = 0;
  std::uint64_t k = 0, length = 0, sum = 0;
  if (!h.pod(magic) || magic != kMagic) return Error{"not a scene record"};
  if (!h.pod(version) || version != kVersion) return Error{"a scene record of another format version"};
  if (!h.pod(k) || k != key) return Error{"a scene record of another model or other options"};
  if (!h.pod(length) || !h.pod(sum) || length != record.size() - kHeaderBytes)
    return Error{"the record's length disagrees with its size (truncated or extended)"};
  const std::string_view payload = record.substr(kHeaderBytes);
  if (XXH3_64bits(payload.data(), payload.size()) != sum) return Error{"checksum mismatch (damaged)"};

  BinaryReader r(payload);
  Scene s;
  bool ok = r.str(s.sourcePath) && r.vec(s.mesh.positions) && r.vec(s.mesh.normals) &&
            r.vec(s.mesh.uvs) && r.vec(s.mesh.componentOfVertex) && r.vec(s.mesh.indices) &&
            r.vec(s.lines.points) && r.vec(s.lines.segments) && r.vec(s.lines.componentOfSegment);
  std::uint64_t n = 0;
  ok = ok && r.pod(n) && n <= r.remaining() / kMinComponentBytes;
  if (!ok) return Error{"truncated or inconsistent arrays"};
  s.components.resize(n);
  for (auto& c : s.components) {
    std::uint8_t has = 0;
    ok = ok && r.str(c.name) && r.str(c.meshName) && r.str(c.materialName) &&
         r.pod(c.materialColour) && r.pod(has) && r.pod(c.textureIndex) && r.pod(c.firstIndex) &&
         r.pod(c.indexCount);
    c.hasMaterialColour = has != 0;
  }
  ok = ok && r.pod(n) && n <= r.remaining() / kMinTextureBytes;
  if (!ok) return Error{"truncated component list"};
  s.textures.resize(n);
  for (auto& t : s.textures) ok = ok && r.str(t.name) && r.pod(t.width) && r.pod(t.height) && r.vec(t.rgba);
  std::int32_t up = 0;
  std::uint8_t upSource = 0, unitsSource = 0;
  ok = ok && r.pod(s.bounds) && r.pod(up) && r.pod(upSource) && r.str(s.upReason) && r.pod(s.unitScale) &&
       r.pod(unitsSource) && r.str(s.unitsReason) && r.atEnd();
  if (!ok) return Error{"truncated or extended record"};
  s.sourceUp = static_cast<UpAxis>(up);
  s.upSource = static_cast<UpSource>(upSource);
  s.unitsSource = static_cast<UnitsSource>(unitsSource);
  if (Status st = validate(s, pendingTextures); !st.ok()) return st.error();
  return s;
}

Status writeSceneCache(const std::filesystem::path& file, const Scene& s, std::uint64_t key) {
  return writeFileAtomic(file, serializeScene(s, key));
}

std::optional<Scene> readSceneCache(const std::filesystem::path& file, std::uint64_t key) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  auto data = readFileText(file);
  if (!data.ok()) return std::nullopt;
  auto s = deserializeScene(*data, key);
  if (!s.ok()) {
    std::filesystem::remove(file, ec);  // rebuilt by the caller's import
    return std::nullopt;
  }
  return std::move(s).value();
}

}  // namespace sf::scene
