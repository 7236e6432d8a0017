// Bad logs and steady tables get errors naming file, line and column (missions/trials_reader.h).
#include "missions/trials_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "missions/input_error.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  return v;
}

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("simauv_trials_reader_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string ErrorOf(const fs::path& p, bool steady = false) {
  try {
    if (steady) {
      ReadSteadyRuns(p);
    } else {
      ReadTrialsLog(p, Theseus());
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "t_s,rpm,depth_m,pitch_deg,sternplane_deg\n";

TEST(IdentifyTrialsReader, ReadsRunsAndIgnoresUnknownColumns) {
  const fs::path p = Write("ok.csv",
      "# "
      "comment\nt_s,run,rpm,depth_m,pitch_deg,sternplane_deg,thrust_N\n0,1,200,50,0,0,1\n1,1,200,50,0,0,"
      "1\n2,1,200,50,0,0,1\n"
      "0,2,210,51,0.1,0,1\n1,2,210,51,0.1,0,1\n2,2,210,51,0.1,0,1\n");
  const TrialsLog log = ReadTrialsLog(p, Theseus());
  ASSERT_EQ(log.runs.size(), 2u);
  EXPECT_EQ(log.runs[1].run, 2);
  EXPECT_EQ(log.runs[1].columns.at("rpm").at(0), 210);
  EXPECT_EQ(log.runs[0].line.at(0), 3);
  ASSERT_EQ(log.ignored_columns.size(), 1u);
  EXPECT_EQ(log.ignored_columns[0], "thrust_N");
}

TEST(IdentifyTrialsReader, MissingColumnNamesFileAndColumn) {
  const fs::path p =
      Write("missing.csv", "t_s,depth_m,pitch_deg,sternplane_deg\n0,50,0,0\n1,50,0,0\n2,50,0,0\n");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find(p.string()), std::string::npos) << e;
  EXPECT_NE(e.find("'rpm' is missing"), std::string::npos) << e;
}

TEST(IdentifyTrialsReader, NanNamesLineAndColumn) {
  const fs::path p =
      Write("nan.csv", std::string(kHeader) + "0,200,50,0,0\n1,200,nan,0,0\n2,200,50,0,0\n");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find(p.string() + ":3"), std::string::npos) << e;
  EXPECT_NE(e.find("depth_m"), std::string::npos) << e;
}

TEST(IdentifyTrialsReader, ABadCellIsReportedBeforeWhatTheHeaderLacks) {
  // The streamed reader still checks every row before it reports the missing rpm column.
  const fs::path p = Write("nan_and_no_rpm.csv", "t_s,depth_m,pitch_deg\n0,5,0\n0.5,5,nan\n");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find(p.string() + ":3"), std::string::npos) << e;
  EXPECT_NE(e.find("pitch_deg"), std::string::npos) << e;
  const fs::path q = Write("no_rpm.csv", "t_s,depth_m,pitch_deg\n0,5,0\n0.5,5,0\n");
  EXPECT_NE(ErrorOf(q).find("'rpm' is missing"), std::string::npos) << ErrorOf(q);
}

TEST(IdentifyTrialsReader, TimeNotIncreasingNamesLineAndColumn) {
  const fs::path p =
      Write("time.csv", std::string(kHeader) + "0,200,50,0,0\n1,200,50,0,0\n1,200,50,0,0\n");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find(p.string() + ":4"), std::string::npos) << e;
  EXPECT_NE(e.find("t_s"), std::string::npos) << e;
  EXPECT_NE(e.find("increase"), std::string::npos) << e;
}

TEST(IdentifyTrialsReader, ShortRowNamesLineAndFirstMissingColumn) {
  const fs::path p = Write("short.csv", std::string(kHeader) + "0,200,50,0,0\n1,200,50\n2,200,50,0,0\n");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find(p.string() + ":3"), std::string::npos) << e;
  EXPECT_NE(e.find("pitch_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("cut short"), std::string::npos) << e;
}

TEST(IdentifyTrialsReader, WrongUnitSaysWhichUnitIsExpected) {
  const fs::path p = Write("units.csv",
      "t_s,rpm,depth_m,pitch_rad,sternplane_deg\n0,200,50,0,0\n1,200,50,0,0\n2,200,50,0,0\n");
  const std::string e = ErrorOf(p);
  EXPECT_NE(e.find(p.string() + ":1"), std::string::npos) << e;
  EXPECT_NE(e.find("pitch_rad"), std::string::npos) << e;
  EXPECT_NE(e.find("pitch_deg"), std::string::npos) << e;
}

TEST(IdentifyTrialsReader, NoPlaneInputIsAnError) {
  const fs::path p = Write("planes.csv", "t_s,rpm,depth_m\n0,200,50\n1,200,50\n2,200,50\n");
  EXPECT_NE(ErrorOf(p).find("plane"), std::string::npos);
}

TEST(IdentifyTrialsReader, SteadyTableReadsTable1AndRejectsNegativeSigma) {
  const SteadyRunTable t = ReadSteadyRuns(fs::path(SIMAUV_DATA_DIR) / "trials" / "theseus_table1.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.rows[1].at("pitch_deg"), -0.90);
  const fs::path p = Write("steady.csv", "stw_mps,rpm,rpm_sigma\n1.5,170,-1\n");
  const std::string e = ErrorOf(p, true);
  EXPECT_NE(e.find(p.string() + ":2"), std::string::npos) << e;
  EXPECT_NE(e.find("rpm_sigma"), std::string::npos) << e;
  const fs::path q = Write("steady_units.csv", "stw_kn,rpm\n3,170\n");
  EXPECT_NE(ErrorOf(q, true).find("stw_mps"), std::string::npos) << ErrorOf(q, true);
}

// Speeds name their frame: a table with the old columns is refused by name, at its header line.
TEST(IdentifyTrialsReader, SteadyTableWithTheOldSpeedColumnsIsRefused) {
  const fs::path p =
      Write("steady_old.csv", "# a comment\nspeed_setpoint_mps,speed_mps,rpm\n1.5,1.53,170\n");
  const std::string e = ErrorOf(p, true);
  EXPECT_EQ(e, p.string() +
                   ":2: column 'speed_setpoint_mps': expected column sog_setpoint_mps (the "
                   "speed-over-ground set point) instead: 'speed_setpoint_mps' was renamed");
}

}  // namespace
}  // namespace simauv
