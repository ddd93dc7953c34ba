// SVG export of the stroked runs (beyond the paper; see svg_lines.h). The raster's look, kept:
// round caps and joins as stroke_raster.cpp draws them; a piece's width and opacity are the
// length-weighted means of its segments', which the raster interpolates linearly along each.
// What SVG cannot carry:
//  - the line texture (a tile along the arc length, two mixed by E): a point's opacity here is
//    its alpha times the texture's mean ink coverage there (SvgStroke::ink), so a run holds the
//    raster's ink on average, without its grain (or a dashed texture's dashes);
//  - the raster's MAX where strokes overlap: where two runs cross or meet, SVG composites one
//    over the other (a + b - ab), darker than max(a, b) where both are translucent. Within a
//    split run the pieces share one point; their <g> carries the run's largest opacity as a
//    group opacity, so a joint adds only the pieces' relative opacities (nothing at all when
//    only the width changed).
#include "sf/io/svg_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sf/base/atomic_file.h"

namespace sf::io {

const char* svgGroupName(SvgGroup g) {
  switch (g) {
    case SvgGroup::Silhouette: return "silhouette";
    case SvgGroup::Boundary: return "boundary";
    case SvgGroup::Border: return "border";
    case SvgGroup::Crease: return "crease";
    case SvgGroup::Authored: return "authored";
  }
  return "lines";
}

namespace {
std::string hexColour(const glm::vec3& c) {
  char b[8];
  auto ch = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
  return b;
}
// v with two decimals, trailing zeros and point dropped ("1.5", "2", "0.07").
void appendNumber(std::string& s, double v) {
  char b[32];
  int n = std::snprintf(b, sizeof b, "%.2f", v);
  while (n > 0 && b[n - 1] == '0') --n;
  if (n > 0 && b[n - 1] == '.') --n;
  if (n == 2 && b[0] == '-' && b[1] == '0') n = 1, b[0] = '0';  // "-0.00"
  s.append(b, static_cast<std::size_t>(n));
}
std::string xmlEscaped(const std::string& t) {
  std::string s;
  for (char c : t) switch (c) {
      case '&': s += "&amp;"; break;
      case '<': s += "&lt;"; break;
      case '>': s += "&gt;"; break;
      case '"': s += "&quot;"; break;
      case '\'': s += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 (tab, newline and return are).
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') s += c;
    }
  return s;
}

struct Piece {
  std::size_t first, last;  // point indices, inclusive
  float width, opacity;
};

// The median of v over the points within kFilterRadius of each point (fewer at the ends): a
// step stays where it is, a one- or two-sample flicker goes.
constexpr std::size_t kFilterRadius = 2;
std::vector<float> medianFiltered(const std::vector<float>& v) {
  const std::size_t n = v.size();
  std::vector<float> s(n), win;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k >= kFilterRadius ? k - kFilterRadius : 0, b = std::min(n - 1, k + kFilterRadius);
    win.assign(v.begin() + static_cast<std::ptrdiff_t>(a), v.begin() + static_cast<std::ptrdiff_t>(b + 1));
    std::nth_element(win.begin(), win.begin() + static_cast<std::ptrdiff_t>(win.size() / 2), win.end());
    s[k] = win[win.size() / 2];
  }
  return s;
}

// Consecutive pieces of one stroke: each ends at the last point whose width and opacity are
// within the steps of the piece's first point (at least one segment), and is at least minLen
// long, as is what is left after it; the next starts where it ends.
// The values compared are medians of 5 points (8 px at the default spacing): the degree of
// visibility that scales the opacity flickers by about ±0.05 from sample to sample, which the
// raster draws but which is no step a reader sees, and which would cut a run every few pixels.
std::vector<Piece> splitStroke(const SvgStroke& st, std::size_t n, float ws, float os, float minLen) {
  std::vector<float> op(n), w(st.widthPx.begin(), st.widthPx.begin() + static_cast<std::ptrdiff_t>(n));
  for (std::size_t k = 0; k < n; ++k) op[k] = st.opacity[k] * (k < st.ink.size() ? st.ink[k] : 1.f);
  const std::vector<float> sw = medianFiltered(w), so = medianFiltered(op);
  std::vector<double> arc(n, 0.0);  // length from the first point
  for (std::size_t k = 1; k < n; ++k) arc[k] = arc[k - 1] + glm::distance(st.points[k - 1], st.points[k]);
  // The run's first and last minLen fade in and out with the degree of visibility: no cut is
  // decided there, and the first piece is compared with its first point past them.
  auto inner = [&](std::size_t k) { return arc[k] >= minLen && arc[n - 1] - arc[k] >= minLen; };
  std::vector<Piece> pieces;
  std::size_t i = 0;
  while (i + 1 < n) {
    std::size_t r = i + 1;  // after a cut, the point past it (which made it)
    if (i == 0)
      while (r + 1 < n && arc[r] < minLen) ++r;
    std::size_t j = i + 1;
    // A cut at j needs minLen behind it in this piece and before the run's end.
    while (j + 1 < n && (!inner(j + 1) || (std::abs(sw[j + 1] - sw[r]) <= ws && std::abs(so[j + 1] - so[r]) <= os) ||
                         arc[j] - arc[i] < minLen || arc[n - 1] - arc[j] < minLen))
      ++j;
    double len = 0, ww = 0, o = 0, wu = 0, ou = 0;
    for (std::size_t k = i; k < j; ++k) {
      const double l = glm::distance(st.points[k], st.points[k + 1]);
      const double mw = 0.5 * (w[k] + w[k + 1]), mo = 0.5 * (op[k] + op[k + 1]);
      len += l, ww += l * mw, o += l * mo, wu += mw, ou += mo;
    }
    const double segs = static_cast<double>(j - i);
    pieces.push_back({i, j, static_cast<float>(len > 1e-6 ? ww / len : wu / segs),
                      static_cast<float>(std::clamp(len > 1e-6 ? o / len : ou / segs, 0.0, 1.0))});
    i = j;
  }
  return pieces;
}

// ` NAME="V"`, left out where V is 1 to two decimals.
void appendOpacity(std::string& out, const char* name, float v) {
  if (std::lround(v * 100.f) >= 100) return;
  out += ' ';
  out += name;
  out += "=\"";
  appendNumber(out, v);
  out += '"';
}

// stroke-width and stroke-opacity, the points as "M x y L x y x y ...".
void appendPath(std::string& out, const SvgStroke& st, const Piece& p, float opacity, const char* indent) {
  out += indent;
  out += "<path stroke-width=\"";
  appendNumber(out, p.width);
  out += '"';
  appendOpacity(out, "stroke-opacity", opacity);
  out += " d=\"M";
  for (std::size_t k = p.first; k <= p.last; ++k) {
    if (k == p.first + 1) out += 'L';
    else if (k > p.first) out += ' ';
    appendNumber(out, st.points[k].x);
    out += ' ';
    appendNumber(out, st.points[k].y);
  }
  out += "\"/>\n";
}
}  // namespace

std::string linesToSvg(std::span<const SvgStroke> strokes, const SvgLinesOptions& opt, SvgCounts* counts) {
  std::string out;
  out.reserve(4096 + strokes.size() * 200);
  char b[256];
  std::snprintf(b, sizeof b,
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n",
                opt.width, opt.height, opt.width, opt.height);
  out += b;
  if (!opt.title.empty()) out += "<title>" + xmlEscaped(opt.title) + "</title>\n";
  if (opt.background) {
    std::snprintf(b, sizeof b, "<rect width=\"100%%\" height=\"100%%\" fill=\"%s\"/>\n", hexColour(*opt.background).c_str());
    out += b;
  }
  const float ws = std::max(opt.widthStepPx, 0.f), os = std::max(opt.opacityStep, 0.f);
  SvgCounts c;
  for (int g = 0; g < kSvgGroupCount; ++g) {
    bool open = false;
    for (const SvgStroke& st : strokes) {
      if (static_cast<int>(st.group) != g) continue;
      const std::size_t n = std::min({st.points.size(), st.widthPx.size(), st.opacity.size()});
      if (n < 2) continue;
      if (!open) {
        std::snprintf(b, sizeof b,
                      "<g id=\"%s\" fill=\"none\" stroke=\"%s\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n",
                      svgGroupName(static_cast<SvgGroup>(g)), hexColour(opt.colour).c_str());
        out += b;
        open = true;
      }
      const std::vector<Piece> pieces = splitStroke(st, n, ws, os, std::max(opt.minPiecePx, 0.f));
      ++c.runs;
      c.paths += pieces.size();
      if (pieces.size() == 1) {
        appendPath(out, st, pieces[0], pieces[0].opacity, "");
        continue;
      }
      float top = 0.f;
      for (const Piece& p : pieces) top = std::max(top, p.opacity);
      out += "<g";
      appendOpacity(out, "opacity", top);
      out += ">\n";
      for (const Piece& p : pieces) appendPath(out, st, p, top > 0.f ? p.opacity / top : 0.f, " ");
      out += "</g>\n";
    }
    if (open) out += "</g>\n";
  }
  out += "</svg>\n";
  if (counts) *counts = c;
  return out;
}

Status writeLinesSvg(const std::filesystem::path& path, std::span<const SvgStroke> strokes, const SvgLinesOptions& opt,
                     SvgCounts* counts) {
  return writeFileAtomic(path, linesToSvg(strokes, opt, counts));
}

}  // namespace sf::io
