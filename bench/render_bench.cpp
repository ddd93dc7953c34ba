// Scene load and colour pass for the 247K-triangle city at 1280×720 (issue: foundation): the
// colour pass alone (lines off) through frame::Renderer, on the backend backends::openBackend(Auto)
// picks; each frame a new view (bench::newView), so that nothing is kept from the last.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "bench_support.h"
#include "frame_bench.h"
#include "sf/colour/colour_composite.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/style/style.h"

using namespace sf;

namespace {
// Median wall time of `runs` colour-only frames (after `warmup`), each from a view of its own.
double colourPassMs(frame::Renderer& r, const frame::FrameSpec& spec, int runs, int warmup) {
  int k = 0;
  return bench::medianMs([&] { (void)r.render(bench::newView(spec, k++)); }, runs, warmup);
}
}  // namespace

SF_BENCH("city") {
  auto path = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (path.empty()) {
    r.skip("city.*", "../shared/assets/models/architecture/0ad_napata_city_247k.obj absent");
    return;
  }
  bench::resetPeakMemory();
  // Cold import (no cache) once, then the cached load as the figure users see after the first run.
  scene::LoadOptions cold;
  cold.useCache = false;
  double coldMs = bench::medianMs([&] { (void)scene::loadModel(path, cold); }, 1, 0);
  bench::useBenchCache();
  (void)scene::loadModel(path);  // fills the cache
  Result<scene::Scene> s = Error{""};
  double warmMs = bench::medianMs([&] { s = scene::loadModel(path); }, 5, 0);
  r.report("city.load", warmMs, "ms", "target <= 1000 (processed-scene cache; Blender 3.4: 220)");
  r.report("city.load_uncached", coldMs, "ms", "Assimp import, first run only");
  if (!s.ok()) return;

  auto ren = bench::openRenderer(backends::Choice::Auto, *s);
  if (!ren) {
    r.skip("city.colour_pass", ren.error().message);
    return;
  }
  frame::Renderer& fr = **ren;
  const bool onCpu = std::string(fr.backend().name()) == "cpu";
  const std::string backend = std::string(" [") + fr.backend().name() + " backend]";
  auto st = style::resolveStyle("watercolor");
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  f.point2d = {0.3f, 0.5f};
  frame::FrameSpec spec = bench::frameSpec(*s, st.ok() ? *st : style::Style{}, f);
  spec.lines = false;
  spec.msaa = 1;  // the interactive setting: FXAA
  double ms = colourPassMs(fr, spec, 7, 2);
  r.report("city.colour_pass", ms, "ms", "target <= 60 (a new view, FXAA, blur on, incl. read-back)" + backend);
  // Stages, medians of 7 frames: the frame's own times (on GL not glFinish'ed: the draws' GPU time
  // shows in the composite's read-back).
  std::vector<double> stage[4];
  for (int i = 0; i < 7; ++i) {
    auto frame = fr.render(bench::newView(spec, i));
    if (!frame.ok()) break;
    const double v[4] = {frame->visibilityMs + frame->shadeMs, frame->colourCompositeMs, frame->visibilityMs, frame->shadeMs};
    for (int k = 0; k < 4; ++k) stage[k].push_back(v[k]);
  }
  auto med = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  if (!stage[0].empty()) {
    r.report("city.colour_pass.geometry", med(stage[0]), "ms", "stages 1-2: visibility + shading" + backend);
    r.report("city.colour_pass.composite", med(stage[1]), "ms", "stage 3: blur pyramid + effects + paper (+ read-back)" + backend);
    if (onCpu) {
      r.report("city.colour_pass.raster", med(stage[2]), "ms", "of the geometry: CPU triangles -> visibility buffer");
      r.report("city.colour_pass.shade", med(stage[3]), "ms", "of the geometry: CPU per-pixel colour and E");
    }
  }
  spec.msaa = 4;
  double ms4 = colourPassMs(fr, spec, 5, 1);
  r.report("city.colour_pass_msaa4", ms4, "ms", "the same with 4x MSAA (the CLI's still default)");
  spec.msaa = 1;
  // The same frame on the GL backend (what a software GL costs without the CPU backend).
  if (onCpu && backends::haveGl()) {
    auto gl = bench::openRenderer(backends::Choice::Gl, *s);
    if (gl) {
      double msGl = colourPassMs(**gl, spec, 5, 1);
      r.report("city.colour_pass_gl_raster", msGl, "ms", "the colour pass on the GL backend: " + (*gl)->backend().description());
    } else {
      r.skip("city.colour_pass_gl_raster", gl.error().message);
    }
  }
  spec.style.blur = Transfer(0, 1, 0, 0);
  double msNoBlur = colourPassMs(fr, spec, 7, 2);
  r.report("city.colour_pass_noblur", msNoBlur, "ms", "FXAA, blur off (no pyramid)");
}

// The CPU blur pyramid + composite alone (colour::ColourComposite) on synthetic 720p layers:
// boxes with hard edges, E a ramp; blur, FXAA and paper on. Needs neither GL nor ../shared.
SF_BENCH("colour_composite") {
  const int W = 1280, H = 720;
  cv::Mat sharp(H, W, CV_8UC4, cv::Scalar::all(0)), ec(H, W, CV_32F, cv::Scalar(0));
  for (int i = 0; i < 12; ++i) {
    const cv::Rect box((i * W) / 12 + W / 48, H / 5 + (i % 3) * H / 7, W / 16, H / 3);
    sharp(box).setTo(cv::Scalar(40 + 15 * i, 200 - 12 * i, 90 + (i % 4) * 40, 255));
    ec(box).setTo(cv::Scalar(1.f - static_cast<float>(i) / 11.f));
  }
  style::Style st;
  st.blur = Transfer(0.f, 1.f, 8.f, 0.f);
  colour::ColourComposite cc;
  cv::Mat out;
  double ms = bench::medianMs([&] { cc.run(sharp, ec, st, {}, out); }, 7, 2);
  r.report("colour_composite_720p", ms, "ms", "CPU blur pyramid + composite (blur, FXAA, paper), synthetic layers");
}
