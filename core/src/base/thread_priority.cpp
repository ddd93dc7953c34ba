// Background threads below the interactive ones (sf/base/thread_priority.h).
#include "sf/base/thread_priority.h"

#include <cerrno>

#include <tbb/task_scheduler_observer.h>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace sf {

int thisThreadNiceness() {
#if defined(__linux__)
  errno = 0;
  const int n = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
  return errno == 0 ? n : 0;
#else
  return 0;
#endif
}

bool lowerThisThreadPriority(int steps) {
#if defined(__linux__)
  if (steps <= 0) return true;
  const int now = thisThreadNiceness();
  return setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), now + steps) == 0;
#else
  (void)steps;
  return false;
#endif
}

struct BackgroundTbbThreads::Observer : tbb::task_scheduler_observer {
  explicit Observer(int s) : steps(s) { observe(true); }
  ~Observer() override { observe(false); }
  void on_scheduler_entry(bool isWorker) override {
    thread_local bool lowered = false;
    if (!isWorker || lowered) return;
    lowered = true;
    lowerThisThreadPriority(steps);
  }
  int steps;
};

BackgroundTbbThreads::BackgroundTbbThreads(int steps) : observer_(std::make_unique<Observer>(steps)) {}
BackgroundTbbThreads::~BackgroundTbbThreads() = default;

}  // namespace sf
