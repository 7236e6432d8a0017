// Mapped logs (missions/mapped_log.h): alog or CSV in, simauv's log columns on one grid out.
#include "missions/mapped_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/units.h"
#include "missions/geo_frame.h"
#include "missions/input_error.h"
#include "missions/input_file.h"
#include "missions/quantity_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

// The grid may not have more points than this (about 8 bytes x columns each): a request
// beyond it is refused with its size, not attempted.
constexpr double kMaxGridPoints = 5e7;

enum class Kind { kLength, kAngle, kRate, kSpeed, kRpm, kMass };

struct UnitFactor {
  const char* unit;
  double factor;  // column unit per declared unit
};

const std::map<Kind, std::vector<UnitFactor>>& Units() {
  static const std::map<Kind, std::vector<UnitFactor>> units = {
      {Kind::kLength, {{"m", 1}, {"ft", 0.3048}, {"km", 1000}}},
      {Kind::kAngle, {{"deg", 1}, {"rad", kDegPerRad}}},
      {Kind::kRate, {{"deg/s", 1}, {"rad/s", kDegPerRad}}},
      {Kind::kSpeed,
          {{"m/s", 1}, {"knots", kMpsPerKnot}, {"kn", kMpsPerKnot}, {"km/h", 1 / 3.6}, {"cm/s", 0.01}}},
      {Kind::kRpm, {{"rpm", 1}, {"rps", 60}, {"Hz", 60}, {"rad/s", 60 / (2 * M_PI)}}},
      {Kind::kMass, {{"kg", 1}, {"lb", 0.45359237}}},
  };
  return units;
}

Kind KindOf(const std::string& column) {
  auto ends = [&](const char* s) {
    const std::string suffix = s;
    return column.size() >= suffix.size() &&
           column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (column == "rpm") return Kind::kRpm;
  if (ends("_dps")) return Kind::kRate;
  if (ends("_deg")) return Kind::kAngle;
  if (ends("_mps")) return Kind::kSpeed;
  if (ends("_kg")) return Kind::kMass;
  return Kind::kLength;  // north_m, east_m, depth_m
}

std::string UnitList(Kind k) {
  std::string s;
  for (const UnitFactor& u : Units().at(k)) s += (s.empty() ? "" : ", ") + std::string(u.unit);
  return s;
}

struct Channel {
  std::string column, variable, unit, source_filter;
  int mapping_line = 0;
  double factor = 1, sign = 1, offset = 0;
  std::optional<double> clock_offset_s;  // the channel's own; else its source's (alog)
  bool compass = true;                   // heading only: false = mathematical yaw (ccw from east)
  std::vector<double> t, v;
  std::vector<int> line;
  std::size_t rejected = 0;
};

struct Mapping {
  std::string file;
  bool alog = true;
  std::string time_column;
  double time_factor = 1;
  double grid_s = 0, max_gap_s = 0;
  std::map<std::string, double> clock_offset_s;  // by alog source or CSV column
  std::optional<GeoPoint> origin;
  std::vector<Channel> channels;
};

Mapping ReadMapping(const fs::path& file, const Vehicle& vehicle) {
  MapReader r = OpenYamlMap(file);
  Mapping m;
  m.file = r.file();
  const std::string format = r.String("format");
  if (format != "alog" && format != "csv") r.Fail("format", "alog (MOOS-IvP) or csv");
  m.alog = format == "alog";
  if (!m.alog) {
    m.time_column = r.String("time_column");
    if (std::optional<std::string> u = r.OptionalString("time_unit")) {
      if (*u == "ms") {
        m.time_factor = 1e-3;
      } else if (*u != "s") {
        r.Fail("time_unit", "s or ms");
      }
    }
  }
  m.grid_s = r.PlainNumber("grid_s", Interval::Closed(1e-3, 60), "(s: the fit's sample interval)");
  m.max_gap_s = r.OptionalPlainNumber("max_gap_s", Interval::Closed(0, 3600), "(s)")
                    .value_or(std::max(1.0, 5 * m.grid_s));
  if (m.max_gap_s < m.grid_s)
    r.Fail("max_gap_s", fmt::format("a gap of at least grid_s = {} s", m.grid_s));
  if (std::optional<MapReader> c = r.OptionalSub("clock_offset_s")) {
    for (const std::string& k : c->Keys())
      m.clock_offset_s[k] =
          c->PlainNumber(k, Interval::Closed(-86400, 86400), "(s added to that source's time stamps)");
    c->Finish();
  }
  if (std::optional<MapReader> o = r.OptionalSub("origin")) {
    GeoPoint p;
    p.latitude_deg = o->PlainNumber("latitude_deg", Interval::Closed(-90, 90));
    p.longitude_deg = o->PlainNumber("longitude_deg", Interval::Closed(-180, 360));
    o->Finish();
    m.origin = p;
  }
  std::set<std::string> known = KnownLogColumns(vehicle);
  known.insert("latitude_deg");
  known.insert("longitude_deg");
  MapReader ch = r.Sub("channels");
  std::set<std::string> used_variables;
  for (const std::string& column : ch.Keys()) {
    if (!known.count(column)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      ch.Fail(column, "a simauv log column (" + list + ")");
    }
    MapReader c = ch.Sub(column);
    Channel x;
    x.column = column;
    x.mapping_line = c.line();
    x.variable = c.String("name");
    x.unit = c.String("unit");
    const Kind kind = KindOf(column);
    bool found = false;
    for (const UnitFactor& u : Units().at(kind))
      if (x.unit == u.unit) {
        x.factor = u.factor;
        found = true;
      }
    if (!found) c.Fail("unit", "a unit for " + column + ": " + UnitList(kind));
    if (std::optional<double> s = c.OptionalPlainNumber("sign", Interval::Closed(-1, 1))) {
      if (*s != 1 && *s != -1) c.Fail("sign", "1 or -1 (-1: the log's sign convention is the opposite)");
      x.sign = *s;
    }
    x.offset = c.OptionalPlainNumber("offset", Interval::Closed(-1e6, 1e6),
                    "(in the simauv column's unit, added after conversion)")
                   .value_or(0);
    x.clock_offset_s = c.OptionalPlainNumber("clock_offset_s", Interval::Closed(-86400, 86400));
    if (std::optional<std::string> s = c.OptionalString("source")) {
      if (!m.alog) c.Fail("source", "no source in a CSV mapping (alog only)");
      x.source_filter = *s;
    }
    if (std::optional<std::string> conv = c.OptionalString("convention")) {
      if (column != "heading_deg") c.Fail("convention", "no convention except on heading_deg");
      if (*conv == "math") {
        x.compass = false;
      } else if (*conv != "compass") {
        c.Fail("convention", "compass (clockwise from north) or math (counter-clockwise from east)");
      }
    }
    c.Finish();
    m.channels.push_back(std::move(x));
  }
  ch.Finish();
  r.Finish();
  auto has = [&](const char* c) {
    return std::any_of(
        m.channels.begin(), m.channels.end(), [&](const Channel& x) { return x.column == c; });
  };
  if (has("latitude_deg") != has("longitude_deg"))
    ch.Fail(has("latitude_deg") ? "longitude_deg" : "latitude_deg",
        "both latitude_deg and longitude_deg, or neither");
  if (has("latitude_deg") && (has("north_m") || has("east_m")))
    ch.Fail(
        has("north_m") ? "north_m" : "east_m", "north_m/east_m or latitude_deg/longitude_deg, not both");
  if (!has("rpm"))
    throw InputError(
        m.file, ch.line(), "channels.rpm", "", "a channel for rpm (the propeller's measured speed)");
  bool plane = false, output = false;
  for (const Channel& x : m.channels) {
    for (const auto& p : vehicle.planes) plane = plane || x.column == p.name + "_deg";
    for (const char* v : {"rudder_deg", "sternplane_deg", "bowplane_deg", "roll_cmd_deg"})
      plane = plane || x.column == v;
    output =
        output || (x.column != "rpm" && KnownLogOutputColumn(x.column)) || x.column == "latitude_deg";
  }
  if (!plane)
    throw InputError(m.file, ch.line(), "channels", "no plane input",
        "a channel for the planes' angles (<plane>_deg) or the virtual commands (rudder_deg, "
        "sternplane_deg, "
        "bowplane_deg, roll_cmd_deg)");
  if (!output)
    throw InputError(m.file, ch.line(), "channels", "no measured output",
        "a channel for at least one measured output (depth_m, pitch_deg, heading_deg, stw_mps, ...)");
  return m;
}

bool ParseNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool IsGap(const std::string& s) { return s.empty() || s == "nan" || s == "NaN" || s == "NAN"; }

void StripLine(std::string* line, bool first) {
  if (!line->empty() && line->back() == '\r') line->pop_back();
  if (first && line->size() >= 3 && line->compare(0, 3, "\xEF\xBB\xBF") == 0) line->erase(0, 3);
}

// A value into its channel: sign, unit, offset, and the clock offset of its source.
void Add(Channel& c, const Mapping& m, double t, const std::string& text, const std::string& source,
    const std::string& file, int line) {
  if (IsGap(text)) {
    ++c.rejected;
    return;
  }
  double v = 0;
  if (!ParseNumber(text, &v) || !std::isfinite(v))
    throw InputError(file, line, c.variable, text,
        fmt::format("a number (the mapping reads it as {} in {})", c.column, c.unit));
  double shift = 0;
  if (c.clock_offset_s) {
    shift = *c.clock_offset_s;
  } else if (auto it = m.clock_offset_s.find(source); it != m.clock_offset_s.end()) {
    shift = it->second;
  }
  double value = c.sign * c.factor * v + c.offset;
  if (!c.compass) value = 90 - value;
  c.t.push_back(t + shift);
  c.v.push_back(value);
  c.line.push_back(line);
}

std::set<std::string> ReadAlog(const fs::path& file, Mapping& m) {
  std::ifstream in = OpenInputFile(file, "a readable alog file");
  std::multimap<std::string, std::size_t> by_var;
  for (std::size_t i = 0; i < m.channels.size(); ++i) by_var.emplace(m.channels[i].variable, i);
  std::set<std::string> unmapped;
  std::string line;
  double last_t = -INFINITY;
  for (int n = 1; std::getline(in, line); ++n) {
    StripLine(&line, n == 1);
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '%') continue;
    std::istringstream ss(line);
    std::string ts, var, src;
    ss >> ts >> var >> src;
    std::string value;
    std::getline(ss, value);
    const auto vb = value.find_first_not_of(" \t");
    value = vb == std::string::npos ? "" : value.substr(vb, value.find_last_not_of(" \t") - vb + 1);
    double t = 0;
    if (src.empty() || value.empty())
      throw InputError(file.string(), n, "", "'" + line.substr(0, 72) + "'",
          "an alog line: TIME VARIABLE SOURCE VALUE");
    if (!ParseNumber(ts, &t) || !std::isfinite(t))
      throw InputError(file.string(), n, var, ts, "a time in seconds in the first field");
    if (t < last_t - 1e-9)
      throw InputError(
          file.string(), n, var, ts, fmt::format("a time at or after the previous line's {} s", last_t));
    last_t = t;
    const auto range = by_var.equal_range(var);
    if (range.first == range.second) {
      if (unmapped.size() < 1000) unmapped.insert(var);
      continue;
    }
    for (auto it = range.first; it != range.second; ++it) {
      Channel& c = m.channels[it->second];
      if (!c.source_filter.empty() && c.source_filter != src) continue;
      Add(c, m, t, value, src, file.string(), n);
    }
  }
  return unmapped;
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto p = cell.find_first_not_of(" \t"), q = cell.find_last_not_of(" \t");
    cells.push_back(p == std::string::npos ? "" : cell.substr(p, q - p + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

std::set<std::string> ReadMappedCsv(const fs::path& file, Mapping& m) {
  std::ifstream in = OpenInputFile(file, "a readable CSV file");
  std::string line;
  std::vector<std::string> header;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    StripLine(&line, n == 1);
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    header = SplitCsv(line);
    break;
  }
  if (header.empty()) throw InputError(file.string(), 0, "", "", "a header row of column names");
  auto find = [&](const std::string& name) {
    return static_cast<int>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const int it = find(m.time_column);
  if (it == static_cast<int>(header.size()))
    throw InputError(m.file, 0, "time_column", m.time_column, "a column of " + file.string());
  std::vector<int> col(m.channels.size());
  for (std::size_t i = 0; i < m.channels.size(); ++i) {
    col[i] = find(m.channels[i].variable);
    if (col[i] == static_cast<int>(header.size()))
      throw InputError(m.file, m.channels[i].mapping_line, "channels." + m.channels[i].column + ".name",
          m.channels[i].variable, "a column of " + file.string());
  }
  std::set<std::string> unmapped(header.begin(), header.end());
  unmapped.erase(m.time_column);
  for (const Channel& c : m.channels) unmapped.erase(c.variable);
  double last_t = -INFINITY;
  while (std::getline(in, line)) {
    ++n;
    StripLine(&line, false);
    const auto b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (cells.size() != header.size())
      throw InputError(file.string(), n, "", fmt::format("{} cells", cells.size()),
          fmt::format("{} cells, one per header column (empty for no sample)", header.size()));
    double t = 0;
    if (!ParseNumber(cells[it], &t) || !std::isfinite(t))
      throw InputError(file.string(), n, m.time_column, cells[it], "a time in every row");
    t *= m.time_factor;
    if (t < last_t - 1e-12)
      throw InputError(
          file.string(), n, m.time_column, cells[it], "a time at or after the previous row's");
    last_t = t;
    for (std::size_t i = 0; i < m.channels.size(); ++i) {
      Channel& c = m.channels[i];
      Add(c, m, t, cells[col[i]], c.variable, file.string(), n);
    }
  }
  return unmapped;
}

// A channel's samples in time order (a stable sort: equal stamps keep the file's order).
void SortByTime(Channel* c) {
  std::vector<std::size_t> idx(c->t.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(
      idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return c->t[a] < c->t[b]; });
  std::vector<double> t(idx.size()), v(idx.size());
  std::vector<int> ln(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i) {
    t[i] = c->t[idx[i]];
    v[i] = c->v[idx[i]];
    ln[i] = c->line[idx[i]];
  }
  c->t = std::move(t);
  c->v = std::move(v);
  c->line = std::move(ln);
}

double Median(std::vector<double> x) {
  if (x.empty()) return 0;
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

}  // namespace

MappedLog ReadMappedLog(const fs::path& log_file, const fs::path& mapping_file, const Vehicle& vehicle) {
  if (fs::is_directory(log_file)) throw InputError(log_file.string(), 0, "", "a folder", "a log file");
  Mapping m = ReadMapping(mapping_file, vehicle);
  const std::set<std::string> unmapped = m.alog ? ReadAlog(log_file, m) : ReadMappedCsv(log_file, m);
  const std::string lf = log_file.string();

  MappedLog out;
  out.grid_s = m.grid_s;
  out.unmapped_variables.assign(unmapped.begin(), unmapped.end());
  double t0 = -INFINITY, t1 = INFINITY;
  for (Channel& c : m.channels) {
    if (c.t.size() < 2)
      throw InputError(m.file, c.mapping_line, "channels." + c.column + ".name", c.variable,
          fmt::format("a variable with at least two numeric samples in {} ({} found{})", lf, c.t.size(),
              c.source_filter.empty() ? "" : " from source " + c.source_filter));
    // Sort by the shifted time (a clock offset keeps the order within one channel, but
    // equal stamps may come in any order); most logs are in order already.
    if (!std::is_sorted(c.t.begin(), c.t.end())) SortByTime(&c);
    if (c.column == "heading_deg")  // unwrap, so that 359 -> 1 interpolates through 0
      for (std::size_t i = 1; i < c.v.size(); ++i)
        c.v[i] += 360 * std::round((c.v[i - 1] - c.v[i]) / 360);
    t0 = std::max(t0, c.t.front());
    t1 = std::min(t1, c.t.back());
    std::vector<double> dt;
    for (std::size_t i = 1; i < c.t.size(); ++i) dt.push_back(c.t[i] - c.t[i - 1]);
    out.channels.push_back(
        {c.column, c.variable, c.unit, c.t.size(), c.rejected, Median(std::move(dt))});
  }
  if (!(t1 > t0))
    throw InputError(
        lf, 0, "", "no overlap", "a stretch of time where every mapped channel has samples");
  const double points = std::floor((t1 - t0) / m.grid_s + 1e-9) + 1;
  if (points > kMaxGridPoints)
    throw InputError(m.file, 0, "grid_s", fmt::format("{}", m.grid_s),
        fmt::format("a grid of at most {:.0f} points ({:.0f} s of log at {} s would be {:.0f})",
            kMaxGridPoints, t1 - t0, m.grid_s, points));
  const std::size_t n = static_cast<std::size_t>(points);

  // Resample every channel, its samples freed once it is on the grid; a grid point is valid
  // when every channel brackets it with samples at most max_gap_s apart.
  std::vector<std::vector<double>> value(m.channels.size());
  std::vector<char> valid(n, 1);
  std::vector<int> line(n, 0);
  for (std::size_t ci = 0; ci < m.channels.size(); ++ci) {
    Channel& c = m.channels[ci];
    value[ci].assign(n, 0.0);
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double t = t0 + static_cast<double>(k) * m.grid_s;
      while (j + 2 < c.t.size() && c.t[j + 1] <= t) ++j;
      const double ta = c.t[j], tb = c.t[j + 1];
      // A sample on the grid point is used as it is; between two samples, they must be at
      // most max_gap_s apart.
      const bool on_a = std::abs(t - ta) <= 1e-9, on_b = std::abs(t - tb) <= 1e-9;
      if (!on_a && !on_b && (t < ta || t > tb || tb - ta > m.max_gap_s + 1e-9)) {
        valid[k] = 0;
        continue;
      }
      const double w = on_a ? 0.0 : on_b ? 1.0 : std::clamp((t - ta) / (tb - ta), 0.0, 1.0);
      value[ci][k] = c.v[j] + w * (c.v[j + 1] - c.v[j]);
      if (ci == 0) line[k] = w < 0.5 ? c.line[j] : c.line[j + 1];
    }
    std::vector<double>().swap(c.t);
    std::vector<double>().swap(c.v);
    std::vector<int>().swap(c.line);
  }

  int lat = -1, lon = -1;
  for (std::size_t ci = 0; ci < m.channels.size(); ++ci) {
    if (m.channels[ci].column == "latitude_deg") lat = static_cast<int>(ci);
    if (m.channels[ci].column == "longitude_deg") lon = static_cast<int>(ci);
  }
  // The runs: stretches of at least 3 valid grid points.
  std::vector<std::pair<std::size_t, std::size_t>> stretches;  // [first, end)
  std::string dropped;
  for (std::size_t k = 0; k < n;) {
    if (!valid[k]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < n && valid[e]) ++e;
    if (e - k < 3) {
      dropped += fmt::format(" {:.1f}-{:.1f} s", t0 + k * m.grid_s, t0 + (e - 1) * m.grid_s);
    } else {
      stretches.emplace_back(k, e);
    }
    k = e;
  }
  if (stretches.empty())
    throw InputError(lf, 0, "", "no run",
        fmt::format("a stretch of at least 3 grid points of {} s where every "
                    "mapped channel has samples at most {} s apart",
            m.grid_s, m.max_gap_s));
  out.log.file = lf;
  out.log.runs.resize(stretches.size());
  for (std::size_t r = 0; r < stretches.size(); ++r) {
    TrialsLogRun& run = out.log.runs[r];
    run.run = static_cast<int>(r) + 1;
    auto& t = run.columns["t_s"];
    for (std::size_t i = stretches[r].first; i < stretches[r].second; ++i) {
      t.push_back(t0 + static_cast<double>(i) * m.grid_s);
      run.line.push_back(line[i]);
    }
  }
  // Then the columns one channel at a time, each grid column freed once copied into the runs.
  if (lat >= 0) {
    std::optional<LocalGeoFrame> frame;
    for (std::size_t r = 0; r < stretches.size(); ++r) {
      auto& north = out.log.runs[r].columns["north_m"];
      auto& east = out.log.runs[r].columns["east_m"];
      for (std::size_t i = stretches[r].first; i < stretches[r].second; ++i) {
        const GeoPoint p{value[lat][i], value[lon][i]};
        if (!(std::abs(p.latitude_deg) <= 90))
          throw InputError(lf, line[i], m.channels[lat].variable, fmt::format("{}", p.latitude_deg),
              "a latitude in [-90, 90] deg");
        if (!frame) frame.emplace(m.origin.value_or(p));
        double nm = 0, em = 0;
        frame->ToLocal(p, &nm, &em);
        north.push_back(nm);
        east.push_back(em);
      }
    }
    std::vector<double>().swap(value[lat]);
    std::vector<double>().swap(value[lon]);
  }
  for (std::size_t ci = 0; ci < m.channels.size(); ++ci) {
    if (static_cast<int>(ci) == lat || static_cast<int>(ci) == lon) continue;
    for (std::size_t r = 0; r < stretches.size(); ++r) {
      std::vector<double> col(
          value[ci].begin() + stretches[r].first, value[ci].begin() + stretches[r].second);
      if (m.channels[ci].column == "heading_deg")
        for (double& h : col) h = std::fmod(std::fmod(h, 360) + 360, 360);
      out.log.runs[r].columns[m.channels[ci].column] = std::move(col);
    }
    std::vector<double>().swap(value[ci]);
  }
  for (const Channel& c : m.channels) out.log.used_columns.push_back(c.column);
  for (const std::string& u : out.unmapped_variables) out.log.ignored_columns.push_back(u);

  std::string s = fmt::format("{}: read through {} ({} grid, {} s; gaps over {} s end a run)\n", lf,
      m.file, m.alog ? "alog" : "CSV", m.grid_s, m.max_gap_s);
  for (const MappedChannel& c : out.channels)
    s += fmt::format("  {:<22} <- {} ({}): {} samples, every {:.3g} s{}\n", c.column, c.variable, c.unit,
        c.samples, c.median_interval_s,
        c.rejected ? fmt::format(", {} empty or NaN dropped", c.rejected) : "");
  s += fmt::format("  {} run(s):", out.log.runs.size());
  for (const TrialsLogRun& r : out.log.runs)
    s += fmt::format(" {:.1f}-{:.1f} s", r.columns.at("t_s").front(), r.columns.at("t_s").back());
  s += "\n";
  if (!dropped.empty()) s += "  stretches too short to use:" + dropped + "\n";
  if (!out.unmapped_variables.empty())
    s += fmt::format("  {} variable(s) not mapped (ignored)\n", out.unmapped_variables.size());
  out.summary = s;
  return out;
}

}  // namespace simauv
