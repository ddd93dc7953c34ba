#include "cli_util.h"

#include <cstdio>

#include <unistd.h>

namespace sf::cli {

int fail(const Error& e) { return fail(e.message); }

int fail(const std::string& message) {
  std::fprintf(stderr, "stylefocus: error: %s\n", message.c_str());
  return 1;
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
  double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\r\033[K");
  // The count actually done: containers often misreport their frame count.
  std::fprintf(stderr, "%s: %ld done in %.1f s\n", label_.c_str(), done_, secs);
}

}  // namespace sf::cli
