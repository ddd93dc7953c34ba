// stylefocus evaluate: whether emphasis drew the eye (Cole et al. 2006, §4.1) — E_f from real
// fixation logs on the stimuli of `stylefocus study`, each test type against its control with a
// permutation test; or, without logs, a proxy viewer's E_s. Arguments and printing only: the
// measures are sf/eval/study.h's.
#include <cstdio>
#include <filesystem>

#include "cli_util.h"
#include "commands.h"
#include "study_report.h"
#include "sf/eval/fixations.h"
#include "sf/eval/proxy_viewer.h"
#include "sf/eval/scan_paths.h"
#include "sf/eval/study.h"
#include "sf/importance/map_io.h"
#include "sf/io/image_io.h"
#include "sf/io/output_set.h"

namespace sf::cli {
namespace fs = std::filesystem;

namespace {

struct EvaluateArgs {
  std::vector<std::string> manifests;
  std::string fixations, proxy, csv, pathsCsv;
  std::string image, control, emphasis;  // one picture against its control
  std::string draw;                      // a folder for pictures of where viewers looked
  int permutations = 10000;
  long long seed = 1;
};

// Each picture into the --draw folder, declared and staged (committed with the other outputs).
Status stagePictures(io::OutputSet& outputs, const std::string& dir, const std::vector<eval::StudyPicture>& pictures) {
  for (const auto& p : pictures) {
    const fs::path path = fs::path(dir) / p.name;
    SF_TRY(outputs.declare("--draw", path, {".png"}));
    SF_TRY(outputs.stage(path, [&](const fs::path& tmp) { return io::writeImage(tmp, p.image); }));
  }
  return okStatus();
}

// The proxy viewer on one picture against its control under one E (a composition against its
// photo, under the importance map that made it).
int runPair(const EvaluateArgs& a, importance::SaliencyModel model, io::OutputSet& outputs) {
  if (a.control.empty() || a.emphasis.empty())
    return fail("--image needs --control (the picture without the emphasis) and --emphasis (E or the importance map)");
  auto image = io::readBgr8(a.image, "--image");
  if (!image) return fail(image.error());
  auto control = io::readBgr8(a.control, "--control");
  if (!control) return fail(control.error());
  auto e = importance::loadImportanceMap(a.emphasis, image->size());
  if (!e) return fail(e.error());
  auto pair = eval::proxyPair(*image, *control, *e, model);
  if (!pair) return fail("--image " + a.image + " against --control " + a.control + ": " + pair.error().message);
  const double test = pair->imageEs, ctl = pair->controlEs;
  if (!a.draw.empty()) {
    const std::vector<eval::StudyPicture> pictures{{"image.predicted.png", eval::drawDensity(*image, pair->imageDensity)},
                                                   {"control.predicted.png", eval::drawDensity(*control, pair->controlDensity)}};
    if (Status st = stagePictures(outputs, a.draw, pictures); !st.ok()) return fail(st.error());
  }
  if (!a.csv.empty()) {
    char row[160];
    std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g\n", test, ctl, ctl > 0 ? test / ctl : 0.0);
    if (Status st = outputs.stageText(a.csv, std::string("e_s_image,e_s_control,ratio\n") + row); !st.ok()) return fail(st.error());
  }
  if (Status st = outputs.commit(); !st.ok()) return fail(st.error());
  if (!commonOptions().quiet) {
    std::printf("proxy viewer (%s saliency; a prediction, not gaze): E_s = sum E(x) P(x) under %s\n", a.proxy.c_str(),
                a.emphasis.c_str());
    std::printf("  %-40s %8.4f\n  %-40s %8.4f\n  ratio %42.3f\n", a.image.c_str(), test, a.control.c_str(), ctl,
                ctl > 0 ? test / ctl : 0.0);
    for (const auto& w : outputs.written()) std::printf("wrote %s\n", w.c_str());
  }
  return 0;
}

int runEvaluate(const EvaluateArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  if (!a.image.empty() && (!a.manifests.empty() || !a.fixations.empty()))
    return fail("--image compares one picture with its control; give it without manifests or --fixations");
  if (a.image.empty() && a.manifests.empty())
    return fail("evaluate: give study manifests (stylefocus study writes them), or --image with --control and --emphasis");
  if (a.image.empty() && (!a.control.empty() || !a.emphasis.empty())) return fail("--control and --emphasis go with --image");
  if (a.permutations < 1 || a.permutations > 10'000'000) return fail("--permutations: 1 to 10000000");
  if (a.fixations.empty() && a.proxy.empty() && a.image.empty())
    return fail("evaluate: give --fixations LOG.csv (real viewers) or --proxy bms|spectral (a saliency model's prediction)");
  if (a.fixations.empty() && !a.pathsCsv.empty()) return fail("--paths-csv needs --fixations");
  std::optional<importance::SaliencyModel> proxy;
  if (!a.proxy.empty()) {
    auto m = importance::parseSaliencyModel(a.proxy);
    if (!m) return fail("--proxy: " + m.error().message);
    proxy = *m;
  }
  std::error_code ec;
  if (!a.draw.empty() && fs::exists(a.draw, ec) && !fs::is_directory(a.draw, ec))
    return fail("--draw " + a.draw + ": exists and is not a folder");
  io::OutputSet outputs;
  if (!a.csv.empty())
    if (Status st = outputs.declare("--csv", a.csv, {".csv"}); !st.ok()) return fail(st.error());
  if (!a.pathsCsv.empty())
    if (Status st = outputs.declare("--paths-csv", a.pathsCsv, {".csv"}); !st.ok()) return fail(st.error());
  if (!a.image.empty()) {
    if (!proxy)
      return fail("--image needs --proxy bms|spectral: judge with a model other than the one that made the map "
                  "(compose's default importance is bms saliency, so judge it with spectral)");
    return runPair(a, *proxy, outputs);
  }

  std::vector<eval::LoadedStudy> studies;
  for (const auto& m : a.manifests) {
    auto s = eval::openStudy(m);
    if (!s) return fail(s.error());
    for (const auto& other : studies)
      if (other.manifest.name == s->manifest.name)
        return fail(m + ": a second study named \"" + s->manifest.name + "\" (" + other.manifestPath.string() +
                    "); give them different names with `stylefocus study --name`");
    studies.push_back(std::move(*s));
  }

  std::string csv;
  if (!a.fixations.empty()) {
    auto log = eval::loadFixationCsv(a.fixations);
    if (!log) return fail(log.error());
    auto res = eval::analyseFixations(studies, *log, a.permutations, static_cast<std::uint64_t>(a.seed));
    if (!res) return fail(res.error());
    if (res->paths.empty() && !res->emptyPaths.empty())
      return fail(a.fixations + ": no fixation path spends time on its stimulus (" + res->emptyPaths.front() +
                  (res->emptyPaths.size() > 1 ? " and " + std::to_string(res->emptyPaths.size() - 1) + " more" : "") +
                  "); without a duration column a fixation lasts until the next");
    if (res->paths.empty())
      return fail(a.fixations + ": no fixation is on a stimulus of the studies given (the image column names a stimulus's file, "
                  "or STUDY/FILE)");
    if (!res->emptyPaths.empty())
      warn(std::to_string(res->emptyPaths.size()) + " fixation path(s) spend no time on the image, left out (" +
           res->emptyPaths.front() + (res->emptyPaths.size() > 1 ? ", ..." : "") + ")");
    if (!res->unknownImages.empty())
      warn(std::to_string(res->unknownImages.size()) + " image(s) of the log are no stimulus of these studies, left out (\"" +
           res->unknownImages.front() + "\"" + (res->unknownImages.size() > 1 ? ", ..." : "") + ")");
    if (!commonOptions().quiet) printConditionsTable(*res);
    csv = eval::conditionsCsv(res->conditions);
    if (!a.pathsCsv.empty())
      if (Status st = outputs.stageText(a.pathsCsv, eval::pathMeasuresCsv(res->paths)); !st.ok()) return fail(st.error());
    if (!a.draw.empty()) {
      auto pictures = eval::scanPathPictures(studies, *log);
      if (!pictures) return fail(pictures.error());
      if (Status st = stagePictures(outputs, a.draw, *pictures); !st.ok()) return fail(st.error());
    }
  }
  if (proxy) {
    std::vector<eval::ProxyMeasure> rows;
    for (const auto& s : studies) {
      std::vector<eval::StudyPicture> pictures;
      auto r = eval::analyseProxy(s, *proxy, {}, a.draw.empty() ? nullptr : &pictures);
      if (!r) return fail(r.error());
      rows.insert(rows.end(), r->begin(), r->end());
      if (Status st = stagePictures(outputs, a.draw, pictures); !st.ok()) return fail(st.error());
    }
    if (!commonOptions().quiet) printProxyTable(rows, a.proxy);
    if (a.fixations.empty()) csv = eval::proxyMeasuresCsv(rows);
  }
  if (!a.csv.empty())
    if (Status st = outputs.stageText(a.csv, csv); !st.ok()) return fail(st.error());
  if (Status st = outputs.commit(); !st.ok()) return fail(st.error());
  if (!commonOptions().quiet)
    for (const auto& w : outputs.written()) std::printf("wrote %s\n", w.c_str());
  return 0;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<EvaluateArgs>();
  auto* cmd = app.add_subcommand("evaluate", "Whether emphasis drew the eye: E_f from fixation logs, or a proxy viewer");
  cmd->footer(
      "Cole et al. 2006, section 4.1: E_f = 1/(t1 - t0) * integral of E(p(t)) dt, the mean emphasis under a viewer's\n"
      "fixations, compared between each emphasised stimulus (types 4-8) and its uniform control (1-3) under the same\n"
      "E(p). The log is a CSV file with a header naming viewer, image, t, x and y (seconds; pixels of the stimulus) and\n"
      "optionally duration; image is a stimulus's file name, or STUDY/FILE when several studies are given. Each\n"
      "viewer should see one version of a scene; the test is one-sided (emphasis draws the eye), shuffling test and\n"
      "control labels within each scene and focal point.\n"
      "\nExamples:\n"
      "  stylefocus evaluate study/manifest.json --fixations log.csv\n"
      "  stylefocus evaluate a/manifest.json b/manifest.json --fixations log.csv --csv conditions.csv --paths-csv paths.csv\n"
      "  stylefocus evaluate study/manifest.json --proxy spectral       (no viewers: a saliency model's prediction)\n"
      "  stylefocus compose photo.jpg -o c.png --importance-out imp.png\n"
      "  stylefocus evaluate --image c.png --control photo.jpg --emphasis imp.png --proxy spectral\n"
      "                    (a composition against its photo; judge with a model other than the map's)");
  cmd->add_option("manifests", a->manifests, "Study manifests (manifest.json, written by `stylefocus study`)");
  cmd->add_option("--fixations", a->fixations, "Fixation log (.csv): viewer,image,t,x,y[,duration]");
  cmd->add_option("--proxy", a->proxy, "Also (or instead) the proxy viewer: bms or spectral saliency")
      ->check(CLI::IsMember({"bms", "spectral"}));
  cmd->add_option("--image", a->image, "The proxy viewer (--proxy, which must be given) on this picture against --control, under --emphasis");
  cmd->add_option("--control", a->control, "With --image: the same picture without the emphasis (the photo a composition was made from)");
  cmd->add_option("--emphasis", a->emphasis, "With --image: E(p) or an importance map (.pfm, .exr, 8/16-bit .png) of the picture's size");
  cmd->add_option("--draw", a->draw,
                  "Also write pictures to this folder: each stimulus with its viewers' fixation paths (STUDY/STEM.fixations.png, "
                  "as the paper's Fig. 7), and with --proxy the predicted fixation density over it (STEM.predicted.png)");
  cmd->add_option("--permutations", a->permutations, "Relabellings of the permutation test (default 10000)");
  cmd->add_option("--seed", a->seed, "Seed of the permutation test's shuffles (the same seed, the same p)");
  cmd->add_option("--csv", a->csv, "Also write the table as CSV: E_f's with --fixations, else the proxy's");
  cmd->add_option("--paths-csv", a->pathsCsv, "Also write E_f of every fixation path as CSV");
  cmd->callback([a, &exitCode] { exitCode = runEvaluate(*a); });
}

}  // namespace sf::cli
