// Chen et al., §V.B: spatially varying styles. Each style's kernel scales with the style's
// weight W_i(x) from eq. 8 and vanishes where the weight is zero, which is what removes the
// ghosting of a blend of globally filtered images (the paper's Fig. 4).
//
// Every style's tunable parameters are declared once below (key, type, default, range, unit,
// help); the option structs, `--set style.key=value`, JSON and `stylefocus params` derive from
// those tables.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sf/base/params.h"
#include "sf/base/result.h"

namespace sf::compose {

enum class StyleKind { Original, Desaturate, Enhance, Smooth, Bilateral, Lines, Quantize };

// "original", "desaturate", ... (the names the CLI takes).
const char* styleName(StyleKind k);
std::vector<std::string> styleNames();
// The names of `kinds`, in their order (what a strokes file may call them).
std::vector<std::string> styleNames(const std::vector<StyleKind>& kinds);
// Parses one name (a few aliases: "gaussian", "blur" -> smooth; "dog", "xdog" -> lines;
// "toon" -> quantize); the error lists the valid names and the nearest one.
Result<StyleKind> parseStyle(const std::string& name);
// "original,desaturate,lines" -> kinds; at least one.
Result<std::vector<StyleKind>> parseStyleList(const std::string& text,
                                              const std::string& where = "--styles");

// The UI sections: one per style, named as the style. None of these is read by the live
// renderer, so what they invalidate stays at the default and the docs leave it out.
inline constexpr ParamMeta kDesaturateGroup{"desaturate"};
inline constexpr ParamMeta kEnhanceGroup{"enhance"};
inline constexpr ParamMeta kSmoothGroup{"smooth"};
inline constexpr ParamMeta kBilateralGroup{"bilateral"};
inline constexpr ParamMeta kLinesGroup{"lines"};
inline constexpr ParamMeta kQuantizeGroup{"quantize"};
inline constexpr ParamMeta kComposeGroup{"compose"};  // the composition itself, not one style

// X(type, member, key, default, lo, hi, unit, meta, help): one line per parameter.
#define SF_DESATURATE_PARAMS(X)                                                                     \
  X(float, amount, "desaturate.amount", 1.f, 0, 1, "", kDesaturateGroup,                            \
    "fraction of the CIE Lab chroma (a*, b*) removed; L* is kept (0 = identity, 1 = grey)")
#define SF_ENHANCE_PARAMS(X)                                                                        \
  X(float, amount, "enhance.amount", 1.2f, 0, 5, "", kEnhanceGroup.soft(0, 3),                      \
    "unsharp-mask gain: out = I + amount * (I - G_sigma * I) (0 = identity)")                       \
  X(float, sigmaPx, "enhance.sigma_px", 2.5f, 0, 10, "px", kEnhanceGroup.soft(0, 6),                \
    "Gaussian sigma of the unsharp mask at full weight; scales with the weight")
#define SF_SMOOTH_PARAMS(X)                                                                         \
  X(float, sigmaPx, "smooth.sigma_px", 5.f, 0, 16, "px", kSmoothGroup.soft(0, 10),                  \
    "Gaussian sigma at full weight; scales with the weight (0 = identity)")
#define SF_BILATERAL_PARAMS(X)                                                                      \
  X(int, diameterPx, "bilateral.diameter_px", 9, 0, 25, "px", kBilateralGroup.soft(0, 15),          \
    "filter diameter at full weight; scales with the weight (below 3 = identity)")                  \
  X(float, sigmaColor, "bilateral.sigma_color", 35.f, 1, 255, "8-bit levels", kBilateralGroup.soft(5, 120).log(), \
    "range sigma: colour differences above this are preserved as edges")                            \
  X(int, passes, "bilateral.passes", 1, 1, 4, "", kBilateralGroup, "iterations of the filter (more = flatter)")
#define SF_LINES_PARAMS(X)                                                                          \
  X(float, sigmaPx, "lines.sigma_px", 1.2f, 0, 5, "px", kLinesGroup.soft(0, 3),                     \
    "DoG centre sigma at full weight; scales with the weight, so lines thin out")                   \
  X(float, k, "lines.k", 1.6f, 1.1f, 5, "", kLinesGroup.soft(1.1f, 3), "surround sigma = k * centre sigma") \
  X(float, tau, "lines.tau", 0.98f, 0.8f, 1, "", kLinesGroup, "DoG sensitivity: D = G_s - tau * G_ks") \
  X(float, epsilon, "lines.epsilon", -0.008f, -0.2f, 0.2f, "", kLinesGroup.soft(-0.05, 0.05),       \
    "threshold on D (line where D < epsilon)")                                                      \
  X(bool, xdog, "lines.xdog", false, 0, 1, "", kLinesGroup,                                         \
    "XDoG soft threshold 1 + tanh(phi (D - epsilon)) instead of a hard one")                        \
  X(float, phi, "lines.phi", 40.f, 1, 500, "", kLinesGroup.soft(5, 200).log(), "XDoG sharpness of the soft threshold") \
  X(float, paperMix, "lines.paper_mix", 0.f, 0, 1, "", kLinesGroup,                                 \
    "background under the lines: 0 = paper colour, 1 = the image itself")                           \
  X(float, tone, "lines.tone", 0.9f, 0, 1, "", kLinesGroup,                                         \
    "tone wash under the lines: paper * ((1 - tone) + tone * L), L the luminance smoothed at the "  \
    "DoG centre sigma (0 = plain paper; 1 = the full tonal range)")                                 \
  X(float, minFragment, "lines.min_fragment", 10.f, 0, 50, "sigma^2", kLinesGroup.soft(0, 30),      \
    "line fragments (8-connected) smaller than this * sigma^2 px are dropped (0 = keep specks)")    \
  X(glm::vec3, ink, "lines.ink", glm::vec3(0.08f), 0, 1, "rgb", kLinesGroup, "line colour")         \
  X(glm::vec3, paper, "lines.paper", glm::vec3(1.f), 0, 1, "rgb", kLinesGroup, "paper colour")      \
  X(std::string, source, "lines.source", "image", "image|geometry|both", 0, "", kLinesGroup,        \
    "what the lines are found in: the image's luminance, a render's normals and depth, or both")
#define SF_QUANTIZE_PARAMS(X)                                                                       \
  X(int, levels, "quantize.levels", 6, 2, 64, "", kQuantizeGroup.soft(2, 16), "number of lightness bands (toon look)") \
  X(float, sharpness, "quantize.sharpness", 12.f, 0, 100, "", kQuantizeGroup.soft(0, 40),           \
    "softness of the band edges (Winnemoller's phi_q; larger = harder)")                            \
  X(float, sigmaPx, "quantize.sigma_px", 2.f, 0, 8, "px", kQuantizeGroup.soft(0, 4),                \
    "pre-smoothing of lightness at full weight; scales with the weight")
// How the composition treats the order of the styles (docs/compose.md).
#define SF_COMPOSITION_PARAMS(X)                                                                    \
  X(bool, monotonic, "compose.monotonic", true, 0, 1, "", kComposeGroup,                            \
    "colour only falls with importance: a style after a desaturating one in the order inherits "    \
    "its desaturation (false = each style as it is, colour may come back at lower importance)")

#define SF_PARAM_FIELD_(type, name, key, def, lo, hi, unit, meta, help) type name = def;
struct DesaturateOptions { SF_DESATURATE_PARAMS(SF_PARAM_FIELD_) };
struct EnhanceOptions { SF_ENHANCE_PARAMS(SF_PARAM_FIELD_) };
struct SmoothOptions { SF_SMOOTH_PARAMS(SF_PARAM_FIELD_) };
struct BilateralOptions { SF_BILATERAL_PARAMS(SF_PARAM_FIELD_) };
struct LinesOptions { SF_LINES_PARAMS(SF_PARAM_FIELD_) };
struct QuantizeOptions { SF_QUANTIZE_PARAMS(SF_PARAM_FIELD_) };
struct CompositionOptions { SF_COMPOSITION_PARAMS(SF_PARAM_FIELD_) };
#undef SF_PARAM_FIELD_

const ParamTable<DesaturateOptions>& desaturateParams();
const ParamTable<EnhanceOptions>& enhanceParams();
const ParamTable<SmoothOptions>& smoothParams();
const ParamTable<BilateralOptions>& bilateralParams();
const ParamTable<LinesOptions>& linesParams();
const ParamTable<QuantizeOptions>& quantizeParams();
const ParamTable<CompositionOptions>& compositionParams();

// The options of every style (a style used twice shares its options), and the composition's
// own (`compose.*`).
struct StyleSettings {
  DesaturateOptions desaturate;
  EnhanceOptions enhance;
  SmoothOptions smooth;
  BilateralOptions bilateral;
  LinesOptions lines;
  QuantizeOptions quantize;
  CompositionOptions compose;
};

// `--set lines.sigma_px=2`: routes the key to its style's table. Unknown keys get a
// "did you mean" over every style key.
Status setStyleParam(StyleSettings& s, const std::string& key, const std::string& value);
// "key=value" (as given to --set).
Status setStyleParam(StyleSettings& s, const std::string& assignment);
// Every style parameter (for `stylefocus params` and docs).
std::vector<ParamInfo> allStyleParams();
nlohmann::json styleSettingsToJson(const StyleSettings& s);

// What a style reads: the photo (8-bit BGR), and for renders optionally the normals (CV_32FC3
// in [-1, 1] or 8-bit) and depth (CV_32F, any range) for lines from geometry (§V.B).
struct StyleInput {
  cv::Mat image;
  cv::Mat normals;
  cv::Mat depth;
};

// A render's normal or depth layer, when the input has one, feeds the lines too: the source
// "image" becomes "both" ("geometry" stays).
void preferGeometryLines(StyleSettings& settings, const StyleInput& input);

}  // namespace sf::compose
