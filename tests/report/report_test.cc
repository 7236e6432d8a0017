// The report of each kind of run: files exist, the HTML is well formed and self-contained,
// the PNGs are of the stated size, every gnuplot script labels its axes with units; gnuplot
// failures and folders without outputs are errors.
#include "report/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <tuple>
#include <map>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "missions/identification_io.h"
#include "missions/input_error.h"
#include "missions/mission_result_io.h"
#include "missions/schedule_io.h"
#include "missions/simulation_run.h"
#include "missions/study_io.h"
#include "missions/study_risk_io.h"
#include "endurance/risk.h"
#include "endurance/risk_statistics.h"
#include "missions/control_reader.h"
#include "tests/missions/sample_records.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"
#include "tests/missions/tiny_mission.h"

namespace simauv::report {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::ScratchFolder;

bool HaveGnuplot() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

#define SKIP_WITHOUT_GNUPLOT()                                           \
  if (!HaveGnuplot())                                                    \
  GTEST_SKIP() << "gnuplot is not installed (scripts/setup.sh installs " \
                  "gnuplot-nox)"

// --- Synthetic runs, in the formats the commands write ----------------------------------

// A short waypoint mission of the test vehicle, flown and written by the I/O layer as
// `simauv simulate` writes it: a real run folder, not a hand-made one.
void WriteSimulation(const ScratchFolder& f, const std::string& dir) {
  WriteRunFolder(f.dir() / dir, FlyMissionFile(f.Write(dir + ".yaml", testing::TinyMission())));
}

// As `simauv optimize` writes it: through the I/O layer, from a small typed record.
void WriteSchedule(const ScratchFolder& f, const std::string& dir) {
  WriteScheduleRun(f.dir() / dir, testing::SampleScheduleRecord());
}

// A folder as `simauv identify` writes it (missions/identification_io.h) from a typed result
// made here: one logged run (pitch measured 1 + sin, the model 1 deg low before the fit and
// 0.05 deg low after) and two steady rows (rpm and pitch before and after).
void WriteIdentification(const ScratchFolder& f, const std::string& dir) {
  using namespace simauv::identify;
  constexpr double kDeg = 3.14159265358979323846 / 180;
  const fs::path theseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  Identification id;
  id.options.vehicle = "theseus";
  id.options.vehicle_folder = theseus.string();
  id.options.logs = {"trials.csv"};
  id.options.steady = "table.csv";
  id.vehicle_name = "Theseus";
  id.corrected = ReadVehicle(theseus);
  id.corrected.mass.cg_m(0) += 0.004;
  id.calibrated = {{"cg_x", "test: cg_x (sigma 0.0001) m"}};
  FittedParameter cg;
  cg.label = "cg_x", cg.unit = "m", cg.value = id.corrected.mass.cg_m(0), cg.sigma = 1e-4;
  LoggedRun run;
  run.label = "trials.csv";
  RunResiduals before, after;
  before.label = after.label = run.label;
  for (int k = 0; k < 100; ++k) {
    run.t_s.push_back(k);
    run.y[kChPitch].push_back((std::sin(k / 9.0) + 1) * kDeg);
    before.r[kChPitch].push_back(-1.0 * kDeg);
    after.r[kChPitch].push_back(-0.05 * kDeg);
  }
  before.t_s = after.t_s = run.t_s;
  LogIdentification L;
  L.runs = 1;
  L.sources = "trials.csv";
  L.search.before.residuals = {before};
  L.search.final.residuals = {after};
  L.search.before.stats[kChPitch] = {100, 1.0 * kDeg, -1.0 * kDeg};
  L.search.final.stats[kChPitch] = {100, 0.05 * kDeg, -0.05 * kDeg};
  L.search.before.run_stats = {L.search.before.stats};
  L.search.final.run_stats = {L.search.final.stats};
  L.search.base.parameters = L.search.final.parameters = {cg};
  id.logs = L;
  SteadyIdentification S;
  S.source = "table.csv";
  for (const auto& [speed, rpm, pitch] : {std::tuple{1.5, 170.0, 1.1}, std::tuple{2.0, 226.0, 0.9}}) {
    SteadyRowResult r;
    r.label = "row";
    r.speed_measured = r.speed_fitted = speed;
    r.rpm_measured = rpm, r.rpm_before = rpm - 4, r.rpm_after = rpm - 0.3;
    r.pitch_measured = pitch * kDeg, r.pitch_before = (pitch - 0.8) * kDeg,
    r.pitch_after = (pitch - 0.05) * kDeg;
    r.speed_sigma = 0.02, r.rpm_sigma = 2, r.pitch_sigma = 0.15 * kDeg;
    S.search.final.rows.push_back(r);
  }
  S.search.final.errors = {{"rpm", "rpm", 3.5, -3.5, 0.4, -0.3, 2}};
  S.search.base.parameters = S.search.final.parameters = {cg};
  id.steady = S;
  simauv::WriteIdentification(f.dir() / dir, id, {run});
}

// As `simauv endurance` writes it: through the I/O layer, from a small typed record (two
// batteries over four speeds, one optimal-speed case, one confirmed case).
void WriteEndurance(const ScratchFolder& f, const std::string& dir) {
  WriteStudyRun(f.dir() / dir, testing::SampleStudyRecord());
}

// A risk study as `simauv endurance` writes it, run for real on Theseus: 2.0 m/s (and, with
// `speeds`, more) through still water, 250 kWh nominal with a normal capacity (sd 10 kWh) and
// a uniform state of health, Sobol on.  Returns the plans' quick-model range per kWh.
std::vector<double> WriteRiskStudy(
    const ScratchFolder& f, const std::string& dir, const std::vector<double>& speeds, double route_km) {
  const fs::path theseus = fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(theseus);
  const ControllerGains gains = ReadControllerGains(theseus, v);
  StudyFile sf;
  sf.vehicle = "theseus";
  sf.vehicle_folder = theseus;
  sf.file = f.dir() / (dir + ".yaml");
  endurance::Study& s = sf.study;
  s.options.name = "risk report test";
  s.options.route_length_m = route_km * 1e3;
  for (double speed : speeds) {
    endurance::CaseSpec c;
    c.capacity_kWh = 250;
    c.hotel_W = 2000;
    c.stw_mps = speed;
    c.label = fmt::format("{:.1f} m/s", speed);
    c.series = "plan";
    s.cases.push_back(c);
  }
  endurance::Uncertainty u;
  u.seed = 5;
  u.samples = 400;
  u.sobol = true;
  endurance::Distribution cap;
  cap.sd = 10;
  u.capacity_kWh = cap;
  endurance::Distribution health;
  health.law = endurance::Law::kUniform;
  health.min = 0.9, health.max = 1.0;
  u.capacity_fraction = health;
  s.uncertainty = u;
  endurance::RunOptions ro;
  ro.threads = 1;
  const endurance::StudyReport report = endurance::RunStudyReport(v, gains, s, ro);
  endurance::RiskRunOptions rr;
  rr.threads = 1;
  const std::vector<endurance::RiskSample> samples =
      endurance::RunRiskSamples(v, gains, s, report.result, rr);
  const endurance::RiskResult risk = endurance::SummarizeRisk(s, report.result, samples);
  WriteStudyRun(f.dir() / dir, MakeStudyRecord(sf, v, report));
  WriteRiskRun(f.dir() / dir, sf, risk, samples);
  std::vector<double> k;
  for (const endurance::CaseResult& c : report.result.cases) k.push_back(c.quick.range_m / 1e3 / 250.0);
  return k;
}

// --- Checks -----------------------------------------------------------------------------

// Well formed: every tag closed in order (void elements excepted), one <html>, text escaped,
// every <img> self-contained with alt text.  Returns the number of images.
int ExpectWellFormedHtml(const std::string& html) {
  static const std::set<std::string> kVoid = {"meta", "img", "br", "hr", "link", "input"};
  std::vector<std::string> stack;
  int html_tags = 0, images = 0;
  std::size_t i = 0;
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  i = html.find('>') + 1;
  while (i < html.size()) {
    const std::size_t lt = html.find('<', i);
    const std::string text = html.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
    // Text holds no markup characters but entities.
    EXPECT_EQ(text.find('>'), std::string::npos) << text.substr(0, 80);
    for (std::size_t a = text.find('&'); a != std::string::npos; a = text.find('&', a + 1))
      EXPECT_TRUE(std::regex_search(text.substr(a, 8), std::regex("^&(amp|lt|gt|quot|#39);")))
          << text.substr(a, 20);
    if (lt == std::string::npos) break;
    // A tag: <name attr="value" ...> or </name> or <name ... />; values hold no < > or ".
    const std::size_t gt = html.find('>', lt);
    if (gt == std::string::npos) {
      ADD_FAILURE() << "unterminated tag at " << lt;
      return images;
    }
    std::string inner = html.substr(lt + 1, gt - lt - 1);
    EXPECT_EQ(inner.find('<'), std::string::npos) << "'<' inside a tag at " << lt;
    const bool closing = !inner.empty() && inner[0] == '/';
    if (closing) inner.erase(0, 1);
    const bool self = !inner.empty() && inner.back() == '/';
    if (self) inner.pop_back();
    const std::size_t name_end = inner.find_first_of(" \n");
    const std::string name = inner.substr(0, name_end);
    const std::string attrs = name_end == std::string::npos ? "" : inner.substr(name_end);
    EXPECT_TRUE(std::regex_match(name, std::regex("[a-zA-Z][a-zA-Z0-9]*")))
        << "tag name '" << name << "'";
    // Attributes: name="value" pairs, quotes balanced.
    EXPECT_EQ(std::count(attrs.begin(), attrs.end(), '"') % 2, 0) << name << attrs.substr(0, 60);
    if (name == "html" && !closing) ++html_tags;
    if (name == "img") {
      ++images;
      EXPECT_NE(attrs.find(" src=\"data:image/png;base64,"), std::string::npos)
          << "an <img> without a data: URI";
      const std::size_t alt = attrs.find(" alt=\"");
      EXPECT_TRUE(alt != std::string::npos && attrs[alt + 6] != '"') << "an <img> without alt text";
    }
    if (closing) {
      EXPECT_FALSE(stack.empty()) << "</" << name << "> with nothing open";
      if (!stack.empty()) {
        EXPECT_EQ(stack.back(), name) << "</" << name << "> closes <" << stack.back() << ">";
        stack.pop_back();
      }
    } else if (!self && !kVoid.count(name)) {
      stack.push_back(name);
    }
    i = gt + 1;
  }
  EXPECT_TRUE(stack.empty()) << "unclosed <" << (stack.empty() ? "" : stack.back()) << ">";
  EXPECT_EQ(html_tags, 1);
  return images;
}

// Width and height from a PNG's IHDR chunk (the first, right after the signature).
void PngSize(const fs::path& png, int* width, int* height) {
  const std::string b = ReadText(png);
  ASSERT_GE(b.size(), 24u) << png;
  ASSERT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  ASSERT_EQ(b.substr(12, 4), "IHDR") << png;
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(b[at]) << 24) | (static_cast<unsigned char>(b[at + 1]) << 16) |
           (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
  };
  *width = static_cast<int>(be32(16));
  *height = static_cast<int>(be32(20));
}

void ExpectValidReport(const ReportResult& r, RunKind kind, std::size_t min_figures) {
  EXPECT_EQ(r.kind, kind);
  ASSERT_TRUE(fs::is_regular_file(r.html));
  ASSERT_TRUE(fs::is_regular_file(r.markdown));
  ASSERT_TRUE(fs::is_regular_file(r.manifest));
  EXPECT_GE(r.figures.size(), min_figures);
  const std::string html = ReadText(r.html);
  EXPECT_EQ(ExpectWellFormedHtml(html), static_cast<int>(r.figures.size()));
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(r.manifest));
  ASSERT_EQ(manifest["figures"].size(), r.figures.size());
  const std::string md = ReadText(r.markdown);
  for (const auto& f : manifest["figures"]) {
    const std::string name = f["name"];
    const fs::path png = r.figures_dir / f["png"].get<std::string>(),
                   svg = r.figures_dir / f["svg"].get<std::string>();
    const fs::path gp = r.figures_dir / f["script"].get<std::string>();
    ASSERT_TRUE(fs::is_regular_file(png)) << png;
    EXPECT_GT(fs::file_size(png), 1000u) << png;
    int w = 0, h = 0;
    PngSize(png, &w, &h);
    EXPECT_EQ(w, f["width_px"].get<int>()) << name;
    EXPECT_EQ(h, f["height_px"].get<int>()) << name;
    // The HTML states the same size.
    EXPECT_NE(html.find("width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) + "\""),
        std::string::npos);
    ASSERT_TRUE(fs::is_regular_file(svg)) << svg;
    EXPECT_NE(ReadText(svg).find("<svg"), std::string::npos) << svg;
    const std::string script = ReadText(gp);
    EXPECT_TRUE(std::regex_search(script, std::regex(R"(\nset xlabel '[^'\n]*\([^()'\n]+\)')"))) << name;
    EXPECT_TRUE(std::regex_search(script, std::regex(R"(\nset ylabel '[^'\n]*\([^()'\n]+\)')"))) << name;
    EXPECT_TRUE(std::regex_search(script, std::regex(R"(\nset title '[^'\n]+')"))) << name;
    EXPECT_NE(script.find("title '"), std::string::npos) << name << ": no legend entry";
    for (const auto& d : f["data"])
      EXPECT_TRUE(fs::is_regular_file(r.figures_dir / d.get<std::string>())) << d;
    EXPECT_NE(md.find("(figures/" + name + ".png)"), std::string::npos) << name;
  }
}

// The value of row `key` of a Markdown key / value table, "" if absent.
std::string MdValue(const std::string& md, const std::string& key) {
  const std::string start = "| " + key + " | ";
  const std::size_t at = md.find(start);
  if (at == std::string::npos) return "";
  const std::size_t from = at + start.size();
  return md.substr(from, md.find(" |", from) - from);
}

// timeseries.csv as columns by name (simauv's own CSV: one header line, numbers).
std::map<std::string, std::vector<double>> CsvColumns(const fs::path& csv) {
  std::istringstream in(ReadText(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::stringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string cell;
    for (std::size_t k = 0; k < names.size() && std::getline(r, cell, ','); ++k)
      cols[names[k]].push_back(cell.empty() ? NAN : std::stod(cell));
  }
  return cols;
}

// Rewrites timeseries.csv with the named columns multiplied by factors (a longer, larger run
// of the same shape: the axes' units are what is tested).
void ScaleColumns(const fs::path& csv, const std::map<std::string, double>& factors) {
  std::istringstream in(ReadText(csv));
  std::string header, line;
  std::getline(in, header);
  std::vector<double> f;
  for (std::stringstream h(header); std::getline(h, line, ',');)
    f.push_back(factors.count(line) ? factors.at(line) : 1.0);
  std::ostringstream out;
  out << header << "\n";
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::string cell;
    for (std::size_t k = 0; std::getline(r, cell, ','); ++k)
      out << (k ? "," : "")
          << (f[k] == 1.0 || cell.empty() ? cell : fmt::format("{:.9g}", std::stod(cell) * f[k]));
    out << "\n";
  }
  std::ofstream(csv, std::ios::binary) << out.str();
}

TEST(Report, SimulationShowsTheFigure3PanelsAsOneGrid) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  WriteSimulation(f, "run");
  const ReportResult r = RenderReport(f.dir() / "run", f.dir() / "run" / "report");
  ExpectValidReport(r, RunKind::kSimulation, 1);
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_EQ(r.figures[0].spec.name, "sim_figure3");
  // One PNG of eight panels: the paper's six, energy and state of charge.
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(r.manifest));
  EXPECT_EQ(manifest["figures"][0]["panels"].get<int>(), 8);
  const std::string script = ReadText(r.figures_dir / "sim_figure3.gp");
  for (const char* panel : {"(a) Speed over ground", "(b) Track over ground", "(c) Propeller speed",
           "(d) Pitch", "(e) Depth", "(f) Roll", "(g) Energy used", "(h) State of charge"})
    EXPECT_NE(script.find(std::string("set title '") + panel + "'"), std::string::npos) << panel;
  // A 300 s run: time in seconds, a 150 m track in metres, the sea surface on the depth panel.
  EXPECT_NE(script.find("set xlabel 'time (s)'"), std::string::npos);
  EXPECT_NE(script.find("set xlabel 'east (m)'"), std::string::npos);
  EXPECT_NE(script.find("title 'sea surface'"), std::string::npos);
  // The mission's two waypoints are drawn on the track, from the stored configuration.
  const std::string waypoints = ReadText(r.figures_dir / "waypoints.dat");
  EXPECT_EQ(std::count(waypoints.begin(), waypoints.end(), '\n'), 2) << waypoints;

  // The summary at the top against the logged time history, computed here independently:
  // the distance over ground is the integral of the logged speed over ground (trapezoids at
  // the 1 s output interval), the energy the last logged energy, the mean speed their ratio.
  const std::string md = ReadText(r.markdown);
  EXPECT_LT(md.find("| at a glance | value |"), md.find("<details>")) << "the summary comes first";
  EXPECT_EQ(MdValue(md, "waypoints reached"), "2 of 2");
  auto cols = CsvColumns(f.dir() / "run" / "timeseries.csv");
  const auto& t = cols["t_s"];
  const auto& sog = cols["sog_mps"];
  ASSERT_GT(t.size(), 10u);
  double distance = 0;
  for (std::size_t k = 1; k < t.size(); ++k) distance += 0.5 * (sog[k] + sog[k - 1]) * (t[k] - t[k - 1]);
  const double shown = std::stod(MdValue(md, "distance over ground"));  // "152 m"
  EXPECT_NEAR(shown, distance, 1 + 0.01 * distance);
  EXPECT_NE(MdValue(md, "distance over ground").find(" m"), std::string::npos);
  const double duration = t.back() - t.front();
  EXPECT_NEAR(
      std::stod(MdValue(md, "mean speed over ground")), distance / duration, 0.01 * distance / duration);
  EXPECT_NEAR(std::stod(MdValue(md, "energy used")), cols["energy_Wh"].back() / 1e3, 0.0015);
  const std::string soc = MdValue(md, "state of charge");
  EXPECT_NE(soc.find(fmt::format("{:.1f} % at the end", 100 * cols["soc"].back())), std::string::npos)
      << soc;
  const double max_depth = *std::max_element(cols["depth_m"].begin(), cols["depth_m"].end());
  EXPECT_NEAR(std::stod(MdValue(md, "max depth")), max_depth, 0.051);
  EXPECT_EQ(MdValue(md, "surfacings"), "none");
}

TEST(Report, ALongRunIsPlottedInHoursAndKilometres) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  WriteSimulation(f, "run");
  // The same run stretched 200 times in time (105 s -> 5.8 h) and 100 times in space (> 5 km).
  ScaleColumns(f.dir() / "run" / "timeseries.csv", {{"t_s", 200}, {"north_m", 100}, {"east_m", 100}});
  const ReportResult r = RenderReport(f.dir() / "run", f.dir() / "run" / "report");
  ExpectValidReport(r, RunKind::kSimulation, 1);
  const std::string script = ReadText(r.figures_dir / "sim_figure3.gp");
  EXPECT_NE(script.find("set xlabel 'time (h)'"), std::string::npos);
  EXPECT_EQ(script.find("set xlabel 'time (s)'"), std::string::npos);
  EXPECT_NE(script.find("set xlabel 'east (km)'"), std::string::npos);
  EXPECT_NE(script.find("set ylabel 'north (km)'"), std::string::npos);
  // The plotted time is the logged time in hours: the last row's first column.
  const auto cols = CsvColumns(f.dir() / "run" / "timeseries.csv");
  std::istringstream dat(ReadText(r.figures_dir / "timeseries.dat"));
  std::string line, last;
  while (std::getline(dat, line))
    if (!line.empty() && line[0] != '#') last = line;
  EXPECT_NEAR(std::stod(last), cols.at("t_s").back() / 3600, 1e-4) << last;
  EXPECT_GT(cols.at("t_s").back(), 3 * 3600);
}

TEST(Report, OpenLoopSimulationShowsItsTrimAndNoWaypoints) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  PilotInputs in;
  in.vehicle = "minimal";
  in.vehicle_folder = fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal";
  in.duration_s = 30;
  in.start_stw_mps = 1.5;
  in.depth_m = 10;
  WriteRunFolder(f.dir() / "pilot", FlyPilotInputs(in));
  const ReportResult r = RenderReport(f.dir() / "pilot", f.dir() / "pilot" / "report");
  ExpectValidReport(r, RunKind::kSimulation, 1);
  EXPECT_FALSE(fs::exists(r.figures_dir / "waypoints.dat"));
  const std::string md = ReadText(r.markdown);
  EXPECT_NE(md.find("## minimal: open loop"), std::string::npos) << md;
  EXPECT_NE(md.find("| initial trim | 1.5 m/s"), std::string::npos) << md;
}

TEST(Report, ScheduleShowsSpeedAndStateOfChargeAlongTheRoute) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  WriteSchedule(f, "opt");
  const ReportResult r = RenderReport(f.dir() / "opt", f.dir() / "out");
  ExpectValidReport(r, RunKind::kSchedule, 1);
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_EQ(r.figures[0].spec.name, "schedule_grid");
  EXPECT_EQ(r.figures[0].spec.panels, 4);  // speed, state of charge, power, rpm
  // The page's data: the state of charge in percent against km, as the record has it.
  const std::string dat = ReadText(r.figures_dir / "schedule.dat");
  EXPECT_NE(dat.find("\n200 2.1 1.9 "), std::string::npos) << dat.substr(dat.size() - 120);

  // The summary against the record's nodes, summed here: 50 steps of 4 km, the first 24 at
  // 2.0 m/s over ground (1.8 through the water), the other 26 at 1.9 (2.1).
  const std::string md = ReadText(r.markdown);
  EXPECT_LT(md.find("| at a glance | value |"), md.find("<details>"));
  const double T = 24 * 4000 / 2.0 + 26 * 4000 / 1.9;                  // s
  const double water = 24 * 4000 / 2.0 * 1.8 + 26 * 4000 / 1.9 * 2.1;  // m through the water
  EXPECT_EQ(MdValue(md, "range (planned)"), "200.00 km");
  EXPECT_NEAR(std::stod(MdValue(md, "time")), T / 3600, 0.006);
  EXPECT_NEAR(std::stod(MdValue(md, "mean speed over ground")), 200e3 / T, 0.0006);
  // The trapezoids between nodes smear the one step where the speed changes: within 0.2 %.
  EXPECT_NEAR(std::stod(MdValue(md, "mean speed through the water")), water / T, 0.002 * water / T);
  EXPECT_NEAR(std::stod(MdValue(md, "energy used")), 3100 * T / 3.6e6, 0.006);
}

TEST(Report, IdentificationShowsMeasuredAgainstModelBeforeAndAfter) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  WriteIdentification(f, "id");
  const ReportResult r = RenderReport(f.dir() / "id", f.dir() / "id" / "report");
  // RMS ratio bars (the fit, the steady fit), the channel grid, the steady rows' grid.
  ExpectValidReport(r, RunKind::kIdentification, 4);
  std::map<std::string, int> panels;
  const nlohmann::json manifest = nlohmann::json::parse(ReadText(r.manifest));
  for (const auto& g : manifest["figures"])
    panels[g["name"].get<std::string>()] = g["panels"].get<int>();
  for (const char* n :
      {"identify_rms", "identify_rms_steady", "identify_channels", "identify_steady_rows"})
    EXPECT_TRUE(panels.count(n)) << n;
  EXPECT_EQ(panels["identify_channels"], 1);     // the one logged channel, pitch
  EXPECT_EQ(panels["identify_steady_rows"], 2);  // rpm and pitch against speed
  // The before/after series are the written values: pitch measured 1 + sin, the model 1 deg
  // low before the fit and 0.05 deg low after (columns t, run, measured, before, after).
  const std::string data = ReadText(r.figures_dir / "predictions.dat");
  EXPECT_NE(data.find("\n0 0 1 0 0.95\n"), std::string::npos) << data.substr(0, 200);
  const std::string grid = ReadText(r.figures_dir / "identify_channels.gp");
  for (const char* c : {"using 1:3 ", "using 1:4 ", "using 1:5 "})
    EXPECT_NE(grid.find(c), std::string::npos) << c;
  // The steady rows with their one-sigma error bars from the table.
  const std::string steady = ReadText(r.figures_dir / "identify_steady_rows.dat");
  EXPECT_NE(steady.find("\n1.5 170 166 169.7 1.1 0.3 1.05 0.02 2 0.15\n"), std::string::npos) << steady;
  EXPECT_NE(
      ReadText(r.figures_dir / "identify_steady_rows.gp").find("with xyerrorbars"), std::string::npos);

  // The tables: fitted value with its sigma, the residuals before and after (1 and 0.05 deg).
  const std::string md = ReadText(r.markdown);
  EXPECT_LT(md.find("| at a glance | value |"), md.find("### Fitted values"))
      << "the summary comes first";
  const double cg_x =
      ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus").mass.cg_m(0) + 0.004;
  EXPECT_NE(md.find(fmt::format("| cg_x | {:.6g} | 0.0001 | m |", cg_x)), std::string::npos) << md;
  EXPECT_NE(md.find("| pitch (deg) | 1 | 0.05 | -95.0 % |"), std::string::npos) << md;
  EXPECT_EQ(MdValue(md, "channels improved"), "1 of 1");
}

TEST(Report, EnduranceShowsRangeAgainstSpeedAndTheEnduranceContour) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  WriteEndurance(f, "end");
  const ReportResult r = RenderReport(f.dir() / "end", f.dir() / "end" / "report");
  ExpectValidReport(r, RunKind::kEndurance, 4);
  std::set<std::string> names;
  for (const RenderedFigure& g : r.figures) names.insert(g.spec.name);
  EXPECT_TRUE(names.count("endurance_range"));
  EXPECT_TRUE(names.count("endurance_contour"));
  // The design point is drawn and named in the legend.
  const std::string script = ReadText(r.figures_dir / "endurance_range.gp");
  EXPECT_NE(script.find("design point 2.0 m/s, 450 km"), std::string::npos);
  EXPECT_NE(ReadText(r.figures_dir / "endurance_contour.gp").find("set cblabel 'endurance (h)'"),
      std::string::npos);
  // The summary's counts are the record's.
  const StudyRecord rec = testing::SampleStudyRecord();
  const std::string md = ReadText(r.markdown);
  EXPECT_LT(md.find("| at a glance | value |"), md.find("<details>"));
  EXPECT_EQ(MdValue(md, "cases"),
      fmt::format("{}: {} ok, {} infeasible, {} failed", rec.cases, rec.ok, rec.infeasible, rec.failed));
  int meets = 0;
  for (const auto& c : rec.design_point->at_design_speed) meets += c.feasible && c.meets_design_range;
  EXPECT_NE(
      MdValue(md, "design point")
          .find(fmt::format("met by {} of {} series", meets, rec.design_point->at_design_speed.size())),
      std::string::npos)
      << MdValue(md, "design point");
}

TEST(Report, EnduranceRiskShowsTheRangeDistributionTheRiskAgainstSpeedAndTheSensitivity) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  const double route_km = 520;
  const std::vector<double> k = WriteRiskStudy(f, "risk", {1.6, 2.0, 2.4}, route_km);
  const ReportResult r = RenderReport(f.dir() / "risk", f.dir() / "risk" / "report");
  std::set<std::string> names;
  for (const RenderedFigure& g : r.figures) names.insert(g.spec.name);
  for (const char* n : {"risk_range", "risk_histogram", "risk_reserve", "risk_sensitivity"})
    EXPECT_TRUE(names.count(n)) << n;
  const StoredRisk stored = ReadRiskRun(f.dir() / "risk");
  ASSERT_EQ(stored.plans.size(), 3u);
  // The histograms: every sample counted once (the shares add up to 100 %), and each one's
  // mean is the analytic mean of the range, k 250 kWh x E[health] = k 250 x 0.95 (range is
  // the product k C h of independent inputs), within 4 sampling errors and half a bin.
  const std::string data = ReadText(r.figures_dir / "risk_histogram.dat");
  std::istringstream in(data);
  std::string line;
  double width = 0;
  std::vector<std::pair<double, double>> sums;  // per block: share, share x centre
  std::vector<double> block_speed;
  while (std::getline(in, line)) {
    if (line.rfind("# range histograms", 0) == 0) {
      width = std::stod(line.substr(line.find("in the ") + 7));
    } else if (line.rfind("# index", 0) == 0) {
      sums.push_back({0, 0});
      block_speed.push_back(std::stod(line.substr(line.find(": ") + 2)));
    } else if (!line.empty() && line[0] != '#') {
      std::istringstream row(line);
      double centre = 0, share = 0;
      row >> centre >> share;
      sums.back().first += share;
      sums.back().second += share * centre;
    }
  }
  ASSERT_GT(width, 0);
  ASSERT_EQ(sums.size(), 3u);  // slowest, design (none: the most likely to keep the reserve), fastest
  for (std::size_t b = 0; b < sums.size(); ++b) {
    EXPECT_NEAR(sums[b].first, 100, 1e-6);
    std::size_t plan = 0;
    while (plan < stored.plans.size() && std::abs(stored.plans[plan].stw_mps - block_speed[b]) > 1e-6)
      ++plan;
    ASSERT_LT(plan, stored.plans.size());
    const double cv_c = 10.0 / 250, cv_h = (0.1 / std::sqrt(12.0)) / 0.95;
    const double mean = k[plan] * 250 * 0.95;
    const double sd = mean * std::sqrt((1 + cv_c * cv_c) * (1 + cv_h * cv_h) - 1);
    EXPECT_NEAR(sums[b].second / 100, mean, 4 * sd / std::sqrt(400.0) + width / 2) << block_speed[b];
  }
  // P(reserve kept) at each speed: P(k C h >= route) of the two independent laws, integrated
  // over h ~ U(0.9, 1) by the midpoint rule, within 3 stated sampling errors.
  for (std::size_t p = 0; p < stored.plans.size(); ++p) {
    double expected = 0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
      const double h = 0.9 + 0.1 * (i + 0.5) / n;
      expected += (1 - endurance::NormalCdf((route_km / (k[p] * h) - 250) / 10)) / n;
    }
    EXPECT_NEAR(
        stored.plans[p].p_reserve_kept, expected, 3 * stored.plans[p].p_reserve_kept_error + 1e-3)
        << stored.plans[p].stw_mps;
  }
  // The summary leads with the risk figures the files hold: the best speed's probability.
  const StoredRiskPlan* best = &stored.plans[0];
  for (const StoredRiskPlan& p : stored.plans)
    if (p.p_reserve_kept > best->p_reserve_kept) best = &p;
  const std::string md = ReadText(r.markdown);
  const std::string row = MdValue(md, "risk: P(reserve kept), best speed");
  EXPECT_EQ(row.rfind(fmt::format("{:.1f}\u00a0±\u00a0{:.1f}\u00a0% at {:.2f} m/s",
                          100 * best->p_reserve_kept, 100 * best->p_reserve_kept_error, best->stw_mps),
                0),
      0u)
      << row;
  EXPECT_LT(md.find("risk: P(reserve kept)"), md.find("<details>"));
  // The sensitivity bars are the focus plan's Sobol indices, capacity and health both ranked.
  const std::string sens = ReadText(r.figures_dir / "risk_sensitivity.dat");
  EXPECT_NE(sens.find("\"battery capacity\""), std::string::npos) << sens;
  EXPECT_NE(sens.find("\"state of health\""), std::string::npos) << sens;
  EXPECT_NE(
      ReadText(r.figures_dir / "risk_sensitivity.gp").find("first-order Sobol S1"), std::string::npos);
}

TEST(Report, EnduranceRiskOfOneSpeedSaysThereIsNoCurveAgainstSpeed) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  WriteRiskStudy(f, "one", {2.0}, 520);
  const ReportResult r = RenderReport(f.dir() / "one", f.dir() / "one" / "report");
  std::set<std::string> names;
  for (const RenderedFigure& g : r.figures) names.insert(g.spec.name);
  EXPECT_TRUE(names.count("risk_histogram"));
  EXPECT_TRUE(names.count("risk_sensitivity"));
  EXPECT_FALSE(names.count("risk_reserve"));
  EXPECT_NE(MdValue(ReadText(r.markdown), "risk: P(reserve kept)").find("one speed in this study"),
      std::string::npos);
}

TEST(Report, AFolderWithoutOutputsIsBadInput) {
  ScratchFolder f;
  f.Write("empty/notes.txt", "nothing");
  EXPECT_THROW(RenderReport(f.dir() / "empty", f.dir() / "out"), InputError);
  EXPECT_THROW(RenderReport(f.dir() / "absent", f.dir() / "out"), InputError);
}

TEST(Report, AMissingGnuplotIsAnError) {
  ScratchFolder f;
  WriteSchedule(f, "opt");
  ReportOptions o;
  o.gnuplot = (f.dir() / "no-such-gnuplot").string();
  EXPECT_THROW(RenderReport(f.dir() / "opt", f.dir() / "out", o), GnuplotError);
}

TEST(Report, AFailingGnuplotScriptIsAnErrorWithItsMessage) {
  SKIP_WITHOUT_GNUPLOT();
  ScratchFolder f;
  FigureSpec s;
  s.name = "broken";
  s.title = "A figure that cannot be drawn";
  s.xlabel = "x (m)";
  s.ylabel = "y (m)";
  s.alt = "nothing";
  s.commands = "plot 'no-such-file.dat' using 1:2 title 'absent'\n";
  try {
    RenderFigure(f.dir(), s);
    FAIL() << "expected GnuplotError";
  } catch (const GnuplotError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-file.dat"), std::string::npos) << e.what();
  }
}

TEST(Report, FiguresWithoutUnitsOnTheirAxesAreRejected) {
  FigureSpec s;
  s.name = "f";
  s.title = "t";
  s.xlabel = "time";
  s.ylabel = "depth (m)";
  s.alt = "a";
  s.commands = "plot x";
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("no unit"), std::string::npos) << why;
  s.xlabel = "time (s)";
  EXPECT_TRUE(s.IsValid(&why)) << why;
}

}  // namespace
}  // namespace simauv::report
