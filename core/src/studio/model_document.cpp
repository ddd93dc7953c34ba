// stylefocus-studio's document as JSON (issue 14; beyond the papers): the scene in the scene
// file's own form (io::sceneFileToJson / parseSceneFile, so focus, camera, overrides and
// keyframes round-trip exactly), the image mode's fields, the mode, the playhead and the path.
#include "sf/studio/document.h"

#include <cmath>

#include "model_checks.h"
#include "sf/base/params.h"
#include "sf/compose/levels.h"

namespace sf::studio {
namespace fs = std::filesystem;
using nlohmann::json;

const char* modeName(Mode m) { return m == Mode::Image ? "image" : "scene"; }

bool Document::operator==(const Document& o) const { return documentToJson(*this) == documentToJson(o); }

std::vector<float> levelsOf(const ImageDoc& d) {
  return d.levels.empty() ? compose::evenLevels(static_cast<int>(d.styles.size())) : d.levels;
}

Result<Document> defaultDocument() {
  SF_ASSIGN(io::SceneFile s, io::sceneOrModel(""));
  Document d;
  d.scene = std::move(s);
  return d;
}

std::string pathRelativeTo(const fs::path& path, const fs::path& dir) {
  if (path.empty()) return {};
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec).lexically_normal();
  if (ec) return path.string();
  const fs::path base = fs::absolute(dir, ec).lexically_normal();
  if (ec || abs.root_path() != base.root_path()) return abs.string();
  const fs::path rel = abs.lexically_relative(base);
  return rel.empty() ? abs.string() : rel.generic_string();
}

namespace {

// A relative path (to `oldDir`) made relative to `newDir`; an absolute path stays as it is.
std::string rebased(const fs::path& p, const fs::path& oldDir, const fs::path& newDir) {
  return p.is_absolute() ? p.string() : pathRelativeTo(oldDir / p, newDir);
}

}  // namespace

json imageDocToJson(const ImageDoc& d) {
  json j;
  j["input"] = d.input;
  j["importance"] = d.importance;
  j["strokes"] = json::array();
  for (const auto& s : d.strokes) {
    json pts = json::array();
    for (const auto& p : s.points) pts.push_back({sf::detail::floatJson(p.x), sf::detail::floatJson(p.y)});
    j["strokes"].push_back({{"points", pts}, {"radius_px", sf::detail::floatJson(s.radiusPx)}, {"style", s.style}});
  }
  j["styles"] = d.styles;
  j["levels"] = json::array();
  for (float e : d.levels) j["levels"].push_back(sf::detail::floatJson(e));
  j["set"] = d.set;
  j["combine"] = d.combine;
  j["refine"] = d.refine;
  j["centre_prior"] = sf::detail::floatJson(d.centrePrior);
  return j;
}

namespace {

Result<std::vector<std::string>> stringList(const detail::Args& a, const std::string& field) {
  SF_ASSIGN(const json* v, a.need(field));
  if (!v->is_array()) return a.error(field, "expected a list of strings");
  std::vector<std::string> out;
  for (const auto& s : *v) {
    if (!s.is_string()) return a.error(field, "expected a list of strings, got " + sf::detail::shortDump(s));
    out.push_back(s.get<std::string>());
  }
  return out;
}

}  // namespace

Result<ImageDoc> imageDocFromJson(const json& j, const std::string& what) {
  const detail::Args a(what, j);
  SF_TRY(a.only({"input", "importance", "strokes", "styles", "levels", "set", "combine", "refine", "centre_prior"}));
  ImageDoc d;
  SF_ASSIGN(const json* input, a.need("input"));
  if (!input->is_string()) return a.error("input", "expected a path (a string)");
  d.input = input->get<std::string>();
  SF_ASSIGN(d.importance, stringList(a, "importance"));
  SF_ASSIGN(d.styles, stringList(a, "styles"));
  SF_ASSIGN(d.levels, detail::floatList(a, "levels", 0, 1));
  SF_ASSIGN(const json* strokes, a.need("strokes"));
  if (!strokes->is_array()) return a.error("strokes", "expected a list of strokes");
  for (std::size_t i = 0; i < strokes->size(); ++i) {
    const detail::Args s(a.what() + ": strokes[" + std::to_string(i) + "]", (*strokes)[i]);
    SF_TRY(s.only({"points", "radius_px", "style"}));
    PaintStroke p;
    SF_ASSIGN(p.points, detail::pointList(s, "points"));
    SF_ASSIGN(double r, s.number("radius_px", 1e-3, 1e6));
    p.radiusPx = static_cast<float>(r);
    SF_ASSIGN(std::size_t st, s.index("style", d.styles.size()));
    p.style = static_cast<int>(st);
    d.strokes.push_back(std::move(p));
  }
  SF_ASSIGN(const json* set, a.need("set"));
  d.set = *set;
  SF_ASSIGN(d.combine, a.text("combine"));
  SF_ASSIGN(d.refine, a.text("refine"));
  SF_ASSIGN(double cp, a.number("centre_prior", 0, 1));
  d.centrePrior = static_cast<float>(cp);
  SF_TRY(detail::checkImageDoc(d, a.what()));
  return d;
}

io::SceneFile sceneForFile(const io::SceneFile& s, const fs::path& file) {
  io::SceneFile out = s;
  const fs::path dir = file.parent_path();
  out.model = rebased(s.model, s.baseDir, dir);
  const bool styleFile = s.style.find('/') != std::string::npos || s.style.find(".json") != std::string::npos;
  if (styleFile) out.style = rebased(s.style, s.baseDir, dir);
  out.baseDir = dir;
  return out;
}

json documentToJson(const Document& d) {
  json j;
  j["mode"] = modeName(d.mode);
  j["scene"] = json::parse(io::sceneFileToJson(d.scene));
  j["scene_dir"] = d.scene.baseDir.string();
  j["image"] = imageDocToJson(d.image);
  j["time"] = d.time;
  j["path"] = d.path.string();
  return j;
}

Result<Document> documentFromJson(const json& j, const std::string& where) {
  const detail::Args a(where, j);
  SF_TRY(a.only({"mode", "scene", "scene_dir", "image", "time", "path"}));
  Document d;
  SF_ASSIGN(std::string mode, a.text("mode"));
  if (mode != "scene" && mode != "image") return a.error("mode", "expected \"scene\" or \"image\", got \"" + mode + "\"");
  d.mode = mode == "image" ? Mode::Image : Mode::Scene;
  SF_ASSIGN(const json* dir, a.need("scene_dir"));
  if (!dir->is_string()) return a.error("scene_dir", "expected a path (a string)");
  SF_ASSIGN(const json* scene, a.need("scene"));
  auto s = io::parseSceneFile(scene->dump(), where + ": scene", dir->get<std::string>());
  if (!s.ok()) return s.error();
  d.scene = std::move(*s);
  SF_ASSIGN(const json* image, a.need("image"));
  SF_ASSIGN(d.image, imageDocFromJson(*image, where + ": image"));
  SF_ASSIGN(d.time, a.number("time", 0, 1e9));
  SF_ASSIGN(const json* path, a.need("path"));
  if (!path->is_string()) return a.error("path", "expected a path (a string)");
  d.path = path->get<std::string>();
  return d;
}

}  // namespace sf::studio
