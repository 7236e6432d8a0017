// Trials logs and steady-run tables, with errors naming file, line and column.
#include "missions/trials_reader.h"

#include <fmt/format.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <set>
#include <sstream>

#include "missions/csv_table.h"
#include "missions/input_error.h"
#include "missions/input_file.h"

namespace simauv {
namespace {

// The measured outputs a log may carry (identify/trials_data.h kChannelColumns).
constexpr const char* kLogOutputColumns[] = {"north_m", "east_m", "depth_m", "roll_deg", "pitch_deg",
    "heading_deg", "u_mps", "v_mps", "w_mps", "p_dps", "q_dps", "r_dps", "sog_mps", "stw_mps"};

const std::set<std::string> kUnitSuffixes = {"rad", "deg", "m", "ft", "mps", "kn", "kt", "knots", "kts",
    "dps", "degps", "radps", "rps", "rpm", "s", "ms", "min", "h", "kg", "lb", "mm", "cm", "km"};

// Rereads `line_no` of `file` and names the first column a short row lacks.
[[noreturn]] void ThrowShortRow(
    const CsvTable& header_only, const std::string& file, const InputError& e) {
  std::ifstream in = OpenInputFile(file, "a readable CSV file");
  std::string line;
  for (int k = 1; k <= e.line() && std::getline(in, line); ++k) {
  }
  std::size_t cells = 1;
  for (char c : line) cells += c == ',';
  if (line.empty()) cells = 0;
  if (cells < header_only.columns.size())
    throw InputError(file, e.line(), header_only.columns[cells], "",
        fmt::format("a value in every column: the row is cut short after {} of {} cells", cells,
            header_only.columns.size()));
  throw e;
}

// The header of a CSV (first non-comment line), for error messages.
CsvTable ReadHeader(const std::string& file) {
  CsvTable t;
  t.file = file;
  std::ifstream in = OpenInputFile(file, "a readable CSV file");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      const auto p = cell.find_first_not_of(" \t"), q = cell.find_last_not_of(" \t");
      t.columns.push_back(p == std::string::npos ? "" : cell.substr(p, q - p + 1));
    }
    break;
  }
  return t;
}

CsvTable ReadTable(const std::filesystem::path& path) {
  try {
    return ReadCsvTable(path);
  } catch (const InputError& e) {
    if (e.value().find("row has") == 0) ThrowShortRow(ReadHeader(path.string()), path.string(), e);
    throw;
  }
}

// Rejects a column that names a known quantity in another unit.
void CheckUnits(const CsvTable& t, const std::set<std::string>& known) {
  std::map<std::string, std::string> by_stem;
  for (const auto& k : known) {
    const auto u = k.rfind('_');
    by_stem[u == std::string::npos ? k : k.substr(0, u)] = k;
  }
  for (const auto& c : t.columns) {
    if (known.count(c)) continue;
    const auto u = c.rfind('_');
    if (u == std::string::npos) continue;
    const std::string stem = c.substr(0, u), unit = c.substr(u + 1);
    const auto it = by_stem.find(stem);
    if (it != by_stem.end() && kUnitSuffixes.count(unit) && it->second != stem)
      throw InputError(t.file, 1, c, "in " + unit,
          fmt::format("'{}' with the unit of the schema: column '{}' (wrong unit '{}')", stem,
              it->second, unit));
  }
}

// The header's cells, trimmed.
std::vector<std::string> SplitHeader(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t a = 0;
  while (true) {
    const std::size_t e = std::min(line.find(',', a), line.size());
    const auto p = line.find_first_not_of(" \t\r", a);
    const auto q = line.find_last_not_of(" \t\r", e == 0 ? 0 : e - 1);
    cells.push_back(p == std::string::npos || p >= e || q == std::string::npos || q < p
                        ? ""
                        : line.substr(p, q - p + 1));
    if (e == line.size()) break;
    a = e + 1;
  }
  return cells;
}

// Reads the next line that is neither blank nor a comment into `line` (a CR at its end
// dropped), counting every line read in `line_no`; false at the end of the stream.
bool NextDataLine(std::istream& in, std::string* line, int* line_no) {
  while (std::getline(in, *line)) {
    ++*line_no;
    if (!line->empty() && line->back() == '\r') line->pop_back();
    const auto b = line->find_first_not_of(" \t");
    if (b != std::string::npos && (*line)[b] != '#') return true;
  }
  return false;
}

// Parses every cell of a data row into `row` (as std::stod would, with the same errors as
// ReadCsvTable: a short or long row, a cell that is not a finite number).
void ParseRow(const std::string& line, const CsvTable& t, int line_no, std::vector<double>* row) {
  const std::size_t n = t.columns.size();
  std::size_t cells = 1;
  for (char c : line) cells += c == ',';
  if (cells < n)
    throw InputError(t.file, line_no, t.columns[cells], "",
        fmt::format("a value in every column: the row is cut short after {} of {} cells", cells, n));
  if (cells > n)
    throw InputError(t.file, line_no, "", "row has " + std::to_string(cells) + " cells",
        std::to_string(n) + " cells, one per column of the header");
  const char* s = line.c_str();
  const char* end = s + line.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char* e = static_cast<const char*>(std::memchr(s, ',', static_cast<std::size_t>(end - s)));
    if (!e) e = end;
    const char* a = s;
    const char* z = e;
    while (a < z && (*a == ' ' || *a == '\t' || *a == '\r')) ++a;
    while (z > a && (z[-1] == ' ' || z[-1] == '\t' || z[-1] == '\r')) --z;
    char* stop = nullptr;
    errno = 0;
    const double v = a < z && !std::isspace(static_cast<unsigned char>(*a)) ? std::strtod(a, &stop) : 0;
    if (a == z || stop != z || errno == ERANGE || !std::isfinite(v)) {
      const std::string cell(a, z);
      throw InputError(t.file, line_no, t.columns[i], "'" + cell + "'",
          "a finite number in column '" + t.columns[i] + "'");
    }
    (*row)[i] = v;
    s = e + 1;
  }
}

}  // namespace

std::set<std::string> KnownLogColumns(const Vehicle& vehicle) {
  std::set<std::string> known = {"rpm", "rudder_deg", "sternplane_deg", "bowplane_deg", "roll_cmd_deg",
      "fore_kg", "aft_kg", "payload_kg"};
  for (const char* c : kLogOutputColumns) known.insert(c);
  for (const auto& p : vehicle.planes) known.insert(p.name + "_deg");
  return known;
}

bool KnownLogOutputColumn(const std::string& column) {
  for (const char* c : kLogOutputColumns)
    if (column == c) return true;
  return false;
}

TrialsLog StreamTrialsLog(const std::filesystem::path& path, const Vehicle& vehicle,
    const std::function<void(TrialsLogRun&&)>& on_run) {
  CsvTable t;  // the header only: its columns name the errors (CsvTable::Require)
  t.file = path.string();
  std::ifstream in = OpenInputFile(path, "a readable CSV file");
  TrialsLog log;
  log.file = t.file;
  std::set<std::string> known = KnownLogColumns(vehicle);
  known.insert("t_s");
  std::string line;
  int line_no = 0;
  // The header: the first line that is not blank or a comment.
  while (NextDataLine(in, &line, &line_no)) {
    t.columns = SplitHeader(line);
    t.header_line = line_no;
    for (std::size_t i = 0; i < t.columns.size(); ++i) {
      if (t.columns[i].empty())
        throw InputError(t.file, line_no, "", "empty column name in column " + std::to_string(i + 1),
            "a named column");
      for (std::size_t j = 0; j < i; ++j)
        if (t.columns[j] == t.columns[i])
          throw InputError(
              t.file, line_no, "", "column '" + t.columns[i] + "' appears twice", "unique column names");
    }
    break;
  }
  if (t.columns.empty())
    throw InputError(t.file, 0, "", "the file is empty", "a header row and data rows");
  // What the header lacks is reported after the rows' own errors (a cell that is not a
  // number, a short row), as when the whole table was read first: the rows are still checked.
  std::exception_ptr header_error;
  int it = -1;
  try {
    CheckUnits(t, known);
    it = t.Require("t_s");
    t.Require("rpm");
    bool any_plane = false, any_virtual = false, any_output = false;
    for (const auto& p : vehicle.planes) any_plane = any_plane || t.Find(p.name + "_deg") >= 0;
    for (const char* v : {"rudder_deg", "sternplane_deg", "bowplane_deg", "roll_cmd_deg"})
      any_virtual = any_virtual || t.Find(v) >= 0;
    for (const std::string& c : t.columns) any_output = any_output || KnownLogOutputColumn(c);
    if (!any_plane && !any_virtual) {
      std::string planes;
      for (const auto& p : vehicle.planes) planes += (planes.empty() ? "" : ", ") + p.name + "_deg";
      throw InputError(t.file, 1, "", "no plane-angle column",
          "the planes' measured angles (" + planes +
              ") or the virtual commands rudder_deg, sternplane_deg, bowplane_deg, roll_cmd_deg");
    }
    if (!any_output)
      throw InputError(t.file, 1, "", "no measured output column",
          "at least one of north_m, east_m, depth_m, roll_deg, pitch_deg, heading_deg, u_mps, v_mps, "
          "w_mps, "
          "p_dps, q_dps, r_dps, sog_mps, stw_mps");
  } catch (const InputError&) {
    header_error = std::current_exception();
  }
  if (header_error) {
    std::vector<double> row(t.columns.size());
    std::size_t rows = 0;
    while (NextDataLine(in, &line, &line_no)) {
      ParseRow(line, t, line_no, &row);
      ++rows;
    }
    if (rows == 0) throw InputError(t.file, line_no, "", "no data rows", "at least one data row");
    std::rethrow_exception(header_error);
  }
  const int irun = t.Find("run");
  std::vector<int> used;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    if (known.count(t.columns[c])) {
      used.push_back(static_cast<int>(c));
      log.used_columns.push_back(t.columns[c]);
    } else if (static_cast<int>(c) != irun) {
      log.ignored_columns.push_back(t.columns[c]);
    }
  }

  // One pass over the rows: each cell parsed into `row`, the used ones appended to the
  // current run's columns; a finished run is checked, trimmed to its size and handed on.
  const std::size_t ncol = t.columns.size();
  std::vector<double> row(ncol);
  std::set<int> seen;
  TrialsLogRun run;
  std::vector<std::vector<double>*> dest(used.size());
  bool have_run = false;
  std::size_t rows = 0;
  auto finish = [&] {
    if (!have_run) return;
    if (run.line.size() < 3)
      throw InputError(
          t.file, run.line.front(), "t_s", "", fmt::format("at least 3 rows in run {}", run.run));
    run.line.shrink_to_fit();
    for (auto& [name, col] : run.columns) col.shrink_to_fit();
    on_run(std::move(run));
    run = TrialsLogRun{};
    have_run = false;
  };
  while (NextDataLine(in, &line, &line_no)) {
    ParseRow(line, t, line_no, &row);
    ++rows;
    int run_no = 0;
    if (irun >= 0) {
      const double v = row[irun];
      if (v != std::floor(v))
        throw InputError(t.file, line_no, "run", fmt::format("{}", v), "an integer run number");
      run_no = static_cast<int>(v);
    }
    if (!have_run || run.run != run_no) {
      finish();
      if (seen.count(run_no))
        throw InputError(t.file, line_no, "run", fmt::format("{}", run_no),
            "the rows of one run together (run " + std::to_string(run_no) +
                " appeared before another run)");
      seen.insert(run_no);
      run.run = run_no;
      for (std::size_t k = 0; k < used.size(); ++k) dest[k] = &run.columns[t.columns[used[k]]];
      have_run = true;
    } else {
      const double prev = run.columns["t_s"].back();
      if (!(row[it] > prev))
        throw InputError(t.file, line_no, "t_s", fmt::format("{}", row[it]),
            fmt::format("a time after the previous row's {} s (time must increase within a run)", prev));
    }
    run.line.push_back(line_no);
    for (std::size_t k = 0; k < used.size(); ++k) dest[k]->push_back(row[used[k]]);
  }
  if (rows == 0) throw InputError(t.file, line_no, "", "no data rows", "at least one data row");
  finish();
  return log;
}

TrialsLog ReadTrialsLog(const std::filesystem::path& path, const Vehicle& vehicle) {
  std::vector<TrialsLogRun> runs;
  TrialsLog log =
      StreamTrialsLog(path, vehicle, [&](TrialsLogRun&& r) { runs.push_back(std::move(r)); });
  log.runs = std::move(runs);
  return log;
}

SteadyRunTable ReadSteadyRuns(const std::filesystem::path& path) {
  const CsvTable t = ReadTable(path);
  const std::set<std::string> known = {"sog_setpoint_mps", "stw_mps", "stw_sigma_mps", "rpm",
      "rpm_sigma", "pitch_deg", "pitch_sigma_deg", "roll_deg", "roll_sigma_deg", "depth_m",
      "heading_deg"};
  // Columns renamed so that speeds name their frame: refused by name, with the new column.
  const std::pair<const char*, const char*> renamed[] = {
      {"speed_setpoint_mps", "sog_setpoint_mps (the speed-over-ground set point)"},
      {"speed_mps", "stw_mps (the achieved speed, taken as through the water)"},
      {"speed_sigma_mps", "stw_sigma_mps (its sigma)"}};
  for (const auto& [old_name, new_name] : renamed)
    if (t.Find(old_name) >= 0)
      throw InputError(t.file, t.header_line, "", fmt::format("column '{}'", old_name),
          fmt::format("column {} instead: '{}' was renamed", new_name, old_name));
  CheckUnits(t, known);
  for (const auto& c : t.columns)
    if (!known.count(c))
      throw InputError(t.file, 1, c, "",
          "a steady-run column: sog_setpoint_mps, stw_mps, stw_sigma_mps, rpm, rpm_sigma, "
          "pitch_deg, pitch_sigma_deg, roll_deg, roll_sigma_deg, depth_m, heading_deg");
  t.Require("rpm");
  if (t.Find("stw_mps") < 0 && t.Find("sog_setpoint_mps") < 0) t.Require("stw_mps");
  SteadyRunTable out;
  out.file = t.file;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::map<std::string, double> row;
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const std::string& name = t.columns[c];
      const double v = t.rows[r][c];
      const bool sigma = name.find("sigma") != std::string::npos;
      if ((sigma && v < 0) || ((name == "stw_mps" || name == "sog_setpoint_mps") && !(v > 0)) ||
          (name == "rpm" && v < 0))
        throw InputError(t.file, t.row_line[r], name, fmt::format("{}", v),
            sigma ? "a sigma >= 0 (0: not known)" : "a positive value");
      row[name] = v;
    }
    out.rows.push_back(row);
    out.line.push_back(t.row_line[r]);
  }
  return out;
}

}  // namespace simauv
