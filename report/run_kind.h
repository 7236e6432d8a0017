// Which command wrote a run folder, from the files in it.
#pragma once

#include <filesystem>
#include <string>

namespace simauv::report {

/// The command a run folder came from.
enum class RunKind { kSimulation, kSchedule, kIdentification, kEndurance };

/// `simulation`, `schedule`, `identification`, `endurance`.
const char* RunKindName(RunKind kind);

/// Detects the kind from the `kind` summary.json declares when it names one of the kinds,
/// else by the files present: cases.csv + summary.json (endurance),
/// schedule.csv + summary.json (optimize), timeseries.csv + summary.json (simulate),
/// report.json (identify), in that order.
/// @throws InputError naming the folder and the files looked for when none matches
RunKind DetectRunKind(const std::filesystem::path& run_dir);

}  // namespace simauv::report
