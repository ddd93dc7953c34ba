// Background threads below the interactive ones (sf/base/thread_priority.h): a thread lowers its
// own priority and nobody else's; TBB's worker threads are lowered as they join, the calling
// thread is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <tbb/parallel_for.h>

#include "sf/base/thread_priority.h"

namespace sf {
namespace {

#if defined(__linux__)
TEST(ThreadPriority, AThreadLowersItsOwnPriorityOnly) {
  const int mine = thisThreadNiceness();
  int before = 0, after = 0;
  bool ok = false;
  std::thread t([&] {
    before = thisThreadNiceness();
    ok = lowerThisThreadPriority(3);
    after = thisThreadNiceness();
  });
  t.join();
  EXPECT_TRUE(ok);
  EXPECT_EQ(before, mine);  // a new thread starts at its creator's niceness
  EXPECT_EQ(after, std::min(19, before + 3));
  EXPECT_EQ(thisThreadNiceness(), mine);
}

TEST(ThreadPriority, TbbWorkersJoiningAreLoweredAndTheCallerIsNot) {
  const int mine = thisThreadNiceness();
  BackgroundTbbThreads background(2);
  const auto caller = std::this_thread::get_id();
  std::mutex m;
  std::vector<int> workers;
  tbb::parallel_for(0, 256, [&](int) {
    std::this_thread::sleep_for(std::chrono::microseconds(500));
    if (std::this_thread::get_id() == caller) return;
    std::lock_guard g(m);
    workers.push_back(thisThreadNiceness());
  });
  EXPECT_EQ(thisThreadNiceness(), mine);
  if (workers.empty()) GTEST_SKIP() << "no TBB worker thread took part (one core?)";
  // Lowered once, on entry: at least two steps below the caller (more where an earlier test of
  // this process lowered them already).
  for (int n : workers) EXPECT_GE(n, std::min(19, mine + 2));
}
#endif

}  // namespace
}  // namespace sf
