// The SIGINT and SIGTERM handlers (missions/stop_request.h); the flag is core/stop_request.h.
#include "missions/stop_request.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

namespace simauv {

namespace {

extern "C" void OnStopSignal(int sig) {
  if (StopSignal() != 0) {  // the second one: end now, as the default action does
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  SetStopSignal(sig);
  static const char kSay[] =
      "\nsimauv: stopping at the next check; nothing of this run is kept (signal again to quit at "
      "once)\n";
  const ssize_t n = write(STDERR_FILENO, kSay, sizeof kSay - 1);
  (void)n;
}

}  // namespace

void InstallStopHandlers() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace simauv
