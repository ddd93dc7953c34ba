// stylefocus coherence: the temporal coherence of the lines over a pull, per frame and in total
// (popping score, toggle rate, flicker), for the binary test, the w = 5 window and the window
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
  auto ratio = [](double num, double den) { return den > 0 ? num / den : 0.0; };
  const double w5OverBinary = ratio(runs[1].totalPoppingPx, runs[0].totalPoppingPx);
  const double temporalOverW5 = ratio(runs[2].totalPoppingPx, runs[1].totalPoppingPx);
  std::printf("coherence over frames %d-%d (%dx%d): lines.temporal_rate %g, lag bound %d frames\n", range->first,
              range->last, pull->base.width, pull->base.height, rate, lag);
  std::printf("  %-18s %12s %12s %14s %10s %9s\n", "lines", "popping px", "px / frame", "popping of v", "toggle %",
              "flicker");
  for (const auto& r : runs)
    std::printf("  %-18s %12.1f %12.2f %14.1f %10.3f %9.4f\n", anim::lineSettingName(r.setting), r.totalPoppingPx,
                r.meanPoppingPx, r.totalPoppingVPx, r.meanTogglePercent, r.meanFlicker);
  std::printf("  popping: w = 5 / binary %.3f, temporal / w = 5 %.3f; of v alone: %.3f, %.3f\n", w5OverBinary,
              temporalOverW5, ratio(runs[1].totalPoppingVPx, runs[0].totalPoppingVPx),
              ratio(runs[2].totalPoppingVPx, runs[1].totalPoppingVPx));
  Status st = okStatus();
  if (!a.csv.empty()) {
    std::string t = "frame";
    for (const auto& r : runs) {
      const std::string n = r.setting == anim::LineSetting::Binary ? "binary" : r.setting == anim::LineSetting::Window ? "w5" : "temporal";
      t += "," + n + "_popping_px," + n + "_popping_v_px," + n + "_toggle_percent," + n + "_flicker";
    }
    t += "\n";
    for (std::size_t i = 0; i < runs[0].steps.size(); ++i) {
      t += std::to_string(range->first + static_cast<int>(i) + 1);
      char buf[128];
      for (const auto& r : runs) {
        std::snprintf(buf, sizeof buf, ",%.3f,%.3f,%.4f,%.5f", r.steps[i].poppingPx, r.steps[i].poppingVPx,
                      r.steps[i].togglePercent(), r.steps[i].flicker);
        t += buf;
      }
      t += "\n";
    }
    st = writeFileAtomic(a.csv, t);
  }
  if (st.ok() && !a.graph.empty()) st = io::writeImage(a.graph, anim::coherenceGraph(runs, 520, 180));
  if (st.ok() && !a.json.empty()) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "{\"popping_w5_over_binary\": %.4f, \"popping_temporal_over_w5\": %.4f, \"toggle_rate_percent\": %.4f, "
                  "\"toggle_rate_percent_w5\": %.4f, \"lag_bound_frames\": %d, \"frames\": %d}\n",
                  w5OverBinary, temporalOverW5, runs[2].meanTogglePercent, runs[1].meanTogglePercent, lag, range->count());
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
      "Popping score: sum over paths of |change of opacity| x visible length (px) per frame; toggle rate: the\n"
      "share of visible stroke length that appears or disappears between frames; flicker: mean |change| of the\n"
      "line layer (0..255). Each for the binary test (w = 1), the w = 5 window, and w = 5 with temporal coherence.\n"
      "Example:\n  stylefocus coherence scene.json --size 640x360 --csv c.csv --graph c.png");
  addPullSceneOptions(cmd, a->scene);
  cmd->add_option("--csv", a->csv, "Also write the per-frame values as CSV");
  cmd->add_option("--graph", a->graph, "Also draw the per-frame popping score as a small graph (.png)");
  cmd->add_option("--json", a->json, "Also write the ratios as JSON (the benchmark's keys)");
  cmd->callback([a, &exitCode] { exitCode = runCoherence(*a); });
}

}  // namespace sf::cli
