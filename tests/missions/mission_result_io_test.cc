// summary.json written from a flown run and read back: the same figures to the written
// precision; a damaged file names itself and the key.
#include "missions/mission_result_io.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "missions/input_error.h"
#include "missions/time_series_log.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::ReadText;
using testing::ScratchFolder;

constexpr double kDeg = 180.0 / M_PI;

fs::path Fixture() { return fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal"; }

// Level at 4 m, ordered to 14 m at 20 s and back to 4 m at 100 s; a level window from 150 s.
std::string DiveMission() {
  return fmt::format(R"(name: io_test
vehicle: {}
origin: {{latitude_deg: 45.0, longitude_deg: -63.0}}
start: {{north_m: 0, east_m: 0, depth_m: 4, heading_deg: 0, stw_mps: 1.5}}
navigation:
  mode: pilot
  schedule:
    - {{t_s: 0, depth_m: 4, heading_deg: 0, sog_mps: 1.5}}
    - {{t_s: 20, depth_m: 14}}
    - {{t_s: 100, depth_m: 4}}
output: {{interval_s: 1}}
stop: {{max_time_s: 200}}
analysis:
  dive_climb: {{}}
  steady: {{from_s: 150}}
)",
      Fixture().string());
}

// A value written with `decimals` decimals reads back within half its last digit.
double Half(int decimals) { return 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9); }

struct Written {
  ScratchFolder scratch;
  fs::path folder;
  MissionRun run;
};

// Flown once for all the tests (a fraction of a second), removed at exit.
const Written& MissionFolder() {
  static Written w;
  static const bool flown = [] {
    w.folder = w.scratch.dir() / "run";
    w.run = FlyMissionFile(w.scratch.Write("io_test.yaml", DiveMission()));
    WriteRunFolder(w.folder, w.run);
    return true;
  }();
  (void)flown;
  return w;
}

TEST(MissionResultIo, MissionSummaryReadsBackToTheWrittenPrecision) {
  const Written& w = MissionFolder();
  const RunSummary& a = w.run.summary;
  ASSERT_TRUE(a.ok) << a.stop_reason << ": " << a.message;
  const StoredSimulation s = ReadSimulationSummary(w.folder / "summary.json");
  const RunSummary& b = s.summary;
  EXPECT_EQ(s.kind, "simulation");
  EXPECT_FALSE(s.open_loop);
  EXPECT_EQ(s.status, "done");
  EXPECT_EQ(s.name, "io_test");
  EXPECT_EQ(s.vehicle, w.run.vehicle.name);
  EXPECT_EQ(s.navigation_mode, "pilot");
  EXPECT_EQ(b.stop_reason, a.stop_reason);
  EXPECT_TRUE(b.ok);
  EXPECT_NEAR(b.duration_s, a.duration_s, Half(3));
  EXPECT_NEAR(b.distance_over_ground_m, a.distance_over_ground_m, Half(2));
  EXPECT_NEAR(b.distance_through_water_m, a.distance_through_water_m, Half(2));
  EXPECT_NEAR(b.final_state.energy_J, a.final_state.energy_J, 3600 * Half(3));
  EXPECT_NEAR(b.final_state.soc, a.final_state.soc, Half(6));
  EXPECT_NEAR(b.final_state.north_m, a.final_state.north_m, Half(2));
  EXPECT_NEAR(b.final_state.depth_m, a.final_state.depth_m, Half(3));
  EXPECT_NEAR(b.final_state.fore_kg, a.final_state.fore_kg, Half(3));
  ASSERT_TRUE(s.final_position_geo.has_value());
  EXPECT_EQ(b.waypoints_reached, -1);
  const RunExtremes &ea = a.extremes, &eb = b.extremes;
  EXPECT_NEAR(eb.max_depth_m, ea.max_depth_m, Half(3));
  EXPECT_NEAR(eb.min_depth_m, ea.min_depth_m, Half(3));
  EXPECT_NEAR(eb.min_pitch_rad, ea.min_pitch_rad, Half(3) / kDeg);
  EXPECT_NEAR(eb.max_pitch_rad, ea.max_pitch_rad, Half(3) / kDeg);
  EXPECT_NEAR(eb.max_abs_pitch_rad, ea.max_abs_pitch_rad, Half(3) / kDeg);
  EXPECT_NEAR(eb.max_abs_roll_rad, ea.max_abs_roll_rad, Half(3) / kDeg);
  EXPECT_NEAR(eb.max_abs_cross_track_m, ea.max_abs_cross_track_m, Half(3));
  EXPECT_NEAR(eb.max_plane_rate_radps.value, ea.max_plane_rate_radps.value, Half(3) / kDeg);
  EXPECT_EQ(eb.max_plane_rate_radps.plane, ea.max_plane_rate_radps.plane);
  EXPECT_EQ(eb.max_plane_angle_rad.plane, ea.max_plane_angle_rad.plane);
  ASSERT_TRUE(a.dive_climb && b.dive_climb);
  EXPECT_TRUE(a.dive_climb->metrics.valid) << a.dive_climb->metrics.message;
  EXPECT_EQ(b.dive_climb->metrics.valid, a.dive_climb->metrics.valid);
  EXPECT_EQ(b.dive_climb->orders_from_run, a.dive_climb->orders_from_run);
  EXPECT_DOUBLE_EQ(b.dive_climb->dive_order_s, a.dive_climb->dive_order_s);
  if (a.dive_climb->metrics.valid) {
    EXPECT_NEAR(b.dive_climb->metrics.dive_rate_mps, a.dive_climb->metrics.dive_rate_mps, Half(4));
    EXPECT_NEAR(b.dive_climb->metrics.climb_rate_mps, a.dive_climb->metrics.climb_rate_mps, Half(4));
    EXPECT_NEAR(b.dive_climb->metrics.dive_trajectory_rad, a.dive_climb->metrics.dive_trajectory_rad,
        Half(3) / kDeg);
  } else {
    EXPECT_EQ(b.dive_climb->metrics.message, a.dive_climb->metrics.message);
  }
  ASSERT_TRUE(a.steady && b.steady);
  EXPECT_EQ(b.steady->samples, a.steady->samples);
  EXPECT_TRUE(std::isinf(b.steady->to_s));  // "to the end", written as null
  EXPECT_NEAR(b.steady->sog_mps, a.steady->sog_mps, Half(4));
  EXPECT_NEAR(b.steady->rpm, a.steady->rpm, Half(3));
  EXPECT_EQ(b.integrator.steps, a.integrator.steps);
  EXPECT_EQ(b.integrator.rhs_evals, a.integrator.rhs_evals);
  EXPECT_EQ(b.controller_ticks, a.controller_ticks);
  EXPECT_NE(s.configuration_text.find("\"mission_file\""), std::string::npos);
}

TEST(MissionResultIo, TimeSeriesReadsBackOneRowPerSample) {
  const Written& w = MissionFolder();
  const CsvTable t = ReadTimeSeries(w.folder / "timeseries.csv");
  ASSERT_EQ(t.rows.size(), w.run.result.samples.size());
  EXPECT_EQ(t.columns, TimeSeriesColumns(w.run.vehicle, {true, true}));
  EXPECT_EQ(ReadSummaryKind(w.folder / "summary.json"), std::optional<std::string>("simulation"));
}

TEST(MissionResultIo, PilotSummaryReadsBackWithItsTrim) {
  ScratchFolder scratch;
  PilotInputs in;
  in.vehicle = "minimal";
  in.vehicle_folder = Fixture();
  in.duration_s = 20;
  in.start_stw_mps = 1.5;
  in.depth_m = 10;
  const PilotFlight f = FlyPilotInputs(in);
  ASSERT_EQ(f.result.status, PilotStatus::kDone) << f.result.message;
  WriteRunFolder(scratch.dir() / "pilot", f);
  const StoredSimulation s = ReadSimulationSummary(scratch.dir() / "pilot" / "summary.json");
  EXPECT_TRUE(s.open_loop);
  EXPECT_EQ(s.status, "done");
  ASSERT_TRUE(s.initial_trim.has_value());
  EXPECT_NEAR(s.initial_trim->stw_mps, f.result.trim.stw_mps, Half(4));
  EXPECT_NEAR(s.initial_trim->rpm, f.result.trim.rpm, Half(3));
  EXPECT_NEAR(s.summary.duration_s, 20, Half(3));
  EXPECT_NEAR(s.summary.extremes.max_depth_m, f.result.summary.extremes.max_depth_m, Half(3));
  EXPECT_TRUE(s.waypoints_ne_m.empty());
}

// The message reading the mission folder's summary.json, edited by `edit`, throws.
std::string DamagedMessage(const std::function<void(nlohmann::json*)>& edit, fs::path* file) {
  const Written& w = MissionFolder();
  nlohmann::json j = nlohmann::json::parse(ReadText(w.folder / "summary.json"));
  edit(&j);
  // Beside the intact folder (removed with it), one damaged copy at a time.
  *file = w.scratch.Write("damaged/summary.json", j.dump(2));
  try {
    ReadSimulationSummary(*file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MissionResultIoError, MissingKeyIsNamed) {
  fs::path file;
  const std::string m = DamagedMessage([](nlohmann::json* j) { j->erase("max_depth_m"); }, &file);
  EXPECT_EQ(m, file.string() + ": key 'max_depth_m' is missing: expected a number");
}

TEST(MissionResultIoError, MissingNestedKeyIsNamedByItsPath) {
  fs::path file;
  const std::string m = DamagedMessage([](nlohmann::json* j) { (*j)["steady"].erase("rpm"); }, &file);
  EXPECT_EQ(m, file.string() + ": key 'steady.rpm' is missing: expected a number");
}

TEST(MissionResultIoError, WrongTypeShowsTheValue) {
  fs::path file;
  const std::string m =
      DamagedMessage([](nlohmann::json* j) { (*j)["integrator"]["steps"] = "many"; }, &file);
  EXPECT_EQ(m, file.string() + ": key 'integrator.steps' = \"many\": expected an integer");
}

TEST(MissionResultIoError, AnotherKindIsRefused) {
  fs::path file;
  const std::string m = DamagedMessage([](nlohmann::json* j) { (*j)["kind"] = "endurance"; }, &file);
  EXPECT_EQ(m, file.string() + ": key 'kind' = endurance: expected 'simulation' (simauv simulate)");
}

TEST(MissionResultIoError, TruncatedFileIsInvalidJson) {
  const Written& w = MissionFolder();
  const std::string text = ReadText(w.folder / "summary.json");
  ScratchFolder scratch;
  const fs::path file = scratch.Write("summary.json", text.substr(0, text.size() / 2));
  try {
    ReadSimulationSummary(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(file.string() + ": ", 0), 0u) << m;
    EXPECT_NE(m.find("expected valid JSON"), std::string::npos) << m;
  }
}

TEST(MissionResultIoError, MissingFileIsNamed) {
  ScratchFolder scratch;
  const fs::path file = scratch.dir() / "nothing" / "summary.json";
  try {
    ReadSimulationSummary(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(
        std::string(e.what()), file.string() + ": expected a readable summary.json (it does not exist)");
  }
}

}  // namespace
}  // namespace simauv
