// Model import through Assimp: glTF/GLB, OBJ+MTL, COLLADA, FBX, 3DS, PLY, OFF, IFC, ... into one
// world-space Scene that keeps node, mesh and material names (the components of a segmentation
// focus), material colours and diffuse textures, and authored line primitives.
#pragma once

#include <filesystem>
#include <optional>

#include "sf/base/result.h"
#include "sf/scene/scene.h"

namespace sf::scene {

struct LoadOptions {
  // Overrides the file's declared up axis (OBJ and PLY carry none; Y is assumed).
  std::optional<UpAxis> upAxis;
  bool loadTextures = true;
  // Use the processed-scene cache in sf::cacheDir() (keyed by path, size, mtime and options).
  bool useCache = true;
};

Result<Scene> loadModel(const std::filesystem::path& path, const LoadOptions& opt = {});

// What was loaded, for `stylefocus info`: counts, bounds, up axis, components, materials.
std::string describeScene(const Scene& s, bool listComponents = true);

}  // namespace sf::scene
