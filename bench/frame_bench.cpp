#include "frame_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <vector>

#include "sf/base/paths.h"
#include "sf/focus/focus.h"
#include "sf/scene/camera.h"

namespace sf::bench {

void useBenchCache() {
  const std::filesystem::path cache = std::filesystem::temp_directory_path() / "stylefocus-bench-cache";
  ::setenv("STYLEFOCUS_CACHE", cache.c_str(), 1);
}

Result<std::unique_ptr<frame::Renderer>> openRenderer(backends::Choice choice, const scene::Scene& s,
                                                      std::string* how) {
  SF_ASSIGN(backends::Opened opened, backends::openBackend(choice));
  if (how) *how = opened.why;
  auto r = std::make_unique<frame::Renderer>(std::move(opened.backend));
  r->setScene(s, frame::SceneOptions{{}, cacheDir()});
  return r;
}

frame::FrameSpec frameSpec(const scene::Scene& s, const style::Style& st, const focus::Focus& f, int W, int H) {
  frame::FrameSpec spec;
  spec.camera = scene::frameBounds(s.bounds, static_cast<float>(W) / static_cast<float>(H));
  spec.style = st;
  spec.width = W;
  spec.height = H;
  spec.focus = *focus::makeFocusFrame(f, s, spec.camera, W, H);
  spec.msaa = 1;
  spec.fxaa = true;
  spec.lines = true;
  return spec;
}

frame::FrameSpec newView(frame::FrameSpec spec, int k) {
  if (k % 2)
    for (int i = 0; i < 4; ++i) spec.camera.eye.x = std::nextafter(spec.camera.eye.x, std::numeric_limits<float>::infinity());
  return spec;
}

namespace {
frame::WorkCounts minus(const frame::WorkCounts& a, const frame::WorkCounts& b) {
  return {a.featureLineExtractions - b.featureLineExtractions, a.colourRecomputes - b.colourRecomputes,
          a.lineSamplings - b.lineSamplings, a.lineVisibilityTests - b.lineVisibilityTests, a.priorityBuffers - b.priorityBuffers,
          a.strokePasses - b.strokePasses, a.frames - b.frames};
}
frame::BackendCounts minus(const frame::BackendCounts& a, const frame::BackendCounts& b) {
  return {a.visibilityPasses - b.visibilityPasses, a.colourShades - b.colourShades, a.emphasisShades - b.emphasisShades,
          a.colourLevelBuilds - b.colourLevelBuilds, a.composites - b.composites};
}
}  // namespace

std::string FocusUpdates::note() const {
  const double n = std::max(frames, 1);
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "shade %.1f + composite %.1f + lines %.1f ms; per update: %.3g samplings, %.3g item buffers, "
                "%.3g visibility passes, %.3g colour shades, %.3g emphasis shades, %.3g priority buffers",
                shadeMs, compositeMs, linesMs, static_cast<double>(work.lineSamplings) / n, static_cast<double>(work.lineVisibilityTests) / n,
                static_cast<double>(backend.visibilityPasses) / n, static_cast<double>(backend.colourShades) / n,
                static_cast<double>(backend.emphasisShades) / n, static_cast<double>(work.priorityBuffers) / n);
  return buf;
}

FocusUpdates measureFocusUpdates(frame::Renderer& r, const frame::FrameSpec& spec, const focus::FocusFrame& a,
                                 const focus::FocusFrame& b, int frames) {
  frame::FrameSpec s = spec;
  FocusUpdates out;
  for (const focus::FocusFrame* f : {&a, &b}) {  // warm-up: the view drawn, one update
    s.focus = *f;
    if (!r.render(s).ok()) return out;
  }
  const frame::WorkCounts work0 = r.work();
  const frame::BackendCounts backend0 = r.backend().counts();
  std::vector<double> ms[4];  // wall, shade, composite, lines
  for (int k = 0; k < frames; ++k) {
    s.focus = k % 2 ? b : a;
    const auto t0 = std::chrono::steady_clock::now();
    auto f = r.render(s);
    if (!f.ok()) return out;
    ms[0].push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ms[1].push_back(f->shadeMs);
    ms[2].push_back(f->colourCompositeMs);
    ms[3].push_back(f->lines.milliseconds);
  }
  double* into[4] = {&out.medianMs, &out.shadeMs, &out.compositeMs, &out.linesMs};
  for (int i = 0; i < 4; ++i) {
    std::sort(ms[i].begin(), ms[i].end());
    *into[i] = ms[i][ms[i].size() / 2];
  }
  out.frames = frames;
  out.work = minus(r.work(), work0);
  out.backend = minus(r.backend().counts(), backend0);
  return out;
}

}  // namespace sf::bench
