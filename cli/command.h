// What every subcommand shares: registration, exit codes, vehicle lookup, output files.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "missions/output_files.h"

namespace simauv::cli {

/// Exit codes of the simauv command, by the kind of error (RunAction maps exceptions):
///   0 kDone              the job is done (also --help and --version)
///   2 kBadInput          bad input: a flag CLI11 rejects, simauv::InputError (a file or flag
///                        value), std::invalid_argument (options that contradict each other)
///   3 kNumericalFailure  a solver or integrator failed: NumericalFailure, or a command whose
///                        result's status says so
///   4 kIoError           an output cannot be written or a file system call failed:
///                        simauv::IoError (missions/io_error.h), std::filesystem::filesystem_error
///   5 kInternalError     anything else: a bug, reported as such ("please report")
///   6 kDoneNotConverged  the job is done and its files written, but a solver stopped at its
///                        iteration limit or left a parameter at its start value (identify:
///                        report.json "converged": false, the warnings say which)
///   130, 143             stopped by SIGINT or SIGTERM (128 + signal): nothing of the run is
///                        kept, --out holds the previous run untouched (missions/stop_request.h)
enum ExitCode {
  kDone = 0,
  kBadInput = 2,
  kNumericalFailure = 3,
  kIoError = 4,
  kInternalError = 5,
  kDoneNotConverged = 6
};

/// A numerical failure (solver or integrator) with its diagnostics; maps to exit code 3.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A subcommand's action, run after parsing; returns the exit code.
using Action = std::function<int()>;

void RegisterTrim(CLI::App& app, Action* action);
void RegisterSimulate(CLI::App& app, Action* action);
void RegisterDerive(CLI::App& app, Action* action);
void RegisterIdentify(CLI::App& app, Action* action);
void RegisterOptimize(CLI::App& app, Action* action);
void RegisterEndurance(CLI::App& app, Action* action);
void RegisterReport(CLI::App& app, Action* action);
void RegisterTrials(CLI::App& app, Action* action);
void RegisterLinearise(CLI::App& app, Action* action);
void RegisterDesign(CLI::App& app, Action* action);

/// Runs a parsed subcommand's action, printing any error to stderr as `simauv: KIND: what`
/// and returning its exit code (above).
int RunAction(const Action& action);

/// After a ParseError: "did you mean" lines for each unknown flag of the subcommand given
/// (nearest of its option names) and for an unknown subcommand (nearest subcommand name);
/// empty if nothing is near.
std::string Suggestions(const CLI::App& app);

/// The --help footer: the built-in vehicles `--vehicle NAME` accepts and where they are.
std::string BuiltinVehiclesFooter();

/// A vehicle argument: an existing folder, or the name of a built-in vehicle in
/// DataDirectory() / "vehicles" (missions/vehicle_locator.h).  Throws InputError.
std::filesystem::path ResolveVehicle(const std::string& arg);

/// Parses "2.0", "1.5,2.0,2.5" or "1.0:2.5:0.25" (first:last:step) into values.
std::vector<double> ParseValueList(const std::string& text, const std::string& option);

using simauv::RunFolder;
using simauv::WriteFileAtomically;

}  // namespace simauv::cli
