// A binary cache of the once-per-model feature lines (static paths and the silhouette mesh), so
// that a model's second load skips extraction. Keyed by a hash of the mesh, the authored lines,
// the component materials and the options.
#pragma once

#include <cstdint>
#include <filesystem>

#include "sf/base/result.h"
#include "sf/lines/feature_edges.h"

namespace sf::lines {

std::uint64_t lineCacheKey(const scene::Scene& scene, const FeatureLineOptions& opt);

// The file a cache folder holds for this key: <dir>/lines-<16 hex digits>.sflc
std::filesystem::path lineCachePath(const std::filesystem::path& dir, std::uint64_t key);

Status saveLineCache(const std::filesystem::path& file, const FeatureLines& lines,
                     std::uint64_t key);
// Fails (with the reason) when the file is absent, truncated, of another format version or
// another key.
Result<FeatureLines> loadLineCache(const std::filesystem::path& file, std::uint64_t key);

// Loads from cacheDir when a valid entry exists; otherwise extracts and (when cacheDir is not
// empty) saves. A failed save is not an error: the lines are returned all the same.
FeatureLines extractFeatureLinesCached(const scene::Scene& scene, const FeatureLineOptions& opt,
                                       const std::filesystem::path& cacheDir,
                                       bool* fromCache = nullptr);

}  // namespace sf::lines
