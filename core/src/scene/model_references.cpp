// The files a model names (MTL libraries and their textures, glTF buffers and images, COLLADA
// images), found by a cheap scan, for the content key of the scene cache and for the check that
// they stay inside the model's folder.
#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "precheck_formats.h"
#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/strings.h"
#include "sf/scene/model_precheck.h"

namespace sf::scene {
namespace fs = std::filesystem;

Result<std::optional<fs::path>> presentReferencedFile(const fs::path& referrer, std::string_view ref,
                                                      std::string_view what) {
  std::string rel(ref);
  std::replace(rel.begin(), rel.end(), '\\', '/');
  if (rel.starts_with("file://")) rel = rel.substr(7);
  if (rel.empty()) return std::optional<fs::path>{};
  const fs::path base = referrer.parent_path().empty() ? fs::path(".") : referrer.parent_path();
  const fs::path r(rel);
  std::error_code ec;
  // Present where named (a dangling symlink counts as absent), else beside the model by its bare
  // name (downloaded models often keep an exporter's absolute texture paths).
  if (fs::exists(r.is_absolute() ? r : base / r, ec) || fs::is_symlink(r.is_absolute() ? r : base / r, ec)) {
    SF_ASSIGN(auto p, resolveReferencedFile(referrer, rel, what));
    return std::optional<fs::path>(p);
  }
  const std::string name = r.filename().string();
  if (!name.empty() && name != "." && name != ".." && fs::exists(base / name, ec)) {
    SF_ASSIGN(auto p, resolveReferencedFile(referrer, name, what));
    return std::optional<fs::path>(p);
  }
  return std::optional<fs::path>{};
}

namespace {

void lines(std::string_view b, const auto& each) {
  std::size_t at = 0;
  while (at < b.size()) {
    std::size_t nl = b.find('\n', at);
    if (nl == std::string_view::npos) nl = b.size();
    each(b.substr(at, nl - at));
    at = nl + 1;
  }
}

Status addPresent(std::vector<fs::path>& out, const fs::path& referrer, std::string_view ref, const char* what) {
  SF_ASSIGN(auto p, presentReferencedFile(referrer, ref, what));
  if (p) out.push_back(*p);
  return okStatus();
}

// The names of an OBJ's "mtllib" lines: a cheap find over the whole file.
std::vector<std::string> mtllibNames(std::string_view bytes) {
  std::vector<std::string> names;
  for (std::size_t at = bytes.find("mtllib"); at != std::string_view::npos; at = bytes.find("mtllib", at + 6)) {
    if (at > 0 && bytes[at - 1] != '\n') continue;
    std::size_t nl = bytes.find('\n', at);
    std::string name = trim(bytes.substr(at + 6, (nl == std::string_view::npos ? bytes.size() : nl) - at - 6));
    if (!name.empty()) names.push_back(std::move(name));
  }
  return names;
}

Status objReferences(const fs::path& path, std::string_view bytes, std::vector<fs::path>& out) {
  std::vector<fs::path> mtls;
  for (const auto& name : mtllibNames(bytes)) SF_TRY(addPresent(mtls, path, name, "mtllib"));
  Status st = okStatus();
  for (const auto& mtl : mtls) {
    out.push_back(mtl);
    auto text = readFileText(mtl);
    if (!text.ok()) return text.error();
    lines(*text, [&](std::string_view l) {
      if (!st.ok()) return;
      std::string t = trim(l);
      std::string key = toLower(t.substr(0, t.find_first_of(" \t")));
      if (!(key.starts_with("map_") || key == "bump" || key == "disp" || key == "decal" || key == "refl" || key == "norm")) return;
      std::size_t last = t.find_last_of(" \t");
      if (last == std::string::npos) return;
      st = addPresent(out, mtl, t.substr(last + 1), "texture");
    });
    if (!st.ok()) return st;
  }
  return okStatus();
}

Status gltfReferences(const fs::path& path, std::string_view bytes, bool binary, std::vector<fs::path>& out) {
  std::string_view text = bytes;
  if (binary) {
    auto parts = precheck::splitGlb(path, bytes);
    if (!parts.ok()) return okStatus();  // the pre-check reports it
    text = parts->json;
  }
  if (jsonNestingExceeds(text, inputLimits().maxJsonDepth)) return okStatus();
  auto j = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (!j.is_object()) return okStatus();
  for (const char* key : {"buffers", "images"}) {
    auto arr = j.find(key);
    if (arr == j.end() || !arr->is_array()) continue;
    for (const auto& e : *arr) {
      auto uri = e.is_object() ? e.find("uri") : e.end();
      if (uri == e.end() || !uri->is_string() || uri->get<std::string>().starts_with("data:")) continue;
      SF_TRY(addPresent(out, path, uri->get<std::string>(), key[0] == 'b' ? "buffer" : "image"));
    }
  }
  return okStatus();
}

Status colladaReferences(const fs::path& path, std::string_view bytes, std::vector<fs::path>& out) {
  for (std::size_t at = bytes.find("<init_from>"); at != std::string_view::npos; at = bytes.find("<init_from>", at + 11)) {
    std::size_t end = bytes.find('<', at + 11);
    if (end == std::string_view::npos) break;
    std::string ref = trim(bytes.substr(at + 11, end - at - 11));
    // Surface samplers' <init_from> name an <image> id, not a file: only names with a dot count.
    if (ref.find('.') == std::string::npos) continue;
    SF_TRY(addPresent(out, path, ref, "image"));
  }
  return okStatus();
}

}  // namespace

Result<MissingMaterials> missingMaterialLibraries(const fs::path& path, std::string_view bytes) {
  MissingMaterials out;
  if (toLower(path.extension().string()) != ".obj") return out;
  for (const auto& name : mtllibNames(bytes)) {
    SF_ASSIGN(auto present, presentReferencedFile(path, name, "mtllib"));
    if (!present) {
      out.libraries.push_back(name);
      continue;
    }
    auto text = readFileText(*present);
    if (!text.ok()) return text.error();
    lines(*text, [&](std::string_view l) {
      const std::string t = trim(l);
      if (toLower(t.substr(0, t.find_first_of(" \t"))) == "newmtl") out.defined.insert(trim(t.substr(6)));
    });
  }
  return out;
}

void applyMissingMaterials(Scene& s, const fs::path& path, const MissingMaterials& m) {
  if (m.libraries.empty()) return;
  for (const auto& lib : m.libraries)
    s.warnings.push_back(path.string() + ": material library " + lib + " not found; using the palette");
  // Assimp invents a grey material for every `usemtl` it cannot find: those are not the file's
  // colours.
  for (auto& c : s.components)
    if (!m.defined.contains(c.materialName)) c.hasMaterialColour = false;
}

Result<std::vector<fs::path>> referencedFiles(const fs::path& path, std::string_view bytes) {
  const std::string ext = toLower(path.extension().string());
  std::vector<fs::path> out;
  if (ext == ".obj") SF_TRY(objReferences(path, bytes, out));
  else if (ext == ".gltf" || ext == ".glb") SF_TRY(gltfReferences(path, bytes, ext == ".glb", out));
  else if (ext == ".dae") SF_TRY(colladaReferences(path, bytes, out));
  std::set<fs::path> seen;
  std::vector<fs::path> unique;
  for (auto& p : out)
    if (seen.insert(p.lexically_normal()).second) unique.push_back(std::move(p));
  return unique;
}

}  // namespace sf::scene
