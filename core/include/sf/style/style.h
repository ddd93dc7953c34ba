// A style: every tunable number of a stylized-focus render, declared once in SF_STYLE_PARAMS.
// From that one table come the Style struct, JSON load/save, `--set key=value`, the studio's
// sliders and `stylefocus params` (see sf/base/params.h).
//
// Cole et al. 2006, §3.1–3.2: the emphasis transfer (d0, d1, e0, e1) plus one four-parameter
// transfer function of emphasis E per effect, and the style's background, paper and colours.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "sf/base/params.h"
#include "sf/base/result.h"

namespace sf::style {

// The values of the enum parameters; the names (in enum order) are what JSON, `--set` and the
// docs use.
enum class LinePriority { Length, SilhouettesFirst };
enum class LineTexture { Solid, Ink, Pencil, Chalk, Charcoal, Dashed };
enum class Palette { Workbench, Pastel, Earth, Illustrator };
enum class ColourSource { Auto, Material, Palette, White };
enum class PaperTexture { None, ColdPress, Rough, Smooth };
enum class Shading { Auto, Flat, Smooth };
constexpr const char* enumChoices(LinePriority) { return "length|silhouettes-first"; }
constexpr const char* enumChoices(LineTexture) { return "solid|ink|pencil|chalk|charcoal|dashed"; }
constexpr const char* enumChoices(Palette) { return "workbench|pastel|earth|illustrator"; }
constexpr const char* enumChoices(ColourSource) { return "auto|material|palette|white"; }
constexpr const char* enumChoices(PaperTexture) { return "none|cold-press|rough|smooth"; }
constexpr const char* enumChoices(Shading) { return "auto|flat|smooth"; }

// The UI sections, each with what a change to its parameters redoes unless a parameter says
// otherwise (.redoes(...)); .soft(lo, hi) is the slider's range, .log() its scale.
inline constexpr ParamMeta kFocus{"Focus", Invalidates::Emphasis};
inline constexpr ParamMeta kColourEffects{"Colour effects", Invalidates::Emphasis};
inline constexpr ParamMeta kModelColours{"Model colours", Invalidates::SceneColours};
inline constexpr ParamMeta kLighting{"Lighting", Invalidates::Shading};
inline constexpr ParamMeta kPaper{"Paper", Invalidates::Emphasis};
inline constexpr ParamMeta kLines{"Lines", Invalidates::Emphasis};
inline constexpr ParamMeta kLineEffects{"Line effects", Invalidates::Emphasis};

// X(type, member, key, default, lo, hi, unit, meta, help). For strings `lo` lists the choices;
// enums take theirs from enumChoices.
#define SF_STYLE_PARAMS(X)                                                                          \
  /* Emphasis: T = clamp((f - d0)/(d1 - d0)), E = (1 - T) e0 + T e1 (§3.1, slip fixed). */          \
  X(float, d0, "focus.d0", 0.05f, 0, 2, "", kFocus.soft(0, 1),                                      \
    "normalised focus distance inside which emphasis is e0")                                        \
  X(float, d1, "focus.d1", 0.45f, 0, 2, "", kFocus.soft(0, 1),                                      \
    "normalised focus distance beyond which emphasis is e1")                                        \
  X(float, e0, "focus.e0", 1.f, 0, 1, "E", kFocus, "emphasis at the focus (the strongest)")         \
  X(float, e1, "focus.e1", 0.f, 0, 1, "E", kFocus, "emphasis far from the focus (the weakest)")     \
  /* Colour effects (§3.2). */                                                                      \
  X(Transfer, desaturation, "desaturation", Transfer(0.f, 1.f, 0.85f, 0.f), 0, 1, "", kColourEffects, \
    "desaturation D(E): 0 keeps the colour, 1 is grey")                                             \
  X(Transfer, fade, "fade", Transfer(0.f, 1.f, 0.6f, 0.f), 0, 1, "", kColourEffects,                \
    "fade F(E) toward the background colour: 0 none, 1 all the way")                                \
  X(Transfer, blur, "blur", Transfer(0.f, 1.f, 4.f, 0.f), 0, 8, "px", kColourEffects.soft(0, 6),    \
    "blur radius B(E) at 720 lines (blends the two nearest of four pre-blurred images)")            \
  /* Model colours and lighting. */                                                                 \
  X(ColourSource, colourSource, "colour.source", ColourSource::Auto, 0, 0, "", kModelColours,       \
    "auto: the file's material colours where it has them, else a palette per component")            \
  X(Palette, palette, "colour.palette", Palette::Illustrator, 0, 0, "", kModelColours,              \
    "the palette for components without colours (illustrator: low chroma, hue per name group, "      \
    "the largest component near-neutral)")                                                          \
  X(float, paletteVariation, "colour.variation", 0.35f, 0, 1, "", kModelColours,                    \
    "how much palette colours vary between components (0 = one colour)")                            \
  X(Shading, shading, "shading.normals", Shading::Auto, 0, 0, "", kLighting,                        \
    "auto: per component, smooth where curved (split at lines.crease_angle_deg), flat where "        \
    "planar; flat: facets everywhere; smooth: the file's vertex normals")                           \
  X(float, lightAzimuthDeg, "light.azimuth_deg", -35.f, -180, 180, "deg", kLighting,                \
    "key light direction around the view axis (0 = from the camera)")                               \
  X(float, lightElevationDeg, "light.elevation_deg", 40.f, -90, 90, "deg", kLighting,               \
    "key light above the view")                                                                     \
  X(float, ambient, "light.ambient", 0.45f, 0, 1, "", kLighting, "ambient light level")             \
  X(float, keyIntensity, "light.key", 0.6f, 0, 2, "", kLighting.soft(0, 1.5), "key light intensity") \
  X(int, quantize, "colour.quantize", 0, 0, 16, "levels", kLighting.soft(0, 8),                     \
    "quantize shading into this many tone levels (0 = off): counters the fog look (Cole §5.1)")     \
  /* Paper and background (§3.2). */                                                                \
  X(glm::vec3, background, "background", glm::vec3(0.97f, 0.96f, 0.93f), 0, 0, "rgb", kPaper,       \
    "background colour (the paper's colour; fade goes toward it)")                                  \
  X(PaperTexture, paperTexture, "paper.texture", PaperTexture::ColdPress, 0, 0, "", kPaper,         \
    "procedural paper texture")                                                                     \
  X(float, paperOpacity, "paper.opacity", 0.35f, 0, 1, "", kPaper, "how strongly the paper grain shows") \
  X(float, paperScale, "paper.scale", 1.f, 0.25f, 4, "", kPaper.log(),                              \
    "paper grain size (1 = natural at 720 lines)")                                                  \
  /* Lines (§3.2–3.3): which feature lines, and the five line effects as transfer functions. */     \
  X(bool, linesEnabled, "lines.enabled", true, 0, 0, "", kLines, "draw feature lines over the colour image") \
  X(glm::vec3, lineColour, "lines.colour", glm::vec3(0.12f, 0.11f, 0.10f), 0, 0, "rgb", kLines, "line colour") \
  X(float, creaseAngleDeg, "lines.crease_angle_deg", 35.f, 1, 179, "deg",                           \
    kLines.soft(10, 90).redoes(Invalidates::FeatureLines), "dihedral angle above which an edge is a crease") \
  X(bool, drawCreases, "lines.creases", true, 0, 0, "", kLines.redoes(Invalidates::LineSelection),  \
    "draw crease edges")                                                                            \
  X(bool, drawBoundaries, "lines.boundaries", true, 0, 0, "", kLines.redoes(Invalidates::LineSelection), \
    "draw boundary edges")                                                                          \
  X(bool, drawBorders, "lines.borders", true, 0, 0, "", kLines.redoes(Invalidates::LineSelection),  \
    "draw borders between components and materials")                                                \
  X(bool, drawAuthored, "lines.authored", true, 0, 0, "", kLines.redoes(Invalidates::LineSelection), \
    "draw line primitives authored in the file")                                                    \
  X(bool, drawSilhouettes, "lines.silhouettes", true, 0, 0, "", kLines.redoes(Invalidates::LineSelection), \
    "draw silhouette edges (per view)")                                                             \
  X(bool, drawMeshDefects, "lines.mesh_defects", false, 0, 0, "", kLines.redoes(Invalidates::FeatureLines), \
    "also draw edges that look like mesh defects: creases of one-vertex bumps, seams and cracks "   \
    "across which the surface goes on (beyond the paper)")                                          \
  X(LinePriority, linePriority, "lines.priority", LinePriority::Length, 0, 0, "", kLines,           \
    "path priority in the priority buffer: 3D length (§3.3), or silhouettes and boundaries first")  \
  X(float, sampleSpacingPx, "lines.sample_spacing_px", 2.f, 0.5f, 8, "px",                          \
    kLines.soft(0.5, 4).log().redoes(Invalidates::LineSelection),                                   \
    "screen spacing of the visibility samples along each path (at 720 lines)")                      \
  X(int, densityWindowPx, "lines.density_window_px", 5, 1, 15, "px", kLines.soft(1, 9),             \
    "the w x w window that measures each sample's degree of visibility (§3.3); 1: the binary test")  \
  X(bool, lineHysteresis, "lines.hysteresis", true, 0, 0, "", kLines,                               \
    "remember each path's visibility between frames to stop popping (beyond the paper)")            \
  X(float, lineTemporalRate, "lines.temporal_rate", 0.084f, 0.01f, 1, "/frame", kLines.soft(0.05, 1).log(), \
    "with lines.hysteresis, the most a path's visibility changes per frame: it settles within ceil(1/rate) frames (12, half a second at 24 fps)") \
  X(Transfer, lineDensity, "line_density", Transfer(0.f, 1.f, 9.f, 1.5f), 0.5, 24, "px",            \
    kLineEffects.soft(0.5, 16).log(),                                                               \
    "density: a line's width in the priority buffer; wide where emphasis is low thins neighbours")  \
  X(Transfer, lineWidth, "line_width", Transfer(0.f, 1.f, 0.8f, 2.0f), 0, 8, "px",                  \
    kLineEffects.soft(0.25, 4).log(), "stroke width")                                               \
  X(Transfer, lineOpacity, "line_opacity", Transfer(0.f, 1.f, 0.35f, 1.f), 0, 1, "", kLineEffects,  \
    "stroke opacity (multiplied by the degree of visibility v)")                                    \
  X(float, outlineOpacity, "lines.outline_opacity", 0.55f, 0, 1, "", kLineEffects,                 \
    "the least opacity of silhouettes and boundaries, whatever the emphasis: the context stays legible") \
  X(float, outlineWidthPx, "lines.outline_width", 1.1f, 0, 8, "px", kLineEffects.soft(0, 4),        \
    "the least width of silhouettes and boundaries, whatever the emphasis")                         \
  X(Transfer, lineTexture, "line_texture", Transfer(0.f, 1.f, 1.f, 0.f), 0, 1, "", kLineEffects,    \
    "blend between lines.texture_strong (0) and lines.texture_weak (1)")                            \
  X(Transfer, lineOvershoot, "line_overshoot", Transfer(0.f, 1.f, 0.f, 0.f), 0, 40, "px",           \
    kLineEffects.soft(0, 16), "extend path ends by this length (the blueprint look)")               \
  X(LineTexture, lineTextureStrong, "lines.texture_strong", LineTexture::Ink, 0, 0, "", kLineEffects, \
    "stroke texture at strong emphasis")                                                            \
  X(LineTexture, lineTextureWeak, "lines.texture_weak", LineTexture::Pencil, 0, 0, "", kLineEffects, \
    "stroke texture at weak emphasis")

struct Style {
#define SF_STYLE_FIELD_(type, member, key, def, lo, hi, unit, meta, help) type member = def;
  SF_STYLE_PARAMS(SF_STYLE_FIELD_)
#undef SF_STYLE_FIELD_
  std::string name = "custom";  // not a parameter: the style's name in files and menus
};

const ParamTable<Style>& styleParams();

// Emphasis disabled: e0 = e1, so every effect sits at one level (the paper's control condition).
bool isUniform(const Style& s);

// JSON: {"format": "stylefocus-style", "version": 1, "name": ..., "params": {...}}.
// Keys missing from "params" keep their defaults; unknown keys and bad values are errors
// naming the file, line, key and nearest valid key.
Result<Style> parseStyle(const std::string& text, const std::string& where);
Result<Style> loadStyleFile(const std::filesystem::path& path);
std::string styleToJson(const Style& s);
Status saveStyleFile(const std::filesystem::path& path, const Style& s);

// Built-in styles live in assets/styles/<name>.json.
std::vector<std::string> builtinStyleNames();
// A built-in name or a file path.
Result<Style> resolveStyle(const std::string& nameOrPath);

}  // namespace sf::style
