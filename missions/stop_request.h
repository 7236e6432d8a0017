// Stopping a run cleanly on SIGINT or SIGTERM: the signal only sets a flag; the work checks
// it where it can stop (the mission loop's progress call, RunFolder::Commit) and throws
// Interrupted, so the run's temporary folder is removed and nothing half-made is left.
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

/// Installs the SIGINT and SIGTERM handlers: the first signal sets the stop flag (and says on
/// stderr that the run stops at its next check); a second one ends the process at once, as
/// the default action would (its temporary folder is then swept by the next run into the same
/// --out, missions/output_files.h).
void InstallStopHandlers();

/// The signal received since InstallStopHandlers, or 0.
int StopSignal();

/// Throws Interrupted if a stop signal was received.
void ThrowIfStopRequested();

/// For tests: as if `signal_number` had been received (0 clears the flag).
void SetStopSignalForTesting(int signal_number);

}  // namespace simauv
