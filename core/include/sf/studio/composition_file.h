// Image mode's document as a file of its own (issue 14; beyond the papers): a composition —
// the photo or video, its importance sources (saliency, gradients, painted strokes), the styles
// with their levels E_i and settings (Chen et al. §III–IV) — saved by stylefocus-studio and read
// back by it and by `stylefocus compose COMPOSITION.json`, so that a look made by hand reopens
// for editing and renders on any machine. The body is the session's "image" object; the input
// path is kept relative to the file's folder, as a scene file keeps its model.
//   {"format": "stylefocus-composition", "version": 1, "input": "photo.jpg",
//    "styles": ["original", "desaturate", "lines"], "levels": [], "importance": ["saliency"],
//    "strokes": [], "set": {}, "combine": "multiply", "refine": "none", "centre_prior": 0.3}
// Every field but "format", "version" and "input" may be left out (the studio's defaults).
#pragma once

#include <filesystem>
#include <string>

#include "sf/base/result.h"
#include "sf/studio/document.h"

namespace sf::studio {

inline constexpr const char* kCompositionFormat = "stylefocus-composition";

// A .json file whose text names the composition format (as io::isSceneFile tells scene files).
bool isCompositionFile(const std::filesystem::path& path);

// The file's text for `d` saved as `file`: the input relative to the file's folder where both
// share a root (an absolute path otherwise).
std::string compositionFileText(const ImageDoc& d, const std::filesystem::path& file);
// An error, and no file, for a document with no photo or video (Image mode chosen from the View
// menu before anything was opened).
Status saveCompositionFile(const std::filesystem::path& file, const ImageDoc& d);

// The document a composition's text holds, its input resolved against `baseDir` (made absolute).
// Errors name `where` and the line of the field: "look.json:4: levels: ...". The input is not
// opened here.
Result<ImageDoc> parseCompositionFile(const std::string& text, const std::string& where,
                                      const std::filesystem::path& baseDir);
Result<ImageDoc> loadCompositionFile(const std::filesystem::path& file);
// The composition's photo or video can be read (sf/base/input_file.h's checkInputFile): the error
// names both, "look.json: input \"/photos/cat.png\": no such file".
Status checkCompositionInput(const std::filesystem::path& file, const ImageDoc& d);

}  // namespace sf::studio
