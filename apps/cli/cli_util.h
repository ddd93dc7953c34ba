// Helpers shared by the subcommands: one-line errors, progress on long work.
#pragma once

#include <chrono>
#include <string>

#include "sf/base/result.h"

namespace sf::cli {

// Prints "stylefocus: error: <message>" on stderr and returns the exit code to use (1).
int fail(const Error& e);
int fail(const std::string& message);

// A progress bar on stderr (only when stderr is a terminal, or always with force=true);
// a final summary line in any case.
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
