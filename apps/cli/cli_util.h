// Helpers shared by the subcommands: the options every subcommand has, one-line errors,
// progress on long work.
#pragma once

#include <chrono>
#include <string>

#include <CLI/CLI.hpp>

#include "sf/base/result.h"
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
