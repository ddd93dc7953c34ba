// stylefocus coherence: the temporal coherence of the lines over a pull, per frame and in total
// (popping score and its share of v, abrupt pops, toggle rate and threshold crossings, flicker,
// near/far-third density), for the binary test, the w = 5 window and the window
// with temporal coherence (sf/anim/coherence.h). Arguments and printing only.
#include <cstdio>
#include <fstream>

#include "cli_util.h"
#include "commands.h"
#include "pull_args.h"
#include "sf/anim/coherence.h"
#include "sf/base/atomic_file.h"
#include "sf/io/image_io.h"
#include "sf/lines/temporal_visibility.h"

namespace sf::cli {

namespace {
struct CoherenceArgs {
  PullSceneArgs scene;
  std::string csv, graph, json;
};

int runCoherence(const CoherenceArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  auto pull = loadPullScene(a.scene);
  if (!pull) return fail(pull.error());
  auto range = framesArg(a.scene, *pull->timeline);
  if (!range) return fail(range.error());
  if (range->count() < 2) return fail("coherence: give at least two frames");
  std::vector<anim::CoherenceRun> runs;
  for (auto s : {anim::LineSetting::Binary, anim::LineSetting::Window, anim::LineSetting::Temporal}) {
    // A renderer per setting: each starts as a separate run would.
    auto r = pullRenderer(a.scene, *pull);
    if (!r) return fail(r.error());
    auto run = anim::measureCoherence(**r, *pull->timeline, *range, s, a.scene.msaa);
    if (!run) return fail(run.error());
    runs.push_back(std::move(*run));
  }
  const float rate = pull->base.style.lineTemporalRate;
  const int lag = lines::TemporalVisibility::lagBoundFrames(rate);
  // The targets are taken on the popping of v (docs/focus.md): the pull's own fade of opacity
  // with emphasis is what was asked for, not popping.
  const anim::CoherenceRatios q = anim::coherenceRatios(runs);
  std::printf("coherence over frames %d-%d (%dx%d): lines.temporal_rate %g, lag bound %d frames\n", range->first,
              range->last, pull->base.width, pull->base.height, rate, lag);
  std::printf("  %-18s %11s %13s %13s %15s %10s %9s %10s %8s %9s\n", "lines", "popping px", "popping of v",
              "v px / frame", "old (path mean)", "abrupt px", "toggle %", "crossed %", "flicker", "near/far");
  for (const auto& r : runs)
    std::printf("  %-18s %11.1f %13.1f %13.2f %15.1f %10.1f %9.3f %10.3f %8.4f %9.2f\n", anim::lineSettingName(r.setting),
                r.totalPoppingPx, r.totalPoppingVPx, r.steps.empty() ? 0.0 : r.totalPoppingVPx / r.steps.size(),
                r.totalPoppingPathMeanPx, r.totalAbruptPx, r.meanTogglePercent, r.meanCrossedPercent, r.meanFlicker,
                r.nearOverFar());
  for (const auto& r : runs)
    std::printf("  %-18s net change, last frame against first: popping of v %.1f px, toggled %.1f px (%.2f %% of the "
                "visible length per frame)\n",
                anim::lineSettingName(r.setting), r.net.poppingVPx, r.net.toggledPx,
                r.steps.empty() || r.net.visiblePx <= 0 ? 0.0 : 100.0 * r.net.toggledPx / r.net.visiblePx / r.steps.size());
  std::printf("  popping of v (the targets'): w = 5 / binary %.3f (target <= 0.4), temporal / w = 5 %.3f (target <= 0.5)\n",
              q.poppingW5OverBinary, q.poppingTemporalOverW5);
  std::printf("  popping with opacity: w = 5 / binary %.3f, temporal / w = 5 %.3f; abrupt: w = 5 / binary %.3f\n",
              q.poppingOpacityW5OverBinary, q.poppingOpacityTemporalOverW5, q.abruptW5OverBinary);
  std::printf("  toggle rate %.3f %% per frame (target <= 1); near/far third line density at the last frame %.2f "
              "(target >= 1.5)\n",
              q.toggleRatePercent, q.nearOverFar);
  Status st = okStatus();
  if (!a.csv.empty()) {
    std::string t = "frame";
    for (const auto& r : runs) {
      const std::string n = r.setting == anim::LineSetting::Binary ? "binary" : r.setting == anim::LineSetting::Window ? "w5" : "temporal";
      t += "," + n + "_popping_px," + n + "_popping_v_px," + n + "_popping_path_mean_px," + n + "_abrupt_px," + n + "_toggle_percent," + n +
           "_crossed_percent," + n + "_flicker";
    }
    t += "\n";
    for (std::size_t i = 0; i < runs[0].steps.size(); ++i) {
      t += std::to_string(range->first + static_cast<int>(i) + 1);
      char buf[128];
      for (const auto& r : runs) {
        std::snprintf(buf, sizeof buf, ",%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.5f", r.steps[i].poppingPx, r.steps[i].poppingVPx,
                      r.steps[i].poppingPathMeanPx, r.steps[i].abruptPx, r.steps[i].togglePercent(),
                      r.steps[i].crossedPercent(), r.steps[i].flicker);
        t += buf;
      }
      t += "\n";
    }
    st = writeFileAtomic(a.csv, t);
  }
  if (st.ok() && !a.graph.empty()) st = io::writeImage(a.graph, anim::coherenceGraphs(runs, 520, 160));
  if (st.ok() && !a.json.empty()) {
    char buf[768];
    std::snprintf(buf, sizeof buf,
                  "{\"popping_w5_over_binary\": %.4f, \"popping_temporal_over_w5\": %.4f, \"toggle_rate_percent\": %.4f, "
                  "\"toggle_rate_percent_w5\": %.4f, \"near_over_far_density\": %.4f, "
                  "\"popping_opacity_w5_over_binary\": %.4f, \"popping_opacity_temporal_over_w5\": %.4f, "
                  "\"abrupt_w5_over_binary\": %.4f, \"lag_bound_frames\": %d, \"frames\": %d}\n",
                  q.poppingW5OverBinary, q.poppingTemporalOverW5, q.toggleRatePercent, q.toggleRatePercentW5, q.nearOverFar,
                  q.poppingOpacityW5OverBinary, q.poppingOpacityTemporalOverW5, q.abruptW5OverBinary, lag, range->count());
    st = writeFileAtomic(a.json, std::string(buf));
  }
  if (!st.ok()) return fail(st.error());
  return 0;
}
}  // namespace

void addCoherenceCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<CoherenceArgs>();
  auto* cmd = app.add_subcommand("coherence", "Measure the temporal coherence of the lines over a pull");
  cmd->footer(
      "Popping score: the integral along each path of |change of opacity| (px) per frame, each sample against the\n"
      "same point of its path in the frame before (when the camera moves too); popping of v: the same for the\n"
      "degree of visibility alone, where the point is in front in both frames (the targets'); old: per path means.\n"
      "Toggle rate: the share of visible stroke length that appears or disappears between frames; flicker: mean\n"
      "|change| of the line layer (0..255); near/far: line ink of the model's third nearest the pull's end over the\n"
      "farthest, at the last frame. Each for the binary test (w = 1), the w = 5 window, and w = 5 with temporal\n"
      "coherence.\n"
      "Example:\n  stylefocus coherence scene.json --size 640x360 --csv c.csv --graph c.png");
  addPullSceneOptions(cmd, a->scene);
  cmd->add_option("--csv", a->csv, "Also write the per-frame values as CSV");
  cmd->add_option("--graph", a->graph, "Also draw the per-frame popping of v, popping and toggle rate as small graphs (.png)");
  cmd->add_option("--json", a->json, "Also write the ratios as JSON (the benchmark's keys)");
  cmd->callback([a, &exitCode] { exitCode = runCoherence(*a); });
}

}  // namespace sf::cli
