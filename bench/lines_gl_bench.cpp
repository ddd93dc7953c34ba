// The whole stylized frame and its line passes (issue 3) through frame::Renderer, on the backend
// backends::openBackend(Auto) picks (the GL one on a GPU, the CPU one on a software GL): the city
// and Fallingwater at 1280×720, the colour pass at msaa 1 + FXAA (the interactive setting). Each
// frame is a new view (bench::newView), so that the live renderer redraws everything. Beside
// them the live renderer's update when only the focus moves, the camera fixed (city, FZK-Haus).
#include <algorithm>
#include <filesystem>

#include "bench_support.h"
#include "frame_bench.h"
#include "sf/base/paths.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/style/style.h"

using namespace sf;

namespace {

struct Medians {
  double frame = 0, lines = 0, colour = 0, silhouettes = 0, sample = 0, visibility = 0, priority = 0, density = 0,
         strokes = 0, composite = 0;
  std::size_t samples = 0, visible = 0, segments = 0, runs = 0, depthVisible = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

Medians measureFrames(frame::Renderer& r, const frame::FrameSpec& spec, int runs) {
  std::vector<double> t[10];
  Medians m;
  for (int k = 0; k < runs + 1; ++k) {
    auto f = r.render(bench::newView(spec, k));
    if (!f.ok() || k == 0) continue;  // the first frame warms up (feature lines, textures, buffers)
    const auto& l = f->lines;
    const double v[10] = {f->milliseconds, f->linesMs,    f->colourMs, l.silhouetteMs, l.sampleMs,
                          l.visibilityMs,  l.priorityMs, l.densityMs, l.strokeMs,    f->compositeMs};
    for (int i = 0; i < 10; ++i) t[i].push_back(v[i]);
    m.samples = l.samples().size();
    m.visible = static_cast<std::size_t>(std::count(l.visible.begin(), l.visible.end(), 1));
    m.segments = l.prioritySegments;
    m.runs = l.runs.size();
    m.depthVisible = l.depthVisible;
  }
  double* out[10] = {&m.frame,      &m.lines,    &m.colour,  &m.silhouettes, &m.sample,
                     &m.visibility, &m.priority, &m.density, &m.strokes,     &m.composite};
  for (int i = 0; i < 10; ++i) *out[i] = median(t[i]);
  return m;
}

// The polygons' depth the line samples are tested against (Backend::depth after a frame): the
// CPU's visibility buffer, or GL's colour-pass depth copied and read back. Inside .visibility.
double depthMs(frame::Renderer& r) {
  return bench::medianMs([&] { (void)r.backend().depth(); }, 7, 1);
}

style::Style inkWash() {
  auto st = style::resolveStyle("ink-wash");
  return st.ok() ? *st : style::Style{};
}

focus::FocusFrame focusFrameOf(const focus::Focus& f, const scene::Scene& s, const frame::FrameSpec& spec) {
  return *focus::makeFocusFrame(f, s, spec.camera, spec.width, spec.height);
}

}  // namespace

SF_BENCH("city_lines_gl") {
  auto path = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (path.empty()) {
    r.skip("city.line_passes", "../shared/assets/models/architecture/0ad_napata_city_247k.obj absent");
    r.skip("city.update_focus", "../shared/assets/models/architecture/0ad_napata_city_247k.obj absent");
    return;
  }
  bench::useBenchCache();
  bench::resetPeakMemory();
  auto s = scene::loadModel(path);
  if (!s.ok()) return r.skip("city.line_passes", s.error().message);
  std::string how;
  auto ren = bench::openRenderer(backends::Choice::Auto, *s, &how);
  if (!ren) return r.skip("city.line_passes", ren.error().message);
  frame::Renderer& fr = **ren;
  const std::string backend = std::string(" [") + fr.backend().name() + " backend]";
  const style::Style style = inkWash();
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  f.point2d = {0.3f, 0.5f};
  frame::FrameSpec spec = bench::frameSpec(*s, style, f);
  // Frames as rendered (line sampling overlapped with the colour pass), and again one part after
  // the other for the parts' own times.
  const Medians whole = measureFrames(fr, spec, 7);
  spec.overlapLineSampling = false;
  const Medians m = measureFrames(fr, spec, 7);
  const double fillMs = depthMs(fr);
  r.report("city.line_passes", m.lines, "ms",
           "target <= 120 (silhouettes, sampling, visibility, priority, strokes)" + backend);
  r.report("city.frame", whole.frame, "ms", "target <= 200 (a new view: colour FXAA + lines + composite; Blender Freestyle ~45 s)" + backend);
  r.report("city.frame_sequential", m.frame, "ms", "the same, line sampling after the colour pass instead of beside it");
  r.report("city.lines.silhouettes", m.silhouettes, "ms", "per-view silhouette edges");
  r.report("city.lines.sample", m.sample, "ms", std::to_string(m.samples) + " samples");
  r.report("city.lines.visibility", m.visibility, "ms",
           "polygon depth + depth test + run filter: " + std::to_string(m.depthVisible) + " samples in front of the depth, " +
               std::to_string(m.visible) + " visible after the filter");
  r.report("city.lines.visibility.depth", fillMs, "ms", "polygon depth: the colour pass's (Backend::depth; inside .visibility)");
  r.report("city.lines.priority_pass", m.priority, "ms", "E, priority, " + std::to_string(m.segments) + " capsules");
  r.report("city.lines.density", m.density, "ms", "v per sample, runs");
  r.report("city.lines.strokes", m.strokes, "ms", std::to_string(m.runs) + " strokes");
  r.report("city.frame.colour", m.colour, "ms", "colour pass inside the sequential frame");
  r.report("city.frame.composite", m.composite, "ms", "lines over colour (CPU)");

  // The live update: camera fixed, the focus moved between two points each frame.
  spec.overlapLineSampling = true;
  focus::Focus other = f;
  other.point2d = {0.7f, 0.5f};
  const bench::FocusUpdates u = bench::measureFocusUpdates(fr, spec, spec.focus, focusFrameOf(other, *s, spec));
  r.report("city.update_focus", u.medianMs, "ms",
           "target <= 60 (camera fixed, 2D focus moved; median of " + std::to_string(u.frames) + "); " + u.note() + backend);

  if (std::string(fr.backend().name()) == "cpu" && backends::haveGl()) {
    // The same frame with every pass on the GL backend, for comparison (a software GL here).
    auto gl = bench::openRenderer(backends::Choice::Gl, *s);
    if (!gl) {
      r.skip("city.line_passes_gl_raster", gl.error().message);
    } else {
      spec.overlapLineSampling = false;
      const Medians g = measureFrames(**gl, spec, 5);
      r.report("city.line_passes_gl_raster", g.lines, "ms", "the same on the GL backend: depth + priority buffer, strokes by " + (*gl)->backend().description());
      r.report("city.frame_gl_raster", g.frame, "ms", "the sequential frame, every pass on the GL backend");
    }
  }
  r.report("city.peak_memory", bench::peakMemoryMB(), "MB", "whole process: load, lines, frames; target <= 1536");
}

SF_BENCH("fallingwater_gl") {
  auto path = bench::sharedAsset("models/architecture/dpix_fallingwater.dae");
  if (path.empty()) {
    r.skip("fallingwater.frame", "../shared/assets/models/architecture/dpix_fallingwater.dae absent");
    return;
  }
  bench::useBenchCache();
  auto s = scene::loadModel(path);
  if (!s.ok()) return r.skip("fallingwater.frame", s.error().message);
  auto ren = bench::openRenderer(backends::Choice::Auto, *s);
  if (!ren) return r.skip("fallingwater.frame", ren.error().message);
  style::Style style = inkWash();
  // Every line effect varying with E (width, opacity, texture, density, overshoot).
  style.lineOvershoot = Transfer(0.f, 1.f, 1.f, 6.f);
  focus::Focus f;
  f.model = focus::FocusModel::Point3D;
  f.point = s->bounds.centre();
  frame::FrameSpec spec = bench::frameSpec(*s, style, f);
  const Medians whole = measureFrames(**ren, spec, 7);
  spec.overlapLineSampling = false;
  const Medians m = measureFrames(**ren, spec, 7);
  const std::string backend = std::string(" [") + (*ren)->backend().name() + " backend]";
  r.report("fallingwater.frame", whole.frame, "ms", "target <= 125 (a new view; the authors' release: 250-280)" + backend);
  r.report("fallingwater.line_passes", m.lines, "ms", std::to_string(m.samples) + " samples, " + std::to_string(m.runs) + " strokes");
  r.report("fallingwater.frame.colour", m.colour, "ms", "colour pass inside the frame");
}

// FZK-Haus, the embedded default model (assets/models/fzk_haus.obj): a new view, and the live
// update with the camera fixed and a 3D focus moved between two points of the house.
SF_BENCH("fzk_gl") {
  const std::filesystem::path path = assetDir() / "models" / "fzk_haus.obj";
  bench::useBenchCache();
  auto s = scene::loadModel(path);
  if (!s.ok()) return r.skip("fzk.update_focus", s.error().message);
  auto ren = bench::openRenderer(backends::Choice::Auto, *s);
  if (!ren) return r.skip("fzk.update_focus", ren.error().message);
  const std::string backend = std::string(" [") + (*ren)->backend().name() + " backend]";
  focus::Focus a, b;
  a.model = b.model = focus::FocusModel::Point3D;
  a.point = glm::mix(s->bounds.lo, s->bounds.hi, glm::vec3(0.25f, 0.5f, 0.25f));
  b.point = glm::mix(s->bounds.lo, s->bounds.hi, glm::vec3(0.75f, 0.5f, 0.75f));
  const frame::FrameSpec spec = bench::frameSpec(*s, inkWash(), a);
  const Medians whole = measureFrames(**ren, spec, 7);
  r.report("fzk.frame", whole.frame, "ms", "a new view (colour FXAA + lines + composite)" + backend);
  const bench::FocusUpdates u = bench::measureFocusUpdates(**ren, spec, spec.focus, focusFrameOf(b, *s, spec));
  r.report("fzk.update_focus", u.medianMs, "ms",
           "target <= 20 (camera fixed, 3D focus moved; median of " + std::to_string(u.frames) + "); " + u.note() + backend);
}
