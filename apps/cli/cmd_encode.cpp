// stylefocus encode: a numbered PNG sequence (the shards of a pull) as one video.
#include <cstdio>

#include "cli_util.h"
#include "commands.h"
#include "sf/anim/pull.h"
#include "sf/video/video_compose.h"

namespace sf::cli {

namespace {
struct EncodeArgs {
  std::string input, output;
  double fps = 24;
  video::EncoderSettings encoder;
};

int runEncode(const EncodeArgs& a) {
  if (Status st = applyCommonOptions(); !st.ok()) return fail(st.error());
  auto p = anim::FramePattern::parse(a.input, "encode");
  if (!p) return fail(p.error());
  if (Status st = video::checkVideoOutput(a.output); !st.ok()) return fail(st.error());
  if (!(a.fps > 0 && a.fps <= 1000)) return fail("--fps must lie in (0, 1000]");
  if (Status st = video::checkEncoderSettings(a.encoder); !st.ok()) return fail(st.error());
  auto rep = anim::encodeSequence(*p, a.output, a.fps, a.encoder);
  if (!rep) return fail(rep.error());
  if (!commonOptions().quiet) {
    std::fprintf(stderr, "encode: frames %d-%d at %g fps (%s)\n", rep->first, rep->first + rep->frames - 1, a.fps,
                 rep->codec.c_str());
    std::printf("wrote %s\n", a.output.c_str());
  }
  return 0;
}
}  // namespace

void addEncodeCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<EncodeArgs>();
  auto* cmd = app.add_subcommand("encode", "Encode a numbered PNG sequence (e.g. a pull's shards) as a video");
  cmd->footer("Example:\n  stylefocus encode 'frames/f_%05d.png' -o pull.mp4 --fps 24 --crf 18");
  cmd->add_option("input", a->input, "The sequence, printf style: 'frames/f_%05d.png'")->required();
  cmd->add_option("-o,--output", a->output, "Output video (.mp4: H.264)")->required();
  cmd->add_option("--fps", a->fps, "Frames per second (default 24)");
  addEncoderOptions(cmd, a->encoder);
  cmd->callback([a, &exitCode] { exitCode = runEncode(*a); });
}

}  // namespace sf::cli
