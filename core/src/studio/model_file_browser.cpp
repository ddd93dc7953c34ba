// The studio's file dialog without its widgets (sf/studio/file_browser.h; issue 14).
#include "sf/studio/file_browser.h"

#include <algorithm>
#include <cstdio>

#include "sf/base/paths.h"
#include "sf/base/strings.h"
#include "sf/io/output_set.h"
#include "sf/scene/load_model.h"
#include "sf/video/video_compose.h"

namespace sf::studio {

namespace fs = std::filesystem;

bool isPhotoOrVideo(const fs::path& path) {
  const std::string e = toLower(path.extension().string());
  return video::looksLikeVideo(path) ||
         std::find(std::begin(io::kImageOutputExtensions), std::end(io::kImageOutputExtensions), e) != std::end(io::kImageOutputExtensions);
}

bool studioCanOpen(const fs::path& path) {
  return toLower(path.extension().string()) == ".json" || isPhotoOrVideo(path) || scene::isModelFormat(path);
}

Result<std::vector<BrowserEntry>> listFolder(const fs::path& folder, BrowseFor what) {
  std::error_code ec;
  fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) return Error::at(folder.string(), "cannot list the folder: " + ec.message());
  std::vector<BrowserEntry> folders, files;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return Error::at(folder.string(), "cannot list the folder: " + ec.message());
    const fs::path p = it->path();
    const std::string name = p.filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (it->is_directory(e2)) {
      folders.push_back({name, true, 0});
      continue;
    }
    if (!it->is_regular_file(e2)) continue;
    const bool offered = what == BrowseFor::Open ? studioCanOpen(p) : toLower(p.extension().string()) == ".json";
    if (!offered) continue;
    const std::uintmax_t bytes = it->file_size(e2);
    files.push_back({name, false, e2 ? 0 : bytes});
  }
  const auto byName = [](const BrowserEntry& a, const BrowserEntry& b) {
    const std::string la = toLower(a.name), lb = toLower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  };
  std::sort(folders.begin(), folders.end(), byName);
  std::sort(files.begin(), files.end(), byName);
  folders.insert(folders.end(), files.begin(), files.end());
  return folders;
}

Result<fs::path> savePath(const fs::path& folder, const std::string& name) {
  const std::string n = trim(name);
  if (n.empty()) return Error{"save: give the scene file a name"};
  if (n.find('/') != std::string::npos || n == "." || n == "..")
    return Error{"save: \"" + n + "\" is a path, not a file name (choose its folder above)"};
  fs::path p = folder / n;
  const std::string e = toLower(p.extension().string());
  if (e.empty()) p += ".json";
  else if (e != ".json") return Error{"save: \"" + n + "\": a scene file ends in .json"};
  std::error_code ec;
  if (fs::is_directory(p, ec)) return Error::at(p.string(), "is a folder");
  return p;
}

namespace {

// The file that names a document's exports: its own, else its photo, video or model.
fs::path exportBase(const Document& d) {
  if (!d.path.empty()) return d.path;
  return d.mode == Mode::Image ? fs::path(d.image.input) : d.scene.modelPath();
}

}  // namespace

std::string defaultExportName(const Document& d) {
  const fs::path base = exportBase(d);
  const std::string stem = base.stem().empty() ? std::string("untitled") : base.stem().string();
  if (d.mode == Mode::Scene) return stem + "_pull.mp4";
  return stem + (video::looksLikeVideo(d.image.input) ? "_styled.mp4" : "_styled.png");
}

fs::path besideDocument(const Document& d, const std::string& typed) {
  const fs::path p(typed);
  if (p.is_absolute()) return p;
  std::error_code ec;
  fs::path folder = exportBase(d).parent_path();
  if (d.path.empty() && d.mode == Mode::Scene) {
    // The embedded default scene's model is an installed asset: not a folder of the user's.
    const fs::path assets = fs::weakly_canonical(assetDir(), ec);
    const fs::path rel = fs::weakly_canonical(folder, ec).lexically_relative(assets);
    if (!rel.empty() && *rel.begin() != "..") folder.clear();
  }
  if (folder.empty()) folder = fs::current_path(ec);
  return (fs::absolute(folder, ec) / p).lexically_normal();
}

std::string sizeText(std::uintmax_t bytes) {
  char buf[32];
  const double b = static_cast<double>(bytes);
  if (bytes < 1024) std::snprintf(buf, sizeof buf, "%ju B", bytes);
  else if (b < 1024.0 * 1024) std::snprintf(buf, sizeof buf, "%.1f KB", b / 1024);
  else if (b < 1024.0 * 1024 * 1024) std::snprintf(buf, sizeof buf, "%.1f MB", b / (1024.0 * 1024));
  else std::snprintf(buf, sizeof buf, "%.2f GB", b / (1024.0 * 1024 * 1024));
  return buf;
}

}  // namespace sf::studio
