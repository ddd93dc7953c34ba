// stylefocus study: the stimuli of the paper's eye-tracking study for one scene (Cole et al. 2006,
// §4.1) — the three uniform controls and types 4-8 for each focal point, their E(p) maps and a
// manifest — and a first verdict from a proxy viewer. Arguments and printing only: the styles are
// sf/eval/stimuli.h's, the rendering sf/eval/study_render.h's, the measures sf/eval/study.h's.
#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>

#include "cli_util.h"
#include "commands.h"
#include "study_report.h"
#include "sf/base/input_file.h"
#include "sf/base/paths.h"
#include "sf/eval/study.h"
#include "sf/eval/study_render.h"
#include "sf/focus/focus.h"
#include "sf/frame/memory_estimate.h"
#include "sf/io/image_io.h"
#include "sf/io/output_set.h"
#include "sf/io/scene_file.h"
#include "sf/io/view_text.h"
#include "sf/scene/load_model.h"

namespace sf::cli {
namespace fs = std::filesystem;

namespace {

struct StudyArgs {
  std::string input, output, name, size, style, camera, up, proxy = "bms", backend = "auto";
  std::vector<std::string> focus, set;
  float uniformAt = -1;
  int msaa = 4;
};

// "NAME=FOCUS" or "FOCUS" (named a, b, c, ...). A segment focus holds '=' after its ':'.
std::pair<std::string, std::string> splitNamedFocus(const std::string& text, std::size_t index) {
  const auto eq = text.find('='), colon = text.find(':');
  if (eq != std::string::npos && (colon == std::string::npos || eq < colon)) return {text.substr(0, eq), text.substr(eq + 1)};
  return {std::string(1, static_cast<char>('a' + index % 26)) + (index >= 26 ? std::to_string(index / 26) : ""), text};
}

int runStudy(const StudyArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  if (a.output.empty()) return fail("study: give the folder to write with -o DIR");
  if (a.focus.empty())
    return fail("study: give each focal point with --focus (the paper used two per scene), e.g. --focus 2d:0.3,0.5 --focus 2d:0.7,0.5");
  if (a.msaa < 1 || a.msaa > 16) return fail("--msaa " + std::to_string(a.msaa) + ": must lie in 1..16");
  if (a.uniformAt != -1 && !(a.uniformAt >= 0 && a.uniformAt <= 1)) return fail("--uniform-at: an emphasis in 0..1");
  std::optional<importance::SaliencyModel> proxy;
  if (a.proxy != "none") {
    auto m = importance::parseSaliencyModel(a.proxy);
    if (!m) return fail("--proxy: " + m.error().message);
    proxy = *m;
  }
  std::error_code ec;
  if (fs::exists(a.output, ec) && !fs::is_directory(a.output, ec)) return fail("-o " + a.output + ": exists and is not a folder");

  auto sceneFile = io::sceneOrModel(a.input, scene::parseUpAxis(a.up));
  if (!sceneFile) return fail(sceneFile.error());
  auto overrides = frameOverrides(a.style, a.set, a.size, a.camera);
  if (!overrides) return fail(overrides.error());
  frame::Overrides& over = *overrides;
  // Every focal point checked before the model loads; "at:X,Y" is picked once it has.
  std::vector<eval::FocalPoint> points;
  std::vector<std::optional<focus::Focus>> foci;
  for (std::size_t i = 0; i < a.focus.size(); ++i) {
    auto [name, spec] = splitNamedFocus(a.focus[i], i);
    if (spec.rfind("at:", 0) == 0) {
      if (auto px = io::parsePixelNumbers(spec.substr(3), "--focus " + a.focus[i]); !px) return fail(px.error());
      foci.emplace_back();
    } else {
      auto f = focus::parseFocus(spec);
      if (!f) return fail(f.error());
      foci.emplace_back(*f);
    }
    points.push_back({name, spec, ""});
  }
  const std::string studyName = !a.name.empty() ? a.name : eval::studyNameFor(sceneFile->modelPath());
  auto plan = eval::planStudy(studyName, points);
  if (!plan) return fail((a.name.empty() ? "" : "--name: ") + plan.error().message);
  if (auto st = frame::resolveStyle(*sceneFile, over); !st.ok()) return fail(st.error());

  io::OutputSet outputs;
  const fs::path dir(a.output);
  Status declared = outputs.declare("-o", dir / "manifest.json", {".json"});
  for (const auto& s : plan->stimuli)
    if (declared.ok()) declared = outputs.declare("-o", dir / s.file, {".png"});
  for (const auto& f : plan->focalPoints) {
    if (declared.ok()) declared = outputs.declare("-o", dir / f.emphasis, {".pfm"});
    if (declared.ok()) declared = outputs.declare("-o", (dir / f.emphasis).replace_extension(".png"), {".png"});
  }
  if (declared.ok() && proxy) declared = outputs.declare("-o", dir / "proxy.csv", {".csv"});
  if (!declared.ok()) return fail(declared.error());

  scene::LoadOptions lo;
  lo.upAxis = sceneFile->up;
  auto model = scene::loadModel(sceneFile->modelPath(), lo);
  if (!model) return fail(model.error());
  for (const auto& w : model->warnings) warn(w);
  auto base = frame::resolveSetup(*sceneFile, *model, over);
  if (!base) return fail(base.error());
  if (Status st = checkMemoryEstimate(frame::estimateFrameBytes(base->width, base->height, a.msaa, model->mesh.triangleCount(), true),
                                      "rendering " + std::to_string(base->width) + "x" + std::to_string(base->height));
      !st.ok())
    return fail(st.error());
  auto opened = openRenderer(a.backend);
  if (!opened) return fail(opened.error());
  frame::Renderer& renderer = **opened;
  renderer.setScene(*model, {sceneFile->colourRules, cacheDir()});

  std::vector<frame::RenderSetup> setups;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!foci[i]) {  // at:X,Y — the 3D point under that pixel
      auto px = io::parsePixel(points[i].focus.substr(3), base->width, base->height, "--focus " + a.focus[i]);
      if (!px) return fail(px.error());
      frame::FrameSpec spec = frame::frameSpecFor(*base);
      spec.msaa = a.msaa;
      auto hit = renderer.pick(spec, px->x, px->y);
      if (!hit) return fail(hit.error());
      if (!*hit) return fail("--focus " + a.focus[i] + ": no model under that pixel (background)");
      focus::Focus f;
      f.point = (*hit)->position;
      foci[i] = f;
      plan->focalPoints[i].focus = focus::focusToString(f);
    }
    frame::Overrides o = over;
    o.focus = *foci[i];
    auto s = frame::resolveSetup(*sceneFile, *model, o);
    if (!s) return fail(s.error());
    setups.push_back(std::move(*s));
  }
  plan->scene = sceneFile->modelPath().string();
  plan->width = base->width;
  plan->height = base->height;
  plan->uniformLevel = a.uniformAt >= 0 ? a.uniformAt : base->style.e0;

  Progress progress("study", static_cast<long>(plan->stimuli.size() + setups.size()));
  eval::StudyRenderOptions ro;
  ro.msaa = a.msaa;
  ro.progress = [&](int done, int) { progress.update(done); };
  auto images = eval::renderStudy(renderer, *plan, setups, ro);
  if (!images) return fail(images.error());
  progress.finish();

  Status st = outputs.stageText(dir / "manifest.json", eval::studyToJson(*plan));
  for (std::size_t i = 0; st.ok() && i < plan->stimuli.size(); ++i)
    st = outputs.stage(dir / plan->stimuli[i].file, [&](const fs::path& tmp) { return io::writeImage(tmp, images->stimuli[i]); });
  for (std::size_t f = 0; st.ok() && f < plan->focalPoints.size(); ++f) {
    const fs::path e = dir / plan->focalPoints[f].emphasis;
    st = outputs.stage(e, [&](const fs::path& tmp) { return io::writeFloatImage(tmp, images->emphasis[f]); });
    cv::Mat e8;
    images->emphasis[f].convertTo(e8, CV_8U, 255.0);
    if (st.ok()) st = outputs.stage(fs::path(e).replace_extension(".png"), [&](const fs::path& tmp) { return io::writeImage(tmp, e8); });
  }
  std::vector<eval::ProxyMeasure> proxyRows;
  if (st.ok() && proxy) {
    eval::LoadedStudy loaded{dir / "manifest.json", *plan, images->emphasis};
    auto rows = eval::analyseProxy(loaded, *proxy, images->stimuli);
    if (!rows) return fail(rows.error());
    proxyRows = std::move(*rows);
    st = outputs.stageText(dir / "proxy.csv", eval::proxyMeasuresCsv(proxyRows));
  }
  if (st.ok()) st = outputs.commit();
  if (!st.ok()) return fail(st.error());
  if (!commonOptions().quiet) {
    std::fprintf(stderr, "%s: %zu stimuli for %zu focal points, %dx%d, style \"%s\"\n", plan->name.c_str(), plan->stimuli.size(),
                 plan->focalPoints.size(), plan->width, plan->height, base->style.name.c_str());
    if (proxy) printProxyTable(proxyRows, a.proxy);
    std::printf("wrote %s (%zu files)\n", a.output.c_str(), outputs.written().size());
  }
  return 0;
}

}  // namespace

void addStudyCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<StudyArgs>();
  auto* cmd = app.add_subcommand("study", "The stimuli of the paper's eye-tracking study for a scene, and a proxy viewer's verdict");
  cmd->footer(
      "Cole et al. 2006, §4.1: for each focal point, five emphasised versions (types 4-8), and three uniform\n"
      "controls (types 1-3) shared by all, each with the E(p) map of its focal point:\n"
      "  1 colour and lines, uniform   4 colour and lines emphasised        7 colour emphasised, no lines\n"
      "  2 uniform colour, no lines    5 colour emphasised, lines uniform   8 lines emphasised, no colour\n"
      "  3 uniform lines, no colour    6 lines emphasised, colour uniform\n"
      "A uniform channel holds each of its transfer functions at its value at E = --uniform-at (default: e0,\n"
      "the focus's look everywhere). DIR gets the stimuli (PNG), emphasis-NAME.pfm (and .png), manifest.json,\n"
      "and proxy.csv: a saliency model's predicted fixations as a stand-in viewer, E_s = sum E(x) P(x), for each\n"
      "test against its control — a prediction, not gaze. With real fixation logs: `stylefocus evaluate`.\n"
      "\nExamples:\n"
      "  stylefocus study model.dae -o study/ --focus 2d:0.3,0.5 --focus 2d:0.7,0.5\n"
      "  stylefocus study scene.json -o study/ --focus tower=at:400,300 --focus terrace=at:900,420 --style muted\n"
      "  stylefocus evaluate study/manifest.json --fixations log.csv");
  cmd->add_option("input", a->input, "Model or scene file (.json); default: the embedded scene");
  cmd->add_option("-o,--output", a->output, "Folder to write the study to (created; files of the same names are replaced, all together)")->required();
  cmd->add_option("--focus", a->focus,
                  "A focal point, [NAME=]FOCUS: 3d:X,Y,Z | 2d:U,V | plane:X,Y,Z | segment:P=F,... | at:X,Y (the 3D point under "
                  "that pixel); repeatable, named a, b, ... by default");
  cmd->add_option("--name", a->name, "The study's name, as fixation logs may prefix it (default: the model's file name)");
  cmd->add_option("--uniform-at", a->uniformAt, "Emphasis at which the uniform channels are held (default: the style's e0)");
  cmd->add_option("--proxy", a->proxy, "Saliency model of the proxy viewer: bms, spectral, or none")
      ->check(CLI::IsMember({"bms", "spectral", "none"}));
  cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT (default 1280x720 or the scene's)");
  cmd->add_option("--style", a->style, "Built-in style name or style file (.json)");
  cmd->add_option("--set", a->set, "Override a style parameter, key=value (repeatable)");
  cmd->add_option("--camera", a->camera, "Explicit camera EX,EY,EZ,TX,TY,TZ[,FOV_DEG]");
  addUpOption(cmd, a->up, "Override the model's up axis");
  cmd->add_option("--msaa", a->msaa, "MSAA samples; 1 = FXAA instead (default 4)");
  cmd->add_option("--backend", a->backend, "auto, cpu or gl (see `stylefocus render --help`)")
      ->check(CLI::IsMember({"auto", "cpu", "gl"}));
  cmd->callback([a, &exitCode] { exitCode = runStudy(*a); });
}

}  // namespace sf::cli
