// Trials logs that are not simauv's own CSV: a MOOS-IvP alog or any CSV, read through a
// mapping file that says which variable is which channel, in which unit and sign, and
// resampled onto the fit's grid (missions/README.md, "Mapped logs").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/vehicle.h"
#include "missions/trials_reader.h"

namespace simauv {

/// What the mapped reader found, channel by channel, for the command to print.
struct MappedChannel {
  std::string column;    ///< the simauv log column it fills, e.g. `depth_m`
  std::string variable;  ///< the alog variable or CSV column it came from
  std::string unit;      ///< the unit the mapping declared
  std::size_t samples = 0;
  std::size_t rejected = 0;  ///< NaN or empty cells dropped (gaps)
  double median_interval_s = 0;
};

/// A log read through a mapping: the runs in simauv's log columns (file units, as
/// ReadTrialsLog returns them, ready for identify), plus what was found.
struct MappedLog {
  TrialsLog log;
  std::vector<MappedChannel> channels;
  std::vector<std::string> unmapped_variables;  ///< alog variables / CSV columns not used
  double grid_s = 0;
  std::string summary;  ///< one line per channel and run, for the terminal
};

/// Reads `log_file` (format `alog` or `csv`, as the mapping says) through `mapping_file`:
/// converts each mapped variable to its simauv column's unit and sign, shifts each source's
/// or column's clock by its offset, converts latitude/longitude to north/east about the
/// mapping's origin (or the first fix), and resamples every channel linearly onto one grid
/// of `grid_s`; a gap longer than `max_gap_s` in any mapped channel ends a run (the next
/// valid stretch is the next run).
/// @throws InputError naming the file, line and key or variable for: a bad mapping (unknown
///         key, unit or column, a unit of the wrong kind, both lat/lon and north/east), an
///         alog line without time, variable, source and value, a mapped variable whose value
///         is not a number, time going backwards, a mapped variable that never appears or
///         has fewer than two samples, no stretch where every channel has data, and what
///         ReadTrialsLog refuses (no rpm, no plane input, no output)
MappedLog ReadMappedLog(const std::filesystem::path& log_file, const std::filesystem::path& mapping_file,
    const Vehicle& vehicle);

}  // namespace simauv
