// stylefocus-studio's document (issue 14): everything a session edits, as one copyable value
// with a lossless JSON form — the undo history stores it, the autosave writes it, a script's
// expected result compares it. No GL, no ImGui, no file I/O beyond what is named.
//   Scene mode (Cole et al. 2006 §3.1): the scene file being edited — model, camera, focus (one
//     click for the focal point), style and its overrides, keyframes of a focus pull.
//   Image mode (Chen et al. §IV.B): a photo or video, its importance (saliency, gradients drawn
//     by two points, painted strokes), the ordered styles with their levels E_i and settings.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "sf/base/result.h"
#include "sf/io/scene_file.h"

namespace sf::studio {

enum class Mode { Scene, Image };
const char* modeName(Mode m);  // "scene", "image"

// A stroke painted on the image (Chen et al. §IV.B, eq. 7): its centre line in image pixels,
// its radius and the style it asks for (an index into ImageDoc::styles).
struct PaintStroke {
  std::vector<glm::vec2> points;
  float radiusPx = 24.f;
  int style = 0;
  bool operator==(const PaintStroke&) const = default;
};

struct ImageDoc {
  std::string input;                       // photo or video path (absolute)
  // Importance sources in `stylefocus compose --importance` syntax, combined in order:
  // "saliency", "radial:X0,Y0,X1,Y1", "linear:...", "symmetric:...". Painted strokes are kept
  // apart (below) and join as one "strokes:" source when composing.
  std::vector<std::string> importance{"saliency"};
  std::vector<PaintStroke> strokes;
  std::vector<std::string> styles{"original", "desaturate", "lines"};  // S_0 (most important) first
  std::vector<float> levels;               // E_0 > ... > E_{N-1}; empty: evenly spaced
  nlohmann::json set = nlohmann::json::object();  // compose style key -> value (checked by the tables)
  std::string combine = "multiply";
  std::string refine = "none";
  float centrePrior = 0.3f;
  bool operator==(const ImageDoc&) const = default;
};

// The levels E_i the document's styles are composed at: its own, or evenly spaced.
std::vector<float> levelsOf(const ImageDoc& d);

struct Document {
  Mode mode = Mode::Scene;
  io::SceneFile scene;   // Scene mode; the embedded default scene when nothing was opened
  ImageDoc image;        // Image mode
  double time = 0;       // the timeline's playhead, seconds
  std::filesystem::path path;  // the file it was opened from or last saved to (empty: none)
  bool operator==(const Document& o) const;
};

// The document a fresh studio starts with: Scene mode, the embedded default scene.
Result<Document> defaultDocument();

// `path` relative to `dir` (both made absolute) where they share a root, else absolute: how a
// saved file names the files it refers to (a scene's model, a composition's photo).
std::string pathRelativeTo(const std::filesystem::path& path, const std::filesystem::path& dir);

// The scene as saved to `file` (what the studio's "save" hands io::saveSceneFile): a relative
// model path, and a style given as a relative file, rewritten relative to file's folder
// (absolute ones stay); baseDir that folder. Path arithmetic only, no file is read.
io::SceneFile sceneForFile(const io::SceneFile& s, const std::filesystem::path& file);

// Image mode's fields as JSON (the session's "image", a composition file's body) and back;
// errors start "<what>: ".
nlohmann::json imageDocToJson(const ImageDoc& d);
Result<ImageDoc> imageDocFromJson(const nlohmann::json& j, const std::string& what);

nlohmann::json documentToJson(const Document& d);
// `where` names the source in errors ("session.json").
Result<Document> documentFromJson(const nlohmann::json& j, const std::string& where);

}  // namespace sf::studio
