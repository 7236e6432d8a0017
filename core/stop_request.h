// The process's stop flag: set when SIGINT or SIGTERM arrives (missions/stop_request.h
// installs the handlers), read by every long loop of every library (the mission loop, the
// optimisers' iterations, the study and Monte Carlo workers, the identifier's search), which
// then stop and throw Interrupted on the calling thread.  The CLI maps Interrupted to exit
// 128 + signal, and the run's staging folder is removed (missions/output_files.h).
#pragma once

#include <stdexcept>
#include <string>

namespace simauv {

/// A run stopped by a signal.  The CLI maps it to exit code 128 + signal (130 for SIGINT,
/// 143 for SIGTERM), as shells do.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(int signal_number);
  int signal_number() const { return signal_number_; }

 private:
  int signal_number_;
};

/// The stop signal received, or 0.  Lock-free: safe from any thread and from a signal handler.
int StopSignal();

/// Sets the stop flag (a signal handler's only action; 0 clears it, for tests).
void SetStopSignal(int signal_number);

/// Throws Interrupted if a stop signal was received.  A worker thread that meets it (or calls
/// code that throws it) stops and leaves the throw to the thread that joins it.
void ThrowIfStopRequested();

}  // namespace simauv
