// Helpers shared by the subcommands: the options every subcommand has, one-line errors,
// progress on long work.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sf/base/result.h"
#include "sf/frame/frame_setup.h"
#include "sf/frame/renderer.h"
#include "sf/video/video_compose.h"

namespace sf::cli {

// Options every subcommand takes, with the same meaning everywhere.
struct CommonOptions {
  bool quiet = false;          // -q: nothing on success
  bool verbose = false;        // --verbose: the libraries' own warnings too
  bool allowExternal = false;  // --allow-external-files
  std::string memoryLimit;     // --memory-limit 8G
  std::string maxImagePixels;  // --max-image-pixels 300M
};
CommonOptions& commonOptions();
void addCommonOptions(CLI::App* cmd);
// Applies them to the library's limits; the error names the option.
Status applyCommonOptions();

// `--crf` and `--preset` on a subcommand that writes video (checked by video::checkEncoderSettings).
void addEncoderOptions(CLI::App* cmd, video::EncoderSettings& e);

// `--up AXIS` on a subcommand: x, y or z, "-z" for a model stored upside down.
CLI::Option* addUpOption(CLI::App* cmd, std::string& up, const std::string& help);

// --style, --set KEY=VALUE (in order), --size WxH and --camera (each may be empty) as the overrides
// of a frame; the error names the option.
Result<frame::Overrides> frameOverrides(const std::string& style, const std::vector<std::string>& set,
                                        const std::string& size, const std::string& camera = "");

// A renderer on the backend --backend names (auto, cpu, gl); with --verbose, which and why.
Result<std::unique_ptr<frame::Renderer>> openRenderer(const std::string& backend);

// Prints "stylefocus: note: <message>" on stderr (one line), unless -q.
void note(const std::string& message);

// Prints "stylefocus: error: <message>" on stderr (one line) and returns the exit code to use (1).
int fail(const Error& e);
int fail(const std::string& message);
// Prints "stylefocus: warning: <message>" on stderr (one line) unless -q.
void warn(const std::string& message);

// A progress bar on stderr (only when stderr is a terminal, or always with force=true);
// a final summary line in any case (unless quiet).
class Progress {
 public:
  Progress(std::string label, long total, bool force = false);
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  long done_ = 0;
  bool tty_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace sf::cli
