// Scene load and colour pass for the 247K-triangle city at 1280×720 (issue: foundation).
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "bench_support.h"
#include "sf/base/paths.h"
#include "sf/colour/colour_composite.h"
#include "sf/focus/focus.h"
#include "sf/gl/colour_renderer.h"
#include "sf/gl/context.h"
#include "sf/scene/camera.h"
#include "sf/scene/load_model.h"
#include "sf/style/palette.h"
#include "sf/style/style.h"

using namespace sf;

SF_BENCH("city") {
  auto path = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (path.empty()) {
    r.skip("city.*", "../shared/assets absent");
    return;
  }
  bench::resetPeakMemory();
  // Cold import (no cache) once, then the cached load as the figure users see after the first run.
  scene::LoadOptions cold;
  cold.useCache = false;
  double coldMs = bench::medianMs([&] { (void)scene::loadModel(path, cold); }, 1, 0);
  std::filesystem::path cache = std::filesystem::temp_directory_path() / "stylefocus-bench-cache";
  ::setenv("STYLEFOCUS_CACHE", cache.c_str(), 1);
  (void)scene::loadModel(path);  // fills the cache
  Result<scene::Scene> s = Error{""};
  double warmMs = bench::medianMs([&] { s = scene::loadModel(path); }, 5, 0);
  r.report("city.load", warmMs, "ms", "target <= 1000 (processed-scene cache; Blender 3.4: 220)");
  r.report("city.load_uncached", coldMs, "ms", "Assimp import, first run only");
  if (!s.ok()) return;

  auto ctx = gl::createHeadlessContext();
  if (!ctx) {
    r.skip("city.colour_pass", ctx.error().message);
    return;
  }
  auto ren = gl::ColourRenderer::create();
  if (!ren) {
    r.skip("city.colour_pass", ren.error().message);
    return;
  }
  (*ren)->setScene(*s);
  const int W = 1280, H = 720;
  gl::ColourFrameSpec spec;
  spec.camera = scene::frameBounds(s->bounds, static_cast<float>(W) / H);
  auto st = style::resolveStyle("watercolor");
  spec.style = st.ok() ? *st : style::Style{};
  spec.width = W;
  spec.height = H;
  spec.componentColours = style::componentColours(*s, spec.style, {});
  focus::Focus f;
  f.model = focus::FocusModel::Point2D;
  f.point2d = {0.3f, 0.5f};
  spec.focus = *focus::makeFocusFrame(f, *s, spec.camera, W, H);
  spec.msaa = 1;  // the interactive setting: FXAA
  double ms = bench::medianMs([&] { (void)(*ren)->render(spec); }, 7, 2);
  r.report("city.colour_pass", ms, "ms", "target <= 60 (FXAA, blur on, incl. read-back)");
  spec.msaa = 1;
  spec.timeStages = true;
  // Stages: glFinish after each, medians of 7 frames.
  std::vector<double> stage[6];
  bool stagedOk = true, cpuGeometry = false;
  for (int i = 0; i < 7; ++i) {
    auto frame = (*ren)->render(spec);
    if (!frame.ok()) {
      stagedOk = false;
      break;
    }
    const double v[6] = {frame->geometryMs, frame->blurMs, frame->compositeMs, frame->readbackMs, frame->rasterMs, frame->shadeMs};
    for (int k = 0; k < 6; ++k) stage[k].push_back(v[k]);
    cpuGeometry = frame->cpuRaster;
  }
  auto med = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  spec.timeStages = false;
  if (stagedOk) {
    const char* where = cpuGeometry ? " (CPU: software GL)" : " (GL)";
    r.report("city.colour_pass.geometry", med(stage[0]), "ms", std::string("stage: geometry") + where);
    r.report("city.colour_pass.blur", med(stage[1]), "ms", std::string("stage: blur pyramid") + where);
    r.report("city.colour_pass.composite", med(stage[2]), "ms", std::string("stage: effects + paper") + where);
    if (!cpuGeometry) r.report("city.colour_pass.readback", med(stage[3]), "ms", "stage: glReadPixels + RGBA->BGR");
    if (cpuGeometry) {
      r.report("city.colour_pass.raster", med(stage[4]), "ms", "of the geometry: CPU triangles -> visibility buffer");
      r.report("city.colour_pass.shade", med(stage[5]), "ms", "of the geometry: CPU per-pixel colour and E");
    }
  }
  spec.msaa = 4;
  double ms4 = bench::medianMs([&] { (void)(*ren)->render(spec); }, 5, 1);
  r.report("city.colour_pass_msaa4", ms4, "ms", "the same with 4x MSAA (the CLI's still default)");
  spec.msaa = 1;
  // The same frame with the GL geometry pass (what a software GL costs without the CPU twin).
  spec.raster = gl::Raster::Gl;
  double msGl = bench::medianMs([&] { (void)(*ren)->render(spec); }, 5, 1);
  r.report("city.colour_pass_gl_raster", msGl, "ms", "the colour pass with GL's geometry, blur and composite");
  spec.raster = gl::Raster::Auto;
  spec.style.blur = Transfer(0, 1, 0, 0);
  double msNoBlur = bench::medianMs([&] { (void)(*ren)->render(spec); }, 7, 2);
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
