// The studio's file dialog without its widgets (issue 14: "open a model or scene (file dialog,
// recent files, drag and drop)", and saving a scene where the user chooses): a folder's entries
// as the dialog lists them, what the studio can open, and where a save goes. No ImGui here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sf/base/result.h"
#include "sf/studio/document.h"

namespace sf::studio {

enum class BrowseFor { Open, Save };

struct BrowserEntry {
  std::string name;
  bool folder = false;
  std::uintmax_t bytes = 0;  // files only
};

// A photo or a video (by extension): what opens Image mode.
bool isPhotoOrVideo(const std::filesystem::path& path);
// What the studio opens: a scene or composition file (.json), a model Assimp reads, a photo or a
// video.
bool studioCanOpen(const std::filesystem::path& path);

// `folder`'s entries for `what`: its folders, then the files it would offer (Open: studioCanOpen;
// Save: .json), each group sorted by name without regard to case; names starting with a dot
// are left out. An unreadable folder is an error naming it.
Result<std::vector<BrowserEntry>> listFolder(const std::filesystem::path& folder, BrowseFor what);

// Where "save as" writes `name` (a scene file, or in Image mode a composition file) typed in `folder`: `.json` added when it has no extension. An
// empty name, a folder's name, one with a path separator, or another extension is an error.
Result<std::filesystem::path> savePath(const std::filesystem::path& folder, const std::string& name);

// The export field's default name for a document: "<stem>_styled.png" in Image mode (".mp4" for
// a video), "<stem>_pull.mp4" in Scene mode, the stem that of the document's file, else of its
// photo, video or model.
std::string defaultExportName(const Document& d);
// Where a file named in a field of the studio (an export, a style file) lies: a relative name in
// the document's folder
// (its file's, else its photo's or model's; the current folder for the embedded default scene,
// whose model lies among the installed assets); an absolute path as it is.
std::filesystem::path besideDocument(const Document& d, const std::string& typed);

// A size for a listing: "812 B", "14.2 KB", "3.1 MB", "1.20 GB".
std::string sizeText(std::uintmax_t bytes);

}  // namespace sf::studio
