// stylefocus pull: the stylized focus pull (issue 13) — a scene file's keyframes, or a quick
// pull from one focus to another, as a video, a PNG sequence and/or an SVG per frame; split for
// render farms with --shard/--chunk, resumable. Arguments and printing only: the frame loop is
// sf/anim/pull.h's.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "cli_util.h"
#include "commands.h"
#include "sf/anim/pull.h"
#include "pull_args.h"
#include "sf/video/video_compose.h"

namespace sf::cli {
namespace fs = std::filesystem;

namespace {

struct PullArgs {
  PullSceneArgs scene;
  std::string output, svg, shard, saveScene;
  int chunk = 0;
  video::EncoderSettings encoder;
  bool resume = false, noLines = false;
};

// The progress of a pull: a bar with the frame count, frames per second and time left on a
// terminal; a plain line per second (and the last frame) otherwise.
void printProgress(const anim::PullProgress& p) {
  static bool tty = ::isatty(2);
  static double lastPrinted = -1;
  if (commonOptions().quiet) return;
  if (tty) {
    const int bar = p.total > 0 ? 30 * p.done / p.total : 30;
    std::fprintf(stderr, "\rpull [%.*s%*s] %d/%d  %.1f fps  %.0f s left ", bar, "==============================", 30 - bar,
                 "", p.done, p.total, p.framesPerSecond, p.remainingSeconds);
    if (p.done == p.total) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    return;
  }
  if (p.done < p.total && p.elapsedSeconds - lastPrinted < 1.0) return;
  lastPrinted = p.elapsedSeconds;
  std::fprintf(stderr, "pull: frame %d (%d/%d), %.1f fps, %.0f s left\n", p.frame, p.done, p.total, p.framesPerSecond,
               p.remainingSeconds);
}

int runPull(const PullArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  if (a.output.empty() && a.svg.empty() && a.saveScene.empty())
    return fail("pull: give -o OUT.mp4 or -o 'frames/f_%05d.png' (or --svg, or --save-scene)");
  if (!a.saveScene.empty() && fs::path(a.saveScene).extension() != ".json")
    return fail("--save-scene " + a.saveScene + ": a scene file is written as .json");
  std::error_code ec;
  if (!a.saveScene.empty() && !a.scene.input.empty() && fs::equivalent(a.saveScene, a.scene.input, ec))
    return fail("--save-scene " + a.saveScene + ": that is the scene this pull reads; give another name");
  anim::PullJob job;
  if (!a.output.empty()) {
    if (a.output.find('%') != std::string::npos) {
      auto p = anim::FramePattern::parse(a.output, "-o");
      if (!p) return fail(p.error());
      if (p->at(0).extension() != ".png") return fail("-o " + a.output + ": a numbered sequence is written as .png");
      job.png = *p;
    } else {
      if (Status st = video::checkVideoOutput(a.output); !st.ok()) return fail(st.error());
      job.video = fs::path(a.output);
    }
  }
  if (!a.svg.empty()) {
    auto p = anim::FramePattern::parse(a.svg, "--svg");
    if (!p) return fail(p.error());
    if (p->at(0).extension() != ".svg") return fail("--svg " + a.svg + ": give a .svg sequence, e.g. 'lines/f_%05d.svg'");
    job.svg = *p;
  }
  if (Status st = video::checkEncoderSettings(a.encoder); !st.ok()) return fail(st.error());
  if (a.chunk < 0) return fail("--chunk must be at least 1 frame");
  auto pull = loadPullScene(a.scene);
  if (!pull) return fail(pull.error());
  if (!a.saveScene.empty()) {
    // Written whole (a temporary name, then renamed) before any frame: the pull it describes.
    if (Status st = io::saveSceneFile(a.saveScene, anim::pullSceneFile(*pull)); !st.ok())
      return fail("--save-scene: " + st.error().message);
    if (!commonOptions().quiet) std::printf("wrote %s\n", a.saveScene.c_str());
    if (a.output.empty() && a.svg.empty()) return 0;
  }
  const frame::RenderSetup& base = pull->base;
  const anim::Timeline& timeline = *pull->timeline;
  auto range = framesArg(a.scene, timeline);
  if (!range) return fail(range.error());
  job.range = *range;
  anim::Shard shard;
  if (!a.shard.empty()) {
    auto s = anim::parseShard(a.shard);
    if (!s) return fail(s.error());
    shard = *s;
  } else {
    auto s = anim::shardFromSlurm([](const char* k) { return std::getenv(k); });
    if (!s) return fail(s.error());
    if (*s) shard = **s;
  }
  if (job.video && shard.count > 1)
    return fail("--shard writes part of the frames: give -o 'frames/f_%05d.png' and assemble them with `stylefocus encode`");
  job.runs = anim::framesOf(job.range, shard, a.chunk);
  job.encoder = a.encoder;
  job.msaa = a.scene.msaa;
  job.lines = !a.noLines && base.style.linesEnabled;
  job.resume = a.resume;

  auto renderer = pullRenderer(a.scene, *pull);
  if (!renderer) return fail(renderer.error());
  auto rep = anim::renderPull(**renderer, timeline, job, printProgress);
  if (!rep) return fail(rep.error());
  if (!commonOptions().quiet) {
    std::fprintf(stderr,
                 "pull: %d frames written, %d already there, %d replayed for the look-back (%d frames); %.1f s, %.2f fps "
                 "(%dx%d, %d frames at %g fps in all)\n",
                 rep->written, rep->skipped, rep->replayed, rep->lookBack, rep->seconds, rep->framesPerSecond,
                 base.width, base.height, timeline.frameCount(), timeline.fps());
    if (job.video) std::printf("wrote %s (%s)\n", job.video->string().c_str(), rep->codec.c_str());
    if (job.png) std::printf("wrote %s\n", job.png->text().c_str());
    if (job.svg) std::printf("wrote %s\n", job.svg->text().c_str());
  }
  return 0;
}

}  // namespace

void addPullCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<PullArgs>();
  auto* cmd = app.add_subcommand("pull", "Render a stylized focus pull (keyframes) as a video or image sequence");
  cmd->footer(
      "Examples:\n"
      "  stylefocus pull scene.json -o pull.mp4                (the scene file's keyframes, version 2)\n"
      "  stylefocus pull house.obj --from 3d:0,0,0 --to 3d:5,0,2 --seconds 5 --fps 24 -o pull.mp4\n"
      "  stylefocus pull house.obj --from at:400,500 --to at:900,300 -o pull.mp4\n"
      "      (the 3D points under those pixels of the first frame, as `stylefocus render house.obj`\n"
      "       draws it at the same --size; the note names them, to reuse)\n"
      "  stylefocus pull house.obj -o pull.mp4                 (no keys, no --from/--to: across the model)\n"
      "  stylefocus pull house.obj --from 'segment:IfcDoor*=1,*=0' --to 'segment:IfcWindow*=1,*=0' -o pull.mp4\n"
      "      (from part to part: each part's emphasis cross-fades; `stylefocus info` lists the parts)\n"
      "  stylefocus pull house.obj --from at:400,500 --to at:900,300 --save-scene pull.json\n"
      "      (the quick pull as a scene file with its keyframes, to edit or to send to a farm)\n"
      "  stylefocus pull scene.json -o 'frames/f_%05d.png' --svg 'lines/f_%05d.svg'\n"
      "  stylefocus pull scene.json -o 'frames/f_%05d.png' --frames 40-59\n"
      "Render farms (a frame does not depend on how the range is split):\n"
      "  parallel stylefocus pull scene.json -o 'frames/f_%05d.png' --shard {}/4 ::: 0 1 2 3\n"
      "  sbatch --array=0-7 scripts/slurm-pull.sbatch scene.json frames   (SLURM_ARRAY_TASK_ID/COUNT)\n"
      "  stylefocus pull scene.json -o 'frames/f_%05d.png' --resume        (after an interruption)\n"
      "  stylefocus encode 'frames/f_%05d.png' -o pull.mp4 --fps 24");
  addPullSceneOptions(cmd, a->scene);
  cmd->add_option("-o,--output", a->output, "Output video (.mp4, H.264) or numbered PNG sequence ('frames/f_%05d.png')");
  cmd->add_option("--svg", a->svg, "Also an SVG per frame of the visible stylized lines ('lines/f_%05d.svg')");
  cmd->add_option("--shard", a->shard, "Shard I/N of the frames (0-based; default from SLURM_ARRAY_TASK_ID/COUNT)");
  cmd->add_option("--chunk", a->chunk, "Split the frames into chunks of K (shards take every N-th chunk)");
  cmd->add_flag("--resume", a->resume, "Skip frames whose files are already written");
  cmd->add_option("--save-scene", a->saveScene,
                  "Save the pull as a scene file (version 2: its keyframes, at:X,Y as the points picked), before any "
                  "frame; alone, without -o, only that");
  addEncoderOptions(cmd, a->encoder);
  cmd->add_flag("--no-lines", a->noLines, "Draw no feature lines");
  cmd->callback([a, &exitCode] { exitCode = runPull(*a); });
}

}  // namespace sf::cli
