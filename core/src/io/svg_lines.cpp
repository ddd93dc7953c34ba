#include "sf/io/svg_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sf/base/atomic_file.h"

namespace sf::io {

namespace {
std::string hexColour(const glm::vec3& c) {
  char b[8];
  auto ch = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
  std::snprintf(b, sizeof b, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
  return b;
}
void appendPoint(std::string& s, const glm::vec2& p) {
  char b[48];
  std::snprintf(b, sizeof b, "%.2f,%.2f ", static_cast<double>(p.x), static_cast<double>(p.y));
  s += b;
}
}  // namespace

std::string linesToSvg(std::span<const SvgStroke> strokes, const SvgLinesOptions& opt) {
  std::string out;
  out.reserve(4096 + strokes.size() * 160);
  char b[256];
  std::snprintf(b, sizeof b,
                "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n",
                opt.width, opt.height, opt.width, opt.height);
  out += b;
  if (opt.background) {
    std::snprintf(b, sizeof b, "<rect width=\"100%%\" height=\"100%%\" fill=\"%s\"/>\n", hexColour(*opt.background).c_str());
    out += b;
  }
  std::snprintf(b, sizeof b,
                "<g fill=\"none\" stroke=\"%s\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n",
                hexColour(opt.colour).c_str());
  out += b;
  const float ws = std::max(opt.widthStepPx, 1e-3f), os = std::max(opt.opacityStep, 1e-3f);
  for (const SvgStroke& st : strokes) {
    const std::size_t n = std::min({st.points.size(), st.widthPx.size(), st.opacity.size()});
    std::size_t i = 0;
    while (i + 1 < n) {
      auto qw = [&](std::size_t k) { return std::lround(0.5f * (st.widthPx[k] + st.widthPx[k + 1]) / ws); };
      auto qo = [&](std::size_t k) { return std::lround(0.5f * (st.opacity[k] + st.opacity[k + 1]) / os); };
      const long w = qw(i), o = qo(i);
      std::size_t j = i + 1;
      while (j + 1 < n && qw(j) == w && qo(j) == o) ++j;
      const float op = std::min(1.f, static_cast<float>(o) * os);
      if (op >= opt.minOpacity && w > 0) {
        std::string pts;
        for (std::size_t k = i; k <= j; ++k) appendPoint(pts, st.points[k]);
        pts.pop_back();
        std::snprintf(b, sizeof b, "<polyline stroke-width=\"%.2f\" stroke-opacity=\"%.2f\" points=\"",
                      static_cast<double>(static_cast<float>(w) * ws), static_cast<double>(op));
        out += b;
        out += pts;
        out += "\"/>\n";
      }
      i = j;
    }
  }
  out += "</g>\n</svg>\n";
  return out;
}

Status writeLinesSvg(const std::filesystem::path& path, std::span<const SvgStroke> strokes,
                     const SvgLinesOptions& opt) {
  return writeFileAtomic(path, linesToSvg(strokes, opt));
}

}  // namespace sf::io
