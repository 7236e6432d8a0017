// Reads an endurance study file (endurance/README.md §6) into an endurance::Study.
#pragma once

#include <filesystem>
#include <string>

#include "endurance/study.h"

namespace simauv {

/// A study file as read: the study with its cases expanded, and the vehicle it names.
struct StudyFile {
  endurance::Study study;
  std::string vehicle;                   ///< as written in the file
  std::filesystem::path vehicle_folder;  ///< resolved: relative to the file, or built-in
  std::filesystem::path file;            ///< as opened
};

/// Reads `path` (YAML, plain numbers, units in the keys: `_km` -> m, `_kWh` stays kWh in the
/// case, `_mps`, `_W`, `_kg`, `_m`, `_s`), checking every key (unknown ones named with the
/// nearest known key), type and range, and the rules that involve several keys (a range's
/// `to` not below its `from`, the speed limits in order, at most 100 000 cases, the vehicle
/// found).  Expands the sweep's Cartesian product (first axis outermost), then appends the
/// explicit cases; a study without either is its base case.  Does not read the vehicle.
/// @throws InputError naming file, line, key, value and expectation for any bad input,
///         including a missing file or a YAML syntax error
StudyFile ReadStudy(const std::filesystem::path& path);

}  // namespace simauv
