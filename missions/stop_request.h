// Stopping a run cleanly on SIGINT or SIGTERM: the signal only sets the stop flag
// (core/stop_request.h); every long loop checks it and the run throws Interrupted, so the
// run's temporary folder is removed and nothing half-made is left.
#pragma once

#include "core/stop_request.h"

namespace simauv {

/// Installs the SIGINT and SIGTERM handlers: the first signal sets the stop flag (and says on
/// stderr that the run stops at its next check); a second one ends the process at once, as
/// the default action would (its temporary folder is then swept by the next run into the same
/// --out, missions/output_files.h).
void InstallStopHandlers();

/// For tests: as if `signal_number` had been received (0 clears the flag).
inline void SetStopSignalForTesting(int signal_number) { SetStopSignal(signal_number); }

}  // namespace simauv
