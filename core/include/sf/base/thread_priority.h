// Background threads below the interactive ones: an application whose UI shares a few cores with
// its renders (the studio on a 2-core machine) runs the renders `nice` steps lower, so the UI
// thread gets a core the moment it wants one. Linux's niceness is per thread and inherited by the
// threads a thread creates; lowering it needs no privilege (raising it back does).
#pragma once

#include <memory>

namespace sf {

// The calling thread's niceness raised by `steps` (a lower priority). False where the platform
// has no per-thread priority or refused it.
bool lowerThisThreadPriority(int steps);
// The calling thread's niceness (0 where unknown).
int thisThreadNiceness();

// While it lives, every TBB worker thread that enters the scheduler runs `steps` lower (once per
// thread; they stay so). The threads that call into TBB themselves are left as they are.
class BackgroundTbbThreads {
 public:
  explicit BackgroundTbbThreads(int steps);
  ~BackgroundTbbThreads();
  BackgroundTbbThreads(const BackgroundTbbThreads&) = delete;
  BackgroundTbbThreads& operator=(const BackgroundTbbThreads&) = delete;

 private:
  struct Observer;
  std::unique_ptr<Observer> observer_;
};

}  // namespace sf
