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
    TrialsLog log;
    if (mapping.empty()) {
      log = ReadTrialsLog(f, v);
    } else {
      MappedLog m = ReadMappedLog(f, mapping, v);
      if (found) *found += m.summary;
      log = std::move(m.log);
    }
    const std::string name = fs::path(f).filename().string();
    for (const TrialsLogRun& r : log.runs)
      runs.push_back(
          LoggedRunFromColumns(log.runs.size() > 1 ? fmt::format("{} run {}", name, r.run) : name,
              r.columns, v, mode - 1, r.line));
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
