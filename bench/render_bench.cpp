// Scene load and colour pass for the 247K-triangle city at 1280×720 (issue: foundation): the
// colour pass alone (lines off) through frame::Renderer, on the backend backends::openBackend(Auto)
// picks; each frame a new view (bench::newView), so that nothing is kept from the last.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "bench_support.h"
#include "frame_bench.h"
#include "sf/colour/colour_composite.h"
#include "sf/colour/shade_layers.h"
#include "sf/colour/triangle_raster.h"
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

// A focus change with the camera fixed, as a live renderer meets it: the CPU colour pass's
// shading and composite for the city at 1280x720 in full, and what depends on the emphasis alone
// (ShadeParts::Emphasis into the last layers; CompositeOptions::sameColour keeps the pyramid's
// colour levels). The visibility buffer is the camera's, drawn once. Watercolor: blur, FXAA,
// paper. Each run moves the focus between two places.
SF_BENCH("city_refocus") {
  auto path = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (path.empty()) {
    r.skip("city_refocus.*", "../shared/assets absent");
    return;
  }
  std::filesystem::path cache = std::filesystem::temp_directory_path() / "stylefocus-bench-cache";
  ::setenv("STYLEFOCUS_CACHE", cache.c_str(), 1);
  auto s = scene::loadModel(path);
  if (!s.ok()) {
    r.skip("city_refocus.*", s.error().message);
    return;
  }
  const int W = 1280, H = 720;
  const float aspect = static_cast<float>(W) / H;
  colour::ShadeSpec spec;
  spec.camera = scene::frameBounds(s->bounds, aspect);
  auto st = style::resolveStyle("watercolor");
  spec.style = st.ok() ? *st : style::Style{};
  spec.componentColours = style::componentColours(*s, spec.style, {});
  colour::TriangleRasteriser raster;
  colour::VisibilityBuffer vis;
  const glm::mat4 viewProj = spec.camera.projection(aspect) * spec.camera.view();
  const double rasterMs = bench::medianMs([&] { raster.draw(s->mesh, viewProj, W, H, vis); }, 5, 1);
  r.report("city_refocus.raster", rasterMs, "ms", "CPU triangles -> visibility buffer (the camera's; kept on a refocus)");
  const colour::SceneShading shading(*s);
  // Two foci of a model, taken in turn.
  auto foci = [&](focus::FocusModel model) {
    std::vector<focus::FocusFrame> v;
    for (int i = 0; i < 2; ++i) {
      focus::Focus f;
      f.model = model;
      f.point2d = {i ? 0.7f : 0.3f, 0.5f};
      f.point = glm::mix(s->bounds.lo, s->bounds.hi, i ? 0.7f : 0.3f);
      v.push_back(*focus::makeFocusFrame(f, *s, spec.camera, W, H));
    }
    return v;
  };
  colour::ShadedLayers layers;
  int turn = 0;
  auto shadeMs = [&](const std::vector<focus::FocusFrame>& f, colour::ShadeParts parts) {
    shading.shade(*s, vis, spec, layers);
    return bench::medianMs([&] {
      spec.focus = f[static_cast<std::size_t>(++turn % 2)];
      shading.shade(*s, vis, spec, layers, parts);
    }, 9, 2);
  };
  const auto f2d = foci(focus::FocusModel::Point2D), f3d = foci(focus::FocusModel::Point3D);
  const double shade2d = shadeMs(f2d, colour::ShadeParts::All);
  const double shade2dE = shadeMs(f2d, colour::ShadeParts::Emphasis);
  const double shade3d = shadeMs(f3d, colour::ShadeParts::All);
  const double shade3dE = shadeMs(f3d, colour::ShadeParts::Emphasis);
  r.report("city_refocus.shade", shade2d, "ms", "CPU shading, colour and E (2D focus)");
  r.report("city_refocus.shade_emphasis", shade2dE, "ms", "the same, E alone (ShadeParts::Emphasis)");
  r.report("city_refocus.shade_3d", shade3d, "ms", "CPU shading, colour and E (3D focus)");
  r.report("city_refocus.shade_emphasis_3d", shade3dE, "ms", "the same, E alone");
  // The composite of one sharp image under the two foci's emphasis.
  cv::Mat emphasis[2];
  for (int i = 0; i < 2; ++i) {
    spec.focus = f2d[static_cast<std::size_t>(i)];
    shading.shade(*s, vis, spec, layers);
    emphasis[i] = layers.emphasisTimesCoverage.clone();
  }
  colour::ColourComposite cc;
  cv::Mat out;
  bool kept = true;
  std::vector<double> levels;
  auto compositeMs = [&](bool sameColour) {
    colour::CompositeOptions o;
    o.sameColour = sameColour;
    cc.run(layers.sharp, emphasis[0], spec.style, {}, out);
    levels.clear();
    const double ms = bench::medianMs([&] {
      cc.run(layers.sharp, emphasis[++turn % 2], spec.style, o, out);
      kept = kept && cc.timings().colourLevelsKept == sameColour;
      levels.push_back(cc.timings().levelsMs);
    }, 9, 2);
    std::sort(levels.begin(), levels.end());
    return ms;
  };
  const double composite = compositeMs(false), compositeLevels = levels[levels.size() / 2];
  const double compositeSame = compositeMs(true), compositeSameLevels = levels[levels.size() / 2];
  r.report("city_refocus.composite", composite, "ms", "CPU blur pyramid + composite");
  r.report("city_refocus.composite_same_colour", compositeSame, "ms",
           kept ? "the same, the colour levels kept (CompositeOptions::sameColour)"
                : "the same with sameColour (colour levels NOT kept: no blur?)");
  r.report("city_refocus.pyramid", compositeLevels, "ms", "of the composite: the blur pyramid");
  r.report("city_refocus.pyramid_same_colour", compositeSameLevels, "ms", "of it: the emphasis levels alone");
  r.report("city_refocus.frame", shade2d + composite, "ms", "shade + composite, 2D focus (raster aside)");
  r.report("city_refocus.frame_refocus", shade2dE + compositeSame, "ms", "E-only shade + composite keeping the colour levels");
}
