// simauv identify's inputs: the logged runs and steady rows of the files named on the
// command line, and the --make-synthetic log.
#pragma once

#include <string>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "identify/parameter_registry.h"
#include "identify/trials_data.h"

namespace simauv::cli {

/// Comma-separated names, spaces dropped.
std::vector<std::string> SplitList(const std::string& s);

/// A finite number, or InputError naming `option`.
double ParseNumber(const std::string& s, const std::string& option);

/// The runs of the logs (labelled by file name, and run if a file has several), plane
/// commands mixed with control mode `mode` (1-3).
std::vector<identify::LoggedRun> ReadLoggedRuns(
    const std::vector<std::string>& logs, const Vehicle& v, int mode);

/// The rows of a steady-run table (labelled by file name and line); none for an empty name.
std::vector<identify::SteadyRun> ReadSteadyRows(const std::string& file);

/// The parameters --fit names, with the --prior NAME=MEAN:SIGMA given to them.
/// @throws InputError naming --fit or --prior for an unknown name or a malformed prior
std::vector<identify::ParameterDef> FitDefinitions(const std::string& fit,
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
