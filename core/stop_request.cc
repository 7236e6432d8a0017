// The stop flag (core/stop_request.h).
#include "core/stop_request.h"

#include <atomic>
#include <csignal>

namespace simauv {

namespace {

std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag is set from a signal handler");

std::string SignalName(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(sig);
}

}  // namespace

Interrupted::Interrupted(int signal_number)
    : std::runtime_error("interrupted by " + SignalName(signal_number) +
                         ": the run was stopped and its temporary folder removed; --out holds the "
                         "previous run, if there was one, untouched"),
      signal_number_(signal_number) {}

int StopSignal() { return g_stop_signal.load(std::memory_order_relaxed); }

void SetStopSignal(int signal_number) { g_stop_signal.store(signal_number, std::memory_order_relaxed); }

void ThrowIfStopRequested() {
  if (const int sig = StopSignal(); sig != 0) throw Interrupted(sig);
}

}  // namespace simauv
