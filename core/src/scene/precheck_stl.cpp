// STL and OBJ pre-checks. STL: a binary file is 84 bytes of header and count plus 50 bytes per
// triangle; a file that is not (at least) that long must be ASCII ("solid ..."). OBJ: the MTL
// files it names (Assimp opens them itself) must stay inside the model's folder and be regular
// files, so "mtllib /dev/stdin" cannot hang the import.
#include <cstring>

#include "precheck_formats.h"
#include "sf/base/strings.h"
#include "sf/scene/model_precheck.h"

namespace sf::scene::precheck {
namespace fs = std::filesystem;

Status stl(const fs::path& path, std::string_view bytes) {
  if (bytes.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + 80, 4);
    const std::uint64_t want = 84 + std::uint64_t{50} * n;
    if (want == bytes.size()) return okStatus();
    std::string_view t = bytes.substr(0, 512);
    std::size_t i = 0;
    while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\r' || t[i] == '\n')) ++i;
    if (toLower(t.substr(i, 5)) == "solid") return okStatus();  // ASCII
    if (want < bytes.size()) return okStatus();                  // binary with trailing bytes
    return at(path, "a binary STL header declaring " + plural(n, "triangle", "triangles") + " (" + std::to_string(want) +
                        " bytes), but the file has " + std::to_string(bytes.size()) + " bytes (cut short or not STL)");
  }
  if (toLower(bytes.substr(0, 5)) == "solid") return okStatus();
  return at(path, "too short for a binary STL (" + std::to_string(bytes.size()) + " bytes) and not ASCII STL (\"solid\")");
}

Status obj(const fs::path& path, std::string_view bytes) {
  std::size_t at = 0;
  while ((at = bytes.find("mtllib", at)) != std::string_view::npos) {
    const bool lineStart = at == 0 || bytes[at - 1] == '\n' || bytes[at - 1] == ' ' || bytes[at - 1] == '\t';
    std::size_t nl = bytes.find('\n', at);
    if (nl == std::string_view::npos) nl = bytes.size();
    std::string_view line = bytes.substr(at, nl - at);
    at = nl;
    if (!lineStart || line.size() < 7 || (line[6] != ' ' && line[6] != '\t')) continue;
    std::string name = trim(line.substr(7));
    if (name.empty()) continue;
    auto f = presentReferencedFile(path, name, "mtllib");
    if (!f.ok()) return f.error();
  }
  return okStatus();
}

}  // namespace sf::scene::precheck
