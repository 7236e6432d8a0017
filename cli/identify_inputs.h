// simauv identify's inputs: the logged runs and steady rows of the files named on the
// command line, and the --make-synthetic log.
#pragma once

#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"
#include "missions/log_inputs.h"

namespace simauv::cli {

/// Comma-separated names, spaces dropped.
std::vector<std::string> SplitList(const std::string& s);

/// A finite number, or InputError naming `option`.
double ParseNumber(const std::string& s, const std::string& option);

/// The --fit names resolved in the registry, with the --prior NAME=MEAN:SIGMA of each.
/// @throws InputError naming the flag for an unknown name or a malformed prior
std::vector<identify::ParameterDef> FitDefs(const std::string& fit,
    const std::vector<std::string>& priors, const Vehicle& v, const ControllerGains& g);

/// What --make-synthetic writes.
struct SyntheticLogRequest {
  std::string vehicle, make_synthetic, truth;
  unsigned long seed = 1;
  double duration_s = 300, interval_s = 0.5;
};

/// Writes the synthetic log; returns the line to print.
/// @throws NumericalFailure if the simulation fails
std::string WriteSyntheticLog(const SyntheticLogRequest& request);

}  // namespace simauv::cli
