// The effective configuration of a simulate run, as stored under summary.json's `config`:
// everything needed to repeat the run exactly.
#pragma once

#include <nlohmann/json.hpp>

#include "missions/simulation_run.h"

namespace simauv {

/// The mission file and vehicle folder (absolute), every controller gain as used, the
/// mission as read (local and, for geographic missions, latitude/longitude positions) and
/// the integrator options.  Degrees at this boundary.
nlohmann::json MissionConfigurationJson(const MissionRun& run);

/// The open-loop options as given (PilotInputs).
nlohmann::json PilotConfigurationJson(const PilotInputs& inputs);

}  // namespace simauv
