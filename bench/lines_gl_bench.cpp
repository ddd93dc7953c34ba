// The GL line passes and the whole stylized frame (issue 3): the city and Fallingwater at
// 1280×720, the colour pass at msaa 1 + FXAA (the interactive setting).
#include <cstdlib>
#include <filesystem>

#include "bench_support.h"
#include "sf/base/paths.h"
#include "sf/focus/focus.h"
#include "sf/gl/context.h"
#include "sf/gl/frame_renderer.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/style/palette.h"
#include "sf/style/style.h"

using namespace sf;

namespace {

struct Medians {
  double frame = 0, lines = 0, colour = 0, silhouettes = 0, sample = 0, item = 0, itemTest = 0, priority = 0,
         density = 0, strokes = 0, composite = 0, fill = 0, cull = 0, itemLines = 0;
  std::size_t samples = 0, visible = 0, segments = 0, runs = 0, itemPaths = 0, itemSegments = 0, itemCandidates = 0;
  bool cpuRaster = false;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

Medians measureFrames(gl::FrameRenderer& fr, const gl::FrameSpec& spec, int runs) {
  std::vector<double> t[14];
  Medians m;
  for (int k = 0; k < runs + 1; ++k) {
    auto f = fr.render(spec);
    if (!f.ok() || k == 0) continue;  // the first frame warms up (texture array, buffers)
    const auto& l = f->lines;
    const double v[14] = {f->milliseconds, f->linesMs, f->colourMs, l.silhouetteMs, l.sampleMs, l.itemMs,
                          l.itemTestMs, l.priorityMs, l.densityMs, l.strokeMs, f->compositeMs,
                          l.itemFillMs, l.itemCullMs, l.itemLinesMs};
    for (int i = 0; i < 14; ++i) t[i].push_back(v[i]);
    m.samples = l.samples.size();
    m.visible = static_cast<std::size_t>(std::count(l.visible.begin(), l.visible.end(), 1));
    m.segments = l.prioritySegments;
    m.runs = l.runs.size();
    m.itemPaths = l.itemPaths;
    m.itemSegments = l.itemSegments;
    m.itemCandidates = l.itemCandidates;
    m.cpuRaster = l.cpuRaster;
  }
  double* out[14] = {&m.frame, &m.lines, &m.colour, &m.silhouettes, &m.sample, &m.item, &m.itemTest, &m.priority,
                     &m.density, &m.strokes, &m.composite, &m.fill, &m.cull, &m.itemLines};
  for (int i = 0; i < 14; ++i) *out[i] = median(t[i]);
  return m;
}

void useBenchCache() {
  std::filesystem::path cache = std::filesystem::temp_directory_path() / "stylefocus-bench-cache";
  ::setenv("STYLEFOCUS_CACHE", cache.c_str(), 1);
}

gl::FrameSpec frameSpec(const scene::Scene& s, const style::Style& st, const focus::Focus& f, int W, int H) {
  gl::FrameSpec spec;
  spec.camera = scene::frameBounds(s.bounds, static_cast<float>(W) / static_cast<float>(H));
  spec.style = st;
  spec.width = W;
  spec.height = H;
  spec.componentColours = style::componentColours(s, spec.style, {});
  spec.focus = *focus::makeFocusFrame(f, s, spec.camera, W, H);
  spec.msaa = 1;
  spec.fxaa = true;
  return spec;
}

}  // namespace

SF_BENCH("city_lines_gl") {
  auto path = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (path.empty()) {
    r.skip("city.line_passes", "../shared/assets absent");
    return;
  }
  useBenchCache();
  bench::resetPeakMemory();
  auto s = scene::loadModel(path);
  if (!s.ok()) return r.skip("city.line_passes", s.error().message);
  auto ctx = gl::createHeadlessContext();
  if (!ctx) return r.skip("city.line_passes", ctx.error().message);
  auto fr = gl::FrameRenderer::create();
  if (!fr) return r.skip("city.line_passes", fr.error().message);
  auto st = style::resolveStyle("ink-wash");
  const style::Style style = st.ok() ? *st : style::Style{};
  (*fr)->setScene(*s, style.creaseAngleDeg, cacheDir());
  const int W = 1280, H = 720;
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  f.point2d = {0.3f, 0.5f};
  gl::FrameSpec spec = frameSpec(*s, style, f, W, H);
  // Frames as rendered (line sampling overlapped with the colour pass), and again one part after
  // the other for the parts' own times.
  const Medians whole = measureFrames(**fr, spec, 7);
  spec.overlapLineSampling = false;
  const Medians m = measureFrames(**fr, spec, 7);
  const std::string raster = m.cpuRaster ? "item + priority buffers on the CPU (software GL)" : "item + priority buffers on GL";
  r.report("city.line_passes", m.lines, "ms", "target <= 120 (silhouettes, sampling, item, priority, strokes); " + raster);
  r.report("city.frame", whole.frame, "ms", "target <= 200 (colour FXAA + lines + composite; Blender Freestyle ~45 s)");
  r.report("city.frame_sequential", m.frame, "ms", "the same, line sampling after the colour pass instead of beside it");
  r.report("city.lines.silhouettes", m.silhouettes, "ms", "per-view silhouette edges");
  r.report("city.lines.sample", m.sample, "ms", std::to_string(m.samples) + " samples");
  r.report("city.lines.item_pass", m.item, "ms", "polygon depth + cull + id lines + read-back");
  r.report("city.lines.item_pass.fill", m.fill, "ms", "polygon depth: the colour pass's (its CPU buffer, or GL's copied and read back)");
  r.report("city.lines.item_pass.cull", m.cull, "ms", std::to_string(m.itemCandidates) + " samples in front of the depth");
  r.report("city.lines.item_pass.lines", m.itemLines, "ms",
           std::to_string(m.itemSegments) + " segments of " + std::to_string(m.itemPaths) + " paths, with ids");
  r.report("city.lines.item_test", m.itemTest, "ms", std::to_string(m.visible) + " visible samples");
  r.report("city.lines.priority_pass", m.priority, "ms", "E, priority, " + std::to_string(m.segments) + " capsules");
  r.report("city.lines.density", m.density, "ms", "v per sample, hysteresis, runs");
  r.report("city.lines.strokes", m.strokes, "ms", std::to_string(m.runs) + " strips + read-back");
  r.report("city.frame.colour", m.colour, "ms", "colour pass inside the sequential frame");
  r.report("city.frame.composite", m.composite, "ms", "lines over colour (CPU)");
  if (m.cpuRaster) {  // the same frame with the GL item and priority passes, for comparison
    spec.idRaster = gl::Raster::Gl;
    spec.colourRaster = gl::Raster::Gl;
    const Medians g = measureFrames(**fr, spec, 5);
    r.report("city.line_passes_gl_raster", g.lines, "ms", "the same, item + priority buffers drawn by llvmpipe");
    r.report("city.frame_gl_raster", g.frame, "ms", "the sequential frame, every pass drawn by llvmpipe");
  }
  r.report("city.peak_memory", bench::peakMemoryMB(), "MB", "whole process: load, lines, frame; target <= 1536");
}

SF_BENCH("fallingwater_gl") {
  auto path = bench::sharedAsset("models/architecture/dpix_fallingwater.dae");
  if (path.empty()) {
    r.skip("fallingwater.frame", "../shared/assets absent");
    return;
  }
  useBenchCache();
  auto s = scene::loadModel(path);
  if (!s.ok()) return r.skip("fallingwater.frame", s.error().message);
  auto ctx = gl::createHeadlessContext();
  if (!ctx) return r.skip("fallingwater.frame", ctx.error().message);
  auto fr = gl::FrameRenderer::create();
  if (!fr) return r.skip("fallingwater.frame", fr.error().message);
  auto st = style::resolveStyle("ink-wash");
  style::Style style = st.ok() ? *st : style::Style{};
  // Every line effect varying with E (width, opacity, texture, density, overshoot).
  style.lineOvershoot = Transfer(0.f, 1.f, 1.f, 6.f);
  (*fr)->setScene(*s, style.creaseAngleDeg, cacheDir());
  const int W = 1280, H = 720;
  focus::Focus f;
  f.model = focus::FocusModel::Point3D;
  f.point = s->bounds.centre();
  gl::FrameSpec spec = frameSpec(*s, style, f, W, H);
  const Medians whole = measureFrames(**fr, spec, 7);
  spec.overlapLineSampling = false;
  const Medians m = measureFrames(**fr, spec, 7);
  r.report("fallingwater.frame", whole.frame, "ms", "target <= 125 (the authors' release: 250-280)");
  r.report("fallingwater.line_passes", m.lines, "ms", std::to_string(m.samples) + " samples, " + std::to_string(m.runs) + " strips");
  r.report("fallingwater.frame.colour", m.colour, "ms", "colour pass inside the frame");
}
