// The line passes (Cole et al. 2006, §3.2–3.3; DESIGN.md 3D pipeline steps 2, 3, 5, 6), written
// once over a Backend:
//   1. samples: the static paths of the enabled kinds and this view's silhouettes, walked at a
//      fixed screen spacing (lines::sampleScreenPaths);
//   2. visibility (beyond the paper, after Cole & Finkelstein 2010): each sample depth-tested
//      against the polygons' depth in its 2x2 footprint with a relative view-depth bias
//      (lines::testSurfaceDepth) — the paper's item buffer let lines hide lines, and paths
//      meeting or running within a pixel of each other came out dashed — then filtered along
//      each path: short, only-just-hidden gaps closed, slivers dropped
//      (lines::closeGapsAndDropSlivers);
//   3. priority buffer: the visible segments as capsules of the width the density transfer gives
//      E, lowest priority first; degree of visibility v per sample in a w x w window
//      (lines::degreeOfVisibility), with per-path hysteresis;
//   4. strokes: the runs with v above a threshold, with width, opacity (x v), texture (two
//      textures mixed by E, along the arc length) and overshoot (path ends extended along their
//      tangent), each a transfer function of E.
#include "line_passes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <utility>

#include <tbb/parallel_for.h>

#include "../lines/path_blocks.h"
#include "sf/base/pixel_scale.h"
#include "sf/lines/continuous_visibility.h"
#include "sf/lines/priority.h"
#include "sf/style/line_textures.h"

namespace sf::frame::detail {

namespace {
constexpr float kDepthBias = 2e-3f;      // relative view-depth offset of a line toward the eye (on its own faces)
constexpr float kClosableDepth = 1e-2f;  // hidden by less than this: a gap that may be closed
// The 1D filter of the visibility bits along each path (beyond the paper), at 720 lines: gaps of
// at most 6 px between visible samples (two missing samples at the default 2-px spacing) are
// closed where the hidden samples are only just hidden; runs shorter than 3 px are dropped.
constexpr float kMaxGapPx = 6.f, kMinRunPx = 3.f;

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point& t) {
  auto now = Clock::now();
  double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}
}  // namespace

std::uint8_t enabledKinds(const style::Style& st) {
  std::uint8_t m = 0;
  if (st.drawCreases) m |= lines::kCrease | lines::kNonManifold;
  if (st.drawBoundaries) m |= lines::kBoundary;
  if (st.drawBorders) m |= lines::kComponentBorder | lines::kMaterialBorder;
  if (st.drawAuthored) m |= lines::kAuthored;
  return m;
}

void selectPaths(const lines::LinePaths& all, std::uint8_t mask, ActivePaths& out) {
  out.mask = mask;
  out.paths = lines::LinePaths{};
  out.ofAll.assign(all.pathCount(), ~0u);
  lines::LinePaths& a = out.paths;
  for (std::size_t p = 0; p < all.pathCount(); ++p) {
    if (!(all.kinds[p] & mask)) continue;
    out.ofAll[p] = static_cast<std::uint32_t>(a.pathCount());
    a.points.insert(a.points.end(), all.points.begin() + all.pointStart[p], all.points.begin() + all.pointStart[p + 1]);
    a.pointStart.push_back(static_cast<std::uint32_t>(a.points.size()));
    a.kinds.push_back(all.kinds[p]);
    a.component.push_back(all.component[p]);
    a.length3d.push_back(all.length3d[p]);
    a.closed.push_back(all.closed[p]);
  }
}

void sampleView(const lines::FeatureLines& fl, const ActivePaths& active, const style::Style& st, const View& v,
                LineView& out) {
  const float scale = pixelScale(v.height);
  auto t = Clock::now();
  out.silhouettes = {};
  if (st.drawSilhouettes && !fl.silhouette.edges.empty()) out.silhouettes = lines::findSilhouettes(fl, v.camera.eye);
  out.staticPaths = static_cast<std::uint32_t>(active.paths.pathCount());
  out.silhouetteMs = msSince(t);
  lines::SampleOptions so;
  so.spacingPx = std::max(0.5f, st.sampleSpacingPx) * scale;
  so.marginPx = 8.f * scale;
  lines::ScreenSamples s = lines::sampleScreenPaths(active.paths, v.camera, v.width, v.height, so, 1);
  if (out.silhouettes.paths.pathCount() > 0)
    lines::appendSamples(s, lines::sampleScreenPaths(out.silhouettes.paths, v.camera, v.width, v.height, so,
                                                     out.staticPaths + 1));
  out.samples = std::make_shared<const lines::ScreenSamples>(std::move(s));
  out.sampleMs = msSince(t);
}

void testVisibility(Backend& b, const View& v, LineView& lv) {
  const lines::ScreenSamples& smp = *lv.samples;
  lv.order = {};  // new samples and visibility: a new draw order
  auto t = Clock::now();
  // Each sample against the polygons' depth (the colour pass's, with its slope-scaled offset):
  // lines do not hide lines (Cole & Finkelstein 2010), so converging and near-coincident paths
  // keep their pixels; then the bits are filtered along each path into runs.
  lines::SurfaceTestOptions so;
  so.depthBias = kDepthBias;
  so.closableDepth = kClosableDepth;
  const std::vector<std::uint8_t> test =
      lines::testSurfaceDepth(smp, b.depth(), v.camera.nearPlane, v.camera.farPlane, so);
  lv.visible.resize(test.size());
  std::vector<std::uint8_t> closable(test.size());
  for (std::size_t i = 0; i < test.size(); ++i) {
    lv.visible[i] = test[i] == 2 ? 1 : 0;
    closable[i] = test[i] != 0 ? 1 : 0;
  }
  lv.depthVisible = static_cast<std::size_t>(std::count(lv.visible.begin(), lv.visible.end(), 1));
  lines::RunFilterOptions rf;
  rf.maxGapPx = kMaxGapPx * pixelScale(v.height);
  rf.minRunPx = kMinRunPx * pixelScale(v.height);
  lv.visibilityFilter = lines::closeGapsAndDropSlivers(smp, lv.visible, closable, rf);
  lv.visibilityMs = msSince(t);
}

namespace {

// Visible segments as capsules, lowest priority first. Consecutive segments that are collinear
// (within 0.05 px) and whose widths stay linear (within 0.05 px) merge into one capsule, up to
// 64 px: the pixels covered are the same, and a rasteriser shades each pixel once instead of
// about width / spacing times.
std::vector<lines::IdCapsule> priorityCapsules(const lines::ScreenSamples& smp, const LineResult& out) {
  const std::size_t N = smp.size();
  auto radius = [&](std::uint32_t i) { return 0.5f * std::max(out.priorityWidthPx[i], 1.f); };
  auto joined = [&](std::uint32_t i) {  // sample i and i + 1 form a drawn segment
    return i + 1 < N && !(smp.flags[i + 1] & lines::kSampleBreakBefore) && out.visible[i] && out.visible[i + 1] &&
           smp.pathId[i + 1] == smp.pathId[i];
  };
  auto build = [&](std::uint32_t p, std::vector<lines::IdCapsule>& segs) {
    const std::uint32_t b = smp.pathSampleStart[p], e = smp.pathSampleStart[p + 1];
    std::uint32_t i = b;
    while (i + 1 < e) {
      if (!joined(i)) {
        ++i;
        continue;
      }
      std::uint32_t j = i + 1;  // the capsule spans samples i..j
      while (j + 1 < e && joined(j)) {
        const glm::vec2 a = smp.pixel[i], c = smp.pixel[j + 1];
        const glm::vec2 d = c - a;
        const float len = glm::length(d);
        if (len > 64.f) break;
        bool ok = len > 1e-4f;
        for (std::uint32_t k = i + 1; k <= j && ok; ++k) {
          const glm::vec2 q = smp.pixel[k] - a;
          const float u = glm::dot(q, d) / (len * len);
          const float off = std::abs(q.x * d.y - q.y * d.x) / len;
          const float rLin = radius(i) + (radius(j + 1) - radius(i)) * u;
          ok = u > 0.f && u < 1.f && off < 0.05f && std::abs(rLin - radius(k)) < 0.05f;
        }
        if (!ok) break;
        ++j;
      }
      segs.push_back({smp.pixel[i], smp.pixel[j], radius(i), radius(j), smp.firstPathId + p});
      i = j;
    }
  };
  // Built in the samples' (memory) order, by blocks of paths (in parallel on a large frame,
  // path_blocks.h), then gathered in the draw order: the draw order visits the paths scattered
  // through the sample arrays.
  const std::size_t paths = smp.pathCount();
  std::vector<std::vector<lines::IdCapsule>> parts(lines::detail::pathBlocks(smp));
  std::vector<std::uint32_t> begin(paths), end(paths);  // path p's capsules in parts[p / kPathBlock]
  lines::detail::forEachPathBlock(smp, [&](std::size_t k, std::size_t first, std::size_t last) {
    for (std::size_t p = first; p < last; ++p) {
      begin[p] = static_cast<std::uint32_t>(parts[k].size());
      build(static_cast<std::uint32_t>(p), parts[k]);
      end[p] = static_cast<std::uint32_t>(parts[k].size());
    }
  });
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  std::vector<lines::IdCapsule> segs;
  segs.reserve(total);
  for (std::uint32_t p : out.drawOrder) {
    const auto& part = parts[p / lines::detail::kPathBlock];
    segs.insert(segs.end(), part.begin() + begin[p], part.begin() + end[p]);
  }
  return segs;
}

// The SVG group of a path of these kinds (with kSilhouette for a static path on this view's
// silhouette): the first of silhouette, boundary, border, crease and authored that it has and the
// style draws (an authored edge on a crease is a crease while creases are drawn, authored when
// only authored lines are).
io::SvgGroup svgGroupOf(std::uint8_t kinds, std::uint8_t enabled) {
  static constexpr std::pair<std::uint8_t, io::SvgGroup> order[] = {
      {lines::kSilhouette, io::SvgGroup::Silhouette},
      {lines::kBoundary, io::SvgGroup::Boundary},
      {lines::kComponentBorder | lines::kMaterialBorder, io::SvgGroup::Border},
      {lines::kCrease | lines::kNonManifold, io::SvgGroup::Crease},
      {lines::kAuthored, io::SvgGroup::Authored}};
  for (std::uint8_t m : {static_cast<std::uint8_t>(enabled | lines::kSilhouette), static_cast<std::uint8_t>(0xff)})
    for (const auto& [bits, g] : order)
      if (kinds & bits & m) return g;
  return io::SvgGroup::Crease;
}

// Per run, its centre line with the effects' values: [overshoot point] samples [overshoot
// point]; runs of fewer than two points dropped. Fills `points`/`start` (Strokes) and, when
// wanted, out.strokes (each run's group from `pathKinds`, per path of `smp`, this frame's kinds).
// Silhouettes and boundaries keep the style's outline floors of width and opacity (the context
// stays legible; beyond the paper, whose transfers apply to every line alike).
void strokePoints(const lines::ScreenSamples& smp, const style::Style& st, float scale, bool wantSvg,
                  std::span<const std::uint8_t> pathKinds, LineResult& out, std::vector<lines::StrokePoint>& packed,
                  std::vector<std::uint32_t>& start) {
  const std::size_t R = out.runs.size();
  std::vector<std::uint32_t> firstPoint(R + 1, 0);
  for (std::size_t k = 0; k < R; ++k) firstPoint[k + 1] = firstPoint[k] + (out.runs[k].last - out.runs[k].first + 1 + 2);
  std::vector<lines::StrokePoint> points(firstPoint[R]);
  std::vector<std::uint32_t> pcount(R, 0);
  if (wantSvg) out.strokes.assign(R, {});
  const std::uint8_t enabled = enabledKinds(st);
  const float inkStrong = style::lineTextureMean(st.lineTextureStrong), inkWeak = style::lineTextureMean(st.lineTextureWeak);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, R, 256), [&](const auto& rr) {
    struct Pt {
      glm::vec2 p;
      float E, v, arc;
    };
    std::vector<Pt> pts;
    for (std::size_t k = rr.begin(); k < rr.end(); ++k) {
      const lines::SampleRun& run = out.runs[k];
      pts.clear();
      for (std::uint32_t i = run.first; i <= run.last; ++i) {
        if (!pts.empty() && glm::distance(pts.back().p, smp.pixel[i]) < 1e-3f) continue;
        pts.push_back({smp.pixel[i], out.emphasis[i], out.v[i], smp.arcPx[i]});
      }
      if (pts.size() < 2) continue;
      // Overshoot: path ends (not ends made by occlusion) extend along their tangent, by at most a
      // third of the run's screen length (tiny details would otherwise grow whiskers).
      const float maxOvershoot = (smp.arcPx[run.last] - smp.arcPx[run.first]) / 3.f;
      const bool pathStart = run.first == smp.begin(run.pathId), pathEnd = run.last + 1 == smp.end(run.pathId);
      if (pathStart) {
        const float os = std::min(std::max(0.f, st.lineOvershoot(pts.front().E)) * scale, maxOvershoot);
        if (os > 0.05f) {
          glm::vec2 d = glm::normalize(pts[0].p - pts[1].p);
          Pt q = pts.front();
          q.p += d * os;
          q.arc -= os;
          pts.insert(pts.begin(), q);
        }
      }
      if (pathEnd) {
        const float os = std::min(std::max(0.f, st.lineOvershoot(pts.back().E)) * scale, maxOvershoot);
        if (os > 0.05f) {
          const std::size_t n = pts.size();
          glm::vec2 d = glm::normalize(pts[n - 1].p - pts[n - 2].p);
          Pt q = pts.back();
          q.p += d * os;
          q.arc += os;
          pts.push_back(q);
        }
      }
      lines::StrokePoint* po = points.data() + firstPoint[k];
      io::SvgStroke* svg = wantSvg ? &out.strokes[k] : nullptr;
      const std::uint8_t kinds = pathKinds[run.pathId - smp.firstPathId];
      if (svg) svg->group = svgGroupOf(kinds, enabled);
      const bool isOutline = (kinds & (lines::kSilhouette | lines::kBoundary)) != 0;
      const float minWidth = isOutline ? st.outlineWidthPx : 0.f, minOpacity = isOutline ? st.outlineOpacity : 0.f;
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const Pt& q = pts[i];
        const float hw = 0.5f * std::max({0.f, st.lineWidth(q.E), minWidth}) * scale;
        const float alpha = std::clamp(std::max(st.lineOpacity(q.E), minOpacity), 0.f, 1.f) * std::clamp(q.v, 0.f, 1.f);
        const float mix = std::clamp(st.lineTexture(q.E), 0.f, 1.f);
        po[i] = {q.p, hw, alpha, mix, q.arc};
        if (svg) {
          svg->points.push_back(q.p);
          svg->widthPx.push_back(2.f * hw);
          svg->opacity.push_back(alpha);
          svg->ink.push_back(inkStrong + (inkWeak - inkStrong) * mix);
        }
      }
      pcount[k] = static_cast<std::uint32_t>(pts.size());
    }
  });
  packed.clear();
  packed.reserve(points.size());
  start.assign(1, 0);
  for (std::size_t k = 0; k < R; ++k) {
    if (pcount[k] < 2) continue;
    packed.insert(packed.end(), points.begin() + firstPoint[k], points.begin() + firstPoint[k] + pcount[k]);
    start.push_back(static_cast<std::uint32_t>(packed.size()));
  }
}


}  // namespace

void drawLines(Backend& b, const LineView& lv, const ActivePaths& active, const FrameSpec& spec,
               LineHistory* history, LineResult& out) {
  const style::Style& st = spec.style;
  const float scale = pixelScale(spec.height);
  const lines::ScreenSamples& smp = out.samples();
  const std::size_t N = smp.size();
  const std::uint32_t Ns = lv.staticPaths;
  const lines::SilhouetteLines& sil = lv.silhouettes;
  auto t = Clock::now();

  // --- 3. emphasis, priority, priority buffer ---
  const focus::EmphasisParams ep{st.d0, st.d1, st.e0, st.e1};
  out.emphasis.assign(N, 0.f);
  out.priorityWidthPx.assign(N, 1.f);
  auto componentOf = [&](std::uint32_t id) -> std::uint32_t {
    const std::uint32_t p = id - 1;
    return p < Ns ? active.paths.component[p] : sil.paths.component[p - Ns];
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, N, 8192), [&](const auto& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      if (!out.visible[i]) continue;
      const float E = focus::emphasis(focus::focusValue(spec.focus, smp.world[i], smp.pixel[i], componentOf(smp.pathId[i])), ep);
      out.emphasis[i] = E;
      out.priorityWidthPx[i] = std::max(0.f, st.lineDensity(E)) * scale;
    }
  });
  lines::LinePaths meta;  // kinds and lengths only: what computePriority reads
  meta.kinds = active.paths.kinds;
  meta.length3d = active.paths.length3d;
  meta.kinds.insert(meta.kinds.end(), sil.paths.kinds.begin(), sil.paths.kinds.end());
  meta.length3d.insert(meta.length3d.end(), sil.paths.length3d.begin(), sil.paths.length3d.end());
  std::vector<std::uint8_t> frameKinds(meta.kinds.size(), 0);  // kSilhouette: a static path on this view's silhouette
  for (std::size_t p = 0; p < sil.staticOnSilhouette.size() && p < active.ofAll.size(); ++p)
    if (active.ofAll[p] != ~0u) frameKinds[active.ofAll[p]] = sil.staticOnSilhouette[p];
  const int rule = static_cast<int>(st.linePriority);
  if (lv.order.rule != rule) {
    lines::PriorityOptions po;
    po.rule = st.linePriority == style::LinePriority::SilhouettesFirst ? lines::PriorityRule::SilhouettesBoundariesFirst
                                                                       : lines::PriorityRule::Length3d;
    lv.order.priority = lines::computePriority(meta, po, frameKinds);
    std::vector<std::uint32_t> visiblePaths;
    for (std::size_t p = 0; p < smp.pathCount(); ++p) {
      const auto first = out.visible.begin() + smp.pathSampleStart[p], last = out.visible.begin() + smp.pathSampleStart[p + 1];
      if (std::find(first, last, std::uint8_t{1}) != last) visiblePaths.push_back(static_cast<std::uint32_t>(p));
    }
    lv.order.drawOrder = lines::drawOrderLowToHigh(lv.order.priority, visiblePaths);
    lv.order.rule = rule;
  }
  out.priority = lv.order.priority;
  out.drawOrder = lv.order.drawOrder;
  const std::vector<lines::IdCapsule> segs = priorityCapsules(smp, out);
  out.prioritySegments = segs.size();
  const IdBuffer pri = b.drawPriorityBuffer(segs);
  if (spec.keepLineBuffers) out.priorityIds = pri.topDown();
  out.priorityMs = msSince(t);

  lines::DensityOptions dopt;
  // The window scales with the image like every pixel-sized parameter; kept odd. w = 1 is the
  // paper's binary test (the sample's own pixel), at any size.
  dopt.windowPx = st.densityWindowPx == 1
                      ? 1
                      : std::max(3, static_cast<int>(std::lround(static_cast<float>(st.densityWindowPx) * scale)) | 1);
  dopt.minWidthPx = 1.f;
  out.v = lines::degreeOfVisibility(smp, out.visible, out.priorityWidthPx, pri.view(), dopt);
  if (st.lineHysteresis && history) {
    // Only static paths keep their id from frame to frame: silhouettes start fresh every frame.
    history->hysteresis.maxStep = st.lineTemporalRate;
    history->hysteresis.apply(smp, Ns, out.visible, out.v);
  }
  std::vector<std::uint8_t> drawable(N, 0);
  for (std::size_t i = 0; i < N; ++i) drawable[i] = out.visible[i] && out.v[i] > spec.minVisibility;
  // The same filter on what is drawn: a density gap inside a visible stretch (v at the threshold
  // flickering along a thinned line) is closed — opacity follows v there, so it fades rather than
  // breaks — and a sliver left by the threshold is dropped.
  lines::RunFilterOptions rf;
  rf.maxGapPx = kMaxGapPx * scale;
  rf.minRunPx = kMinRunPx * scale;
  out.drawFilter = lines::closeGapsAndDropSlivers(smp, drawable, out.visible, rf);
  out.runs = lines::visibleRuns(smp, drawable, 2);
  out.densityMs = msSince(t);

  // --- 4. strokes ---
  std::vector<lines::StrokePoint> points;
  std::vector<std::uint32_t> start;
  // Each path's kinds in this frame: its own, and kSilhouette where a static path lies on the
  // silhouette (the outline floors and the SVG groups read them).
  for (std::size_t p = 0; p < frameKinds.size(); ++p) frameKinds[p] |= meta.kinds[p];
  strokePoints(smp, st, scale, spec.wantStrokes, frameKinds, out, points, start);
  out.strokePoints = points.size();
  out.strokeCount = start.size() - 1;
  Strokes s;
  s.points = points;
  s.start = start;
  s.strongTexture = static_cast<int>(st.lineTextureStrong);  // the order of style::lineTextureNames()
  s.weakTexture = static_cast<int>(st.lineTextureWeak);
  s.periodPx = style::kLineTexturePeriodPx * scale;
  out.coverage = b.drawStrokes(s);
  out.strokeMs = msSince(t);
}

}  // namespace sf::frame::detail
