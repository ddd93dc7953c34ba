// Small procedural scenes for tests, benchmarks and examples.
#pragma once

#include <string>

#include "sf/scene/scene.h"

namespace sf::scene {

// Appends an axis-aligned box as one component (12 triangles, 8 shared vertices, so creases are
// found from the dihedral angle, not from cut seams).
void addBox(Scene& s, const glm::vec3& lo, const glm::vec3& hi, const std::string& name,
            const glm::vec3& colour = glm::vec3(0.8f));

// Appends a closed cylinder along +Y from `base` as one component: `segments` side quads and two
// fans of caps, the side and the caps sharing the rim vertices (so the rims are creases by the
// dihedral angle and the side is curved).
void addCylinder(Scene& s, const glm::vec3& base, float radius, float height, int segments, const std::string& name,
                 const glm::vec3& colour = glm::vec3(0.8f));

// Appends a flat grid in the XZ plane at height y: cellsX × cellsZ quads of shared vertices.
// With componentPerCell each cell is its own component named "<name>_<i>_<j>" (a checkerboard of
// materials); otherwise the whole grid is one component.
void addGrid(Scene& s, const glm::vec3& lo, const glm::vec3& hi, int cellsX, int cellsZ,
             const std::string& name, bool componentPerCell = false);

// Recomputes bounds and smooth vertex normals after edits.
void finalizeScene(Scene& s);

}  // namespace sf::scene
