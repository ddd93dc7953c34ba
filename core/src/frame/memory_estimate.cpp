#include "sf/frame/memory_estimate.h"

#include <algorithm>

#include "sf/colour/colour_composite.h"
#include "sf/colour/shade_layers.h"

namespace sf::frame {

namespace {
// Peak resident sizes measured on this project's CLI (docs/performance.md, "Memory"): the
// default scene (36K triangles) and the city (247K) at 1280x720 and 3840x2160, with and without
// lines and multisampling; a photo of 1024² and 4096² with two and four styles. The estimate is
// those fits times kMargin.
constexpr double kMargin = 1.5;
constexpr double kFrameBase = 160e6;        // the process, its libraries, the GL driver
constexpr double kPerTriangle = 800;        // mesh, feature edges, GL copies, caches
constexpr double kPerPixelColour = 32;      // one-sample colour pass: layers, pyramid, composite
constexpr double kPerPixelPerSample = 3;    // each further sample pass (accumulated, not kept)
constexpr double kPerPixelLines = 16;       // item, priority and density buffers, strokes
// What a live renderer (pull, studio) keeps for focus-only frames, measured after the fits above
// and so added to them: the CPU shading's points (12 bytes a pixel and sample, up to
// colour::kKeptPointsBytes) and the CPU composite's FXAA output (16 bytes a pixel at one sample,
// up to colour::kKeptFxaaBytes).
constexpr double kKeptPointsPerPixelPerSample = 12, kKeptFxaaPerPixel = 16;
constexpr double kComposeBase = 120e6;
constexpr double kComposePerPixel = 12;     // importance, saliency, output
constexpr double kComposePerPixelPerStyle = 4;   // each style's image and weight
}  // namespace

std::uint64_t estimateFrameBytes(int width, int height, int msaa, std::size_t triangles, bool lines) {
  const double px = static_cast<double>(std::max(width, 0)) * static_cast<double>(std::max(height, 0));
  double perPixel = kPerPixelColour + kPerPixelPerSample * std::max(msaa - 1, 0) + (lines ? kPerPixelLines : 0);
  const int samples = msaa <= 1 ? 1 : msaa == 2 ? 2 : 4;  // the backends' samplesFor
  const double keptPoints = kKeptPointsPerPixelPerSample * px * samples;
  double kept = keptPoints <= colour::kKeptPointsBytes ? keptPoints : 0;  // beyond the budget none are kept
  if (samples == 1 && kKeptFxaaPerPixel * px <= colour::kKeptFxaaBytes) kept += kKeptFxaaPerPixel * px;
  return static_cast<std::uint64_t>(kMargin * (kFrameBase + static_cast<double>(triangles) * kPerTriangle + px * perPixel + kept));
}

std::uint64_t estimateComposeBytes(int width, int height, int styles) {
  const double px = static_cast<double>(std::max(width, 0)) * static_cast<double>(std::max(height, 0));
  return static_cast<std::uint64_t>(
      kMargin * (kComposeBase + px * (kComposePerPixel + kComposePerPixelPerStyle * std::max(styles, 1))));
}

}  // namespace sf::frame
