#include "sf/base/library_quiet.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include <fcntl.h>
#include <unistd.h>

namespace sf {

namespace {
std::atomic<bool> gChatter{false};
// Nested and concurrent scopes share one redirection.
std::mutex gMutex;
int gDepth = 0;
int gSaved = -1;
}  // namespace

void setLibraryChatter(bool show) { gChatter = show; }
bool libraryChatter() { return gChatter; }

LibraryQuiet::LibraryQuiet() {
  if (gChatter) return;
  std::lock_guard lock(gMutex);
  active_ = true;
  if (gDepth++ > 0) return;
  std::fflush(stderr);
  int devnull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (devnull < 0) return;
  gSaved = ::fcntl(2, F_DUPFD_CLOEXEC, 3);
  if (gSaved >= 0) ::dup2(devnull, 2);
  ::close(devnull);
}

LibraryQuiet::~LibraryQuiet() {
  if (!active_) return;
  std::lock_guard lock(gMutex);
  if (--gDepth > 0) return;
  std::fflush(stderr);
  if (gSaved >= 0) {
    ::dup2(gSaved, 2);
    ::close(gSaved);
    gSaved = -1;
  }
}

}  // namespace sf
