// simauv identify's inputs (cli/identify_inputs.h).
#include "cli/identify_inputs.h"

#include <fmt/core.h>

#include <cmath>

#include "cli/command.h"
#include "identify/synthetic_logs.h"
#include "missions/control_reader.h"
#include "missions/input_error.h"
#include "missions/trials_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace fs = std::filesystem;
using namespace simauv::identify;

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (c != ' ') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

double ParseNumber(const std::string& s, const std::string& option) {
  // One number: the shared list parser (cli/command.h), refusing lists and ranges.
  const std::vector<double> v =
      s.find_first_of(",:") == std::string::npos ? ParseValueList(s, option) : std::vector<double>{};
  if (v.size() != 1) throw InputError(option, 0, "", "'" + s + "'", "a number");
  return v[0];
}

std::vector<LoggedRun> ReadLoggedRuns(const std::vector<std::string>& logs, const Vehicle& v, int mode) {
  std::vector<LoggedRun> runs;
  for (const std::string& f : logs) {
    const TrialsLog log = ReadTrialsLog(f, v);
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

std::string WriteSyntheticLog(const SyntheticLogRequest& a) {
  const fs::path folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains g = ReadControllerGains(folder, v);
  SyntheticLogOptions o;
  const double T = a.duration_s;
  o.runs = {{1.5, 0, 50, T}, {2.0, 90, 60, T}, {1.8, 180, 50, T}, {2.2, 270, 40, T}};
  o.noise = RealisticNoise();
  o.output_interval_s = a.interval_s;
  o.seed = a.seed;
  for (const std::string& item : SplitList(a.truth)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError("--truth", 0, "", "'" + item + "'", "NAME=VALUE in file units");
    o.truth.push_back({item.substr(0, eq), ParseNumber(item.substr(eq + 1), "--truth")});
  }
  const SyntheticLog log = MakeSyntheticLog(v, g, o);
  if (!log.ok) throw NumericalFailure("synthetic log: " + log.message);
  std::string comment = fmt::format(
      "Synthetic trials log made by `simauv identify --make-synthetic` (identify/synthetic_logs.h): "
      "RunMission of {} ({}),\n"
      "4 runs of {:.0f} s (1.5, 2.0, 1.8, 2.2 m/s at headings 0, 90, 180, 270 deg), depth and heading "
      "steps, speed step,\n"
      "sampled every {} s with seeded sensor noise (seed {}: position 0.5 m, depth 0.02 m, roll/pitch "
      "0.05 deg,\n"
      "heading 0.1 deg, DVL 0.01 m/s, rates 0.02 deg/s, planes 0.05 deg, rpm 0.2).\nTruth not in the "
      "declared vehicle: {}",
      v.name, folder.string(), T, a.interval_s, a.seed, a.truth.empty() ? "none (clean log)" : a.truth);
  WriteFileAtomically(a.make_synthetic, LogCsv(log.runs, v, comment));
  return fmt::format(
      "wrote {} ({} runs, {} samples each)\n", a.make_synthetic, log.runs.size(), log.runs[0].size());
}

std::vector<ParameterDef> FitDefinitions(const std::string& fit, const std::vector<std::string>& priors,
    const Vehicle& v, const ControllerGains& g) {
  std::vector<ParameterDef> defs;
  for (const std::string& n : SplitList(fit)) {
    try {
      defs.push_back(ResolveParameter(n, v, g));
    } catch (const std::invalid_argument& e) {
      throw InputError("--fit", 0, "", e.what(), "registry names (identify/README.md)");
    }
  }
  for (const std::string& p : priors) {
    const auto eq = p.find('='), colon = p.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      throw InputError("--prior", 0, "", "'" + p + "'", "NAME=MEAN:SIGMA in file units");
    const std::string name = p.substr(0, eq);
    Prior pr{ParseNumber(p.substr(eq + 1, colon - eq - 1), "--prior"),
        ParseNumber(p.substr(colon + 1), "--prior")};
    if (!(pr.sigma > 0)) throw InputError("--prior", 0, "", "'" + p + "'", "a positive sigma");
    bool found = false;
    for (auto& d : defs)
      if (d.name == name) d.prior = pr, found = true;
    if (!found) throw InputError("--prior", 0, "", "'" + name + "'", "a name also given to --fit");
  }
  return defs;
}

}  // namespace simauv::cli
