// loadModel: check the input, pre-check the bytes, look the content key up in the scene cache,
// else import (in a child process, or here), decode textures, and cache the result.
#include "sf/scene/load_model.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <system_error>

#include <xxhash.h>

#include "assimp_import.h"
#include "sf/base/atomic_file.h"
#include "sf/base/input_file.h"
#include "sf/base/paths.h"
#include "sf/scene/import_isolated.h"
#include "sf/scene/model_precheck.h"
#include "sf/scene/scene_cache.h"
#include "sf/scene/up_axis_inference.h"

namespace sf::scene {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t kLoaderVersion = 7;  // bump when the processed result changes

// XXH3 over the model's bytes, the files it names (name and content) and the options: an edit in
// place that keeps size and modification time still changes the key.
Result<std::uint64_t> contentKey(const fs::path& path, std::string_view bytes, const LoadOptions& opt) {
  SF_ASSIGN(auto refs, referencedFiles(path, bytes));
  XXH3_state_t* st = XXH3_createState();
  if (!st) return Error::at(path.string(), "out of memory");
  XXH3_64bits_reset(st);
  const std::int32_t head[3] = {static_cast<std::int32_t>(kLoaderVersion), opt.upAxis ? static_cast<std::int32_t>(*opt.upAxis) : -1,
                                opt.loadTextures ? 1 : 0};
  XXH3_64bits_update(st, head, sizeof head);
  const std::uint64_t n = bytes.size();
  XXH3_64bits_update(st, &n, sizeof n);
  XXH3_64bits_update(st, bytes.data(), bytes.size());
  for (const auto& r : refs) {
    const std::string name = r.lexically_relative(path.parent_path()).generic_string();
    XXH3_64bits_update(st, name.data(), name.size() + 1);
    auto text = readFileText(r);
    const std::uint64_t len = text.ok() ? text->size() : ~std::uint64_t{0};
    XXH3_64bits_update(st, &len, sizeof len);
    if (text.ok()) XXH3_64bits_update(st, text->data(), text->size());
  }
  const std::uint64_t key = XXH3_64bits_digest(st);
  XXH3_freeState(st);
  return key;
}

fs::path cacheFileFor(std::uint64_t key) {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.sfscene", static_cast<unsigned long long>(key));
  return cacheDir() / "scenes" / name;
}

}  // namespace

Result<fs::path> sceneCachePath(const fs::path& path, const LoadOptions& opt) {
  if (!opt.useCache || cacheDir().empty()) return fs::path();
  SF_TRY(checkInputFile(path));
  SF_ASSIGN(std::string bytes, readFileText(path));
  SF_ASSIGN(std::uint64_t key, contentKey(path, bytes, opt));
  return cacheFileFor(key);
}

Result<Scene> loadModel(const fs::path& path, const LoadOptions& opt) {
  SF_TRY(checkInputFile(path));
  std::error_code ec;
  if (fs::file_size(path, ec) == 0) return Error::at(path.string(), "the file is empty");
  SF_ASSIGN(std::string bytes, readFileText(path));
  SF_ASSIGN(const MissingMaterials missing, missingMaterialLibraries(path, bytes));

  fs::path cacheFile;
  std::uint64_t key = 0;
  if (opt.useCache && !cacheDir().empty()) {
    SF_ASSIGN(key, contentKey(path, bytes, opt));
    cacheFile = cacheFileFor(key);
    if (auto cached = readSceneCache(cacheFile, key)) {
      cached->sourcePath = path.string();
      applyMissingMaterials(*cached, path, missing);
      return std::move(*cached);
    }
  }

  SF_TRY(precheckModel(path, bytes));
  bytes.clear();
  bytes.shrink_to_fit();
  SF_ASSIGN(Scene s, opt.isolate ? importIsolated(path, opt) : importWithAssimp(path, opt));
  SF_TRY(resolveTextures(s, path));
  bool textured = false;
  for (const auto& c : s.components) textured = textured || c.textureIndex >= 0;
  if (!textured) s.mesh.uvs.clear();
  if (!s.mesh.uvs.empty()) s.mesh.uvs.resize(s.mesh.positions.size(), glm::vec2(0.f));
  s.sourcePath = path.string();
  applyMissingMaterials(s, path, missing);

  if (!cacheFile.empty()) (void)writeSceneCache(cacheFile, s, key);  // a cache failure is not fatal
  return s;
}

namespace {

// "y", "-z": as --up and the scene file's "up" take it.
std::string upArgument(UpAxis a) {
  std::string n = upAxisName(a);
  n[1] = static_cast<char>(n[1] - 'A' + 'a');
  return n[0] == '+' ? n.substr(1) : n;
}

std::string overrideHint(UpAxis suggest) {
  const std::string a = upArgument(suggest);
  return "override with --up " + a + " or \"up\": \"" + a + "\" in the scene file";
}

std::string describeUpAxis(const Scene& s) {
  switch (s.upSource) {
    case UpSource::File: return "from the file: " + s.upReason;
    case UpSource::Override: return s.upReason;
    case UpSource::Inferred: return "inferred: " + s.upReason + "; " + overrideHint(UpAxis::Y);
    case UpSource::Convention:
      return "not stated in the file: " + s.upReason + "; " + overrideHint(s.sourceUp == UpAxis::Y ? UpAxis::Z : UpAxis::Y);
  }
  return s.upReason;
}

std::string describeUnits(const Scene& s) {
  const std::string name = unitName(s.unitScale);
  char scale[64];
  std::snprintf(scale, sizeof scale, "%g m per file unit", s.unitScale);
  switch (s.unitsSource) {
    case UnitsSource::File: return (name.empty() ? std::string(scale) : name + " (" + scale + ")") + ", as the file says";
    case UnitsSource::Guessed: return (name.empty() ? std::string(scale) : name) + " (inferred, " + s.unitsReason + ")";
    case UnitsSource::Unknown: return "unknown (" + s.unitsReason + ")";
  }
  return scale;
}

}  // namespace

std::string upAxisNote(const Scene& s) {
  if (s.upSource != UpSource::Inferred) return {};
  return fs::path(s.sourcePath).filename().string() + ": the file states no up axis; up axis inferred as " +
         upAxisName(s.sourceUp) + " (" + s.upReason + "); " + overrideHint(UpAxis::Y);
}

std::string describeScene(const Scene& s, bool listComponents) {
  std::ostringstream o;
  o << "file:        " << s.sourcePath << "\n";
  o << "triangles:   " << s.mesh.triangleCount() << "\n";
  o << "vertices:    " << s.mesh.positions.size() << "\n";
  o << "lines:       " << s.lines.segmentCount() << " authored segments\n";
  o << "components:  " << s.components.size() << "\n";
  o << "textures:    " << s.textures.size() << "\n";
  o << "up axis:     " << upAxisName(s.sourceUp) << " (" << describeUpAxis(s) << "; shown Y-up)\n";
  o << "units:       " << describeUnits(s) << "\n";
  glm::vec3 sz = s.bounds.size();
  o << "bounds:      [" << s.bounds.lo.x << ", " << s.bounds.lo.y << ", " << s.bounds.lo.z << "] .. ["
    << s.bounds.hi.x << ", " << s.bounds.hi.y << ", " << s.bounds.hi.z << "]"
    << (s.sourceUp == UpAxis::Y ? "" : " (shown Y-up: the coordinates a 3d: or plane: focus takes)") << "\n";
  o << "size:        " << sz.x << " x " << sz.y << " x " << sz.z << " (diameter " << s.diameter() << ")\n";
  std::map<std::string, int> materials;
  for (const auto& c : s.components) materials[c.materialName]++;
  o << "materials:   " << materials.size() << "\n";
  if (listComponents) {
    o << "\ncomponents (name / mesh / material / triangles):\n";
    for (const auto& c : s.components)
      o << "  " << c.name << " / " << c.meshName << " / " << c.materialName << " / " << c.indexCount / 3
        << (c.hasMaterialColour ? "" : " (no colour)") << "\n";
    o << "\nmaterials (name: components):\n";
    for (const auto& [name, n] : materials) o << "  " << (name.empty() ? "(none)" : name) << ": " << n << "\n";
  }
  return o.str();
}

}  // namespace sf::scene
