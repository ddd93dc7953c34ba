// OFF pre-check: the header's counts against the file's length (Assimp reserves what they
// declare), then every face's vertex indices against the vertex count (Assimp clamps or drops a
// bad one silently). Errors name the line: "x.off:14: face 3 names vertex 17, but there are 8
// vertices".
#include <charconv>
#include <vector>

#include "precheck_formats.h"

namespace sf::scene::precheck {
namespace fs = std::filesystem;

namespace {

// Lines of the file with '#' comments removed, numbered from 1; blank lines skipped.
struct Lines {
  std::string_view b;
  std::size_t at = 0;
  int line = 0;
  bool next(std::vector<std::string_view>& words) {
    while (at < b.size()) {
      std::size_t nl = b.find('\n', at);
      if (nl == std::string_view::npos) nl = b.size();
      std::string_view l = b.substr(at, nl - at);
      at = nl + 1;
      ++line;
      if (auto h = l.find('#'); h != std::string_view::npos) l = l.substr(0, h);
      words.clear();
      std::size_t i = 0;
      while (i < l.size()) {
        while (i < l.size() && (l[i] == ' ' || l[i] == '\t' || l[i] == '\r')) ++i;
        std::size_t j = i;
        while (j < l.size() && l[j] != ' ' && l[j] != '\t' && l[j] != '\r') ++j;
        if (j > i) words.push_back(l.substr(i, j - i));
        i = j;
      }
      if (!words.empty()) return true;
    }
    return false;
  }
};

template <class T>
bool number(std::string_view t, T& v) {
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc{} && p == t.data() + t.size();
}

}  // namespace

Status off(const fs::path& path, std::string_view bytes) {
  Lines in{bytes};
  std::vector<std::string_view> w;
  if (!in.next(w) || !w[0].ends_with("OFF")) return at(path, "not an OFF file: no OFF header");
  for (auto t : w)
    if (t == "BINARY") return okStatus();  // binary OFF: Assimp refuses it itself
  std::vector<std::string_view> counts(w.begin() + 1, w.end());
  const int headerLine = in.line;
  while (counts.size() < 3) {
    if (!in.next(w)) break;
    counts.insert(counts.end(), w.begin(), w.end());
  }
  if (counts.size() < 2) return at(path, "the OFF header lacks the vertex and face counts");
  std::int64_t nv = 0, nf = 0;
  if (!number(counts[0], nv) || !number(counts[1], nf) || nv < 0 || nf < 0 || nv > 0xFFFFFFFFll || nf > 0xFFFFFFFFll)
    return at(path, in.line, "the counts \"" + std::string(counts[0]) + " " + std::string(counts[1]) +
                                 "\" are not vertex and face counts below 2^32");
  (void)headerLine;
  // A vertex takes at least "0 0 0\n", a face at least "1 0\n".
  const std::uint64_t rest = bytes.size() - std::min(bytes.size(), in.at);
  const std::uint64_t need = static_cast<std::uint64_t>(nv) * 6 + static_cast<std::uint64_t>(nf) * 4;
  if (need > rest + 1)
    return at(path, in.line, "the header declares " + plural(static_cast<std::uint64_t>(nv), "vertex", "vertices") + " and " +
                                 plural(static_cast<std::uint64_t>(nf), "face", "faces") + ", needing at least " +
                                 std::to_string(need) + " bytes, but the file holds only " + std::to_string(rest) +
                                 " more bytes");
  for (std::int64_t v = 0; v < nv; ++v) {
    if (!in.next(w)) return at(path, "the file is cut short: vertex " + std::to_string(v) + " of " + std::to_string(nv) + " is missing");
    if (w.size() < 3) return at(path, in.line, "vertex " + std::to_string(v) + " has fewer than 3 coordinates");
  }
  for (std::int64_t f = 0; f < nf; ++f) {
    if (!in.next(w)) return at(path, "the file is cut short: face " + std::to_string(f) + " of " + std::to_string(nf) + " is missing");
    std::int64_t n = 0;
    if (!number(w[0], n) || n < 1)
      return at(path, in.line, "face " + std::to_string(f) + ": \"" + std::string(w[0]) + "\" is not a vertex count");
    if (static_cast<std::size_t>(n) > w.size() - 1)
      return at(path, in.line, "face " + std::to_string(f) + " declares " + std::to_string(n) + " vertices but lists " +
                                   std::to_string(w.size() - 1));
    for (std::int64_t k = 1; k <= n; ++k) {
      std::int64_t v = 0;
      if (!number(w[static_cast<std::size_t>(k)], v))
        return at(path, in.line, "face " + std::to_string(f) + ": \"" + std::string(w[static_cast<std::size_t>(k)]) + "\" is not a vertex index");
      if (v < 0 || v >= nv)
        return at(path, in.line, "face " + std::to_string(f) + " names vertex " + std::to_string(v) + ", but there are " +
                                     plural(static_cast<std::uint64_t>(nv), "vertex", "vertices"));
    }
  }
  return okStatus();
}

}  // namespace sf::scene::precheck
