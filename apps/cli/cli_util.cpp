#include "cli_util.h"

#include <cstdio>

#include <unistd.h>

#include "sf/backends/open_backend.h"
#include "sf/base/input_file.h"
#include "sf/base/library_quiet.h"
#include "sf/base/strings.h"
#include "sf/io/view_text.h"

namespace sf::cli {

Result<frame::Overrides> frameOverrides(const std::string& style, const std::vector<std::string>& set,
                                        const std::string& size, const std::string& camera) {
  frame::Overrides o;
  if (!style.empty()) o.style = style;
  for (const auto& kv : set) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) return Error{"--set \"" + kv + "\": expected key=value"};
    o.set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  if (!size.empty()) {
    SF_ASSIGN(auto wh, io::parseSize(size));
    o.width = wh.first;
    o.height = wh.second;
  }
  if (!camera.empty()) { SF_ASSIGN(o.camera, io::parseCamera(camera)); }
  return o;
}

Result<std::unique_ptr<frame::Renderer>> openRenderer(const std::string& backend) {
  SF_ASSIGN(auto choice, backends::parseChoice(backend));
  SF_ASSIGN(auto opened, backends::openBackend(choice));
  if (commonOptions().verbose) std::fprintf(stderr, "backend: %s\n", opened.why.c_str());
  return std::make_unique<frame::Renderer>(std::move(opened.backend));
}

CommonOptions& commonOptions() {
  static CommonOptions o;
  return o;
}

void addCommonOptions(CLI::App* cmd) {
  CommonOptions& o = commonOptions();
  cmd->add_flag("-q,--quiet", o.quiet, "Print nothing on success");
  cmd->add_flag("--verbose", o.verbose, "Also show the warnings of the libraries underneath (libpng, FFmpeg, Assimp)");
  cmd->add_flag("--allow-external-files", o.allowExternal,
                "Let a model or scene reach files outside its own folder (absolute paths, \"..\")");
  cmd->add_option("--memory-limit", o.memoryLimit,
                  "Refuse work estimated to need more memory than this, e.g. 8G, 512M (default: a quarter of RAM)");
  cmd->add_option("--max-image-pixels", o.maxImagePixels,
                  "Refuse to decode images larger than this many pixels, e.g. 300M (default 268M = 16384x16384)");
}

void addEncoderOptions(CLI::App* cmd, video::EncoderSettings& e) {
  cmd->add_option("--crf", e.crf,
                  "Video quality: H.264's constant rate factor, 0..51 (0 lossless, 18 near transparent, 28 small)")
      ->capture_default_str();
  std::string presets;
  for (const auto& p : video::x264Presets()) presets += (presets.empty() ? "" : ", ") + p;
  cmd->add_option("--preset", e.preset, "Video encoding speed against file size: " + presets)->capture_default_str();
}

Status applyCommonOptions() {
  const CommonOptions& o = commonOptions();
  InputLimits l = inputLimits();
  l.allowExternalFiles = o.allowExternal;
  if (!o.memoryLimit.empty()) {
    auto b = parseByteSize(o.memoryLimit);
    if (!b || *b == 0) return Error{"--memory-limit \"" + o.memoryLimit + "\": expected a size such as 8G or 512M"};
    l.memoryLimitBytes = *b;
  }
  if (!o.maxImagePixels.empty()) {
    auto b = parseByteSize(o.maxImagePixels);
    if (!b || *b == 0) return Error{"--max-image-pixels \"" + o.maxImagePixels + "\": expected a count such as 300M"};
    l.maxImagePixels = *b;
  }
  setInputLimits(l);
  setLibraryChatter(o.verbose);
  return okStatus();
}

CLI::Option* addUpOption(CLI::App* cmd, std::string& up, const std::string& help) {
  return cmd->add_option("--up", up, help)->check(CLI::IsMember({"x", "y", "z", "+x", "+y", "+z", "-x", "-y", "-z"}));
}

void note(const std::string& message) {
  if (!commonOptions().quiet) std::fprintf(stderr, "stylefocus: note: %s\n", message.c_str());
}

int fail(const Error& e) { return fail(e.message); }

namespace {
// One line, always: a library's message may carry newlines of its own.
// Nor may it carry a terminal's control bytes or invalid UTF-8 the user typed (shown as '?').
std::string oneLine(const std::string& message) {
  std::string line = message;
  const bool utf8 = isValidUtf8(line);
  for (char& c : line) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = ' ';
    else if (u >= 0x80 && !utf8) c = '?';
  }
  return line;
}
}  // namespace

int fail(const std::string& message) {
  std::fprintf(stderr, "stylefocus: error: %s\n", oneLine(message).c_str());
  return 1;
}

void warn(const std::string& message) {
  if (!commonOptions().quiet) std::fprintf(stderr, "stylefocus: warning: %s\n", oneLine(message).c_str());
}

Progress::Progress(std::string label, long total, bool force)
    : label_(std::move(label)), total_(total), tty_(force || ::isatty(2)) {
  start_ = last_ = std::chrono::steady_clock::now();
}

void Progress::update(long done) {
  done_ = done;
  if (!tty_ || total_ <= 0) return;
  auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  double f = static_cast<double>(done) / static_cast<double>(total_);
  int bar = static_cast<int>(f * 30);
  double secs = std::chrono::duration<double>(now - start_).count();
  double eta = f > 0 ? secs / f - secs : 0;
  std::fprintf(stderr, "\r%s [%.*s%*s] %ld/%ld  %.0fs left ", label_.c_str(), bar,
               "==============================", 30 - bar, "", done, total_, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (commonOptions().quiet) {
    if (tty_) std::fprintf(stderr, "\r\033[K");
    return;
  }
  double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\r\033[K");
  // The count actually done: containers often misreport their frame count.
  std::fprintf(stderr, "%s: %ld done in %.1f s\n", label_.c_str(), done_, secs);
}

}  // namespace sf::cli
