// Tests of the time-history CSV: the documented columns, in order, for both kinds of run.
#include "missions/time_series_log.h"

#include <gtest/gtest.h>

#include <sstream>

#include "missions/input_error.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

Vehicle Fixture() { return ReadVehicle(fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal"); }

// The documented columns (missions/README.md, "Output"), for the fixture's four planes.
const std::vector<std::string> kPlant = {"t_s", "north_m", "east_m", "depth_m", "roll_deg", "pitch_deg",
    "heading_deg", "u_mps", "v_mps", "w_mps", "p_dps", "q_dps", "r_dps", "sog_mps", "stw_mps", "rpm",
    "rpm_cmd", "thrust_N", "shaft_power_W", "electrical_power_W", "energy_Wh", "soc", "fore_kg",
    "aft_kg", "upper_rudder_deg", "upper_rudder_cmd_deg", "lower_rudder_deg", "lower_rudder_cmd_deg",
    "starboard_sternplane_deg", "starboard_sternplane_cmd_deg", "port_sternplane_deg",
    "port_sternplane_cmd_deg"};
const std::vector<std::string> kClosedLoop = {"depth_sp_m", "heading_sp_deg", "pitch_sp_deg",
    "sog_sp_mps", "rudder_deg", "sternplane_deg", "bowplane_deg", "roll_cmd_deg", "fore_cmd_kg",
    "aft_cmd_kg", "payload_kg", "cross_track_m", "leg", "distance_ground_m", "distance_water_m"};
const std::vector<std::string> kGeographic = {"latitude_deg", "longitude_deg"};

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> SplitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  return cells;
}

TEST(TimeSeriesLog, ColumnsAreTheDocumentedOnes) {
  const Vehicle v = Fixture();
  EXPECT_EQ(TimeSeriesColumns(v, {}), kPlant);
  EXPECT_EQ(TimeSeriesColumns(v, {true, false}), Concat(kPlant, kClosedLoop));
  EXPECT_EQ(TimeSeriesColumns(v, {true, true}), Concat(Concat(kPlant, kClosedLoop), kGeographic));
}

TEST(TimeSeriesLog, EveryRowHasTheHeadersCells) {
  const Vehicle v = Fixture();
  MissionResult mission;
  MissionSample s;
  s.x = InitialState(v, 10.0, 1.5, 600.0, 0.5);
  s.leg = 2;
  s.set_points.heading_rad = -0.5;
  mission.samples = {s, s};
  const LocalGeoFrame frame(GeoPoint{45, -63});
  std::stringstream csv(TimeSeriesCsv(v, Environment{}, mission, &frame));
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> header = SplitLine(line);
  EXPECT_EQ(header, Concat(Concat(kPlant, kClosedLoop), kGeographic));
  int rows = 0;
  while (std::getline(csv, line)) {
    const std::vector<std::string> cells = SplitLine(line);
    ASSERT_EQ(cells.size(), header.size());
    EXPECT_EQ(cells[header.size() - kGeographic.size() - 3], "2") << "leg is an integer";
    EXPECT_EQ(cells[kPlant.size() + 1], "331.3521") << "heading set point in [0, 360)";
    EXPECT_EQ(cells[header.size() - 2], "45.0000000");
    ++rows;
  }
  EXPECT_EQ(rows, 2);

  SimulationResult open;
  open.samples = {Sample{0.0, s.x, s.command, s.out}};
  std::stringstream open_csv(TimeSeriesCsv(v, Environment{}, open));
  std::getline(open_csv, line);
  EXPECT_EQ(SplitLine(line), kPlant);
  std::getline(open_csv, line);
  EXPECT_EQ(SplitLine(line).size(), kPlant.size());
}

TEST(TimeSeriesLog, WrittenCsvReadsBackToItsDecimals) {
  const Vehicle v = Fixture();
  MissionResult mission;
  MissionSample s;
  s.x = InitialState(v, 10.0, 1.5, 600.0, 0.5);
  s.x(StateIndex::kDown) = 12.345678;  // written with 4 decimals
  s.t_s = 2.5;
  s.leg = 1;
  mission.samples = {s};
  testing::ScratchFolder f;
  const fs::path p = f.Write("timeseries.csv", TimeSeriesCsv(v, Environment{}, mission));
  const CsvTable t = ReadTimeSeries(p);
  EXPECT_EQ(t.columns, Concat(kPlant, kClosedLoop));
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.rows[0][t.Find("t_s")], 2.5);
  EXPECT_EQ(t.rows[0][t.Find("depth_m")], 12.3457);
  EXPECT_EQ(t.rows[0][t.Find("leg")], 1);
}

TEST(TimeSeriesLog, ATableWithoutTimeIsBadInput) {
  testing::ScratchFolder f;
  const fs::path p = f.Write("timeseries.csv", "depth_m,pitch_deg\n5,0\n");
  try {
    ReadTimeSeries(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p.string());
    EXPECT_NE(std::string(e.what()).find("t_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace simauv
