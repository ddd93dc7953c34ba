// Temporal coherence of the lines measured over an animation (sf/anim/coherence.h). The
// popping score and toggle rate are beyond the paper: Cole et al. 2006 §3.3 state the goal (no
// "popping", the binary test's "weak temporal coherence") but measure nothing.
#include "sf/anim/coherence.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "sf/lines/path_matching.h"

namespace sf::anim {

LineSnapshot snapshotOf(const frame::LineResult& L, const style::Style& st) {
  LineSnapshot s;
  const lines::ScreenSamples& smp = L.samples();
  const std::size_t n = std::min(L.staticPaths, smp.pathCount());
  s.opacity.assign(n, 0.f);
  s.lengthPx.assign(n, 0.f);
  s.visibility.assign(n, 0.f);
  s.pathSampleStart.assign(smp.pathSampleStart.begin(), smp.pathSampleStart.begin() + static_cast<std::ptrdiff_t>(n + 1));
  const std::uint32_t ns = s.pathSampleStart.back();
  s.drawnPx.assign(ns, 0.f);
  s.sampleOpacity.assign(ns, 0.f);
  s.sampleV.assign(ns, 0.f);
  s.samplePx.assign(ns, 0.f);
  s.aboveThreshold.assign(ns, 0);
  s.inFront.assign(ns, 0);
  s.samples = L.samplesShared;
  const float threshold = frame::FrameSpec{}.minVisibility;
  for (std::uint32_t i = 0; i < ns && i < L.v.size() && i < L.visible.size(); ++i) {
    s.aboveThreshold[i] = L.visible[i] && L.v[i] > threshold;
    s.inFront[i] = L.visible[i];
  }
  // Half the arc to each neighbour on the stretch [b, e]: what a sample stands for.
  auto halfArc = [&](std::uint32_t i, std::uint32_t b, std::uint32_t e) {
    return 0.5f * (smp.arcPx[std::min(i + 1, e)] - smp.arcPx[std::max(i, b + 1) - 1]);
  };
  for (std::size_t p = 0; p < n; ++p)
    for (std::uint32_t i = s.pathSampleStart[p]; i < s.pathSampleStart[p + 1]; ++i)
      s.samplePx[i] = halfArc(i, s.pathSampleStart[p], s.pathSampleStart[p + 1] - 1);
  std::vector<double> weighted(n, 0.0), weightedV(n, 0.0);
  for (const lines::SampleRun& r : L.runs) {
    const std::size_t p = r.pathId - smp.firstPathId;
    if (p >= n) continue;
    for (std::uint32_t i = r.first; i <= r.last; ++i) {
      const float seg = halfArc(i, r.first, r.last);
      const float E = i < L.emphasis.size() ? L.emphasis[i] : 0.f;
      const float vi = std::min(1.f, L.v[i]);
      const float op = std::min(1.f, st.lineOpacity(E) * L.v[i]);
      s.drawnPx[i] = std::max(seg, 1e-6f);
      s.sampleOpacity[i] = op;
      s.sampleV[i] = vi;
      s.lengthPx[p] += seg;
      weighted[p] += static_cast<double>(seg) * op;
      weightedV[p] += static_cast<double>(seg) * vi;
    }
  }
  for (std::size_t p = 0; p < n; ++p)
    if (s.lengthPx[p] > 0.f) {
      s.opacity[p] = static_cast<float>(weighted[p] / s.lengthPx[p]);
      s.visibility[p] = static_cast<float>(weightedV[p] / s.lengthPx[p]);
    }
  s.coverage = L.coverage;
  return s;
}

namespace {
// Whether two frames sampled their static paths at the same points (a fixed camera).
bool sameSamples(const LineSnapshot& a, const LineSnapshot& b) {
  if (a.pathSampleStart != b.pathSampleStart) return false;
  if (a.samples == b.samples) return true;
  if (!a.samples || !b.samples) return false;
  const std::size_t n = a.pathSampleStart.back();
  return a.samples->pixel.size() >= n && b.samples->pixel.size() >= n &&
         std::equal(a.samples->pixel.begin(), a.samples->pixel.begin() + static_cast<std::ptrdiff_t>(n),
                    b.samples->pixel.begin());
}

// One frame's samples of path p compared with the other frame's values at the same points, each
// sample weighted by `weight` × the length it stands for (a moving camera; compareFrames).
void compareAlongPath(const LineSnapshot& x, const LineSnapshot& y, std::size_t p, double weight, CoherenceStep& c) {
  const std::uint32_t f0 = x.pathSampleStart[p], f1 = x.pathSampleStart[p + 1];
  const std::uint32_t t0 = y.pathSampleStart[p], t1 = y.pathSampleStart[p + 1];
  const std::vector<lines::PathPoint> m =
      lines::matchAlongPath(x.samples->along, f0, f1, y.samples->along, y.samples->flags, t0, t1);
  for (std::uint32_t i = f0; i < f1; ++i) {
    const lines::PathPoint& q = m[i - f0];
    double vOther = 0, opOther = 0;
    bool drawnOther = false, aboveOther = false, inFrontOther = false;
    if (q.found) {
      const std::uint32_t near = lines::nearestSample(q);
      vOther = lines::valueAt(y.sampleV, q);
      opOther = lines::valueAt(y.sampleOpacity, q);
      drawnOther = y.drawnPx[near] > 0.f;
      aboveOther = y.aboveThreshold[near] != 0;
      inFrontOther = y.inFront[near] != 0;
    }
    // Where the other frame has no samples, this one's stand for the whole change.
    const double len = (q.found ? weight : 2.0 * weight) * x.samplePx[i];
    c.poppingPx += std::fabs(x.sampleOpacity[i] - opOther) * len;
    if ((x.drawnPx[i] > 0.f) != drawnOther) c.toggledPx += len;
    if (!x.inFront[i] || !inFrontOther) continue;  // hidden in one of the frames: not density
    const double dv = std::fabs(x.sampleV[i] - vOther);
    c.poppingVPx += dv * len;
    if ((x.aboveThreshold[i] != 0) != aboveOther) c.crossedPx += len;
    if (dv > 0.5) c.abruptPx += len;
  }
}
}  // namespace

CoherenceStep compareFrames(const LineSnapshot& a, const LineSnapshot& b) {
  CoherenceStep c;
  const std::size_t n = std::min(a.opacity.size(), b.opacity.size());
  double perPathPopping = 0, perPathPoppingV = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const double len = std::max(a.lengthPx[p], b.lengthPx[p]);
    perPathPopping += std::fabs(static_cast<double>(b.opacity[p]) - a.opacity[p]) * len;
    perPathPoppingV += std::fabs(static_cast<double>(b.visibility[p]) - a.visibility[p]) * len;
  }
  c.poppingPathMeanPx = perPathPopping;
  for (float l : b.lengthPx) c.visiblePx += l;
  if (sameSamples(a, b)) {
    // A fixed camera: the frames share their samples; the integral along each path of |Δ|.
    for (std::size_t i = 0; i < a.drawnPx.size(); ++i) {
      const double len = std::max(a.samplePx[i], b.samplePx[i]);
      c.poppingPx += std::fabs(static_cast<double>(b.sampleOpacity[i]) - a.sampleOpacity[i]) * len;
      c.poppingVPx += std::fabs(static_cast<double>(b.sampleV[i]) - a.sampleV[i]) * len;
      if ((a.drawnPx[i] > 0.f) != (b.drawnPx[i] > 0.f)) c.toggledPx += std::max(a.drawnPx[i], b.drawnPx[i]);
      if (a.aboveThreshold[i] != b.aboveThreshold[i]) c.crossedPx += len;
      if (std::fabs(b.sampleV[i] - a.sampleV[i]) > 0.5f) c.abruptPx += len;
    }
  } else if (a.samples && b.samples && a.pathSampleStart.size() == b.pathSampleStart.size() &&
             a.samples->along.size() >= a.drawnPx.size() && b.samples->along.size() >= b.drawnPx.size()) {
    // A moving camera: each frame's samples against the other's values at the same points of the
    // path, half their length from each side (so that sample i against sample i where they do
    // coincide, as above).
    for (std::size_t p = 0; p < n; ++p) {
      compareAlongPath(a, b, p, 0.5, c);
      compareAlongPath(b, a, p, 0.5, c);
    }
  } else {  // no positions to match (or another model): the paths' means
    c.poppingPx = perPathPopping;
    c.poppingVPx = perPathPoppingV;
    for (std::size_t p = 0; p < n; ++p) c.toggledPx += std::fabs(static_cast<double>(b.lengthPx[p]) - a.lengthPx[p]);
  }
  if (!a.coverage.empty() && a.coverage.size() == b.coverage.size()) {
    cv::Mat d;
    cv::absdiff(a.coverage, b.coverage, d);
    c.flicker = cv::mean(d)[0];
  }
  return c;
}

ThirdsInk thirdsInk(const cv::Mat& lineCoverage, const cv::Mat& modelCoverage, glm::vec2 direction) {
  ThirdsInk t;
  if (lineCoverage.empty() || modelCoverage.size() != lineCoverage.size() || glm::length(direction) <= 0.f) return t;
  const glm::vec2 d = glm::normalize(direction);
  auto along = [&](int x, int y) { return d.x * (static_cast<float>(x) + 0.5f) + d.y * (static_cast<float>(y) + 0.5f); };
  float lo = INFINITY, hi = -INFINITY;
  for (int y = 0; y < modelCoverage.rows; ++y)
    for (int x = 0; x < modelCoverage.cols; ++x)
      if (modelCoverage.at<float>(y, x) > 0.5f) {
        lo = std::min(lo, along(x, y));
        hi = std::max(hi, along(x, y));
      }
  if (!(hi > lo)) return t;
  const float third = (hi - lo) / 3.f;
  double nearSum = 0, farSum = 0;
  long nearCount = 0, farCount = 0;
  for (int y = 0; y < lineCoverage.rows; ++y)
    for (int x = 0; x < lineCoverage.cols; ++x) {
      const float a = along(x, y);
      const double ink = lineCoverage.at<std::uint8_t>(y, x) / 255.0;
      if (a >= hi - third && a <= hi) {
        nearSum += ink;
        ++nearCount;
      } else if (a <= lo + third && a >= lo) {
        farSum += ink;
        ++farCount;
      }
    }
  t.nearInk = nearCount ? nearSum / static_cast<double>(nearCount) : 0.0;
  t.farInk = farCount ? farSum / static_cast<double>(farCount) : 0.0;
  return t;
}

namespace {
// The emphasis-weighted centre of a frame's visible line samples (px); nothing without emphasis.
std::optional<glm::vec2> emphasisCentre(const frame::LineResult& L) {
  const lines::ScreenSamples& smp = L.samples();
  glm::dvec2 sum(0.0);
  double w = 0;
  for (std::size_t i = 0; i < smp.size() && i < L.emphasis.size() && i < L.visible.size(); ++i)
    if (L.visible[i]) {
      sum += glm::dvec2(smp.pixel[i]) * static_cast<double>(L.emphasis[i]);
      w += L.emphasis[i];
    }
  if (w <= 0) return std::nullopt;
  return glm::vec2(sum / w);
}
}  // namespace

const char* lineSettingName(LineSetting s) {
  switch (s) {
    case LineSetting::Binary: return "binary (w = 1)";
    case LineSetting::Window: return "w = 5";
    case LineSetting::Temporal: return "w = 5 + temporal";
  }
  return "?";
}

Result<CoherenceRun> measureCoherence(frame::Renderer& r, const Timeline& tl, FrameRange range, LineSetting setting,
                                      int msaa) {
  CoherenceRun run;
  run.setting = setting;
  frame::LineHistory history;
  auto render = [&](int f) -> Result<std::pair<frame::Frame, style::Style>> {
    SF_ASSIGN(frame::RenderSetup s, tl.setupAt(f));
    s.style.densityWindowPx = setting == LineSetting::Binary ? 1 : 5;
    s.style.lineHysteresis = setting == LineSetting::Temporal;
    frame::FrameSpec spec = frame::frameSpecFor(s);
    spec.msaa = msaa;
    spec.readEmphasis = f == range.last;  // the model's coverage, for the thirds
    SF_ASSIGN(frame::Frame fr, r.render(spec, &history));
    return std::make_pair(std::move(fr), s.style);
  };
  if (setting == LineSetting::Temporal)
    for (int g = std::max(0, range.first - lookBackFrames(tl)); g < range.first; ++g) SF_TRY(render(g));
  LineSnapshot prev, first;
  std::optional<glm::vec2> firstCentre;
  for (int f = range.first; f <= range.last; ++f) {
    SF_ASSIGN(auto fs, render(f));
    const frame::Frame& fr = fs.first;
    LineSnapshot cur = snapshotOf(fr.lines, fs.second);
    if (f > range.first) run.steps.push_back(compareFrames(prev, cur));
    if (f == range.first) {
      firstCentre = emphasisCentre(fr.lines);
      first = cur;
    }
    if (f == range.last && f > range.first) run.net = compareFrames(first, cur);
    if (f == range.last && !fr.coverage.empty()) {
      // The pull's direction on screen; from the model's centre when the centres coincide.
      const cv::Moments m = cv::moments(fr.coverage > 0.5f, true);
      const glm::vec2 modelCentre = m.m00 > 0 ? glm::vec2(m.m10 / m.m00, m.m01 / m.m00) : glm::vec2(0.f);
      const std::optional<glm::vec2> lastCentre = emphasisCentre(fr.lines);
      glm::vec2 dir(1.f, 0.f);
      if (lastCentre && firstCentre && glm::length(*lastCentre - *firstCentre) > 1.f) dir = *lastCentre - *firstCentre;
      else if (lastCentre && glm::length(*lastCentre - modelCentre) > 1.f) dir = *lastCentre - modelCentre;
      const ThirdsInk t = thirdsInk(fr.lines.coverage, fr.coverage, dir);
      run.nearInk = t.nearInk;
      run.farInk = t.farInk;
    }
    prev = std::move(cur);
  }
  for (const auto& s : run.steps) {
    run.totalPoppingPx += s.poppingPx;
    run.totalPoppingVPx += s.poppingVPx;
    run.totalPoppingPathMeanPx += s.poppingPathMeanPx;
    run.meanCrossedPercent += s.crossedPercent();
    run.totalAbruptPx += s.abruptPx;
    run.meanTogglePercent += s.togglePercent();
    run.meanFlicker += s.flicker;
  }
  if (!run.steps.empty()) {
    const double k = static_cast<double>(run.steps.size());
    run.meanPoppingPx = run.totalPoppingPx / k;
    run.meanTogglePercent /= k;
    run.meanCrossedPercent /= k;
    run.meanFlicker /= k;
  }
  return run;
}

CoherenceRatios coherenceRatios(const std::vector<CoherenceRun>& runs) {
  CoherenceRatios q;
  if (runs.size() < 3) return q;
  auto ratio = [](double num, double den) { return den > 0 ? num / den : 0.0; };
  const CoherenceRun &binary = runs[0], &window = runs[1], &temporal = runs[2];
  q.poppingW5OverBinary = ratio(window.totalPoppingVPx, binary.totalPoppingVPx);
  q.poppingTemporalOverW5 = ratio(temporal.totalPoppingVPx, window.totalPoppingVPx);
  q.poppingOpacityW5OverBinary = ratio(window.totalPoppingPx, binary.totalPoppingPx);
  q.poppingOpacityTemporalOverW5 = ratio(temporal.totalPoppingPx, window.totalPoppingPx);
  q.abruptW5OverBinary = ratio(window.totalAbruptPx, binary.totalAbruptPx);
  q.toggleRatePercent = temporal.meanTogglePercent;
  q.toggleRatePercentW5 = window.meanTogglePercent;
  q.nearOverFar = temporal.nearOverFar();
  return q;
}

namespace {
double graphValue(const CoherenceStep& s, GraphValue v) {
  switch (v) {
    case GraphValue::Popping: return s.poppingPx;
    case GraphValue::PoppingV: return s.poppingVPx;
    case GraphValue::TogglePercent: return s.togglePercent();
  }
  return 0;
}
}  // namespace

cv::Mat coherenceGraph(const std::vector<CoherenceRun>& runs, GraphValue value, int width, int height) {
  cv::Mat g(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 46, right = 10, top = 22, bottom = 22;
  double top_ = 1e-9;
  std::size_t steps = 1;
  for (const auto& r : runs) {
    for (const auto& s : r.steps) top_ = std::max(top_, graphValue(s, value));
    steps = std::max(steps, r.steps.size());
  }
  const cv::Scalar axis(90, 90, 90);
  cv::line(g, {left, top}, {left, height - bottom}, axis);
  cv::line(g, {left, height - bottom}, {width - right, height - bottom}, axis);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const bool percent = value == GraphValue::TogglePercent;
  char buf[64];
  std::snprintf(buf, sizeof buf, percent ? "%.1f %%" : "%.0f px", top_);
  cv::putText(g, buf, {2, top + 4}, font, 0.33, axis, 1, cv::LINE_AA);
  cv::putText(g, "0", {left - 12, height - bottom + 4}, font, 0.33, axis, 1, cv::LINE_AA);
  std::snprintf(buf, sizeof buf, "frame -> %zu", steps);
  cv::putText(g, buf, {width - right - 70, height - 6}, font, 0.33, axis, 1, cv::LINE_AA);
  const char* title = value == GraphValue::Popping    ? "popping score per frame (opacity)"
                      : value == GraphValue::PoppingV ? "popping of v per frame (the targets')"
                                                      : "toggle rate per frame (% of visible length)";
  cv::putText(g, title, {left + 4, 14}, font, 0.38, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const cv::Scalar colours[] = {cv::Scalar(40, 40, 220), cv::Scalar(200, 110, 30), cv::Scalar(40, 150, 40)};
  int legendY = top + 10;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const cv::Scalar c = colours[static_cast<int>(runs[k].setting) % 3];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < runs[k].steps.size(); ++i) {
      const double x = left + (width - left - right) * (steps > 1 ? static_cast<double>(i) / static_cast<double>(steps - 1) : 0.0);
      const double y = height - bottom - (height - top - bottom) * graphValue(runs[k].steps[i], value) / top_;
      pts.emplace_back(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
    }
    if (!pts.empty()) cv::polylines(g, pts, false, c, 1, cv::LINE_AA);
    const int lx = left + 8;  // top left: the pulls start calm
    cv::line(g, {lx, legendY - 3}, {lx + 14, legendY - 3}, c, 2);
    cv::putText(g, lineSettingName(runs[k].setting), {lx + 18, legendY}, font, 0.33, c, 1, cv::LINE_AA);
    legendY += 13;
  }
  return g;
}

cv::Mat coherenceGraphs(const std::vector<CoherenceRun>& runs, int width, int panelHeight) {
  cv::Mat g;
  cv::vconcat(std::vector<cv::Mat>{coherenceGraph(runs, GraphValue::PoppingV, width, panelHeight),
                                   coherenceGraph(runs, GraphValue::Popping, width, panelHeight),
                                   coherenceGraph(runs, GraphValue::TogglePercent, width, panelHeight)},
              g);
  return g;
}

}  // namespace sf::anim
