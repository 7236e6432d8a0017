// Which command wrote a run folder, from the files in it.
#include "report/run_kind.h"

#include <optional>
#include <string>

#include "missions/input_error.h"
#include "missions/mission_result_io.h"

namespace simauv::report {

const char* RunKindName(RunKind kind) {
  switch (kind) {
    case RunKind::kSimulation:
      return "simulation";
    case RunKind::kSchedule:
      return "schedule";
    case RunKind::kIdentification:
      return "identification";
    case RunKind::kEndurance:
      return "endurance";
  }
  return "?";
}

RunKind DetectRunKind(const std::filesystem::path& run_dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(run_dir))
    throw InputError(run_dir.string(), 0, "", "not a folder", "the output folder of a simauv run");
  auto has = [&](const char* name) { return fs::is_regular_file(run_dir / name); };
  // The kind summary.json declares, where it does; an unreadable file is left to the section
  // that reads it, which names the problem.
  if (has("summary.json")) {
    std::optional<std::string> kind;
    try {
      kind = ReadSummaryKind(run_dir / "summary.json");
    } catch (const InputError&) {
    }
    // The file each declared kind is written with: a summary that declares a kind whose
    // data file is not beside it is a wrong or stray summary, named as such.
    struct KindFile {
      RunKind kind;
      const char* file;
    };
    for (const KindFile& k : {KindFile{RunKind::kSimulation, "timeseries.csv"},
             KindFile{RunKind::kSchedule, "schedule.csv"}, KindFile{RunKind::kEndurance, "cases.csv"}}) {
      if (!kind || *kind != RunKindName(k.kind)) continue;
      if (!has(k.file))
        throw InputError((run_dir / "summary.json").string(), 0, "kind", *kind,
            std::string("the kind of the run whose files are in the folder (a ") + RunKindName(k.kind) +
                " summary has " + k.file + " beside it)");
      return k.kind;
    }
    if (kind && *kind == RunKindName(RunKind::kIdentification)) return RunKind::kIdentification;
  }
  if (has("cases.csv") && has("summary.json")) return RunKind::kEndurance;
  if (has("schedule.csv") && has("summary.json")) return RunKind::kSchedule;
  if (has("timeseries.csv") && has("summary.json")) return RunKind::kSimulation;
  if (has("report.json")) return RunKind::kIdentification;
  throw InputError(run_dir.string(), 0, "", "no run outputs found",
      "cases.csv + summary.json (endurance), schedule.csv + summary.json (optimize), "
      "timeseries.csv + summary.json (simulate) or report.json (identify)");
}

}  // namespace simauv::report
