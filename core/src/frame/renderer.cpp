// The stylized-focus frame (Cole et al. 2006, §3.1–3.3) over a backend, and what a change redoes
// (§4: "when only parameters such as the degree of focus are adjusted, the application refreshes
// at video rates"). See sf/frame/renderer.h.
#include "sf/frame/renderer.h"

#include <chrono>
#include <cmath>
#include <future>

#include "line_passes.h"
#include "sf/lines/line_cache.h"

namespace sf::frame {

namespace {
using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

// What changed between two styles, as the parameter table declares it: one flag per
// sf::Invalidates value.
unsigned changedStages(const style::Style& a, const style::Style& b) {
  unsigned flags = 0;
  const auto& table = style::styleParams();
  for (const auto& e : table.entries())
    if (table.get(a, e) != table.get(b, e)) flags |= 1u << static_cast<unsigned>(e.info.invalidates);
  return flags;
}
constexpr unsigned bit(Invalidates i) { return 1u << static_cast<unsigned>(i); }

float weakestEmphasis(const style::Style& st) { return std::min(st.e0, st.e1); }

// E per pixel from the coverage-weighted layers: E * cov / cov where the model covers the pixel
// (any part of it), the weakest emphasis elsewhere.
void emphasisOf(const cv::Mat& e2, float weakest, cv::Mat& E, cv::Mat& coverage) {
  cv::extractChannel(e2, coverage, 1);
  E.create(e2.size(), CV_32F);
  for (int y = 0; y < E.rows; ++y) {
    const cv::Vec2f* in = e2.ptr<cv::Vec2f>(y);
    float* o = E.ptr<float>(y);
    for (int x = 0; x < E.cols; ++x) o[x] = in[x][1] > 1e-3f ? std::clamp(in[x][0] / in[x][1], 0.f, 1.f) : weakest;
  }
}
}  // namespace

// What the last frame left for the next one.
struct Renderer::Cache {
  bool haveFrame = false;
  View view;                 // of the visibility pass
  style::Style style;        // of the last frame
  std::vector<glm::vec3> colours;
  bool coloursValid = false;
  // Lines: the active paths and the samples + item test of `lineViewOf`.
  detail::ActivePaths active;
  std::uint64_t pathsGeneration = 1;
  bool lineViewValid = false;
  View lineViewOf;
  detail::LineView lineView;
};

Renderer::Renderer(std::unique_ptr<Backend> backend) : backend_(std::move(backend)), cache_(std::make_unique<Cache>()) {}
Renderer::~Renderer() = default;

void Renderer::setScene(const scene::Scene& s, SceneOptions o) {
  scene_ = std::make_shared<const scene::Scene>(s);
  sceneOptions_ = std::move(o);
  backend_->setScene(scene_);
  lines_ = {};
  linesGiven_ = false;
  linesOptions_.reset();
  const std::uint64_t generation = cache_->pathsGeneration + 1;
  *cache_ = Cache{};
  cache_->pathsGeneration = generation;
}

void Renderer::setFeatureLines(lines::FeatureLines fl) {
  lines_ = std::move(fl);
  linesGiven_ = true;
  cache_->active.mask = -1;
  cache_->lineViewValid = false;
  ++cache_->pathsGeneration;
}

Result<Frame> Renderer::render(const FrameSpec& spec, LineHistory* history) {
  if (!scene_) return Error{"render: no scene"};
  const int W = spec.width, H = spec.height;
  if (W < 1 || H < 1 || W > 16384 || H > 16384)
    return Error{"render: image size " + std::to_string(W) + "x" + std::to_string(H) + " is outside 1..16384"};
  if (!spec.componentColours.empty() && spec.componentColours.size() != scene_->components.size())
    return Error{"render: one colour per component is needed"};
  const auto t0 = Clock::now();
  Cache& c = *cache_;
  const style::Style& st = spec.style;
  const View view{spec.camera, W, H, backend_->samplesFor(spec.msaa)};
  const unsigned changed = c.haveFrame ? changedStages(c.style, st) : ~0u;
  const bool viewChanged = !c.haveFrame || !(view == c.view);
  Frame f;
  f.drewLines = spec.lines && st.linesEnabled;
  ++work_.frames;

  // The per-component colours: given, or the style's (palette, source, variation).
  bool coloursChanged = false;
  if (!spec.componentColours.empty()) {
    coloursChanged = !c.haveFrame || c.colours != spec.componentColours;
    if (coloursChanged) c.colours = spec.componentColours;
    c.coloursValid = false;  // next frame without given colours recomputes
  } else if (!c.coloursValid || (changed & bit(Invalidates::SceneColours))) {
    auto colours = style::componentColours(*scene_, st, sceneOptions_.colourRules);
    coloursChanged = colours != c.colours || !c.haveFrame;
    c.colours = std::move(colours);
    c.coloursValid = true;
    ++work_.colourRecomputes;
  }

  // The scene's feature lines, with this style's crease angle and defect test (re-extracted
  // when either changes).
  lines::FeatureLineOptions lineOpt;
  lineOpt.creaseAngleDeg = st.creaseAngleDeg;
  lineOpt.dropMeshDefects = !st.drawMeshDefects;
  if (f.drewLines && !linesGiven_ && linesOptions_ != lineOpt) {
    lines_ = lines::extractFeatureLinesCached(*scene_, lineOpt, sceneOptions_.lineCacheDir);
    linesOptions_ = lineOpt;
    c.active.mask = -1;
    ++c.pathsGeneration;
    ++work_.featureLineExtractions;
  }
  if (history && history->pathsGeneration != c.pathsGeneration) {
    history->reset();
    history->pathsGeneration = c.pathsGeneration;
  }

  // Line samples for this view, on another thread while the colour pass draws.
  bool resample = false;
  if (f.drewLines) {
    const std::uint8_t mask = detail::enabledKinds(st);
    if (c.active.mask != mask) {
      detail::selectPaths(lines_.paths, mask, c.active);
      ++c.pathsGeneration;  // path ids changed
      if (history) {
        history->reset();
        history->pathsGeneration = c.pathsGeneration;
      }
      c.lineViewValid = false;
    }
    resample = !c.lineViewValid || !(c.lineViewOf == view) || (changed & bit(Invalidates::LineSelection));
  }
  std::future<void> sampling;
  auto sample = [&] {
    detail::sampleView(lines_, c.active, st, view, c.lineView);
    ++work_.lineSamplings;
  };
  if (resample && spec.overlapLineSampling) sampling = std::async(std::launch::async, sample);

  // --- the colour pass (§3.2) ---
  auto tc = Clock::now();
  Status colourStatus = okStatus();
  cv::Mat colourImage;
  if (viewChanged) colourStatus = backend_->drawVisibility(view);
  auto tv = Clock::now();
  // The crease angle also picks the shading normals of shading.normals = auto.
  const bool shadeColour = viewChanged || coloursChanged || (changed & bit(Invalidates::Shading)) ||
                           ((changed & bit(Invalidates::FeatureLines)) && st.shading == style::Shading::Auto);
  const ShadeInputs in{&spec.focus, &st, c.colours};
  if (colourStatus.ok()) colourStatus = backend_->shade(in, shadeColour ? kShadeAll : kShadeEmphasis);
  auto ts = Clock::now();
  if (colourStatus.ok()) colourStatus = backend_->composite(st, spec.fxaa, !shadeColour, colourImage);
  auto t1 = Clock::now();
  f.visibilityMs = ms(tc, tv);
  f.shadeMs = ms(tv, ts);
  f.colourCompositeMs = ms(ts, t1);
  f.colourMs = ms(tc, t1);
  f.featureLinesMs = ms(t0, tc);
  if (sampling.valid()) sampling.get();
  if (!colourStatus.ok()) {
    c.haveFrame = false;
    return colourStatus.error();
  }
  c.haveFrame = true;
  c.view = view;
  c.style = st;
  f.colour = colourImage;
  if (spec.readEmphasis || spec.readLayers) {
    SharpLayers layers = backend_->readSharpLayers();
    if (spec.readEmphasis) emphasisOf(layers.emphasis, weakestEmphasis(st), f.emphasis, f.coverage);
    if (spec.readLayers) f.sharp = std::move(layers);
  }

  // --- the line passes (§3.2–3.3) ---
  if (f.drewLines) {
    LineResult& L = f.lines;
    if (resample) {
      if (!spec.overlapLineSampling) sample();
      detail::testVisibility(*backend_, view, c.lineView);
      ++work_.lineVisibilityTests;
      c.lineViewValid = true;
      c.lineViewOf = view;
      L.silhouetteMs = c.lineView.silhouetteMs;
      L.sampleMs = c.lineView.sampleMs;
      L.visibilityMs = c.lineView.visibilityMs;
    } else {
      L.reusedView = true;
    }
    const detail::LineView& lv = c.lineView;
    const auto tl = Clock::now();
    L.samplesShared = lv.samples;
    L.staticPaths = lv.staticPaths;
    L.silhouettePaths = lv.silhouettes.paths.pathCount();
    L.visible = lv.visible;
    L.depthVisible = lv.depthVisible;
    L.visibilityFilter = lv.visibilityFilter;
    detail::drawLines(*backend_, lv, c.active, spec, history, L);
    ++work_.priorityBuffers;
    ++work_.strokePasses;
    L.milliseconds = ms(tl, Clock::now()) + L.silhouetteMs + L.sampleMs + L.visibilityMs;
  } else {
    f.lines.coverage = cv::Mat(H, W, CV_8UC1, cv::Scalar(0));
  }
  auto t2 = Clock::now();
  f.linesMs = ms(t1, t2);

  // --- lines over colour ---
  f.image = f.drewLines ? compositeLines(colourImage, f.lines.coverage, st.lineColour) : colourImage.clone();
  if (spec.wantLayers) {
    f.colourOnly = colourImage;
    f.linesRgba = linesLayerRgba(f.lines.coverage, st.lineColour);
  }
  auto t3 = Clock::now();
  f.compositeMs = ms(t2, t3);
  f.milliseconds = ms(t0, t3);
  return f;
}

Result<AuxLayers> Renderer::auxFor(const FrameSpec& spec) {
  if (!scene_) return Error{"pick: no scene"};
  Cache& c = *cache_;
  const View view{spec.camera, spec.width, spec.height, backend_->samplesFor(spec.msaa)};
  if (!c.haveFrame || !(view == c.view)) {
    SF_TRY(backend_->drawVisibility(view));
    c.view = view;
    c.haveFrame = false;  // the next frame shades again
  }
  if (!c.coloursValid && spec.componentColours.empty()) {
    c.colours = style::componentColours(*scene_, spec.style, sceneOptions_.colourRules);
    c.coloursValid = true;
  }
  const std::vector<glm::vec3>& colours = spec.componentColours.empty() ? c.colours : spec.componentColours;
  return backend_->readAux({&spec.focus, &spec.style, colours});
}

namespace {
Pick pickAt(const AuxLayers& aux, int x, int y) {
  const cv::Vec3f p = aux.positions.at<cv::Vec3f>(y, x);
  return Pick{glm::vec3(p[0], p[1], p[2]), aux.ids.at<int>(y, x) - 1};
}
}  // namespace

Result<std::optional<Pick>> Renderer::pick(const FrameSpec& spec, int x, int y) {
  if (!scene_) return Error{"pick: no scene"};
  if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) return std::optional<Pick>{};
  SF_ASSIGN(AuxLayers aux, auxFor(spec));
  if (aux.ids.at<int>(y, x) == 0) return std::optional<Pick>{};
  return std::optional<Pick>{pickAt(aux, x, y)};
}

Result<std::optional<Renderer::NearestPick>> Renderer::nearestPick(const FrameSpec& spec, int x, int y) {
  SF_ASSIGN(AuxLayers aux, auxFor(spec));
  std::optional<NearestPick> best;
  long bestD2 = -1;
  for (int r = 0; r < aux.ids.rows; ++r) {
    const int* id = aux.ids.ptr<int>(r);
    for (int c = 0; c < aux.ids.cols; ++c) {
      if (id[c] == 0) continue;
      const long d2 = static_cast<long>(c - x) * (c - x) + static_cast<long>(r - y) * (r - y);
      if (bestD2 >= 0 && d2 >= bestD2) continue;
      bestD2 = d2;
      best = NearestPick{pickAt(aux, c, r), c, r, std::sqrt(static_cast<float>(d2))};
    }
  }
  return best;
}

}  // namespace sf::frame
