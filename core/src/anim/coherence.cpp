// Temporal coherence of the lines measured over an animation (sf/anim/coherence.h). The
// popping score and toggle rate are beyond the paper: Cole et al. 2006 §3.3 state the goal (no
// "popping", the binary test's "weak temporal coherence") but measure nothing.
#include "sf/anim/coherence.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace sf::anim {

LineSnapshot snapshotOf(const frame::LineResult& L, const style::Style& st) {
  LineSnapshot s;
  const lines::ScreenSamples& smp = L.samples();
  const std::size_t n = std::min(L.staticPaths, smp.pathCount());
  s.opacity.assign(n, 0.f);
  s.lengthPx.assign(n, 0.f);
  s.visibility.assign(n, 0.f);
  s.pathSampleStart.assign(smp.pathSampleStart.begin(), smp.pathSampleStart.begin() + static_cast<std::ptrdiff_t>(n + 1));
  s.drawnPx.assign(s.pathSampleStart.back(), 0.f);
  std::vector<double> weighted(n, 0.0), weightedV(n, 0.0);
  for (const lines::SampleRun& r : L.runs) {
    const std::size_t p = r.pathId - smp.firstPathId;
    if (p >= n) continue;
    for (std::uint32_t i = r.first; i <= r.last; ++i) {
      const float seg = 0.5f * (smp.arcPx[std::min(i + 1, r.last)] - smp.arcPx[std::max(i, r.first + 1) - 1]);
      const float E = i < L.emphasis.size() ? L.emphasis[i] : 0.f;
      const float op = std::min(1.f, st.lineOpacity(E) * L.v[i]);
      s.drawnPx[i] = std::max(seg, 1e-6f);
      s.lengthPx[p] += seg;
      weighted[p] += static_cast<double>(seg) * op;
      weightedV[p] += static_cast<double>(seg) * std::min(1.f, L.v[i]);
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

CoherenceStep compareFrames(const LineSnapshot& a, const LineSnapshot& b) {
  CoherenceStep c;
  const std::size_t n = std::min(a.opacity.size(), b.opacity.size());
  for (std::size_t p = 0; p < n; ++p) {
    const double len = std::max(a.lengthPx[p], b.lengthPx[p]);
    c.poppingPx += std::fabs(static_cast<double>(b.opacity[p]) - a.opacity[p]) * len;
    c.poppingVPx += std::fabs(static_cast<double>(b.visibility[p]) - a.visibility[p]) * len;
  }
  for (float l : b.lengthPx) c.visiblePx += l;
  if (a.pathSampleStart == b.pathSampleStart) {
    for (std::size_t i = 0; i < a.drawnPx.size(); ++i)
      if ((a.drawnPx[i] > 0.f) != (b.drawnPx[i] > 0.f)) c.toggledPx += std::max(a.drawnPx[i], b.drawnPx[i]);
  } else {
    for (std::size_t p = 0; p < n; ++p) c.toggledPx += std::fabs(static_cast<double>(b.lengthPx[p]) - a.lengthPx[p]);
  }
  if (!a.coverage.empty() && a.coverage.size() == b.coverage.size()) {
    cv::Mat d;
    cv::absdiff(a.coverage, b.coverage, d);
    c.flicker = cv::mean(d)[0];
  }
  return c;
}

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
    SF_ASSIGN(frame::Frame fr, r.render(spec, &history));
    return std::make_pair(std::move(fr), s.style);
  };
  if (setting == LineSetting::Temporal)
    for (int g = std::max(0, range.first - lookBackFrames(tl)); g < range.first; ++g) SF_TRY(render(g));
  LineSnapshot prev;
  for (int f = range.first; f <= range.last; ++f) {
    SF_ASSIGN(auto fs, render(f));
    LineSnapshot cur = snapshotOf(fs.first.lines, fs.second);
    if (f > range.first) run.steps.push_back(compareFrames(prev, cur));
    prev = std::move(cur);
  }
  for (const auto& s : run.steps) {
    run.totalPoppingPx += s.poppingPx;
    run.totalPoppingVPx += s.poppingVPx;
    run.meanTogglePercent += s.togglePercent();
    run.meanFlicker += s.flicker;
  }
  if (!run.steps.empty()) {
    const double k = static_cast<double>(run.steps.size());
    run.meanPoppingPx = run.totalPoppingPx / k;
    run.meanTogglePercent /= k;
    run.meanFlicker /= k;
  }
  return run;
}

cv::Mat coherenceGraph(const std::vector<CoherenceRun>& runs, int width, int height) {
  cv::Mat g(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 46, right = 10, top = 22, bottom = 22;
  double top_ = 1e-9;
  std::size_t steps = 1;
  for (const auto& r : runs) {
    for (const auto& s : r.steps) top_ = std::max(top_, s.poppingPx);
    steps = std::max(steps, r.steps.size());
  }
  const cv::Scalar axis(90, 90, 90);
  cv::line(g, {left, top}, {left, height - bottom}, axis);
  cv::line(g, {left, height - bottom}, {width - right, height - bottom}, axis);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f px", top_);
  cv::putText(g, buf, {2, top + 4}, font, 0.33, axis, 1, cv::LINE_AA);
  cv::putText(g, "0", {left - 12, height - bottom + 4}, font, 0.33, axis, 1, cv::LINE_AA);
  std::snprintf(buf, sizeof buf, "frame -> %zu", steps);
  cv::putText(g, buf, {width - right - 70, height - 6}, font, 0.33, axis, 1, cv::LINE_AA);
  cv::putText(g, "popping score per frame", {left + 4, 14}, font, 0.38, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const cv::Scalar colours[] = {cv::Scalar(40, 40, 220), cv::Scalar(200, 110, 30), cv::Scalar(40, 150, 40)};
  int legendY = top + 10;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const cv::Scalar c = colours[static_cast<int>(runs[k].setting) % 3];
    std::vector<cv::Point> pts;
    for (std::size_t i = 0; i < runs[k].steps.size(); ++i) {
      const double x = left + (width - left - right) * (steps > 1 ? static_cast<double>(i) / static_cast<double>(steps - 1) : 0.0);
      const double y = height - bottom - (height - top - bottom) * runs[k].steps[i].poppingPx / top_;
      pts.emplace_back(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
    }
    if (!pts.empty()) cv::polylines(g, pts, false, c, 1, cv::LINE_AA);
    const int lx = width - right - 130;
    cv::line(g, {lx, legendY - 3}, {lx + 14, legendY - 3}, c, 2);
    cv::putText(g, lineSettingName(runs[k].setting), {lx + 18, legendY}, font, 0.33, c, 1, cv::LINE_AA);
    legendY += 13;
  }
  return g;
}

}  // namespace sf::anim
