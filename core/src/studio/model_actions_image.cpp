// The image-mode actions (Chen et al. §IV.B: importance from saliency, gradients and painted
// strokes, eq. 7; §IV–V.A: the ordered styles and their levels E_0 > ... > E_{N-1}): the input,
// the importance sources and how they combine, the strokes, the styles and the levels. Strokes
// follow their style through add/move/remove; levels stay by position.
#include <algorithm>
#include <filesystem>

#include "model_action_handlers.h"
#include "sf/compose/levels.h"
#include "sf/importance/importance_spec.h"
#include "sf/importance/map_io.h"
#include "sf/importance/refine.h"

namespace sf::studio::detail {
using nlohmann::json;

namespace {

template <class T>
void eraseAt(std::vector<T>& v, std::size_t i) {
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
}

Status openImage(Document& d, const Args& a) {
  SF_TRY(a.only({"path"}));
  SF_ASSIGN(std::string path, a.text("path"));
  if (!std::filesystem::path(path).is_absolute()) return a.error("path", "must be an absolute path, got \"" + path + "\"");
  d.image.input = path;
  d.mode = Mode::Image;
  d.time = 0;  // a video opens at its first frame
  return okStatus();
}

Status addImportance(Document& d, const Args& a) {
  SF_TRY(a.only({"source"}));
  SF_ASSIGN(std::string source, a.text("source"));
  if (auto spec = importance::parseImportanceSpec(source); !spec.ok()) {
    const std::string& m = spec.error().message;  // "--importance TEXT: ...": the flag is not ours
    const std::string flag = "--importance ";
    return a.error("source", m.rfind(flag, 0) == 0 ? m.substr(flag.size()) : m);
  }
  d.image.importance.push_back(source);
  return okStatus();
}

// {"index": i}: the i-th entry of `list` goes.
template <class T>
Status removeIndexed(std::vector<T>& list, const Args& a) {
  SF_TRY(a.only({"index"}));
  SF_ASSIGN(std::size_t i, a.index("index", list.size()));
  eraseAt(list, i);
  return okStatus();
}

Status removeImportance(Document& d, const Args& a) { return removeIndexed(d.image.importance, a); }

Status setImportanceOptions(Document& d, const Args& a) {
  SF_TRY(a.only({"combine", "refine", "centre_prior"}));
  if (!a.has("combine") && !a.has("refine") && !a.has("centre_prior"))
    return Error{a.what() + ": give at least one of combine, refine, centre_prior"};
  ImageDoc& im = d.image;
  if (a.has("combine")) {
    SF_ASSIGN(im.combine, a.text("combine"));
    if (auto op = importance::parseCombineOp(im.combine); !op.ok()) return a.error("combine", op.error().message);
  }
  if (a.has("refine")) {
    SF_ASSIGN(im.refine, a.text("refine"));
    if (auto r = importance::parseRefine(im.refine); !r.ok()) return a.error("refine", r.error().message);
  }
  if (a.has("centre_prior")) {
    SF_ASSIGN(double c, a.number("centre_prior", 0, 1));
    im.centrePrior = static_cast<float>(c);
  }
  return okStatus();
}

Status addStroke(Document& d, const Args& a) {
  SF_TRY(a.only({"points", "radius_px", "style"}));
  PaintStroke s;
  SF_ASSIGN(s.points, pointList(a, "points"));
  SF_ASSIGN(double r, a.number("radius_px", 0.01, 1e5));
  s.radiusPx = static_cast<float>(r);
  SF_ASSIGN(std::size_t style, a.index("style", d.image.styles.size()));
  s.style = static_cast<int>(style);
  d.image.strokes.push_back(std::move(s));
  return okStatus();
}

Status removeStroke(Document& d, const Args& a) { return removeIndexed(d.image.strokes, a); }

Status addStyle(Document& d, const Args& a) {
  SF_TRY(a.only({"name", "at"}));
  SF_ASSIGN(std::string name, a.text("name"));
  auto canonical = composeStyleName(name);
  if (!canonical.ok()) return a.error("name", canonical.error().message);
  ImageDoc& im = d.image;
  std::size_t at = im.styles.size();
  if (a.has("at")) { SF_ASSIGN(at, a.index("at", im.styles.size() + 1)); }
  im.styles.insert(im.styles.begin() + static_cast<std::ptrdiff_t>(at), *canonical);
  for (auto& s : im.strokes)
    if (s.style >= static_cast<int>(at)) ++s.style;
  if (!im.levels.empty()) {
    // Midway between the neighbours' levels (1 above the first, 0 below the last).
    const float above = at == 0 ? 1.f : im.levels[at - 1];
    const float below = at == im.levels.size() ? 0.f : im.levels[at];
    im.levels.insert(im.levels.begin() + static_cast<std::ptrdiff_t>(at), 0.5f * (above + below));
    if (!compose::checkLevels(im.levels, im.styles.size()).ok()) im.levels.clear();  // no room: evenly spaced
  }
  return okStatus();
}

Status removeStyle(Document& d, const Args& a) {
  SF_TRY(a.only({"index"}));
  ImageDoc& im = d.image;
  SF_ASSIGN(std::size_t i, a.index("index", im.styles.size()));
  if (im.styles.size() == 1) return a.error("index", "the last style cannot be removed (a composition needs one)");
  eraseAt(im.styles, i);
  const int removed = static_cast<int>(i);
  std::erase_if(im.strokes, [&](const PaintStroke& s) { return s.style == removed; });
  for (auto& s : im.strokes)
    if (s.style > removed) --s.style;
  if (!im.levels.empty()) eraseAt(im.levels, i);
  return okStatus();
}

Status moveStyle(Document& d, const Args& a) {
  SF_TRY(a.only({"from", "to"}));
  ImageDoc& im = d.image;
  SF_ASSIGN(std::size_t from, a.index("from", im.styles.size()));
  SF_ASSIGN(std::size_t to, a.index("to", im.styles.size()));
  std::string moved = im.styles[from];
  eraseAt(im.styles, from);
  im.styles.insert(im.styles.begin() + static_cast<std::ptrdiff_t>(to), std::move(moved));
  // Each stroke follows its style to where it went.
  const int f = static_cast<int>(from), t = static_cast<int>(to);
  for (auto& s : im.strokes) {
    if (s.style == f) s.style = t;
    else if (f < t && s.style > f && s.style <= t) --s.style;
    else if (t < f && s.style >= t && s.style < f) ++s.style;
  }
  return okStatus();
}

Status setLevel(Document& d, const Args& a) {
  SF_TRY(a.only({"index", "value"}));
  ImageDoc& im = d.image;
  SF_ASSIGN(std::size_t i, a.index("index", im.styles.size()));
  SF_ASSIGN(double e, a.number("value", 0, 1));
  std::vector<float> levels = levelsOf(im);
  levels[i] = static_cast<float>(e);
  if (Status st = compose::checkLevels(levels, im.styles.size(), a.what() + ": value"); !st.ok()) return st;
  im.levels = std::move(levels);
  return okStatus();
}

Status setLevels(Document& d, const Args& a) {
  SF_TRY(a.only({"levels"}));
  SF_ASSIGN(std::vector<float> levels, floatList(a, "levels", 0, 1));
  if (!levels.empty()) SF_TRY(compose::checkLevels(levels, d.image.styles.size(), a.what() + ": levels"));
  d.image.levels = std::move(levels);
  return okStatus();
}

}  // namespace

const std::vector<ActionHandler>& imageActionHandlers() {
  static const std::vector<ActionHandler> h{
      {"open_image", openImage},     {"add_importance", addImportance}, {"remove_importance", removeImportance},
      {"set_importance_options", setImportanceOptions},
      {"add_stroke", addStroke},     {"remove_stroke", removeStroke},   {"add_style", addStyle},
      {"remove_style", removeStyle}, {"move_style", moveStyle},         {"set_level", setLevel},
      {"set_levels", setLevels}};
  return h;
}

}  // namespace sf::studio::detail
