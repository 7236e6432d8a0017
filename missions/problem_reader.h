// Reads a speed-schedule problem file (optimize/README.md §8) into an optimize::SpeedProblem.
#pragma once

#include <filesystem>
#include <string>

#include <optional>

#include "endurance/chance.h"
#include "optimize/speed_problem.h"

namespace simauv {

/// A problem file as read: the problem, and the vehicle as the file names it.
struct SpeedProblemFile {
  optimize::SpeedProblem problem;
  std::string vehicle;         ///< a built-in vehicle name or a folder, as written
  std::filesystem::path file;  ///< the file read
  /// `chance:` (endurance/README.md §10): plan for P(reserve kept) >= probability.
  std::optional<endurance::ChanceConstraint> chance;
};

/// Reads `file` (YAML, plain numbers, units in the keys: `_km`, `_h`, `_kWh`, `_mps`, `_W`,
/// `_kg`, `_m`, `_C`), checking every key, its type and range, and the rules that involve
/// several keys (one way to give a leg's length and one to give its current; model
/// parameters only for their model; windows in order; the start within the route).
/// Converts to SI at the boundary (km -> m, h -> s, kWh -> J).  Does not read the vehicle.
/// @throws InputError naming file, line, key, value and expectation for any bad input
SpeedProblemFile ReadSpeedProblem(const std::filesystem::path& file);

}  // namespace simauv
