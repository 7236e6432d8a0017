// identify's data from files (missions/log_inputs.h).
#include "missions/log_inputs.h"

#include <fmt/format.h>

#include <filesystem>

#include "missions/input_error.h"
#include "missions/mapped_log.h"
#include "missions/trials_reader.h"

namespace simauv {

namespace fs = std::filesystem;
using namespace simauv::identify;

std::vector<LoggedRun> ReadLoggedRuns(const std::vector<std::string>& logs, const std::string& mapping,
    const Vehicle& v, int mode, std::string* found) {
  std::vector<LoggedRun> runs;
  for (const std::string& f : logs) {
    if (mapping.empty() && fs::path(f).extension() == ".alog")
      throw InputError(
          "--log", 0, "", f, "a simauv log CSV; an alog is read with --log-map MAPPING.yaml");
    const std::string name = fs::path(f).filename().string();
    const std::size_t first = runs.size();
    // Each run's columns are moved into its LoggedRun as soon as it is read: one copy of
    // the data (missions/README.md, "Reading logs").
    auto add = [&](TrialsLogRun&& r) {
      runs.push_back(LoggedRunFromColumns(
          fmt::format("{} run {}", name, r.run), std::move(r.columns), v, mode - 1, std::move(r.line)));
    };
    if (mapping.empty()) {
      StreamTrialsLog(f, v, add);
    } else {
      MappedLog m = ReadMappedLog(f, mapping, v);
      if (found) *found += m.summary;
      for (TrialsLogRun& r : m.log.runs) add(std::move(r));
    }
    if (runs.size() == first + 1) runs.back().label = name;  // one run: the file's name
  }
  return runs;
}

std::vector<SteadyRun> ReadSteadyRows(const std::string& file) {
  std::vector<SteadyRun> rows;
  if (file.empty()) return rows;
  const SteadyRunTable table = ReadSteadyRuns(file);
  for (std::size_t i = 0; i < table.rows.size(); ++i)
    rows.push_back(
        SteadyRunFromValues(fmt::format("{} line {}", fs::path(file).filename().string(), table.line[i]),
            table.rows[i], table.line[i]));
  return rows;
}

}  // namespace simauv
