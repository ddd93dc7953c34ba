// Where stylefocus finds its own assets (built-in styles, the default scene, textures).
#pragma once

#include <filesystem>

namespace sf {

// $STYLEFOCUS_ASSETS if set, else the source tree's assets/ (compiled in), else
// <executable>/../share/stylefocus/assets.
std::filesystem::path assetDir();

// $XDG_CACHE_HOME/stylefocus or ~/.cache/stylefocus ($STYLEFOCUS_CACHE overrides; "off" disables).
// Returns an empty path when caching is disabled.
std::filesystem::path cacheDir();

// The folder for a run's temporary files: $TMPDIR (std::filesystem::temp_directory_path) where it
// names a folder, else /tmp. Never throws.
std::filesystem::path temporaryFolder();

}  // namespace sf
