// A binary cache of FeatureLines: magic, format version, key, payload length, XXH3 checksum of
// the payload, then each array as a count and its raw bytes (little-endian, as this machine
// writes them). Written atomically; on reading, the checksum and every offset and index are
// checked, so a damaged or tampered entry is refused (and rebuilt) instead of reaching the
// renderer.
#include "sf/lines/line_cache.h"

#include <cstdio>
#include <cstring>
#include <string>

#include <xxhash.h>

#include "sf/base/atomic_file.h"
#include "sf/base/binary_io.h"

namespace sf::lines {

namespace {
constexpr char kMagic[8] = {'S', 'F', 'L', 'I', 'N', 'E', 'S', '\0'};
constexpr std::uint32_t kVersion = 3;
constexpr std::size_t kHeaderBytes = sizeof kMagic + 4 + 8 + 8 + 8;

struct Hasher {
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  void word(std::uint64_t w) {
    h ^= w + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
  }
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, c + i, 8);
      word(w);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, c + i, n - i);
    word(tail ^ (std::uint64_t{n} << 56));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    word(v.size());
    if (!v.empty()) bytes(v.data(), v.size() * sizeof(T));
  }
  void str(const std::string& s) { bytes(s.data(), s.size()); }
};

}  // namespace

std::uint64_t lineCacheKey(const scene::Scene& s, const FeatureLineOptions& o) {
  Hasher h;
  h.word(kVersion);
  h.vec(s.mesh.positions);
  h.vec(s.mesh.indices);
  h.vec(s.lines.points);
  h.vec(s.lines.segments);
  h.vec(s.lines.componentOfSegment);
  h.word(s.components.size());
  for (const auto& c : s.components) {
    h.str(c.materialName);
    h.word((std::uint64_t{c.firstIndex} << 32) | c.indexCount);
  }
  const float f[] = {o.creaseAngleDeg, o.weldTolerance, o.chain.maxTurnDeg};
  h.bytes(f, sizeof f);
  h.word((o.boundaries ? 1u : 0u) | (o.componentBorders ? 2u : 0u) | (o.materialBorders ? 4u : 0u) |
         (o.authoredLines ? 8u : 0u) | (o.chain.chainThroughJunctions ? 16u : 0u) | (o.dropMeshDefects ? 32u : 0u));
  return h.h;
}

std::filesystem::path lineCachePath(const std::filesystem::path& dir, std::uint64_t key) {
  char name[40];
  std::snprintf(name, sizeof name, "lines-%016llx.sflc", static_cast<unsigned long long>(key));
  return dir / name;
}

Status saveLineCache(const std::filesystem::path& file, const FeatureLines& l, std::uint64_t key) {
  BinaryWriter p;
  p.vec(l.paths.points);
  p.vec(l.paths.pointStart);
  p.vec(l.paths.kinds);
  p.vec(l.paths.component);
  p.vec(l.paths.length3d);
  p.vec(l.paths.closed);
  p.vec(l.silhouette.vertices);
  p.vec(l.silhouette.facePlanes);
  p.vec(l.silhouette.edges);
  p.pod(l.stats);
  const std::string& payload = p.bytes();
  BinaryWriter w;
  w.raw(kMagic, sizeof kMagic);
  w.pod(kVersion);
  w.pod(key);
  w.pod<std::uint64_t>(payload.size());
  w.pod<std::uint64_t>(XXH3_64bits(payload.data(), payload.size()));
  w.raw(payload.data(), payload.size());
  return writeFileAtomic(file, w.bytes());
}

Result<FeatureLines> loadLineCache(const std::filesystem::path& file, std::uint64_t key) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return Error::at(file.string(), "no line cache here");
  auto buf = readFileText(file);
  if (!buf.ok()) return Error::at(file.string(), "cannot read line cache");
  BinaryReader r(*buf);
  char magic[sizeof kMagic] = {};
  std::uint32_t version = 0;
  std::uint64_t k = 0;
  for (char& c : magic) r.pod(c);
  r.pod(version);
  r.pod(k);
  if (!r.ok() || std::memcmp(magic, kMagic, sizeof kMagic) != 0) return Error::at(file.string(), "not a line cache");
  if (version != kVersion) return Error::at(file.string(), "line cache of format " + std::to_string(version) + ", expected " + std::to_string(kVersion));
  if (k != key) return Error::at(file.string(), "line cache of another model or other options");
  std::uint64_t length = 0, sum = 0;
  r.pod(length);
  r.pod(sum);
  if (!r.ok() || length != buf->size() - kHeaderBytes) return Error::at(file.string(), "truncated or extended line cache");
  const std::string_view payload = std::string_view(*buf).substr(kHeaderBytes);
  if (XXH3_64bits(payload.data(), payload.size()) != sum) return Error::at(file.string(), "line cache checksum mismatch (damaged)");
  r = BinaryReader(payload);
  FeatureLines l;
  r.vec(l.paths.points);
  r.vec(l.paths.pointStart);
  r.vec(l.paths.kinds);
  r.vec(l.paths.component);
  r.vec(l.paths.length3d);
  r.vec(l.paths.closed);
  r.vec(l.silhouette.vertices);
  r.vec(l.silhouette.facePlanes);
  r.vec(l.silhouette.edges);
  r.pod(l.stats);
  const std::size_t n = l.paths.kinds.size();
  const bool consistent = r.ok() && r.atEnd() && l.paths.pointStart.size() == n + 1 &&
                          l.paths.component.size() == n && l.paths.length3d.size() == n &&
                          l.paths.closed.size() == n && l.paths.pointStart.back() == l.paths.points.size();
  if (!consistent || l.paths.pointStart.front() != 0) return Error::at(file.string(), "truncated or inconsistent line cache");
  for (std::size_t i = 0; i < n; ++i)
    if (l.paths.pointStart[i] > l.paths.pointStart[i + 1] || l.paths.closed[i] > 1)
      return Error::at(file.string(), "inconsistent line cache (path offsets out of order)");
  for (const auto& e : l.silhouette.edges)
    if (e.v0 >= l.silhouette.vertices.size() || e.v1 >= l.silhouette.vertices.size() ||
        e.f0 >= l.silhouette.facePlanes.size() || e.f1 >= l.silhouette.facePlanes.size() ||
        (e.staticPath != kNoPath && e.staticPath >= n))
      return Error::at(file.string(), "inconsistent line cache (edge out of range)");
  return l;
}

FeatureLines extractFeatureLinesCached(const scene::Scene& scene, const FeatureLineOptions& opt,
                                       const std::filesystem::path& cacheDir, bool* fromCache) {
  if (fromCache) *fromCache = false;
  if (cacheDir.empty()) return extractFeatureLines(scene, opt);
  const std::uint64_t key = lineCacheKey(scene, opt);
  const auto file = lineCachePath(cacheDir, key);
  auto cached = loadLineCache(file, key);
  if (cached.ok()) {
    // Component ids must name the scene's components (the key is a hash, not a proof).
    const std::size_t nc = scene.components.size();
    bool inRange = true;
    for (auto c : cached->paths.component) inRange = inRange && (c == kNoComponent || c < nc);
    for (const auto& e : cached->silhouette.edges) inRange = inRange && (e.component == kNoComponent || e.component < nc);
    if (!inRange) cached = Error::at(file.string(), "line cache names components the scene lacks");
  }
  if (!cached.ok()) {
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) std::filesystem::remove(file, ec);  // rebuilt below
  } else {
    if (fromCache) *fromCache = true;
    return std::move(cached).value();
  }
  FeatureLines l = extractFeatureLines(scene, opt);
  (void)saveLineCache(file, l, key);
  return l;
}

}  // namespace sf::lines
