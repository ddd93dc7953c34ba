#include "sf/io/output_set.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <unistd.h>

#include "sf/base/atomic_file.h"
#include "sf/base/strings.h"

namespace sf::io {
namespace fs = std::filesystem;

namespace {

// The nearest folder of `p` that exists (p's parent, or an ancestor of it).
fs::path nearestExisting(fs::path folder) {
  std::error_code ec;
  if (folder.empty()) folder = ".";
  while (!fs::exists(folder, ec) && folder.has_parent_path() && folder.parent_path() != folder)
    folder = folder.parent_path();
  if (!fs::exists(folder, ec) && folder.is_relative()) return ".";
  return folder;
}

}  // namespace

OutputSet::~OutputSet() {
  if (!committed_) rollback();
}

const OutputSet::Declared* OutputSet::find(const fs::path& path) const {
  std::error_code ec;
  const fs::path key = fs::weakly_canonical(fs::absolute(path, ec), ec);
  for (const auto& d : declared_)
    if (d.key == key) return &d;
  return nullptr;
}

Status OutputSet::declare(std::string_view flag, const fs::path& path,
                          std::span<const std::string_view> extensions) {
  const std::string where = std::string(flag) + " " + path.string();
  if (path.empty() || path.filename().empty() || path.filename() == "." || path.filename() == "..")
    return Error{where + ": give a file name"};
  if (!extensions.empty()) {
    const std::string ext = toLower(path.extension().string());
    if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
      std::string all;
      for (auto e : extensions) all += (all.empty() ? "" : ", ") + std::string(e);
      return Error{where + ": the extension must be one of " + all};
    }
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) return Error{where + ": is a folder, not a file"};
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    return Error{where + ": exists and is not a regular file"};
  if (const Declared* other = find(path))
    return Error{where + ": names the same file as " + other->flag + " " + other->path.string()};
  const fs::path folder = nearestExisting(path.parent_path());
  if (!fs::is_directory(folder, ec))
    return Error{where + ": " + folder.string() + " is not a folder"};
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    return Error{where + ": cannot write in " + folder.string() + ": " + std::strerror(errno)};
  Declared d{std::string(flag), path, {}};
  d.key = fs::weakly_canonical(fs::absolute(path, ec), ec);
  declared_.push_back(std::move(d));
  return okStatus();
}

Status OutputSet::ensureFolder(const fs::path& folder) {
  if (folder.empty()) return okStatus();
  std::error_code ec;
  if (fs::is_directory(folder, ec)) return okStatus();
  // Record each folder made, outermost first, to remove them again on failure.
  std::vector<fs::path> made;
  for (fs::path f = folder; !f.empty() && !fs::exists(f, ec); f = f.parent_path()) {
    made.push_back(f);
    if (f == f.parent_path()) break;
  }
  fs::create_directories(folder, ec);
  if (ec) return Error::at(folder.string(), "cannot create folder: " + ec.message());
  createdFolders_.insert(createdFolders_.end(), made.begin(), made.end());
  return okStatus();
}

Status OutputSet::stage(const fs::path& path, const std::function<Status(const fs::path& tmp)>& produce) {
  if (!find(path)) return Error::at(path.string(), "internal: an output staged without being declared");
  SF_TRY(ensureFolder(path.parent_path()));
  const fs::path tmp = sideFileFor(path, "tmp");
  staged_.push_back({path, tmp});
  Status st = produce(tmp);
  std::error_code ec;
  if (!st.ok()) {
    fs::remove(tmp, ec);
    staged_.pop_back();
    // The writer's message names the temporary file; the user knows the path they typed.
    std::string m = st.error().message;
    const std::string t = tmp.string(), p = path.string();
    for (auto at = m.find(t); at != std::string::npos; at = m.find(t, at + p.size())) m.replace(at, t.size(), p);
    return Error{m};
  }
  if (!fs::is_regular_file(tmp, ec)) {
    staged_.pop_back();
    return Error::at(path.string(), "the writer produced no file");
  }
  return okStatus();
}

Status OutputSet::stageBytes(const fs::path& path, std::span<const std::uint8_t> bytes) {
  return stage(path, [&](const fs::path& tmp) { return writeFileAtomic(tmp, bytes); });
}

Status OutputSet::stageText(const fs::path& path, const std::string& text) {
  return stageBytes(path, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

Status OutputSet::commit() {
  struct Done {
    fs::path target, backup;  // backup empty: the target did not exist before
  };
  std::vector<Done> done;
  std::error_code ec;
  auto undo = [&] {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      if (it->backup.empty()) fs::remove(it->target, ec);
      else fs::rename(it->backup, it->target, ec);
    }
  };
  for (const auto& s : staged_) {
    Done d{s.target, {}};
    if (fs::exists(s.target, ec)) {
      // A hard link keeps the previous contents under a side name until every rename is done.
      d.backup = sideFileFor(s.target, "old");
      fs::create_hard_link(s.target, d.backup, ec);
      if (ec) {
        undo();
        return Error::at(s.target.string(), "cannot replace: " + ec.message());
      }
    }
    fs::rename(s.tmp, s.target, ec);
    if (ec) {
      const std::string why = ec.message();
      if (!d.backup.empty()) fs::remove(d.backup, ec);
      undo();
      return Error::at(s.target.string(), "cannot write: " + why);
    }
    done.push_back(std::move(d));
  }
  for (const auto& d : done)
    if (!d.backup.empty()) fs::remove(d.backup, ec);
  for (const auto& s : staged_) written_.push_back(s.target);
  staged_.clear();
  createdFolders_.clear();
  committed_ = true;
  return okStatus();
}

void OutputSet::rollback() {
  std::error_code ec;
  for (const auto& s : staged_) fs::remove(s.tmp, ec);
  staged_.clear();
  // Innermost first; a folder that holds something else now stays.
  std::sort(createdFolders_.begin(), createdFolders_.end(),
            [](const fs::path& a, const fs::path& b) { return a.string().size() > b.string().size(); });
  for (const auto& f : createdFolders_) fs::remove(f, ec);
  createdFolders_.clear();
}

}  // namespace sf::io
