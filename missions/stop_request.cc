// The stop flag set by SIGINT and SIGTERM (missions/stop_request.h).
#include "missions/stop_request.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace simauv {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void OnStopSignal(int sig) {
  if (g_stop_signal != 0) {  // the second one: end now, as the default action does
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_stop_signal = sig;
  static const char kSay[] =
      "\nsimauv: stopping at the next check; nothing of this run is kept (signal again to quit at "
      "once)\n";
  const ssize_t n = write(STDERR_FILENO, kSay, sizeof kSay - 1);
  (void)n;
}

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

void InstallStopHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int StopSignal() { return static_cast<int>(g_stop_signal); }

void ThrowIfStopRequested() {
  if (const int sig = StopSignal(); sig != 0) throw Interrupted(sig);
}

void SetStopSignalForTesting(int signal_number) { g_stop_signal = signal_number; }

}  // namespace simauv
