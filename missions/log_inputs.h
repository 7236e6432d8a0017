// identify's data as the files give it: the runs of time-series logs (simauv CSV, or any
// CSV or alog through a mapping file) and the rows of a steady-run table, for the command
// and the Python module alike.
#pragma once

#include <string>
#include <vector>

#include "core/vehicle.h"
#include "identify/trials_data.h"

namespace simauv {

/// The runs of the logs (labelled by file name, and run if a file has several), plane
/// commands mixed with control mode `mode` (1-3).  With a mapping file every log is read
/// through it (missions/mapped_log.h) and `found` (if not null) gets what the reader found
/// per channel; an .alog without one is refused.
/// @throws InputError for a bad log or mapping
std::vector<identify::LoggedRun> ReadLoggedRuns(const std::vector<std::string>& logs,
    const std::string& mapping, const Vehicle& v, int mode, std::string* found = nullptr);

/// The rows of a steady-run table (labelled by file name and line); none for an empty name.
/// @throws InputError for a bad table
std::vector<identify::SteadyRun> ReadSteadyRows(const std::string& file);

}  // namespace simauv
