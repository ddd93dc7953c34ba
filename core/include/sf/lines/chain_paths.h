// Chaining feature edges into line paths (Cole et al. 2006, §3.3: "line paths" are what the
// item and priority buffers identify; a roofline must be one path, not forty segments).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "sf/lines/line_paths.h"

namespace sf::lines {

// One feature edge between two welded vertices (indices into a position array).
struct FeatureEdge {
  std::uint32_t v0 = 0, v1 = 0;
  std::uint8_t kind = 0;                   // EdgeKind mask
  std::uint32_t component = kNoComponent;  // paths never continue across components
};

struct ChainOptions {
  // A path continues through a vertex only where it turns by less than this (the angle between
  // the incoming and the outgoing direction; 0 = straight on). The corners of a box (90°) end
  // paths; the facets of a tessellated arc (a few degrees) do not.
  float maxTurnDeg = 40.f;
  // Also continue through vertices where three or more edges meet, pairing the straightest
  // continuations first (a ridge passes straight through the point where a gable meets it).
  // Off: paths continue only through vertices of valence 2, as in the design notes.
  bool chainThroughJunctions = true;

  bool operator==(const ChainOptions&) const = default;
};

// Edges that join the same two vertices collapse to one (their kinds OR-ed) before chaining, so
// an authored edge on a crease or coincident duplicate geometry yields one path.
// Degenerate edges (v0 == v1, or zero length) are dropped.
// pathOfEdge, when given, receives for each input edge the index of the path it went into
// (~0u for dropped degenerate edges).
LinePaths chainEdges(std::span<const FeatureEdge> edges, std::span<const glm::vec3> vertices,
                     const ChainOptions& opt = {},
                     std::vector<std::uint32_t>* pathOfEdge = nullptr);

}  // namespace sf::lines
