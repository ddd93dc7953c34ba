#include "sf/base/paths.h"

#include <cstdlib>
#include <string>
#include <system_error>

namespace sf {
namespace fs = std::filesystem;

fs::path assetDir() {
  if (const char* env = std::getenv("STYLEFOCUS_ASSETS"); env && *env) return fs::path(env);
#ifdef SF_SOURCE_ASSET_DIR
  {
    fs::path p(SF_SOURCE_ASSET_DIR);
    std::error_code ec;
    if (fs::exists(p / "styles", ec)) return p;
  }
#endif
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) return exe.parent_path().parent_path() / "share" / "stylefocus" / "assets";
  return fs::path("assets");
}

fs::path cacheDir() {
  if (const char* env = std::getenv("STYLEFOCUS_CACHE"); env && *env) {
    if (std::string(env) == "off") return {};
    return fs::path(env);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "stylefocus";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "stylefocus";
  return {};
}

fs::path temporaryFolder() {
  std::error_code ec;
  fs::path dir = fs::temp_directory_path(ec);
  return ec ? fs::path("/tmp") : dir;
}

}  // namespace sf
