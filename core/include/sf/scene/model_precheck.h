// Checks a model file's bytes before Assimp sees them: Assimp 5.2 trusts what a file declares
// (counts, indices, nesting), so a hostile file can crash it, hang it, make it allocate
// gigabytes, or be silently clamped into garbage. Each check is a cheap scan of the text or the
// binary layout; errors name the file and, where there is one, the line or field.
//
//   content vs extension   a .gltf holding PLY, a .ply holding JSON, ... are refused
//   glTF / GLB             node graph depth and cycles, buffers and their sizes, accessor bounds,
//                          index values against the POSITION count, buffer/image files it names
//   COLLADA                <node> nesting depth, element depth, absurd counts and indices
//   PLY                    end_header within 64 KB, counts against the file length, face indices
//   OFF                    header counts against the file length, face indices (file:LINE)
//   STL                    binary size 84 + 50 n, else ASCII "solid"
//   OBJ                    mtllib files stay inside the model's folder and are regular files
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sf/base/result.h"
#include "sf/scene/scene.h"

namespace sf::scene {

inline constexpr int kMaxNodeDepth = 256;  // node hierarchies deeper than this are refused

// All the checks above for the file at `path` whose whole content is `bytes`.
Status precheckModel(const std::filesystem::path& path, std::string_view bytes);

// The files the model names that change what it imports as (OBJ mtllib and the textures the
// MTL names, glTF buffers and images, COLLADA <init_from> images), for the content key. A
// file that is named but missing is left out (a missing texture is tolerated); one that escapes
// the model's folder or is not a regular file is an error.
Result<std::vector<std::filesystem::path>> referencedFiles(const std::filesystem::path& path,
                                                           std::string_view bytes);

// An OBJ's material libraries that are absent (`mtllib missing.mtl`), as the file names them, and
// the materials its present libraries define. Other formats: none. Errors as referencedFiles'.
struct MissingMaterials {
  std::vector<std::string> libraries;
  std::set<std::string> defined;  // `newmtl` names
};
Result<MissingMaterials> missingMaterialLibraries(const std::filesystem::path& path, std::string_view bytes);
// Adds one warning per missing library to s.warnings ("<model>: material library missing.mtl not
// found; using the palette") and drops the grey colours Assimp invents for the materials no
// present library defines, so that the palette colours those components.
void applyMissingMaterials(Scene& s, const std::filesystem::path& path, const MissingMaterials& m);

// A file a model names, tolerated when missing: nullopt when neither `ref` (resolved against the
// referrer's folder) nor its bare file name beside the referrer exists; an error when it exists
// but escapes the folder (absolute, "..", a symlink out; unless --allow-external-files) or is not
// a regular file (a FIFO, /dev/stdin); else its path.
Result<std::optional<std::filesystem::path>> presentReferencedFile(const std::filesystem::path& referrer,
                                                                   std::string_view ref,
                                                                   std::string_view what);

}  // namespace sf::scene
