// The SVG writer on hand-made runs: one <g> per kind of line in a fixed order, one <path> per run
// while its width and opacity stay within the steps of the path's first point, pieces that share
// a point where they do not (no cut for a flicker, a run's fading ends, or a piece under 6 px),
// the texture's ink folded into the opacity, escaped text.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "sf/io/svg_lines.h"

using namespace sf;

namespace {
// A straight run along x, a point every 2 px, with width and opacity given per point.
io::SvgStroke run(io::SvgGroup g, std::vector<float> width, std::vector<float> opacity, float y = 10.f) {
  io::SvgStroke s;
  s.group = g;
  for (std::size_t i = 0; i < width.size(); ++i) s.points.push_back({2.f * static_cast<float>(i), y});
  s.widthPx = std::move(width);
  s.opacity = std::move(opacity);
  return s;
}
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + what.size())) ++n;
  return n;
}
struct PathEl {
  std::string width, opacity, d;
};
std::vector<PathEl> paths(const std::string& svg) {
  static const std::regex re(R"re(<path stroke-width="([^"]+)"(?: stroke-opacity="([^"]+)")? d="([^"]+)"/>)re");
  std::vector<PathEl> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({(*it)[1], (*it)[2], (*it)[3]});
  return out;
}
// "M0 10L2 10 4 10" -> its first and last coordinate pairs.
std::pair<std::string, std::string> ends(const std::string& d) {
  const std::string body = d.substr(1);
  const std::size_t l = body.find('L');
  const std::string first = body.substr(0, l);
  const std::size_t sp = body.rfind(' ', body.rfind(' ') - 1);
  return {first, body.substr(std::max(sp, l) + 1)};
}
struct Written {
  std::string svg;
  io::SvgCounts counts;
  std::vector<PathEl> paths;
};
Written write(const std::vector<io::SvgStroke>& s, const io::SvgLinesOptions& o = {}) {
  Written w;
  w.svg = io::linesToSvg(s, o, &w.counts);
  w.paths = paths(w.svg);
  return w;
}
std::vector<float> ramp(float from, float step, int n) {
  std::vector<float> v;
  for (int i = 0; i < n; ++i) v.push_back(from + step * static_cast<float>(i));
  return v;
}
std::vector<float> steps(std::vector<std::pair<int, float>> parts) {
  std::vector<float> v;
  for (auto [n, x] : parts) v.insert(v.end(), static_cast<std::size_t>(n), x);
  return v;
}
}  // namespace

TEST(SvgLines, GroupsRunsByKindInAFixedOrderAndLeavesEmptyGroupsOut) {
  const std::vector<io::SvgStroke> s = {run(io::SvgGroup::Crease, {1, 1}, {1, 1}),
                                        run(io::SvgGroup::Silhouette, {2, 2}, {1, 1}),
                                        run(io::SvgGroup::Authored, {1, 1}, {1, 1}),
                                        run(io::SvgGroup::Crease, {1, 1, 1}, {1, 1, 1})};
  io::SvgCounts c;
  const std::string svg = io::linesToSvg(s, {}, &c);
  EXPECT_EQ(c.runs, 4u);
  EXPECT_EQ(c.paths, 4u);
  const std::size_t sil = svg.find("<g id=\"silhouette\""), cr = svg.find("<g id=\"crease\""),
                    au = svg.find("<g id=\"authored\"");
  ASSERT_NE(sil, std::string::npos);
  ASSERT_NE(cr, std::string::npos);
  ASSERT_NE(au, std::string::npos);
  EXPECT_LT(sil, cr);
  EXPECT_LT(cr, au);
  EXPECT_EQ(svg.find("id=\"boundary\""), std::string::npos);
  EXPECT_EQ(svg.find("id=\"border\""), std::string::npos);
  EXPECT_EQ(count(svg.substr(cr, au - cr), "<path"), 2u) << "both creases in the crease group";
  EXPECT_EQ(count(svg, "stroke-linecap=\"round\" stroke-linejoin=\"round\""), 3u) << "as the raster draws";
  EXPECT_EQ(count(svg, "<polyline"), 0u);
}

TEST(SvgLines, ARunIsOnePathWhileWidthAndOpacityStayWithinTheSteps) {
  // Width 1 .. 1.2 and opacity 0.5 .. 0.54 along 11 points: within 0.25 px and 0.04 of the start.
  const auto [svg, c, p] = write({run(io::SvgGroup::Crease, ramp(1.f, 0.02f, 11), ramp(0.5f, 0.0039f, 11))});
  EXPECT_EQ(c.runs, 1u);
  ASSERT_EQ(c.paths, 1u);
  ASSERT_EQ(p.size(), 1u) << svg;
  EXPECT_EQ(p[0].d, "M0 10L2 10 4 10 6 10 8 10 10 10 12 10 14 10 16 10 18 10 20 10") << "every point, as it is";
  EXPECT_EQ(p[0].width, "1.1") << "the length-weighted mean width";
  EXPECT_EQ(p[0].opacity, "0.52") << "the mean opacity";
  EXPECT_EQ(svg.find("<g>"), std::string::npos) << "a run of one path has no group of its own";
}

TEST(SvgLines, SplitsWhereTheWidthStepsAndPiecesShareAPoint) {
  // Width 1 over 0..20 px, then 2 over 22..40 px: two pieces that meet at (20, 10).
  const auto [svg, c, p] = write({run(io::SvgGroup::Border, steps({{11, 1.f}, {10, 2.f}}), steps({{21, 1.f}}))});
  EXPECT_EQ(c.runs, 1u);
  ASSERT_EQ(p.size(), 2u) << svg;
  EXPECT_EQ(c.paths, 2u);
  EXPECT_EQ(p[0].d, "M0 10L2 10 4 10 6 10 8 10 10 10 12 10 14 10 16 10 18 10 20 10");
  EXPECT_EQ(ends(p[1].d).first, "20 10") << "the second piece starts where the first ends";
  EXPECT_EQ(ends(p[1].d).second, "40 10");
  EXPECT_EQ(p[0].width, "1");
  EXPECT_EQ(p[1].width, "1.95") << "the segment across the step counts 1.5";
  EXPECT_TRUE(p[0].opacity.empty() && p[1].opacity.empty()) << "opaque pieces have no stroke-opacity";
  EXPECT_EQ(count(svg, "<g>\n"), 1u) << "the pieces of one run in one group";
  EXPECT_EQ(count(svg, "\n <path"), 2u) << "indented inside it";
}

TEST(SvgLines, AnOpacityStepSplitsAndTheRunsGroupCarriesItsLargestOpacity) {
  const auto [svg, c, p] = write({run(io::SvgGroup::Crease, steps({{21, 1.f}}), steps({{11, 0.2f}, {10, 0.6f}}))});
  EXPECT_EQ(c.paths, 2u);
  EXPECT_NE(svg.find("<g opacity=\"0.58\">"), std::string::npos) << "the second piece's mean: " << svg;
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].opacity, "0.34") << "0.2 of 0.58";
  EXPECT_TRUE(p[1].opacity.empty()) << "the largest piece is the group's opacity";
}

TEST(SvgLines, NoCutForAFlickerOrTheFadeAtARunsEnds) {
  // Opacity 0.5 with a one-sample flicker of +-0.1 every 4 points, fading in and out over the
  // first and last 4 px; width flickering by 0.4 px at single points: one path.
  std::vector<float> o = steps({{25, 0.5f}}), w = steps({{25, 1.f}});
  for (std::size_t k = 3; k < 22; k += 4) o[k] = k % 8 == 3 ? 0.6f : 0.4f;
  for (std::size_t k = 5; k < 22; k += 6) w[k] = 1.4f;
  o[0] = o[24] = 0.1f;
  o[1] = o[23] = 0.3f;
  io::SvgCounts c;
  const std::string svg = io::linesToSvg(std::vector<io::SvgStroke>{run(io::SvgGroup::Crease, w, o)}, {}, &c);
  EXPECT_EQ(c.paths, 1u) << svg;
  // But a step of 0.1 in the middle is seen.
  std::vector<float> o2 = steps({{12, 0.5f}, {13, 0.6f}});
  EXPECT_EQ(paths(io::linesToSvg(std::vector<io::SvgStroke>{run(io::SvgGroup::Crease, steps({{25, 1.f}}), o2)}, {})).size(), 2u);
}

TEST(SvgLines, NoPieceIsShorterThanTheMinimumButARunThatIs) {
  // A step 4 px from the end is no cut (the end piece would be 4 px); a 4 px run is one path.
  io::SvgCounts c;
  io::linesToSvg(std::vector<io::SvgStroke>{run(io::SvgGroup::Crease, steps({{18, 1.f}, {3, 3.f}}), steps({{21, 1.f}})),
                                            run(io::SvgGroup::Crease, {1, 2, 3}, {0.1f, 0.5f, 1.f})},
                 {}, &c);
  EXPECT_EQ(c.runs, 2u);
  EXPECT_EQ(c.paths, 2u);
}

TEST(SvgLines, TheTexturesInkScalesTheOpacity) {
  io::SvgStroke s = run(io::SvgGroup::Crease, {1, 1, 1}, {0.8f, 0.8f, 0.8f});
  s.ink = {0.5f, 0.5f, 0.5f};
  const auto p = paths(io::linesToSvg(std::vector<io::SvgStroke>{s}, {}));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].opacity, "0.4");
}

TEST(SvgLines, CoordinatesHaveTwoDecimalsAndTheTitleIsEscaped) {
  io::SvgStroke s;
  s.points = {{1.234f, 5.f}, {-0.001f, 7.5f}};
  s.widthPx = {1.5f, 1.5f};
  s.opacity = {1.f, 1.f};
  io::SvgLinesOptions o;
  o.width = 64;
  o.height = 48;
  o.title = "a<b & \"c\" 'd'\x01.dae";
  const std::string svg = io::linesToSvg(std::vector<io::SvgStroke>{s}, o);
  EXPECT_NE(svg.find("d=\"M1.23 5L0 7.5\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("<title>a&lt;b &amp; &quot;c&quot; &apos;d&apos;.dae</title>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("width=\"64\" height=\"48\" viewBox=\"0 0 64 48\""), std::string::npos);
}
