// The trials suite: read, flown on a vehicle folder, scored against the paper's tables.
#include "missions/trials_suite.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/controller.h"
#include "core/mission.h"
#include "core/units.h"
#include "missions/control_reader.h"
#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/mission_reader.h"
#include "missions/output_files.h"
#include "missions/quantity_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using identify::kNumManoeuvreMetrics;

// Table 2's quantity keys, in identify::ManoeuvreMetric order, with their unit.
const char* const kTable2Keys[kNumManoeuvreMetrics] = {"max_dive_rate", "max_climb_rate",
    "dive_trajectory", "climb_trajectory", "max_transient_dive_pitch", "max_transient_climb_pitch"};
bool IsRate(int m) { return m <= identify::kClimbRate; }

fs::path Resolve(const fs::path& base, const std::string& p) {
  const fs::path q(p);
  return q.is_absolute() ? q : base / q;
}

fs::path ExistingFile(MapReader& r, const std::string& key, const fs::path& base) {
  const std::string text = r.String(key);
  const fs::path p = Resolve(base, text);
  if (!fs::is_regular_file(p)) r.Fail(key, "an existing file (relative to the suite file's folder)");
  return p;
}

// Table 2 (data/reference/theseus_table2.csv): quantity,unit,trials_<c>,simauv_paper_<c>,...
struct Table2 {
  std::map<std::string, std::map<std::string, double>> cell;  // quantity -> column -> value
};

Table2 ReadTable2(const fs::path& file) {
  std::ifstream in = OpenInputFile(file, "a readable Table 2 CSV file");
  Table2 t;
  std::string line;
  std::vector<std::string> header;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      if (header.size() < 3 || header[0] != "quantity")
        throw InputError(file.string(), n, "header", line, "quantity,unit,<columns>");
      continue;
    }
    if (cells.size() != header.size())
      throw InputError(file.string(), n, "", line, fmt::format("{} cells as the header", header.size()));
    for (std::size_t k = 2; k < cells.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(cells[k].c_str(), &end);
      if (end == cells[k].c_str() || !std::isfinite(v))
        throw InputError(file.string(), n, header[k], cells[k], "a finite number");
      t.cell[cells[0]][header[k]] = v;
    }
  }
  return t;
}

std::optional<double> Cell(const Table2& t, const std::string& q, const std::string& col) {
  auto it = t.cell.find(q);
  if (it == t.cell.end()) return std::nullopt;
  auto jt = it->second.find(col);
  if (jt == it->second.end()) return std::nullopt;
  return jt->second;
}

// A mission file flown with the vehicle folder given (its control.yaml and the mission's
// overrides), summarised with the analyses it asks for.  `flown_sog_mps` > 0 replaces the
// mission's start speed and every speed-over-ground set point of its schedule (the Table 1
// cases fly at the speed the trials achieved, not at their set point).
TrialsFlight Fly(const fs::path& mission, const fs::path& vehicle_folder, double flown_sog_mps = 0) {
  MissionFile mf = ReadMission(mission);
  if (flown_sog_mps > 0) {
    mf.spec.start_stw_mps = flown_sog_mps;
    for (TimedSetPoints& entry : mf.spec.schedule)
      if (entry.set_points.speed_control) entry.set_points.sog_mps = flown_sog_mps;
  }
  const Vehicle v = ReadVehicle(vehicle_folder);
  ControllerGains gains = ReadControllerGains(vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  const MissionResult r = RunMission(v, gains, mf.spec, mf.integrator);  // the file's tolerances
  TrialsFlight f;
  f.mission = mission.filename().string();
  f.summary = SummarizeMission(v, mf.spec, r, ManoeuvreRequests{mf.dive_climb, mf.steady});
  return f;
}

std::string Condition(double speed) { return fmt::format("{:.1f} m/s", speed); }

double MetricDisplay(const DiveClimbMetrics& m, int k) {
  const double si[kNumManoeuvreMetrics] = {m.dive_rate_mps, m.climb_rate_mps, m.dive_trajectory_rad,
      m.climb_trajectory_rad, m.max_dive_pitch_rad, m.max_climb_pitch_rad};
  return IsRate(k) ? si[k] : si[k] * kDegPerRad;
}

// Rows of one vehicle's flights, in suite order; `slot` selects simauv or compare.
void FillRows(const TrialsSuite& suite, const std::vector<TrialsFlight>& flights, bool compare,
    std::vector<ScoreRow>* rows, bool* ok, std::string* message) {
  std::size_t i = 0, f = 0;
  auto put = [&](std::optional<double> v) {
    ScoreRow& row = (*rows)[i++];
    (compare ? row.compare : row.simauv) = v;
  };
  for (std::size_t c = 0; c < suite.level.size(); ++c, ++f) {
    const RunSummary& s = flights[f].summary;
    if (!s.ok || !s.steady) {
      *ok = false;
      *message += flights[f].mission + ": " + s.stop_reason + " " + s.message + "; ";
    }
    const bool have = s.steady && s.steady->samples > 0;
    put(have ? std::optional<double>(s.steady->stw_mps) : std::nullopt);
    put(have ? std::optional<double>(s.steady->rpm) : std::nullopt);
    put(have ? std::optional<double>(s.steady->pitch_rad * kDegPerRad) : std::nullopt);
  }
  auto dive_rows = [&](const RunSummary& s, const std::string& mission) {
    const bool have = s.dive_climb && s.dive_climb->metrics.valid;
    if (!s.ok || !have) {
      *ok = false;
      *message += mission + ": " +
                  (have ? s.stop_reason + " " + s.message
                        : (s.dive_climb ? s.dive_climb->metrics.message : "no analysis")) +
                  "; ";
    }
    for (int k = 0; k < kNumManoeuvreMetrics; ++k)
      put(have ? std::optional<double>(MetricDisplay(s.dive_climb->metrics, k)) : std::nullopt);
  };
  for (std::size_t c = 0; c < suite.dive_climb.size(); ++c, ++f)
    dive_rows(flights[f].summary, flights[f].mission);
  if (suite.figure3) {
    const RunSummary& s = flights[f].summary;
    dive_rows(s, flights[f].mission);
    put(s.extremes.max_abs_roll_rad * kDegPerRad);
    put(s.waypoints_reached);
  }
}

std::string Num(const std::optional<double>& v, int decimals) {
  return v ? fmt::format("{:.{}f}", *v, decimals) : "-";
}

int Decimals(const ScoreRow& r) {
  if (r.unit == "rpm") return 1;
  if (r.unit == "m/s") return 3;
  if (r.unit == "count") return 0;
  return 2;
}

nlohmann::json Opt(const std::optional<double>& v) { return v ? JsonNumber(*v, 6) : nlohmann::json(); }

}  // namespace

TrialsSuite ReadTrialsSuite(const fs::path& file) {
  MapReader r = OpenYamlMap(file);
  TrialsSuite s;
  s.file = file;
  const fs::path base = file.parent_path();
  s.name = r.String("name");
  {
    MapReader l = r.Sub("level_flight");
    s.table1 = ExistingFile(l, "table", base);
    s.level_calibration = l.PlainBool("calibration");
    for (MapReader& c : l.List("cases", 1, 20)) {
      TrialsCase tc;
      tc.mission = ExistingFile(c, "mission", base);
      c.RefuseRenamed("speed_setpoint_mps", "sog_setpoint_mps", "the speed-over-ground set point");
      tc.sog_setpoint_mps = c.PlainNumber("sog_setpoint_mps", Interval::Closed(0.1, 10.0));
      c.Finish();
      s.level.push_back(tc);
    }
    l.Finish();
  }
  {
    MapReader d = r.Sub("dive_climb");
    s.table2 = ExistingFile(d, "table", base);
    s.dive_climb_calibration = d.PlainBool("calibration");
    for (MapReader& c : d.List("cases", 1, 20)) {
      TrialsCase tc;
      tc.mission = ExistingFile(c, "mission", base);
      c.RefuseRenamed("speed_mps", "sog_setpoint_mps", "the speed-over-ground set point");
      tc.sog_setpoint_mps = c.PlainNumber("sog_setpoint_mps", Interval::Closed(0.1, 10.0));
      tc.column = c.String("column");
      c.Finish();
      s.dive_climb.push_back(tc);
    }
    d.Finish();
  }
  if (std::optional<MapReader> f = r.OptionalSub("figure3")) {
    s.figure3 = ExistingFile(*f, "mission", base);
    f->Finish();
  }
  if (std::optional<MapReader> m = r.OptionalSub("manoeuvre_fit")) {
    MapReader sg = m->Sub("sigmas");
    s.fit.sigmas.rate_mps = sg.PlainNumber("rate_mps", Interval::Closed(1e-6, 1.0));
    s.fit.sigmas.trajectory_rad =
        sg.PlainNumber("trajectory_deg", Interval::Closed(1e-4, 30.0)) / kDegPerRad;
    s.fit.sigmas.pitch_rad = sg.PlainNumber("pitch_deg", Interval::Closed(1e-4, 30.0)) / kDegPerRad;
    sg.Finish();
    s.fit.max_iterations = static_cast<int>(m->PlainNumber("max_iterations", Interval::Closed(1, 200)));
    for (MapReader& c : m->List("candidates", 1, 50)) {
      s.fit.candidates.push_back(c.String("name"));
      c.OptionalString("note");
      c.Finish();
    }
    m->Finish();
  }
  r.Finish();
  // The tables' columns the cases name must be there.
  const Table2 t2 = ReadTable2(s.table2);
  for (const TrialsCase& c : s.dive_climb)
    for (const char* q : kTable2Keys)
      if (!Cell(t2, q, "trials_" + c.column))
        throw InputError(s.table2.string(), 0, q, "trials_" + c.column,
            "a row for every Table 2 quantity with a column for each case of " + file.string());
  return s;
}

TrialsScoreboard RunTrialsSuite(
    const TrialsSuite& suite, const fs::path& vehicle, const fs::path& compare) {
  TrialsScoreboard b;
  b.suite = suite.name;
  b.vehicle = vehicle.string();
  b.compare = compare.string();
  const CsvTable t1 = ReadCsvTable(suite.table1);
  const Table2 t2 = ReadTable2(suite.table2);
  // The rows, with the trials and the paper's columns.  Table 1 is flown at the achieved
  // speeds (trials_stw_mps), where the drag was calibrated: the rpm rows then compare
  // like with like, and the speed row is the condition flown, not a prediction.
  std::vector<double> level_sog_mps;
  for (const TrialsCase& c : suite.level) {
    int row = -1;
    const int sp = t1.Require("sog_setpoint_mps");
    for (std::size_t k = 0; k < t1.rows.size(); ++k)
      if (std::abs(t1.rows[k][sp] - c.sog_setpoint_mps) < 1e-9) row = static_cast<int>(k);
    if (row < 0)
      throw InputError(t1.file, 0, "sog_setpoint_mps", fmt::format("{}", c.sog_setpoint_mps),
          "a Table 1 row for each level case of " + suite.file.string());
    const std::vector<double>& v = t1.rows[row];
    const auto col = [&](const char* n) { return v[t1.Require(n)]; };
    level_sog_mps.push_back(col("trials_stw_mps"));
    b.rows.push_back({"Table 1", "speed", "m/s", Condition(c.sog_setpoint_mps), col("trials_stw_mps"),
        col("trials_stw_sigma_mps"), col("simauv_paper_stw_mps"), {}, {}, {}, suite.level_calibration});
    b.rows.push_back({"Table 1", "rpm", "rpm", Condition(c.sog_setpoint_mps), col("trials_rpm"),
        col("trials_rpm_sigma"), col("simauv_paper_rpm"), {}, {}, {}, suite.level_calibration});
    b.rows.push_back({"Table 1", "pitch", "deg", Condition(c.sog_setpoint_mps), col("trials_pitch_deg"),
        col("trials_pitch_sigma_deg"), col("simauv_paper_pitch_deg"), {}, {}, {},
        suite.level_calibration});
  }
  for (const TrialsCase& c : suite.dive_climb)
    for (int k = 0; k < kNumManoeuvreMetrics; ++k)
      b.rows.push_back({"Table 2", kTable2Keys[k], IsRate(k) ? "m/s" : "deg",
          Condition(c.sog_setpoint_mps), Cell(t2, kTable2Keys[k], "trials_" + c.column), {},
          Cell(t2, kTable2Keys[k], "simauv_paper_" + c.column), {}, {}, {},
          suite.dive_climb_calibration});
  if (suite.figure3) {
    for (int k = 0; k < kNumManoeuvreMetrics; ++k)
      b.rows.push_back({"Figure 3", kTable2Keys[k], IsRate(k) ? "m/s" : "deg", "2.0 m/s", {}, {}, {}, {},
          {}, {}, false});
    b.rows.push_back({"Figure 3", "max_abs_roll", "deg", "2.0 m/s", {}, {}, {}, {}, {}, {}, false});
    b.rows.push_back(
        {"Figure 3", "waypoints_reached", "count", "2.0 m/s", {}, {}, {}, {}, {}, {}, false});
  }
  auto fly_all = [&](const fs::path& folder) {
    std::vector<TrialsFlight> out;
    for (std::size_t c = 0; c < suite.level.size(); ++c)
      out.push_back(Fly(suite.level[c].mission, folder, level_sog_mps[c]));
    for (const TrialsCase& c : suite.dive_climb) out.push_back(Fly(c.mission, folder));
    if (suite.figure3) out.push_back(Fly(*suite.figure3, folder));
    return out;
  };
  b.flights = fly_all(vehicle);
  FillRows(suite, b.flights, false, &b.rows, &b.ok, &b.message);
  if (!compare.empty()) {
    b.compare_flights = fly_all(compare);
    FillRows(suite, b.compare_flights, true, &b.rows, &b.ok, &b.message);
  }
  return b;
}

std::vector<identify::ManoeuvreCase> TrialsManoeuvreCases(const TrialsSuite& suite) {
  const Table2 t2 = ReadTable2(suite.table2);
  std::vector<identify::ManoeuvreCase> out;
  for (const TrialsCase& c : suite.dive_climb) {
    const MissionFile mf = ReadMission(c.mission);
    identify::ManoeuvreCase mc;
    mc.label = Condition(c.sog_setpoint_mps);
    mc.spec = mf.spec;
    if (!mf.dive_climb)
      throw InputError(
          c.mission.string(), 0, "analysis.dive_climb", "", "a dive_climb analysis (Table 2 case)");
    mc.request = *mf.dive_climb;
    for (int k = 0; k < kNumManoeuvreMetrics; ++k) {
      const double v = *Cell(t2, kTable2Keys[k], "trials_" + c.column);
      mc.measured[k] = IsRate(k) ? v : v / kDegPerRad;
    }
    out.push_back(std::move(mc));
  }
  return out;
}

void AddCrossValidation(const identify::ManoeuvreCrossValidation& cv,
    const std::vector<std::string>& candidates, TrialsScoreboard* b) {
  b->cross_validation = cv;
  b->cross_validation_candidates = candidates;
  std::size_t c = 0;
  int k = 0;
  for (ScoreRow& row : b->rows) {
    if (row.table != "Table 2") continue;
    if (c < cv.held_out_prediction.size()) {
      const double v = cv.held_out_prediction[c][k];
      row.held_out = IsRate(k) ? v : v * kDegPerRad;
    }
    if (++k == kNumManoeuvreMetrics) {
      k = 0;
      ++c;
    }
  }
}

std::string TrialsJsonText(const TrialsScoreboard& b) {
  nlohmann::json j;
  j["kind"] = "trials";
  j["suite"] = b.suite;
  j["vehicle"] = b.vehicle;
  j["compare"] = b.compare.empty() ? nlohmann::json() : nlohmann::json(b.compare);
  j["status"] = b.ok ? "done" : "failed";
  j["message"] = b.message;
  j["rows"] = nlohmann::json::array();
  for (const ScoreRow& r : b.rows)
    j["rows"].push_back({{"table", r.table}, {"quantity", r.quantity}, {"unit", r.unit},
        {"condition", r.condition}, {"trials", Opt(r.trials)}, {"trials_sigma", Opt(r.trials_sigma)},
        {"paper_simauv", Opt(r.paper)}, {"simauv", Opt(r.simauv)}, {"compare", Opt(r.compare)},
        {"held_out", Opt(r.held_out)}, {"calibration", r.calibration}});
  if (b.cross_validation) {
    const identify::ManoeuvreCrossValidation& cv = *b.cross_validation;
    nlohmann::json x;
    x["vehicle"] = b.compare.empty() ? b.vehicle : b.compare;
    x["protocol"] =
        "fit on one speed, predict the others, for each choice; forward selection on the mean held-out "
        "RMS";
    x["candidates"] = b.cross_validation_candidates;
    x["kept"] = cv.kept;
    x["baseline_held_out_rms"] = JsonNumber(cv.baseline_held_out_rms, 6);
    x["held_out_rms"] = JsonNumber(cv.held_out_rms, 6);
    x["flights"] = cv.flights;
    x["steps"] = nlohmann::json::array();
    for (const identify::SelectionStep& s : cv.steps)
      x["steps"].push_back({{"round", s.round}, {"candidate", s.candidate},
          {"held_out_rms", JsonNumber(s.held_out_rms, 6)}, {"kept", s.kept}, {"note", s.note},
          {"fold_value", s.fold_value}, {"fold_sigma", s.fold_sigma}});
    x["folds"] = nlohmann::json::array();
    for (const identify::ManoeuvreFold& f : cv.folds) {
      nlohmann::json fj;
      fj["train"] = cv.labels[f.train];
      fj["held_out_rms"] = JsonNumber(f.held_out_rms, 6);
      fj["converged"] = f.fit.converged;
      fj["message"] = f.fit.message;
      fj["chi2_start"] = JsonNumber(f.fit.chi2_start, 6);
      fj["chi2"] = JsonNumber(f.fit.chi2, 6);
      fj["condition_number"] = JsonNumber(f.fit.identifiability.condition_number, 6);
      fj["warnings"] = f.fit.identifiability.warnings;
      for (std::size_t k = 0; k < f.fit.names.size(); ++k)
        fj["parameters"].push_back({{"name", f.fit.names[k]}, {"value", JsonNumber(f.fit.value[k], 8)},
            {"sigma", JsonNumber(f.fit.sigma[k], 8)}, {"unit", f.fit.units[k]},
            {"at_bound", bool(f.fit.at_bound[k])}});
      const Eigen::MatrixXd& C = f.fit.identifiability.correlation;
      for (Eigen::Index r = 0; r < C.rows(); ++r) {
        std::vector<double> row(C.cols());
        for (Eigen::Index c = 0; c < C.cols(); ++c) row[c] = std::round(C(r, c) * 1e4) / 1e4;
        fj["correlation"].push_back(row);
      }
      x["folds"].push_back(fj);
    }
    j["cross_validation"] = x;
  }
  return j.dump(2) + "\n";
}

std::string TrialsMarkdown(const TrialsScoreboard& b) {
  std::string md = fmt::format("# Trials suite `{}`\n\nvehicle: `{}`{}\n\n", b.suite, b.vehicle,
      b.compare.empty() ? "" : fmt::format("; compared with `{}`", b.compare));
  md += "| table | quantity | condition | trials | paper SIMAUV | simauv";
  if (!b.compare.empty()) md += " | simauv (compare)";
  if (b.cross_validation) md += " | held-out (CV)";
  md += " | calibration |\n|---|---|---|---|---|---";
  if (!b.compare.empty()) md += "|---";
  if (b.cross_validation) md += "|---";
  md += "|---|\n";
  for (const ScoreRow& r : b.rows) {
    const int d = Decimals(r);
    std::string trials = Num(r.trials, d);
    if (r.trials && r.trials_sigma) trials += " ± " + Num(r.trials_sigma, d);
    if (!r.trials && r.table == "Figure 3") trials = "figure only";
    md += fmt::format("| {} | {} ({}) | {} | {} | {} | {}", r.table, r.quantity, r.unit, r.condition,
        trials, Num(r.paper, d), Num(r.simauv, d));
    if (!b.compare.empty()) md += " | " + Num(r.compare, d);
    if (b.cross_validation) md += " | " + Num(r.held_out, d);
    md += fmt::format(" | {} |\n", r.calibration ? "yes" : "no");
  }
  if (b.cross_validation) {
    const identify::ManoeuvreCrossValidation& cv = *b.cross_validation;
    md += fmt::format(
        "\n## Manoeuvre-metric identification, cross-validated\n\nFit on one speed, predict the other "
        "two, "
        "for each choice; a candidate is kept only if it lowers the mean held-out RMS (normalised by "
        "the assumed metric sigmas).  Baseline (nothing fitted) held-out RMS {:.3f}; with the kept set "
        "[{}] {:.3f}; {} flights.\n\n| round | candidate | mean held-out RMS | kept | value ± sigma per "
        "fold (trained on {}) | note |\n|---|---|---|---|---|---|\n",
        cv.baseline_held_out_rms, fmt::join(cv.kept, ", "), cv.held_out_rms, cv.flights,
        fmt::join(cv.labels, ", "));
    for (const identify::SelectionStep& s : cv.steps) {
      std::vector<std::string> v;
      for (std::size_t k = 0; k < s.fold_value.size(); ++k)
        v.push_back(fmt::format("{:.4g} ± {:.2g}", s.fold_value[k], s.fold_sigma[k]));
      md += fmt::format("| {} | {} | {:.3f} | {} | {} | {} |\n", s.round, s.candidate, s.held_out_rms,
          s.kept ? "yes" : "no", fmt::join(v, "; "), s.note);
    }
    for (const identify::ManoeuvreFold& f : cv.folds) {
      md += fmt::format(
          "\nFold trained on {}: χ² {:.2f} -> {:.2f}, {}; condition number {:.3g}; held-out RMS "
          "{:.3f}\n\n",
          cv.labels[f.train], f.fit.chi2_start, f.fit.chi2, f.fit.message,
          f.fit.identifiability.condition_number, f.held_out_rms);
      for (std::size_t k = 0; k < f.fit.names.size(); ++k)
        md += fmt::format("- {} = {:.6g} ± {:.3g} {}{}\n", f.fit.names[k], f.fit.value[k],
            f.fit.sigma[k], f.fit.units[k], f.fit.at_bound[k] ? " (at its bound)" : "");
      for (const std::string& w : f.fit.identifiability.warnings) md += "- warning: " + w + "\n";
    }
  }
  if (!b.ok) md += "\nFailed cases: " + b.message + "\n";
  return md;
}

void WriteTrialsFolder(const fs::path& out, const TrialsScoreboard& b) {
  WriteFileAtomically(out / "summary.json", TrialsJsonText(b));
  WriteFileAtomically(out / "scoreboard.md", TrialsMarkdown(b));
}

}  // namespace simauv
