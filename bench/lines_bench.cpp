// Feature-line extraction, per-view silhouettes, screen sampling and the read-back side of the
// item and priority buffers (issue 3), for the 247K-triangle city at 1280×720 and for a
// procedural scene of the same size (which runs without ../shared).
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>

#include "bench_support.h"
#include "sf/lines/feature_edges.h"
#include "sf/lines/id_image.h"
#include "sf/lines/line_cache.h"
#include "sf/lines/priority.h"
#include "sf/lines/silhouettes.h"
#include "sf/lines/visibility.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/scene/primitives.h"

using namespace sf;

namespace {

constexpr int kW = 1280, kH = 720;

void benchLines(bench::Reporter& r, const std::string& prefix, const scene::Scene& s) {
  lines::FeatureLines fl;
  const double extractMs = bench::medianMs([&] { fl = lines::extractFeatureLines(s); }, 3, 1);
  r.report(prefix + ".lines_extract", extractMs, "ms", "target <= 1000, cached thereafter");
  const auto dir = std::filesystem::temp_directory_path() / "stylefocus-bench-lines";
  std::filesystem::remove_all(dir);
  (void)lines::extractFeatureLinesCached(s, {}, dir);
  const double cachedMs = bench::medianMs([&] { (void)lines::extractFeatureLinesCached(s, {}, dir); }, 5, 1);
  r.report(prefix + ".lines_extract_cached", cachedMs, "ms", "hash + load of the line cache");
  r.report(prefix + ".line_paths", static_cast<double>(fl.paths.pathCount()), "paths",
           std::to_string(fl.stats.featureEdges) + " feature edges, " + std::to_string(fl.stats.faces) + " faces");

  const scene::Camera cam = scene::frameBounds(s.bounds, static_cast<float>(kW) / kH);
  lines::SilhouetteLines sil;
  const double silMs = bench::medianMs([&] { sil = lines::findSilhouettes(fl, cam.eye); }, 9, 2);
  r.report(prefix + ".lines_silhouettes", silMs, "ms",
           "target <= 20 per frame; " + std::to_string(sil.paths.pathCount()) + " paths");

  lines::ScreenSamples samples;
  const double sampleMs = bench::medianMs([&] {
    samples = lines::sampleScreenPaths(fl.paths, cam, kW, kH);
    lines::appendSamples(samples, lines::sampleScreenPaths(sil.paths, cam, kW, kH, {},
                                                           static_cast<std::uint32_t>(fl.paths.pathCount() + 1)));
  }, 7, 1);
  r.report(prefix + ".lines_sample", sampleMs, "ms", std::to_string(samples.size()) + " samples at 2 px");

  // A CPU item buffer without polygons (every line depth-tested against the others only): an
  // upper bound of the visible samples the read-back side has to walk.
  const std::size_t paths = samples.pathCount();
  std::vector<std::uint32_t> order(paths);
  std::iota(order.begin(), order.end(), 0u);
  cv::Mat item(kH, kW, CV_32SC1, cv::Scalar(0));
  cv::Mat depth(kH, kW, CV_32FC1, cv::Scalar(1e30f));
  const std::vector<float> ones(samples.size(), 1.f);
  const double itemRasterMs = bench::medianMs([&] {
    item.setTo(0);
    depth.setTo(1e30f);
    lines::drawPathsIntoIdImage(item, samples, ones, order, {}, &depth);
  }, 3, 0);
  r.report(prefix + ".lines_cpu_item_raster", itemRasterMs, "ms", "reference rasteriser: every path as capsules, one thread");
  std::vector<std::uint8_t> vis;
  const double itemMs = bench::medianMs([&] { vis = lines::testItemBuffer(samples, lines::viewOf(item)); }, 9, 2);
  const auto nVis = std::accumulate(vis.begin(), vis.end(), std::size_t{0});
  r.report(prefix + ".lines_item_test", itemMs, "ms", std::to_string(nVis) + " visible samples");

  std::vector<float> widths(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) widths[i] = 1.f + 6.f * samples.pixel[i].x / kW;  // a 2D focus on the left
  std::vector<float> priority = lines::computePriority(fl.paths);
  priority.insert(priority.end(), sil.paths.length3d.begin(), sil.paths.length3d.end());
  cv::Mat pri(kH, kW, CV_32SC1, cv::Scalar(0));
  const auto drawOrder = lines::drawOrderLowToHigh(priority);
  const double priRasterMs = bench::medianMs([&] {
    pri.setTo(0);
    lines::drawPathsIntoIdImage(pri, samples, widths, drawOrder, vis);
  }, 3, 0);
  r.report(prefix + ".lines_cpu_priority_raster", priRasterMs, "ms", "reference rasteriser, one thread (the renderer: banded drawCapsules)");
  std::vector<float> v;
  const double densityMs = bench::medianMs([&] { v = lines::degreeOfVisibility(samples, vis, widths, lines::viewOf(pri)); }, 9, 2);
  r.report(prefix + ".lines_density", densityMs, "ms", "degree of visibility v, w = 5");
  std::vector<lines::SampleRun> runs;
  const double runsMs = bench::medianMs([&] { runs = lines::visibleRuns(samples, vis); }, 9, 2);
  r.report(prefix + ".lines_runs", runsMs, "ms", std::to_string(runs.size()) + " visible runs");
}

// About 240K triangles of boxes on a ground grid: a city's worth of creases without ../shared.
scene::Scene proceduralCity() {
  scene::Scene s;
  scene::addGrid(s, glm::vec3(-1.f, 0.f, -1.f), glm::vec3(101.f, 0.f, 101.f), 100, 100, "ground");
  for (int i = 0; i < 135; ++i)
    for (int j = 0; j < 135; ++j) {
      const float h = 0.5f + static_cast<float>((i * 7 + j * 13) % 11) * 0.3f;
      const glm::vec3 lo(static_cast<float>(i) * 0.74f, 0.f, static_cast<float>(j) * 0.74f);
      scene::addBox(s, lo, lo + glm::vec3(0.56f, h, 0.5f), "b" + std::to_string(i) + "_" + std::to_string(j));
    }
  scene::finalizeScene(s);
  return s;
}

}  // namespace

SF_BENCH("procedural.lines") { benchLines(r, "procedural", proceduralCity()); }

SF_BENCH("city.lines") {
  auto path = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (path.empty()) {
    r.skip("city.lines_*", "../shared/assets absent");
    return;
  }
  auto s = scene::loadModel(path);
  if (!s.ok()) {
    r.skip("city.lines_*", s.error().message);
    return;
  }
  benchLines(r, "city", *s);
}
