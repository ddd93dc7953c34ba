// Beyond the paper: which way is up, and in what units, for a model whose format says neither
// (OBJ, PLY, OFF, STL). The formats that carry an up axis (COLLADA, glTF, FBX, IFC) keep theirs.
#pragma once

#include <string>
#include <string_view>

#include "sf/scene/scene.h"

namespace sf::scene {

// What a format (and its exporter, named in the header comments) assumes when it says nothing:
// OBJ, PLY and OFF Y-up, STL Z-up (CAD and 3D-printing); an OBJ written by FreeCAD Z-up.
struct UpConvention {
  UpAxis up = UpAxis::Y;
  std::string why;  // "OBJ's convention", "STL's convention (CAD, 3D printing)", ...
};
UpConvention upConvention(std::string_view extension, std::string_view header);

// The geometry's evidence for one axis (X, Y or Z), as fractions.
struct AxisEvidence {
  float flatArea = 0;    // area of faces normal to the axis / all area (floors, roofs, table tops)
  float baseLow = 0;     // area of faces normal to the axis lying at its minimum / the bounding
  float baseHigh = 0;    //   box's cross-section (a model resting on a plane covers it); at its maximum
  float extent = 0;      // the axis's extent / the largest extent
  float score = 0;       // what the axis scores as up (see inferUpAxis)
};

struct UpInference {
  UpAxis up = UpAxis::Y;
  bool fromGeometry = false;  // the geometry overrode the convention (false: it agreed, or was unclear)
  float confidence = 0;       // 0..1: how far the chosen axis leads the next one
  AxisEvidence axis[3];       // X, Y, Z
  std::string reason;         // one clause for `stylefocus info`
};

// Infers the up axis from the triangles, in the file's own coordinates. Evidence: a model resting
// on a ground plane has flat area spread over its footprint at the bottom of the up axis (a base
// plate, a floor slab, a plinth, feet) and not as much at the top (score: the difference, as
// walls at both ends of an axis say nothing), and horizontal faces (floors, roofs, decks, table
// tops) make up more of its area along the up axis than along the others. The sign is the
// convention's unless the flat base is clearly at the other end. When the geometry leads
// another axis only weakly, the convention is kept. Face orientation is not used: the winding
// of game and scan models is not to be trusted.
UpInference inferUpAxis(const Mesh& mesh, const UpConvention& convention);

// A guess at the file's units from its size (file units, largest extent) and format: a model
// 2000 or more units across is taken for millimetres, one under 200 for metres; STL is
// millimetres by convention; between them the guess is "unknown".
struct UnitsGuess {
  UnitsSource source = UnitsSource::Unknown;
  float metresPerUnit = 1.f;  // 1 where unknown
  std::string reason;
};
UnitsGuess guessUnits(const Bounds& bounds, std::string_view extension);

// "millimetres", "centimetres", "metres", "inches", or "" for another scale.
std::string unitName(float metresPerUnit);

}  // namespace sf::scene
