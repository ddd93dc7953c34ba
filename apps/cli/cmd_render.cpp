// stylefocus render: a stylized-focus still of a model or scene file (Cole et al. 2006).
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "cli_util.h"
#include "commands.h"
#include "sf/base/input_file.h"
#include "sf/base/paths.h"
#include "sf/base/strings.h"
#include "sf/focus/focus.h"
#include "sf/frame/renderer.h"
#include "sf/io/svg_lines.h"
#include "sf/io/image_io.h"
#include "sf/io/output_set.h"
#include "sf/frame/memory_estimate.h"
#include "sf/frame/frame_setup.h"
#include "sf/io/scene_file.h"
#include "sf/scene/load_model.h"

namespace sf::cli {
namespace fs = std::filesystem;

namespace {

struct RenderArgs {
  std::string input;
  std::string output;
  std::string size;
  std::string focus;
  std::string focusAtPixel;
  std::string pickModel = "3d";
  std::string style;
  std::vector<std::string> set;
  std::string camera;
  std::string emphasisOut;
  std::string saveScene;
  std::string up;
  std::string layers;
  std::string linesSvg;
  int msaa = 4;
  std::string backend = "auto";
  bool noLines = false;
  std::optional<float> d0, d1, e0, e1;
};

Result<frame::Overrides> overridesFor(const RenderArgs& a) {
  SF_ASSIGN(frame::Overrides o, frameOverrides(a.style, a.set, a.size, a.camera));
  if (!a.focus.empty()) { SF_ASSIGN(o.focus, focus::parseFocus(a.focus)); }
  o.d0 = a.d0;
  o.d1 = a.d1;
  o.e0 = a.e0;
  o.e1 = a.e1;
  return o;
}

// Every output of the run, declared before any work: bad paths and clashes are errors up front.
Status declareOutputs(const RenderArgs& a, io::OutputSet& out) {
  if (a.output.empty()) return Error{"render: give an output image with -o OUT.png"};
  SF_TRY(out.declare("-o", a.output, io::kImageOutputExtensions));
  if (!a.emphasisOut.empty()) {
    SF_TRY(out.declare("--emphasis-out", a.emphasisOut, {".pfm", ".exr"}));
    fs::path png = fs::path(a.emphasisOut).replace_extension(".png");
    SF_TRY(out.declare("--emphasis-out (its 8-bit copy)", png, {".png"}));
  }
  if (!a.layers.empty()) {
    std::error_code ec;
    if (fs::exists(a.layers, ec) && !fs::is_directory(a.layers, ec))
      return Error{"--layers " + a.layers + ": exists and is not a folder"};
    SF_TRY(out.declare("--layers", fs::path(a.layers) / "lines.png", {".png"}));
    SF_TRY(out.declare("--layers", fs::path(a.layers) / "colour.png", {".png"}));
  }
  if (!a.linesSvg.empty()) SF_TRY(out.declare("--lines-svg", a.linesSvg, {".svg"}));
  if (!a.saveScene.empty()) SF_TRY(out.declare("--save-scene", a.saveScene, {".json"}));
  return okStatus();
}

int runRender(const RenderArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  io::OutputSet outputs;
  if (Status st = declareOutputs(a, outputs); !st.ok()) return fail(st.error());
  if (a.msaa < 1 || a.msaa > 16) return fail("--msaa " + std::to_string(a.msaa) + ": must lie in 1..16");
  auto sceneFile = io::sceneOrModel(a.input, scene::parseUpAxis(a.up));
  if (!sceneFile) return fail(sceneFile.error());
  auto over = overridesFor(a);
  if (!over) return fail(over.error());
  // Validate the style before the (slow) model import.
  if (auto st = frame::resolveStyle(*sceneFile, *over); !st.ok()) return fail(st.error());

  scene::LoadOptions lo;
  lo.upAxis = sceneFile->up;
  auto t0 = std::chrono::steady_clock::now();
  auto model = scene::loadModel(sceneFile->modelPath(), lo);
  if (!model) return fail(model.error());
  for (const auto& w : model->warnings) warn(w);
  if (const std::string n = scene::upAxisNote(*model); !n.empty()) note(n);
  double loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  auto setup = frame::resolveSetup(*sceneFile, *model, *over);
  if (!setup) return fail(setup.error());
  if (Status st = checkMemoryEstimate(frame::estimateFrameBytes(setup->width, setup->height, a.msaa,
                                                                 model->mesh.triangleCount(), !a.noLines),
                                      "rendering " + std::to_string(setup->width) + "x" + std::to_string(setup->height));
      !st.ok())
    return fail(st.error());

  auto opened = openRenderer(a.backend);
  if (!opened) return fail(opened.error());
  frame::Renderer& renderer = **opened;
  const bool wantLines = !a.noLines && setup->style.linesEnabled;
  renderer.setScene(*model, {sceneFile->colourRules, cacheDir()});

  auto specFor = [&](const frame::RenderSetup& s) {
    frame::FrameSpec spec = frame::frameSpecFor(s);
    spec.msaa = a.msaa;
    spec.lines = wantLines;
    return spec;
  };

  if (!a.focusAtPixel.empty()) {
    auto px = io::parsePixel(a.focusAtPixel, setup->width, setup->height);
    if (!px) return fail(px.error());
    auto picked = renderer.pick(specFor(*setup), px->x, px->y);
    if (!picked) return fail(picked.error());
    if (!*picked) return fail("--focus-at-pixel " + a.focusAtPixel + ": no model under that pixel (background)");
    focus::Focus f;
    f.model = a.pickModel == "plane" ? focus::FocusModel::FocalPlane : focus::FocusModel::Point3D;
    f.point = (*picked)->position;
    over->focus = f;
    setup = frame::resolveSetup(*sceneFile, *model, *over);
    if (!setup) return fail(setup.error());
    if (!commonOptions().quiet) std::fprintf(stderr, "focus picked at pixel (%d, %d): %s\n", px->x, px->y, focus::focusToString(f).c_str());
  }

  if (setup->focus.model == focus::FocusModel::Point2D && !commonOptions().quiet) {
    // A 2D focus off the model leaves it de-emphasised, as asked; say so, and where it is nearest.
    const glm::vec2 fp = setup->focus.point2d * glm::vec2(setup->width, setup->height);
    const int fx = static_cast<int>(fp.x), fy = static_cast<int>(fp.y);
    auto near = renderer.nearestPick(specFor(*setup), fx, fy);
    if (!near) return fail(near.error());
    if (!*near)
      std::fprintf(stderr, "stylefocus: warning: the model is nowhere in view\n");
    else if ((*near)->distancePx > 0.f)
      std::fprintf(stderr,
                   "stylefocus: warning: the 2D focus %s lies off the model; its nearest surface point is %.0f px away, "
                   "at pixel %d,%d (world %.4g, %.4g, %.4g): --focus-at-pixel %d,%d focuses there\n",
                   focus::focusToString(setup->focus).c_str(), (*near)->distancePx, (*near)->x, (*near)->y,
                   (*near)->pick.position.x, (*near)->pick.position.y, (*near)->pick.position.z, (*near)->x, (*near)->y);
  }

  auto spec = specFor(*setup);
  spec.readEmphasis = !a.emphasisOut.empty();
  spec.wantLayers = !a.layers.empty();
  spec.wantStrokes = !a.linesSvg.empty();
  auto t1 = std::chrono::steady_clock::now();
  auto frame = renderer.render(spec);
  if (!frame) return fail(frame.error());
  const double frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();

  // Every output is staged, then all are committed together: a failure leaves none of them.
  auto stageImage = [&](const fs::path& p, const cv::Mat& m) {
    return outputs.stage(p, [&](const fs::path& tmp) { return io::writeImage(tmp, m); });
  };
  io::SvgCounts svgCounts;
  Status st = stageImage(a.output, frame->image);
  if (st.ok() && !a.emphasisOut.empty()) {
    fs::path ep(a.emphasisOut);
    cv::Mat e8;
    frame->emphasis.convertTo(e8, CV_8U, 255.0);
    st = outputs.stage(ep, [&](const fs::path& tmp) { return io::writeFloatImage(tmp, frame->emphasis); });
    if (st.ok()) st = stageImage(fs::path(ep).replace_extension(".png"), e8);
  }
  if (st.ok() && !a.layers.empty()) {
    st = stageImage(fs::path(a.layers) / "lines.png", frame->linesRgba);
    if (st.ok()) st = stageImage(fs::path(a.layers) / "colour.png", frame->colourOnly);
  }
  if (st.ok() && !a.linesSvg.empty()) {
    io::SvgLinesOptions so;
    so.width = setup->width;
    so.height = setup->height;
    so.colour = setup->style.lineColour;
    so.title = sceneFile->modelPath().filename().string();
    st = outputs.stage(a.linesSvg, [&](const fs::path& tmp) { return io::writeLinesSvg(tmp, frame->lines.strokes, so, &svgCounts); });
  }
  if (st.ok() && !a.saveScene.empty()) {
    const io::SceneFile resolved = frame::resolvedSceneFile(*sceneFile, *setup, *over);
    st = outputs.stage(a.saveScene, [&](const fs::path& tmp) { return io::saveSceneFile(tmp, resolved); });
  }
  if (st.ok()) st = outputs.commit();
  if (!st.ok()) return fail(st.error());
  const bool quiet = commonOptions().quiet;
  if (!quiet) {
    std::fprintf(stderr, "%s: %zu triangles, %dx%d, style \"%s\", focus %s\n", sceneFile->modelPath().string().c_str(),
                 model->mesh.triangleCount(), setup->width, setup->height, setup->style.name.c_str(),
                 focus::focusToString(setup->focus).c_str());
    std::fprintf(stderr, "load %.0f ms, frame %.0f ms (colour pass %.1f ms", loadMs, frameMs, frame->colourMs);
    if (frame->drewLines)
      std::fprintf(stderr, ", lines %.1f ms: %zu + %zu paths, %zu samples, %zu strokes", frame->linesMs,
                   frame->lines.staticPaths, frame->lines.silhouettePaths, frame->lines.samples().size(),
                   frame->lines.strokeCount);
    std::fprintf(stderr, ")");
    std::fprintf(stderr, "\n");
    if (!a.linesSvg.empty())
      std::fprintf(stderr, "lines SVG: %zu runs in %zu paths (%zu split where the width or opacity changes)\n",
                   svgCounts.runs, svgCounts.paths, svgCounts.paths - svgCounts.runs);
    for (const auto& w : outputs.written()) std::printf("wrote %s\n", w.c_str());
  }
  return 0;
}

}  // namespace

void addRenderCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render a stylized-focus still of a model or scene file");
  cmd->footer(
      "Focus models (Cole et al. 2006, §3.1):\n"
      "  3d:X,Y,Z          a 3D focal point (world units)\n"
      "  2d:U,V            a 2D focal point, fractions of the image from the top left\n"
      "  plane:X,Y,Z       a focal plane through the point, perpendicular to the view\n"
      "  segment:P=F,...   per-component focus values (glob patterns over component,\n"
      "                    mesh and material names; *=F sets the rest)\n"
      "\nExamples:\n"
      "  stylefocus render -o out/house.png                 (the embedded default scene)\n"
      "  stylefocus render model.obj -o a.png --focus 2d:0.3,0.5 --style muted\n"
      "  stylefocus render house.obj -o a.png --focus 'segment:IfcDoor*=1,*=0'\n"
      "  stylefocus render scene.json -o a.png --set blur.at_lo=6 --emphasis-out e.pfm\n"
      "  stylefocus render city.obj -o a.png --focus-at-pixel 400,300 --size 1920x1080\n"
      "  stylefocus render model.dae -o a.png --style blueprint --layers out/layers\n"
      "                    (also out/layers/lines.png, RGBA over transparent, and out/layers/colour.png)\n"
      "  stylefocus render model.dae -o a.png --lines-svg lines.svg --set line_width.at_hi=3\n"
      "  stylefocus render model.obj -o a.png --no-lines     (the colour pass only)");
  cmd->add_option("input", a->input, "Model (any Assimp format) or scene file (.json); default: the embedded scene");
  cmd->add_option("-o,--output", a->output, "Output image (.png, .jpg)")->required();
  cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT (default 1280x720 or the scene's)");
  cmd->add_option("--focus", a->focus, "Focus: 3d:X,Y,Z | 2d:U,V | plane:X,Y,Z | segment:PATTERN=F,...");
  cmd->add_option("--focus-at-pixel", a->focusAtPixel, "Focus on the 3D point under pixel X,Y");
  cmd->add_option("--pick-model", a->pickModel, "Focus model for --focus-at-pixel")->check(CLI::IsMember({"3d", "plane"}));
  cmd->add_option("--d0", a->d0, "Emphasis transfer: distance inside which E = e0");
  cmd->add_option("--d1", a->d1, "Emphasis transfer: distance beyond which E = e1");
  cmd->add_option("--e0", a->e0, "Emphasis at the focus");
  cmd->add_option("--e1", a->e1, "Emphasis far from the focus");
  cmd->add_option("--style", a->style, "Built-in style name or style file (.json)");
  cmd->add_option("--set", a->set, "Override a style parameter, key=value (repeatable; see `stylefocus params`)");
  cmd->add_option("--camera", a->camera, "Explicit camera EX,EY,EZ,TX,TY,TZ[,FOV_DEG] (default: automatic 3/4 view)");
  addUpOption(cmd, a->up, "Override the model's up axis (inferred for OBJ, PLY, OFF and STL; -z: upside down)");
  cmd->add_option("--msaa", a->msaa, "MSAA samples for anti-aliasing; 1 = FXAA instead (default 4 for stills)");
  cmd->add_option("--emphasis-out", a->emphasisOut, "Also write E(p) as a float image (.pfm or .exr) and as an 8-bit .png beside it");
  cmd->add_option("--save-scene", a->saveScene, "Save the resolved scene (camera, focus, style overrides) as a scene file");
  cmd->add_option("--layers", a->layers, "Also write DIR/lines.png (the lines, RGBA over transparent) and DIR/colour.png (the colour pass alone)");
  cmd->add_option("--lines-svg", a->linesSvg, "Also write the visible stylized lines as SVG (.svg): a path per stroked run, grouped by kind of line");
  cmd->add_option("--backend", a->backend,
                  "Where the frame rasterises: auto (the GPU through OpenGL; the CPU where the GL is a software "
                  "rasteriser such as llvmpipe, or none can be made), cpu, gl")
      ->check(CLI::IsMember({"auto", "cpu", "gl"}));
  cmd->add_flag("--no-lines", a->noLines, "Draw no feature lines (the same as --set lines.enabled=false)");
  cmd->callback([a, &exitCode] { exitCode = runRender(*a); });
}

}  // namespace sf::cli
