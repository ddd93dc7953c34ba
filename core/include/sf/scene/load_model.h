// Model import through Assimp: glTF/GLB, OBJ+MTL, COLLADA, FBX, 3DS, PLY, OFF, IFC, ... into one
// world-space Scene that keeps node, mesh and material names (the components of a segmentation
// focus), material colours and diffuse textures, and authored line primitives.
//
// Hostile files: the bytes are pre-checked first (model_precheck.h), Assimp then runs in a child
// process (import_isolated.h) so that a crash, hang or runaway allocation inside it becomes an
// Error, and the files the model names must stay inside its folder (input_file.h).
#pragma once

#include <filesystem>
#include <optional>

#include "sf/base/result.h"
#include "sf/scene/scene.h"

namespace sf::scene {

struct LoadOptions {
  // Overrides the file's declared up axis (OBJ, PLY, OFF and STL carry none: it is inferred,
  // up_axis_inference.h).
  std::optional<UpAxis> upAxis;
  bool loadTextures = true;
  // Use the processed-scene cache in sf::cacheDir() (keyed by the content of the model and the
  // files it names, and the options).
  bool useCache = true;
  // Run Assimp in a forked child process (memory-limited, time-limited); false imports in this
  // process (for environments where fork is unwanted).
  bool isolate = true;
  // The isolated import is killed after this long.
  int importTimeoutSeconds = 300;
};

Result<Scene> loadModel(const std::filesystem::path& path, const LoadOptions& opt = {});

// Whether the file's extension is a model format Assimp reads (by name only: nothing is opened).
bool isModelFormat(const std::filesystem::path& path);

// The scene-cache entry loadModel uses for this model's current content and these options
// (an empty path when the cache is off); errors as loadModel's for unreadable input.
Result<std::filesystem::path> sceneCachePath(const std::filesystem::path& path, const LoadOptions& opt = {});

// What was loaded, for `stylefocus info`: counts, bounds, up axis, components, materials.
std::string describeScene(const Scene& s, bool listComponents = true);

// One line for stderr when the up axis was inferred from the geometry against the format's
// convention (what it was inferred as, why, and how to override it); empty otherwise.
std::string upAxisNote(const Scene& s);

}  // namespace sf::scene
