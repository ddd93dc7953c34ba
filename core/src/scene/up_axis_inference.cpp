// Beyond the paper: the up axis and the units of a model whose format says neither
// (up_axis_inference.h). Plain C++ on the merged mesh: it runs in the isolated import child.
#include "sf/scene/up_axis_inference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sf/base/strings.h"

namespace sf::scene {
namespace {

constexpr const char* kAxisLetter[3] = {"X", "Y", "Z"};
// A face is "normal to" an axis within about 8 degrees.
constexpr float kFlatCos = 0.99f;
// The bottom (top) band: faces lying within this fraction of the axis's extent of its minimum
// (maximum).
constexpr float kBandFraction = 0.01f;
// A base at the far end of the axis covering this much more of the footprint than at the near
// end turns the model upside down.
constexpr float kFlipBase = 0.25f;
// Another axis than the convention's must lead it by this factor and this margin.
constexpr float kLeadFactor = 1.5f;
constexpr float kLeadMargin = 0.1f;

// Axis index and sign of an up axis.
int axisIndex(UpAxis a) {
  switch (a) {
    case UpAxis::X: case UpAxis::NegX: return 0;
    case UpAxis::Y: case UpAxis::NegY: return 1;
    case UpAxis::Z: case UpAxis::NegZ: return 2;
  }
  return 1;
}

UpAxis axisOf(int k, bool negative) {
  constexpr UpAxis pos[3] = {UpAxis::X, UpAxis::Y, UpAxis::Z};
  constexpr UpAxis neg[3] = {UpAxis::NegX, UpAxis::NegY, UpAxis::NegZ};
  return negative ? neg[k] : pos[k];
}

int percent(float f) { return static_cast<int>(std::lround(100.f * std::clamp(f, 0.f, 1.f))); }

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

}  // namespace

UpConvention upConvention(std::string_view extension, std::string_view header) {
  const std::string ext = toLower(std::string(extension));
  const std::string head = toLower(std::string(header.substr(0, 4096)));
  if (ext == ".stl") return {UpAxis::Z, "STL's convention (CAD and 3D printing are Z-up)"};
  if (ext == ".obj" && head.find("freecad") != std::string::npos)
    return {UpAxis::Z, "the convention of FreeCAD, which wrote it (Z-up)"};
  if (ext == ".obj" && head.find("blender") != std::string::npos)
    return {UpAxis::Y, "the convention of Blender's OBJ export, which wrote it (Y-up)"};
  if (ext == ".ply") return {UpAxis::Y, "PLY's convention (Y-up, as the Stanford scans)"};
  if (ext == ".off") return {UpAxis::Y, "OFF's convention (Y-up)"};
  return {UpAxis::Y, "OBJ's convention (Y-up)"};
}

UpInference inferUpAxis(const Mesh& mesh, const UpConvention& convention) {
  UpInference out;
  out.up = convention.up;
  Bounds b;
  for (auto i : mesh.indices)
    if (i < mesh.positions.size()) b.extend(mesh.positions[i]);
  if (b.empty()) {
    out.reason = convention.why + "; no faces to judge by";
    return out;
  }
  const glm::vec3 ext = b.size();
  const float largest = std::max({ext.x, ext.y, ext.z});

  double total = 0, flat[3] = {}, low[3] = {}, high[3] = {};
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= mesh.positions.size() || i1 >= mesh.positions.size() || i2 >= mesh.positions.size()) continue;
    const glm::vec3 &p0 = mesh.positions[i0], &p1 = mesh.positions[i1], &p2 = mesh.positions[i2];
    const glm::vec3 cr = glm::cross(p1 - p0, p2 - p0);
    const float twice = glm::length(cr);
    if (!(twice > 0.f) || !std::isfinite(twice)) continue;
    const glm::vec3 n = cr / twice;
    const double area = 0.5 * twice;
    total += area;
    for (int k = 0; k < 3; ++k) {
      if (std::abs(n[k]) < kFlatCos) continue;
      flat[k] += area;
      const float band = kBandFraction * ext[k];
      const float lo = std::min({p0[k], p1[k], p2[k]}), hi = std::max({p0[k], p1[k], p2[k]});
      if (hi <= b.lo[k] + band) low[k] += area;
      if (lo >= b.hi[k] - band) high[k] += area;
    }
  }
  if (!(total > 0)) {
    out.reason = convention.why + "; no faces to judge by";
    return out;
  }

  for (int k = 0; k < 3; ++k) {
    AxisEvidence& e = out.axis[k];
    const double section = double(ext[(k + 1) % 3]) * double(ext[(k + 2) % 3]);
    e.flatArea = static_cast<float>(flat[k] / total);
    e.baseLow = section > 0 ? static_cast<float>(std::min(1.0, low[k] / section)) : 0.f;
    e.baseHigh = section > 0 ? static_cast<float>(std::min(1.0, high[k] / section)) : 0.f;
    e.extent = largest > 0 ? ext[k] / largest : 0.f;
    // A base is one end unlike the other: walls at both ends of an axis (the sides of a box, a
    // temple's gables) cover the footprint alike, and say nothing. A flat model (extent 0 along
    // k) has no section there and is judged by its plane alone.
    e.score = std::abs(e.baseLow - e.baseHigh) + e.flatArea;
  }

  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (out.axis[k].score > out.axis[best].score) best = k;
  int second = best == 0 ? 1 : 0;
  for (int k = 0; k < 3; ++k)
    if (k != best && out.axis[k].score > out.axis[second].score) second = k;
  const AxisEvidence& eb = out.axis[best];
  out.confidence = eb.score > 0 ? (eb.score - out.axis[second].score) / eb.score : 0.f;

  const int conv = axisIndex(convention.up);
  const float convScore = out.axis[conv].score;
  const bool leads = best != conv && eb.score >= kLeadFactor * convScore && eb.score - convScore >= kLeadMargin;
  const int k = leads ? best : conv;
  const AxisEvidence& e = out.axis[k];
  const bool flip = e.baseHigh - e.baseLow >= kFlipBase;
  out.up = axisOf(k, flip);
  const bool agrees = best == conv && out.confidence >= 0.25f;
  out.fromGeometry = out.up != convention.up;

  const std::string others = format("(X %.0f %%, Y %.0f %%, Z %.0f %%)", 100.0 * out.axis[0].flatArea,
                                    100.0 * out.axis[1].flatArea, 100.0 * out.axis[2].flatArea);
  const std::string evidence = "flat faces cover " + std::to_string(percent(flip ? e.baseHigh : e.baseLow)) +
                               " % of the footprint at the " + (flip ? "top" : "bottom") + " of " + kAxisLetter[k] +
                               " (" + std::to_string(percent(flip ? e.baseLow : e.baseHigh)) + " % at the " +
                               (flip ? "bottom" : "top") + "), and " + std::to_string(percent(e.flatArea)) +
                               " % of the area faces along " + kAxisLetter[k] + " " + others;
  if (out.fromGeometry)
    out.reason = evidence + "; " + convention.why + " would be " + upAxisName(convention.up);
  else if (agrees)
    out.reason = evidence + "; as " + convention.why;
  else
    out.reason = convention.why + ", the geometry being unclear: " + evidence;
  return out;
}

std::string unitName(float m) {
  auto near = [&](float v) { return std::abs(m / v - 1.f) < 1e-3f; };
  if (near(1e-3f)) return "millimetres";
  if (near(1e-2f)) return "centimetres";
  if (near(1.f)) return "metres";
  if (near(0.0254f)) return "inches";
  return "";
}

UnitsGuess guessUnits(const Bounds& bounds, std::string_view extension) {
  UnitsGuess g;
  if (bounds.empty()) {
    g.reason = "no geometry to judge by";
    return g;
  }
  const glm::vec3 ext = bounds.size();
  const double d = std::max({ext.x, ext.y, ext.z});
  const std::string across = format("%.4g units across", d);
  if (toLower(std::string(extension)) == ".stl" && d >= 2) {
    g.source = UnitsSource::Guessed;
    g.metresPerUnit = 1e-3f;
    g.reason = "STL's convention; " + across + format(", %.3g m", d * 1e-3);
  } else if (d >= 2000) {
    g.source = UnitsSource::Guessed;
    g.metresPerUnit = 1e-3f;
    g.reason = "a guess from its size: " + across + format(", %.3g m as millimetres (%.3g km as metres)", d * 1e-3, d * 1e-3);
  } else if (d < 50) {
    g.source = UnitsSource::Guessed;
    g.metresPerUnit = 1.f;
    g.reason = "a guess from its size: " + across;
  } else {
    g.reason = across + format(": %.3g m as centimetres, %.3g m as metres", d * 1e-2, d);
  }
  return g;
}

}  // namespace sf::scene
