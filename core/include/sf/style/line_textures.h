// Procedural stroke textures for the line effects (Cole et al. 2006, §3.2: "the texture of the
// line is interpolated between two textures by E"). Each texture is a tile that wraps along the
// stroke (s follows the stroke's screen arc length, so a still line's texture does not slide) and
// spans the stroke's width across (t = 0 at one edge, 1 at the other). Values are ink coverage.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/style/style.h"

namespace sf::style {

// The texture names in layer order, one per LineTexture (whose value is its layer): solid, ink,
// pencil, chalk, charcoal, dashed (the choices of lines.texture_strong / lines.texture_weak).
const std::vector<std::string>& lineTextureNames();

// One tile: CV_8UC1, `length` texels along the stroke (tileable in that direction), `across`
// texels across it; 255 = full ink. Deterministic (the same bytes on every machine). A value
// outside the enum gives an empty Mat.
cv::Mat makeLineTexture(LineTexture kind, int length = 256, int across = 32);

// The mean ink coverage of a tile of the default size, in [0, 1] (what an SVG stroke, which has
// no texture, takes as its opacity factor); 1 for a value outside the enum.
float lineTextureMean(LineTexture kind);

// Length of one tile along a stroke, in px at 720 lines (scale with the image height).
inline constexpr float kLineTexturePeriodPx = 128.f;

}  // namespace sf::style
