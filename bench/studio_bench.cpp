// The studio's viewport (issue 14, point 4): frames through the RenderWorker, as the studio asks
// for them — the document resolved on the UI thread by a ViewResolver, interactive quality
// (msaa 1 + FXAA), 1280x720, the backend backends::openBackend(Auto) picks — while d1 is dragged
// (FZK-Haus, the studio's default scene; the city) and while the city is orbited. Each request
// waits for its frame (the frame's time is the worker's; a drag's next request would replace a
// pending one). Beyond the paper.
#include <algorithm>
#include <filesystem>
#include <numeric>

#include "bench_support.h"
#include "frame_bench.h"
#include "sf/base/paths.h"
#include "sf/scene/load_model.h"
#include "sf/studio/render_worker.h"
#include "sf/studio/view.h"

using namespace sf;
namespace fs = std::filesystem;

namespace {

constexpr int kW = 1280, kH = 720, kSteps = 30;

struct Series {
  std::vector<double> ms;
  double mean() const { return ms.empty() ? 0 : std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size()); }
  double p95() const {
    if (ms.empty()) return 0;
    std::vector<double> v = ms;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * static_cast<double>(v.size())))];
  }
  double max() const { return ms.empty() ? 0 : *std::max_element(ms.begin(), ms.end()); }
};

struct Run {
  Series frame, setup;  // the worker's frame ms; the UI thread's resolve ms
  Series colour, lines, composite;  // the renderer's parts of the frame
  double afterRefineMs = -1;        // a drag's frame after the worker refined the last one
  double firstSetupMs = -1;         // the warm-up's resolve: the automatic framing and colours
  std::string error;
};

// One viewport: a worker on the Auto backend with the scene, and the UI thread's resolver.
struct Viewport {
  std::shared_ptr<const scene::Scene> scene;
  studio::ViewResolver resolver;
  studio::RenderWorker worker;
  std::string backendName;
  std::uint64_t id = 0;

  explicit Viewport(std::shared_ptr<const scene::Scene> s)
      : scene(s), resolver(s), worker(studio::RenderWorker::BackendFactory([this]() -> Result<std::unique_ptr<frame::Backend>> {
          SF_ASSIGN(backends::Opened o, backends::openBackend(backends::Choice::Auto));
          backendName = o.backend->name();
          return std::move(o.backend);
        })) {
    worker.setRefineDelay(std::chrono::hours(1));  // the drag's frames only
  }

  // Resolves (timed) and renders one interactive frame; false on an error.
  bool frame(const studio::Document& d, Run& run) {
    const auto t0 = std::chrono::steady_clock::now();
    auto spec = resolver.frameSpecAt(d, d.time, kW, kH);
    run.setup.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!spec) {
      run.error = spec.error().message;
      return false;
    }
    studio::FrameRequest r;
    r.id = ++id;
    r.spec = std::move(*spec);
    r.interactive = true;
    worker.submit(std::move(r));
    for (;;) {
      if (auto f = worker.takeFinished()) {
        if (!f->error.empty()) {
          run.error = f->error;
          return false;
        }
        run.frame.ms.push_back(f->milliseconds);
        run.colour.ms.push_back(f->colourMs);
        run.lines.ms.push_back(f->linesMs);
        run.composite.ms.push_back(f->compositeMs);
        return true;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
};

Result<studio::Document> documentFor(const fs::path& model) {
  SF_ASSIGN(io::SceneFile base, io::loadSceneFile(assetDir() / "scenes" / "default.json"));
  studio::Document d;
  d.mode = studio::Mode::Scene;
  d.scene = base;
  if (!model.empty()) {  // another model, opened as the studio opens one: the default scene's settings
    d.scene.model = fs::absolute(model).string();
    d.scene.colourRules.clear();
    d.scene.focus.reset();
  }
  return d;
}

// d1 dragged from 0.15 to 0.6 over kSteps requests (one warm-up frame first).
Run drag(Viewport& v, studio::Document d) {
  Run run, warm;
  if (!v.frame(d, warm)) return warm;
  run.firstSetupMs = warm.setup.ms.front();
  for (int i = 0; i < kSteps; ++i) {
    d.scene.styleOverrides["focus.d1"] = 0.15 + 0.45 * i / (kSteps - 1);
    if (!v.frame(d, run)) break;
  }
  // A pause (the worker refines the last frame at full quality), then the drag goes on.
  v.worker.waitIdle();
  (void)v.worker.takeFinished();
  Run after;
  d.scene.styleOverrides["focus.d1"] = 0.5;
  if (v.frame(d, after)) run.afterRefineMs = after.frame.ms.front();
  return run;
}

// kSteps orbit steps of 12 px across the viewport, as a mouse drag sets the camera.
Run orbit(Viewport& v, studio::Document d) {
  Run run, warm;
  if (!v.frame(d, warm)) return warm;
  auto setup = v.resolver.setupAt(d, 0, kW, kH);
  if (!setup) {
    warm.error = setup.error().message;
    return warm;
  }
  studio::OrbitCamera oc = studio::OrbitCamera::from(setup->camera);
  for (int i = 0; i < kSteps; ++i) {
    oc.orbit(12.f, 0.f, kH);
    d.scene.camera.automatic = false;
    d.scene.camera.camera = oc.camera(*v.scene);
    if (!v.frame(d, run)) break;
  }
  return run;
}

void report(bench::Reporter& r, const std::string& key, const Run& run, const std::string& target, const std::string& what,
            const std::string& backend) {
  if (!run.error.empty()) return r.skip(key, run.error);
  const double mean = run.frame.mean();
  r.report(key, mean > 0 ? 1000.0 / mean : 0.0, "fps",
           target + "; " + what + ": frame mean " + std::to_string(mean) + " ms, p95 " + std::to_string(run.frame.p95()) +
               " ms over " + std::to_string(run.frame.ms.size()) + " (colour " + std::to_string(run.colour.mean()) + " + lines " +
               std::to_string(run.lines.mean()) + " + composite " + std::to_string(run.composite.mean()) +
               " ms; 1280x720, msaa 1 + FXAA" +
               (run.afterRefineMs >= 0 ? "; after a refinement " + std::to_string(run.afterRefineMs) + " ms" : std::string()) +
               ") [" + backend + " backend]");
}

Result<std::shared_ptr<const scene::Scene>> load(const fs::path& p) {
  SF_ASSIGN(scene::Scene s, scene::loadModel(p));
  return std::make_shared<const scene::Scene>(std::move(s));
}

}  // namespace

void reportSetup(bench::Reporter& r, const std::string& key, const std::vector<const Run*>& runs, const std::string& what) {
  Series setup;
  double first = -1;
  for (const Run* run : runs) {
    setup.ms.insert(setup.ms.end(), run->setup.ms.begin(), run->setup.ms.end());
    first = std::max(first, run->firstSetupMs);
  }
  if (setup.ms.empty()) return;
  r.report(key, setup.mean(), "ms",
           "target well under 1: the UI thread's ViewResolver::frameSpecAt per edit, " + what + " (p95 " +
               std::to_string(setup.p95()) + ", max " + std::to_string(setup.max()) + " ms over " +
               std::to_string(setup.ms.size()) + "; the first, which frames the model: " + std::to_string(first) +
               " ms, on the worker for a FrameRequest::view)");
}

SF_BENCH("studio_fzk") {
  bench::useBenchCache();
  auto s = load(assetDir() / "models" / "fzk_haus.obj");
  auto d = documentFor({});
  if (!s || !d) return r.skip("studio.fzk_drag_fps", !s ? s.error().message : d.error().message);
  Viewport v(*s);
  v.worker.setScene(*s, frame::SceneOptions{d->scene.colourRules, cacheDir()});
  const Run run = drag(v, *d);
  report(r, "studio.fzk_drag_fps", run, "target >= 30", "FZK-Haus (the default scene), d1 dragged", v.backendName);
  reportSetup(r, "studio.fzk_setup_ms", {&run}, "FZK-Haus");
}

SF_BENCH("studio_city") {
  bench::useBenchCache();
  const fs::path cityPath = bench::sharedAsset("models/architecture/0ad_napata_city_247k.obj");
  if (cityPath.empty()) return r.skip("studio.city_*", "../shared/assets/models/architecture/0ad_napata_city_247k.obj absent");
  auto s = load(cityPath);
  auto d = documentFor(cityPath);
  if (!s || !d) return r.skip("studio.city_*", !s ? s.error().message : d.error().message);
  Viewport v(*s);
  v.worker.setScene(*s, frame::SceneOptions{{}, cacheDir()});
  const Run dr = drag(v, *d);
  report(r, "studio.city_drag_fps", dr, "target >= 12", "the city, d1 dragged", v.backendName);
  const Run orb = orbit(v, *d);
  report(r, "studio.city_orbit_fps", orb, "target >= 6", "the city orbited", v.backendName);
  reportSetup(r, "studio.setup_ms", {&dr, &orb}, "the city dragged and orbited");
  // For comparison: the free frameSpecAt, which resolves everything afresh (frame::resolveSetup).
  Series fresh;
  for (int i = 0; i < 10; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto spec = studio::frameSpecAt(*d, **s, 0, kW, kH);
    fresh.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!spec) return r.skip("studio.setup_uncached_ms", spec.error().message);
  }
  r.report("studio.setup_uncached_ms", fresh.mean(), "ms",
           "the city: studio::frameSpecAt without the resolver, per edit (max " + std::to_string(fresh.max()) + " ms over 10)");
}
