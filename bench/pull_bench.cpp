// The stylized focus pull (issue 13, point 5): frames per second of a 24-frame pull of the city
// and of Fallingwater at 1280x720 to MP4 (H.264 encode included), on the backend
// backends::openBackend(Auto) picks; and the coherence of the Fallingwater pull of point 3
// (fixed camera, 960x540, the three line settings of sf/anim/coherence.h): popping of v, with
// opacity, toggle rate and near/far-third density; and the same pull with the camera orbiting.
#include <cmath>
#include <filesystem>

#include "bench_support.h"
#include "frame_bench.h"
#include "sf/anim/coherence.h"
#include "sf/anim/pull.h"
#include "sf/frame/frame_setup.h"
#include "sf/scene/load_model.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {
// The quick-form pulls of docs/focus.md: a 2D focus from 2d:U0,0.6 to 2d:U1,0.4, ink-wash.
std::unique_ptr<anim::Timeline> pullOf(const scene::Scene& s, int W, int H, double seconds, double fps, float u0 = 0.2f,
                                       float u1 = 0.8f) {
  io::SceneFile sf;
  sf.width = W;
  sf.height = H;
  auto base = frame::resolveSetup(sf, s, {});
  if (!base) return nullptr;
  focus::Focus a, b;
  a.model = b.model = focus::FocusModel::Point2D;
  a.point2d = {u0, 0.6f};
  b.point2d = {u1, 0.4f};
  return std::make_unique<anim::Timeline>(anim::quickPull(a, b, seconds, fps), *base, s);
}

std::unique_ptr<anim::Timeline> acrossPull(const scene::Scene& s, int W, int H, double seconds, double fps) {
  io::SceneFile sf;
  sf.width = W;
  sf.height = H;
  auto base = frame::resolveSetup(sf, s, {});
  if (!base) return nullptr;
  const anim::FocusPair ends = anim::acrossModel(s);
  return std::make_unique<anim::Timeline>(anim::quickPull(ends.from, ends.to, seconds, fps), *base, s);
}

// The pull across with the camera orbiting 20 degrees about the model's middle as the focus moves
// (docs/focus.md, point 1: keys at azimuth 25 and 45 degrees, elevation 28, fov 35, 3600 units
// away: Fallingwater's distance).
std::unique_ptr<anim::Timeline> orbitingPull(const scene::Scene& s, int W, int H) {
  auto across = acrossPull(s, W, H, 5.0, 24.0);
  if (!across) return nullptr;
  io::Animation a = across->animation();
  const glm::vec3 target = s.bounds.centre();
  auto at = [&](float azimuthDeg) {
    const float az = glm::radians(azimuthDeg), el = glm::radians(28.f), d = 3600.f;
    io::CameraKey k;
    k.target = target;
    k.eye = target + d * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    k.fovYDeg = 35.f;
    return k;
  };
  a.keys.front().camera = at(25.f);
  a.keys.back().camera = at(45.f);
  io::SceneFile sf;
  sf.width = W;
  sf.height = H;
  auto base = frame::resolveSetup(sf, s, {});
  if (!base) return nullptr;
  return std::make_unique<anim::Timeline>(std::move(a), *base, s);
}

// The three line settings' coherence over a timeline, each on a fresh renderer.
Result<std::vector<anim::CoherenceRun>> coherenceRuns(const scene::Scene& s, const anim::Timeline& tl) {
  std::vector<anim::CoherenceRun> runs;
  for (auto setting : {anim::LineSetting::Binary, anim::LineSetting::Window, anim::LineSetting::Temporal}) {
    SF_ASSIGN(auto ren, bench::openRenderer(backends::Choice::Auto, s));
    SF_ASSIGN(anim::CoherenceRun run, anim::measureCoherence(*ren, tl, {0, tl.frameCount() - 1}, setting, 1));
    runs.push_back(std::move(run));
  }
  return runs;
}

void pullFps(bench::Reporter& r, const char* key, const char* rel, const char* target) {
  auto path = bench::sharedAsset(rel);
  if (path.empty()) {
    r.skip(key, std::string("../shared/assets/") + rel + " absent");
    return;
  }
  bench::useBenchCache();
  auto s = scene::loadModel(path);
  if (!s) return r.skip(key, s.error().message);
  auto ren = bench::openRenderer(backends::Choice::Auto, *s);
  if (!ren) return r.skip(key, ren.error().message);
  auto tl = pullOf(*s, 1280, 720, 1.0, 24.0);
  if (!tl) return r.skip(key, "no setup");
  anim::PullJob job;
  job.range = {0, tl->frameCount() - 1};
  job.runs = {job.range};
  job.video = fs::temp_directory_path() / "stylefocus-bench-pull.mp4";
  auto rep = anim::renderPull(**ren, *tl, job);
  std::error_code ec;
  fs::remove(*job.video, ec);
  if (!rep) return r.skip(key, rep.error().message);
  r.report(key, rep->framesPerSecond, "fps",
           std::string(target) + " (24 frames, 1280x720, 4x MSAA, H.264 encode included) [" + (*ren)->backend().name() + " backend]");
}
}  // namespace

SF_BENCH("pull") {
  pullFps(r, "pull.city_fps", "models/architecture/0ad_napata_city_247k.obj", "target >= 5");
  pullFps(r, "pull.fallingwater_fps", "models/architecture/dpix_fallingwater.dae", "target >= 20");

  auto path = bench::sharedAsset("models/architecture/dpix_fallingwater.dae");
  if (path.empty()) return r.skip("pull.popping_*", "../shared/assets/models/architecture/dpix_fallingwater.dae absent");
  auto s = scene::loadModel(path);
  if (!s) return r.skip("pull.popping_*", s.error().message);
  // The pull of the point 1 (cli.PullOfSharedModels): 120 frames, 5 s at 24 fps, the
  // focus through the model's centre along its widest horizontal axis, from a tenth of the way
  // across to nine tenths.
  auto tl = acrossPull(*s, 960, 540, 5.0, 24.0);
  if (!tl) return r.skip("pull.popping_*", "no setup");
  auto measured = coherenceRuns(*s, *tl);
  if (!measured) return r.skip("pull.popping_*", measured.error().message);
  // On the popping of v, the density decisions (docs/focus.md says why); with the pull's own fade
  // of opacity in it, the ratios are reported beside.
  const anim::CoherenceRatios q = anim::coherenceRatios(*measured);
  r.report("pull.popping_w5_over_binary", q.poppingW5OverBinary, "",
           "target <= 0.4 (popping of v; Fallingwater, fixed camera, the 120-frame pull across it at 960x540; docs/focus.md)");
  r.report("pull.popping_temporal_over_w5", q.poppingTemporalOverW5, "", "target <= 0.5 (popping of v)");
  r.report("pull.popping_opacity_w5_over_binary", q.poppingOpacityW5OverBinary, "",
           "popping with the emphasis's fade of opacity in it (no target)");
  r.report("pull.popping_opacity_temporal_over_w5", q.poppingOpacityTemporalOverW5, "",
           "popping with the emphasis's fade of opacity in it (no target)");
  r.report("pull.toggle_rate_percent", q.toggleRatePercent, "%", "target <= 1 (w = 5 + temporal, per frame)");
  r.report("pull.near_over_far_density", q.nearOverFar, "",
           "target >= 1.5 (w = 5 + temporal: line ink of the model's third nearest the focus over the farthest, last frame)");
  r.report("pull.abrupt_w5_over_binary", q.abruptW5OverBinary, "",
           "length whose v changes by more than 0.5 in a frame: the pops proper (no target)");

  // The same pull with the camera orbiting: lines slide across the pixel grid, the binary test's
  // case of weak coherence in the paper (§3.3).
  auto orbit = orbitingPull(*s, 960, 540);
  if (!orbit) return r.skip("pull.orbit_*", "no setup");
  auto orbitRuns = coherenceRuns(*s, *orbit);
  if (!orbitRuns) return r.skip("pull.orbit_*", orbitRuns.error().message);
  const anim::CoherenceRatios o = anim::coherenceRatios(*orbitRuns);
  r.report("pull.orbit_popping_w5_over_binary", o.poppingW5OverBinary, "",
           "popping of v, the pull with the camera orbiting 20 degrees (no target; docs/focus.md)");
  r.report("pull.orbit_popping_temporal_over_w5", o.poppingTemporalOverW5, "", "popping of v, camera orbiting (no target)");
  r.report("pull.orbit_abrupt_w5_over_binary", o.abruptW5OverBinary, "", "pops proper, camera orbiting (no target)");
  r.report("pull.orbit_toggle_rate_percent", o.toggleRatePercent, "%", "w = 5 + temporal, camera orbiting (no target)");
}
