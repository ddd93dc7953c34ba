// The studio's recent files (issue 14: "open a model or scene (file dialog, recent files, drag
// and drop)"), kept across launches: a list of absolute paths, newest first, in the state folder
// beside the autosaved session (dir/recent.json; a clean quit removes the session, not this).
#pragma once

#include <cstddef>
#include <filesystem>
#include <vector>

#include "sf/base/result.h"

namespace sf::studio {

class RecentFiles {
 public:
  static constexpr std::size_t kMax = 10;
  explicit RecentFiles(std::filesystem::path file) : file_(std::move(file)) {}
  const std::filesystem::path& file() const { return file_; }

  // Reads the list. No file is an empty list; a damaged one is an error naming it (and the line, for
  // bad JSON), and the list starts empty (the file is replaced at the next add).
  Status load();
  // `path` made absolute, first; an earlier entry of it removed; at most kMax kept. Written at
  // once (atomically: another studio reading it never sees half a list).
  Status add(const std::filesystem::path& path);
  const std::vector<std::filesystem::path>& entries() const { return entries_; }
  // The entries whose files still exist, newest first (what the menu offers).
  std::vector<std::filesystem::path> existing() const;

 private:
  std::filesystem::path file_;
  std::vector<std::filesystem::path> entries_;
};

}  // namespace sf::studio
