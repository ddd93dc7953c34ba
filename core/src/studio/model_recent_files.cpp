// The studio's recent files, kept across launches (sf/studio/recent_files.h).
#include "sf/studio/recent_files.h"

#include <algorithm>
#include <system_error>

#include <nlohmann/json.hpp>

#include "sf/base/atomic_file.h"
#include "sf/base/json_input.h"

namespace sf::studio {

namespace fs = std::filesystem;

Status RecentFiles::load() {
  entries_.clear();
  std::error_code ec;
  if (!fs::exists(file_, ec)) return okStatus();
  SF_ASSIGN(std::string text, readFileText(file_));
  SF_ASSIGN(nlohmann::json j, parseJsonText(text, file_.string()));
  const auto* list = j.is_object() && j.contains("recent") ? &j.at("recent") : nullptr;
  if (!list || !list->is_array())
    return Error::at(file_.string(), "expected {\"recent\": [\"/path/to/file\", ...]}");
  std::vector<fs::path> read;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const auto& e = (*list)[i];
    if (!e.is_string() || e.get<std::string>().empty() || !fs::path(e.get<std::string>()).is_absolute())
      return Error::at(file_.string(), "\"recent\"[" + std::to_string(i) + "]: expected an absolute path");
    if (read.size() < kMax) read.emplace_back(e.get<std::string>());
  }
  entries_ = std::move(read);
  return okStatus();
}

Status RecentFiles::add(const fs::path& path) {
  std::error_code ec;
  fs::path abs = fs::absolute(path, ec).lexically_normal();
  if (ec) abs = path;
  std::erase(entries_, abs);
  entries_.insert(entries_.begin(), abs);
  if (entries_.size() > kMax) entries_.resize(kMax);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : entries_) list.push_back(e.string());
  return writeFileAtomic(file_, nlohmann::json{{"recent", list}}.dump(2) + "\n");
}

std::vector<fs::path> RecentFiles::existing() const {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : entries_)
    if (fs::exists(e, ec)) out.push_back(e);
  return out;
}

}  // namespace sf::studio
