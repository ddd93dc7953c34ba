// The files one run writes, committed together: all of them or none.
//
// Every output is declared before any work (so a bad path, a wrong extension or two outputs
// naming the same file are errors before a second is spent rendering), then staged — written to
// a temporary file beside its target — and finally committed: each staged file is renamed into
// place, and if any rename fails the targets already replaced get their previous contents back.
// An OutputSet that is destroyed uncommitted removes its temporary files and the folders it
// created, so a failed run leaves nothing behind and clobbers nothing.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sf/base/result.h"

namespace sf::io {

// The image formats every subcommand writes (OpenCV encodes them), compared case-insensitively.
inline constexpr std::string_view kImageOutputExtensions[] = {".png", ".jpg", ".jpeg", ".bmp",
                                                              ".tif", ".tiff", ".webp"};

class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  // `flag` is the option the user gave the path with ("-o", "--emphasis-out"). Checks that the
  // extension is one of `extensions` (compared case-insensitively; empty = any), that the path is
  // not a folder, that no output declared before names the same file, and that its folder exists
  // and is writable or can be created.
  Status declare(std::string_view flag, const std::filesystem::path& path,
                 std::span<const std::string_view> extensions);
  Status declare(std::string_view flag, const std::filesystem::path& path,
                 std::initializer_list<std::string_view> extensions) {
    return declare(flag, path, std::span<const std::string_view>(extensions.begin(), extensions.size()));
  }

  // Writes a declared output to a temporary file of its own, through `produce` (which gets the
  // temporary path; it keeps the target's extension, for writers that choose the format by it).
  // A failure's message names the target where the writer's named the temporary file.
  Status stage(const std::filesystem::path& path,
               const std::function<Status(const std::filesystem::path& tmp)>& produce);
  Status stageBytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
  Status stageText(const std::filesystem::path& path, const std::string& text);

  // Renames every staged output into place, all or none.
  Status commit();

  // The targets committed, in the order they were staged (for "wrote ..." lines).
  const std::vector<std::filesystem::path>& written() const { return written_; }

 private:
  struct Declared {
    std::string flag;
    std::filesystem::path path;
    std::filesystem::path key;  // weakly canonical, for same-file checks
  };
  struct Staged {
    std::filesystem::path target, tmp;
  };
  const Declared* find(const std::filesystem::path& path) const;
  Status ensureFolder(const std::filesystem::path& folder);
  void rollback();

  std::vector<Declared> declared_;
  std::vector<Staged> staged_;
  std::vector<std::filesystem::path> createdFolders_;
  std::vector<std::filesystem::path> written_;
  bool committed_ = false;
};

}  // namespace sf::io
