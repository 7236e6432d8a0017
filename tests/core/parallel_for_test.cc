// The worker pool: every item once, an exception rethrown on the calling thread, and a stop
// signal arriving mid-run stops every worker and throws Interrupted after the join.
#include "core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/stop_request.h"

namespace simauv {
namespace {

TEST(ParallelFor, EveryItemOnce) {
  for (int threads : {1, 3}) {
    std::vector<std::atomic<int>> seen(100);
    ParallelFor(100, threads, [&](int i) { ++seen[i]; });
    for (const auto& s : seen) EXPECT_EQ(s.load(), 1);
  }
}

TEST(ParallelFor, AnExceptionIsRethrownAfterTheJoin) {
  // Each other item takes 200 us, so the 10 000 items need about 0.7 s on 3 threads: they
  // are not all done by the time the failure is seen even when the throwing thread is
  // descheduled for a while on a loaded machine (with instant items, the other two threads
  // finished all 1000 during one such pause in a parallel ctest run).
  for (int threads : {1, 3}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(ParallelFor(10000, threads,
                     [&](int i) {
                       ++ran;
                       if (i == 5) throw std::invalid_argument("item 5");
                       std::this_thread::sleep_for(std::chrono::microseconds(200));
                     }),
        std::invalid_argument);
    EXPECT_LT(ran.load(), 10000);  // no new item after the failure
  }
}

// Items that each take "long" (they spin, checking the flag as the mission loop does); the
// signal comes from another thread after 50 ms: Interrupted on this thread, promptly.
TEST(ParallelFor, AStopSignalStopsEveryWorker) {
  for (int threads : {1, 2}) {
    SetStopSignal(0);
    std::atomic<int> started{0};
    std::thread signaller([] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      SetStopSignal(SIGTERM);
    });
    const auto t0 = std::chrono::steady_clock::now();
    try {
      ParallelFor(1000, threads, [&](int) {
        ++started;
        const auto start = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() - start < std::chrono::seconds(10))
          ThrowIfStopRequested();
      });
      ADD_FAILURE() << "no Interrupted";
    } catch (const Interrupted& e) {
      EXPECT_EQ(e.signal_number(), SIGTERM);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    signaller.join();
    SetStopSignal(0);
    EXPECT_LT(s, 5.0);                   // not the 10 s an item would take
    EXPECT_LE(started.load(), threads);  // no item started after the signal
  }
}

}  // namespace
}  // namespace simauv
