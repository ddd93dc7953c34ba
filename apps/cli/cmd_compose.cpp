// `stylefocus compose`: importance-driven composition of styles (Chen et al.) for a photo, a
// video (audio kept) or a render's colour / normal / depth layers. Arguments, outputs, video and
// printing only: the composition is the job of sf/compose/compose_job.h (stylefocus-studio's too).
#include <cmath>
#include <optional>

#include <unistd.h>

#include "cli_util.h"
#include "commands.h"
#include "sf/base/input_file.h"
#include "sf/base/paths.h"
#include "sf/compose/compose_job.h"
#include "sf/frame/memory_estimate.h"
#include "sf/importance/importance_spec.h"
#include "sf/io/image_io.h"
#include "sf/io/output_set.h"
#include "sf/studio/composition_file.h"
#include "sf/studio/image_job.h"
#include "sf/video/frame_reader.h"
#include "sf/video/video_compose.h"

namespace sf::cli {

namespace {

struct ComposeArgs {
  std::string input, output;
  compose::ComposeJobText job;  // styles, levels, importance, combine, refine, sets, centre prior
  std::string importanceOut, levelsOut;
  std::string normals, depth;
  std::string temporal = "flow";
  float temporalAlpha = 0.3f;
  long frame = -1;  // a video's one frame, composed into an image (-1: the whole video)
  video::EncoderSettings encoder;
  // The job's options given on the command line (they override a composition file's).
  const CLI::Option *styles = nullptr, *levels = nullptr, *importance = nullptr, *combine = nullptr,
                    *refine = nullptr, *centrePrior = nullptr;
};

// A painted strokes file written for one run and removed after it.
struct TempStrokes {
  std::filesystem::path path = temporaryFolder() / ("stylefocus-compose-" + std::to_string(::getpid()) + ".strokes.json");
  TempStrokes() = default;
  TempStrokes(const TempStrokes&) = delete;
  TempStrokes& operator=(const TempStrokes&) = delete;
  ~TempStrokes() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

// A composition file saved by stylefocus-studio (sf/studio/composition_file.h) as the input: its
// photo or video and its job, with the job's options given on the command line taking their
// place (--set adds to the file's settings).
Status readComposition(ComposeArgs& a, const TempStrokes& strokes) {
  SF_ASSIGN(studio::ImageDoc doc, studio::loadCompositionFile(a.input));
  SF_ASSIGN(compose::ComposeJobText job, studio::jobTextFor(doc, strokes.path));
  const compose::ComposeJobText& given = a.job;
  if (a.styles->count()) job.styles = given.styles;
  if (a.levels->count()) job.levels = given.levels;
  if (a.importance->count()) job.importance = given.importance;
  if (a.combine->count()) job.combine = given.combine;
  if (a.refine->count()) job.refine = given.refine;
  if (a.centrePrior->count()) job.centrePrior = given.centrePrior;
  job.sets.insert(job.sets.end(), given.sets.begin(), given.sets.end());
  a.job = std::move(job);
  SF_TRY(studio::checkCompositionInput(a.input, doc));
  a.input = doc.input;
  return okStatus();
}

// Every output, declared before any work (a video goes to a video container only).
Status declareOutputs(const ComposeArgs& a, bool isVideo, io::OutputSet& out) {
  if (isVideo) {
    if (!a.importanceOut.empty() || !a.levelsOut.empty())
      return Error{"--importance-out and --levels-out apply to images, not video"};
    if (Status st = video::checkVideoOutput(a.output); !st.ok())
      return Error{"-o " + st.error().message + (video::looksLikeVideo(a.output) ? "" : "; or --frame N composes one frame into an image")};
    return out.declare("-o", a.output, {});
  }
  if (video::looksLikeVideo(a.output))
    return Error{"-o " + a.output + ": " + (a.frame >= 0 ? "--frame composes one frame" : "the input is an image") +
                 "; give an image output (.png, .jpg, ...)"};
  SF_TRY(out.declare("-o", a.output, io::kImageOutputExtensions));
  if (!a.importanceOut.empty()) SF_TRY(out.declare("--importance-out", a.importanceOut, {".png", ".exr", ".pfm"}));
  if (!a.levelsOut.empty()) SF_TRY(out.declare("--levels-out", a.levelsOut, io::kImageOutputExtensions));
  return okStatus();
}

// The picture composed as an image: the input image, or the video's frame --frame.
Result<cv::Mat> readPicture(const ComposeArgs& a, bool isVideo) {
  if (!isVideo) return io::readBgr8(a.input, "input");
  SF_ASSIGN(auto reader, video::FrameReader::open(a.input));
  return reader->read(a.frame);
}

int run(ComposeArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  const bool quiet = commonOptions().quiet;
  if (Status st = checkInputFile(a.input); !st.ok()) return fail(st.error());
  std::optional<TempStrokes> strokes;  // a composition's painted strokes, for this run
  if (studio::isCompositionFile(a.input))
    if (Status st = readComposition(a, strokes.emplace()); !st.ok()) return fail(st.error());
  const bool isVideo = video::looksLikeVideo(a.input);
  if (a.frame >= 0 && !isVideo) return fail("--frame " + std::to_string(a.frame) + ": applies to a video input, not " + a.input);
  const bool wholeVideo = isVideo && a.frame < 0;
  io::OutputSet outputs;
  if (Status st = declareOutputs(a, wholeVideo, outputs); !st.ok()) return fail(st.error());
  if (!std::isfinite(a.temporalAlpha) || a.temporalAlpha <= 0.f || a.temporalAlpha > 1.f)
    return fail("--temporal-alpha: must lie in (0, 1]");
  auto temporal = video::parseTemporalMode(a.temporal);
  if (!temporal) return fail(Error::at("--temporal", temporal.error().message));
  if (Status st = video::checkEncoderSettings(a.encoder); !st.ok()) return fail(st.error());
  // Styles, levels, parameters, importance.
  auto job = compose::parseComposeJob(a.job);
  if (!job) return fail(job.error());
  const compose::ComposeOptions& opt = job->options;

  // Video.
  if (wholeVideo) {
    if (!a.normals.empty() || !a.depth.empty()) return fail("--normals/--depth apply to images, not video");
    video::VideoComposeOptions vo = video::videoOptionsFor(*job);
    vo.temporal = *temporal;
    vo.temporalAlpha = a.temporalAlpha;
    vo.encoder = a.encoder;
    std::unique_ptr<Progress> progress;
    vo.progress = [&](long done, long total) {
      if (!progress) progress = std::make_unique<Progress>("compose", total);
      progress->update(done);
    };
    Result<video::VideoReport> rep = Error{""};
    Status st = outputs.stage(a.output, [&](const std::filesystem::path& tmp) -> Status {
      rep = video::composeVideo(a.input, tmp, vo);
      if (rep) return okStatus();
      // An error about the staged file names the user's -o.
      std::string msg = rep.error().message;
      if (const auto at = msg.find(tmp.string()); at != std::string::npos)
        msg.replace(at, tmp.string().size(), "-o " + a.output);
      return Status(Error{msg});
    });
    if (progress) progress->finish();
    if (st.ok()) st = outputs.commit();
    if (!st.ok()) return fail(st.error());
    if (quiet) return 0;
    std::fprintf(stderr, "%d frames at %.2f fps (%s), audio %s; importance flicker %.4f raw, %.4f smoothed (%s, alpha %.2f)\n",
                 rep->frames, rep->fps, rep->codec.c_str(), rep->audioKept ? "kept" : "none in the input", rep->flickerRaw,
                 rep->flickerSmoothed, video::temporalModeName(vo.temporal), a.temporalAlpha);
    std::fprintf(stderr,
                 "motion-compensated flicker: importance %.4f raw, %.4f smoothed; stylisation %.2f levels; "
                 "flow %.1f ms/frame (%.0f%% of pixels trusted), measures %.1f ms/frame\n",
                 rep->flickerRawCompensated, rep->flickerSmoothedCompensated, rep->stylisationFlicker,
                 rep->flowMsPerFrame, 100.0 * rep->flowValidFraction, rep->measureMsPerFrame);
    std::printf("%s\n", a.output.c_str());
    return 0;
  }

  // Image (or a render's layers, or a video's one frame).
  compose::StyleInput in;
  auto img = readPicture(a, isVideo);
  if (!img) return fail(img.error());
  in.image = *img;
  if (!a.normals.empty()) {
    auto n = io::readNormalLayer(a.normals, "--normals");
    if (!n) return fail(n.error());
    in.normals = *n;
  }
  if (!a.depth.empty()) {
    auto d = importance::loadImportanceMap(a.depth, in.image.size());  // any range -> [0, 1]
    if (!d) return fail(Error::at("--depth", d.error().message));
    in.depth = *d;
  }
  if (Status st = checkMemoryEstimate(frame::estimateComposeBytes(in.image.cols, in.image.rows,
                                                                   static_cast<int>(opt.styles.size())),
                                      "composing " + std::to_string(in.image.cols) + "x" + std::to_string(in.image.rows));
      !st.ok())
    return fail(st.error());
  auto out = compose::runComposeJob(*job, in);
  if (!out) return fail(out.error());
  // Every output is staged, then all are committed together: a failure leaves none of them.
  Status st = outputs.stage(a.output, [&](const std::filesystem::path& tmp) { return io::writeImage(tmp, out->image); });
  if (st.ok() && !a.importanceOut.empty())
    st = outputs.stage(a.importanceOut, [&](const std::filesystem::path& tmp) { return importance::saveImportanceMap(tmp, out->importance); });
  if (st.ok() && !a.levelsOut.empty())
    st = outputs.stage(a.levelsOut, [&](const std::filesystem::path& tmp) {
      return io::writeImage(tmp, compose::visualizeLevels(out->importance, job->context.levels));
    });
  if (st.ok()) st = outputs.commit();
  if (!st.ok()) return fail(st.error());
  if (!quiet)
    for (const auto& w : outputs.written()) std::printf("wrote %s\n", w.c_str());
  return 0;
}

}  // namespace

void addComposeCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<ComposeArgs>();
  auto* cmd = app.add_subcommand(
      "compose",
      "Importance-driven composition of styles (Chen et al.) for a photo, a video or a render");
  cmd->footer(
      "Importance (one or more, combined with --combine):\n"
      "  saliency[:bms|spectral]        Boolean Map Saliency (default) or spectral residual, with a\n"
      "                                 centre prior (--centre-prior)\n"
      "  radial:X0,Y0,X1,Y1             eq. 4 (also linear: eq. 5, symmetric: eq. 6); pixels, or\n"
      "                                 fractions of width/height when all four lie in [0, 1]\n"
      "  strokes:FILE.json              circles tagged with styles, eq. 7:\n"
      "                                 {\"strokes\": [{\"style\": \"lines\", \"circles\": [[x, y, r], ...]}]}\n"
      "  map:FILE                       8/16-bit PNG, EXR or PFM (e.g. the E(p) of a 3D render)\n"
      "Styles: original, desaturate, enhance, smooth, bilateral, lines, quantize\n"
      "        (their parameters: `stylefocus params`, set with --set key=value)\n\n"
      "Examples:\n"
      "  stylefocus compose photo.jpg -o out.png\n"
      "  stylefocus compose photo.jpg -o out.png --styles original,desaturate,lines \\\n"
      "      --importance radial:0.5,0.4,0.9,0.9 --levels 1,0.6,0\n"
      "  stylefocus compose photo.jpg -o out.png --importance saliency --importance radial:0.5,0.5,1,1 \\\n"
      "      --refine cbf --importance-out map.png --set lines.xdog=true\n"
      "  stylefocus compose clip.mp4 -o styled.mp4 --styles enhance,original,desaturate,bilateral,lines\n"
      "  stylefocus compose clip.mp4 --frame 120 -o frame120.png\n"
      "  stylefocus compose look.json -o out.png          (a composition saved by stylefocus-studio)\n"
      "  stylefocus compose render.png --normals normals.png --depth depth.exr -o out.png \\\n"
      "      --importance map:emphasis.pfm");
  cmd->add_option("input", args->input,
                  "image or video to compose, or a composition saved by stylefocus-studio (.json: its "
                  "photo or video and settings; the options below given as well take their place)")
      ->required();
  cmd->add_option("-o,--output", args->output, "output image (.png, .jpg, .webp, ...) or video (.mp4, .mkv, ...)")->required();
  args->styles = cmd->add_option("--styles", args->job.styles, "comma-separated styles, most important first")->capture_default_str();
  args->levels = cmd->add_option("--levels", args->job.levels, "E_0 > ... > E_{N-1} in [0, 1], one per style (default: evenly spaced)");
  args->importance = cmd->add_option("--importance", args->job.importance, "importance source (repeatable; see below)")->capture_default_str();
  args->combine = cmd->add_option("--combine", args->job.combine, "how several importance maps combine: multiply, min, max, mean")->capture_default_str();
  args->refine = cmd->add_option("--refine", args->job.refine, "refine the map against the image: none, cbf (eq. 2), segments (eq. 3)")->capture_default_str();
  cmd->add_option("--importance-out", args->importanceOut, "also save the importance map (.png 16-bit, .exr, .pfm)");
  cmd->add_option("--levels-out", args->levelsOut, "also save the map coloured per style (as the paper's Fig. 3)");
  cmd->add_option("--set", args->job.sets, "style parameter key=value (repeatable), e.g. lines.sigma_px=1.5");
  cmd->add_option("--normals", args->normals, "a render's normal layer (lines from geometry)");
  cmd->add_option("--depth", args->depth, "a render's depth layer (lines from geometry)");
  args->centrePrior = cmd->add_option("--centre-prior", args->job.centrePrior, "saliency centre prior weight in [0, 1]")->capture_default_str();
  cmd->add_option("--temporal", args->temporal,
                  std::string("video: how the importance map is smoothed over time: ") + video::temporalModeChoices() +
                      " (flow: warped along the optical flow before blending; ema: in place; none)")
      ->capture_default_str();
  cmd->add_option("--temporal-alpha", args->temporalAlpha,
                  "video: weight of the current frame's map in its moving average (1 = no smoothing)")->capture_default_str();
  cmd->add_option("--frame", args->frame,
                  "video: compose frame N (from 0) alone into an image, as stylefocus-studio previews and exports it "
                  "(without the smoothing over time)")
      ->check(CLI::NonNegativeNumber);
  addEncoderOptions(cmd, args->encoder);
  cmd->callback([args, &exitCode] { exitCode = run(*args); });
}

}  // namespace sf::cli
