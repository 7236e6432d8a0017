// What every subcommand shares: registration, exit codes, vehicle lookup, output files.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "missions/output_files.h"

namespace simauv::cli {

/// Exit codes of the simauv command.
enum ExitCode { kDone = 0, kBadInput = 2, kNumericalFailure = 3 };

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

/// A vehicle argument: an existing folder, or the name of a built-in vehicle in
/// $SIMAUV_DATA_DIR/vehicles (default: the source tree's data/).  Throws InputError.
std::filesystem::path ResolveVehicle(const std::string& arg);

/// Parses "2.0", "1.5,2.0,2.5" or "1.0:2.5:0.25" (first:last:step) into values.
std::vector<double> ParseValueList(const std::string& text, const std::string& option);

using simauv::WriteFileAtomically;
/// JSON number that is never NaN or infinite in the output (null instead, which readers see).
inline nlohmann::json Num(double x, int decimals = -1) { return JsonNumber(x, decimals); }

}  // namespace simauv::cli
