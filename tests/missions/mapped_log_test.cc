// Logs read through a mapping file (missions/mapped_log.h): units, signs, clocks, heading
// wrap, latitude/longitude, gaps, several rates, and the errors for what cannot be used.
#include "missions/mapped_log.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "missions/input_error.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using simauv::testing::ScratchFolder;

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  return v;
}

// Variables at 1 Hz from t = 0 to 4 s; the encoder's stamps are 0.3 s late.
std::string Alog() {
  std::string s = "%% LOGSTART 0.0\n";
  const double heading[] = {358, 2, 6, 10, 14};
  for (int k = 0; k <= 4; ++k) {
    s += fmt::format("{}.000 DEPTH_FT iPressure {}\n", k, 10 + k);
    s += fmt::format("{}.000 PITCH iAHRS {}\n", k, 0.01 * k);
    s += fmt::format("{}.000 HDG iAHRS {}\n", k, heading[k]);
    s += fmt::format("{}.000 STW iDVL {}\n", k, 2 + 0.1 * k);
    s += fmt::format("{}.000 RUD iFins {}\n", k, 3);
    s += fmt::format("{}.000 HELM pHelm DRIVE now\n", k);
    s += fmt::format("{}.300 RPM iEncoder {}\n", k, 100 + 10 * k);
  }
  return s;
}

std::string Map(const std::string& extra = "") {
  return "format: alog\n"
         "grid_s: 0.5\n"
         "max_gap_s: 1.5\n"
         "clock_offset_s: {iEncoder: -0.3}\n"
         "channels:\n"
         "  depth_m: {name: DEPTH_FT, unit: ft}\n"
         "  pitch_deg: {name: PITCH, unit: rad}\n"
         "  heading_deg: {name: HDG, unit: deg}\n"
         "  stw_mps: {name: STW, unit: knots}\n"
         "  rudder_deg: {name: RUD, unit: deg, sign: -1}\n"
         "  rpm: {name: RPM, unit: rpm}\n" +
         extra;
}

std::string ErrorOf(const fs::path& log, const fs::path& map) {
  try {
    ReadMappedLog(log, map, Theseus());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MappedLog, AlogUnitsSignsClockOffsetAndHeadingWrap) {
  ScratchFolder d;
  const MappedLog m = ReadMappedLog(d.Write("t.alog", Alog()), d.Write("t.yaml", Map()), Theseus());
  ASSERT_EQ(m.log.runs.size(), 1u);
  const auto& c = m.log.runs[0].columns;
  ASSERT_EQ(c.at("t_s").size(), 9u);  // 0, 0.5, ..., 4 s
  EXPECT_DOUBLE_EQ(c.at("t_s")[3], 1.5);
  EXPECT_NEAR(c.at("depth_m")[3], 11.5 * 0.3048, 1e-12);        // feet, interpolated
  EXPECT_NEAR(c.at("pitch_deg")[2], 0.01 * 180 / M_PI, 1e-12);  // radians
  EXPECT_NEAR(c.at("heading_deg")[1], 0.0, 1e-9);               // 358 -> 2 passes 0, not 180
  EXPECT_NEAR(c.at("heading_deg")[0], 358.0, 1e-9);
  EXPECT_NEAR(c.at("stw_mps")[4], 2.2 * 1852.0 / 3600.0, 1e-12);  // knots
  EXPECT_DOUBLE_EQ(c.at("rudder_deg")[5], -3.0);                  // sign convention
  EXPECT_NEAR(c.at("rpm")[2], 110.0, 1e-9);                       // the encoder's lag removed
  EXPECT_NEAR(c.at("rpm")[3], 115.0, 1e-9);
  ASSERT_EQ(m.unmapped_variables.size(), 1u);
  EXPECT_EQ(m.unmapped_variables[0], "HELM");
  EXPECT_NE(m.summary.find("depth_m"), std::string::npos);
}

TEST(MappedLog, LatitudeLongitudeBecomeNorthEastOnTheEllipsoid) {
  ScratchFolder d;
  std::string s;
  for (int k = 0; k <= 4; ++k)
    s += fmt::format(
        "{0} LAT nav {1:.9f}\n{0} LON nav {2:.9f}\n{0} D nav 50\n{0} R nav 0\n{0} N nav 150\n", k,
        44.0 + 0.000125 * k, -68.0 + 0.00025 * k);
  const std::string map =
      "format: alog\ngrid_s: 1\norigin: {latitude_deg: 44, longitude_deg: -68}\nchannels:\n"
      "  latitude_deg: {name: LAT, unit: deg}\n  longitude_deg: {name: LON, unit: deg}\n"
      "  depth_m: {name: D, unit: m}\n  rudder_deg: {name: R, unit: deg}\n  rpm: {name: N, unit: rpm}\n";
  const MappedLog m = ReadMappedLog(d.Write("g.alog", s), d.Write("g.yaml", map), Theseus());
  ASSERT_EQ(m.log.runs.size(), 1u);
  const auto& c = m.log.runs[0].columns;
  // WGS84 radii of curvature at 44 deg (meridian M, prime vertical N): 56 m north and 80 m
  // east, where the tangent plane departs from these first-order arcs by x^2 tan(lat) / 2N,
  // under 0.5 mm.
  const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double sl = std::sin(44.0 * M_PI / 180), w = std::sqrt(1 - e2 * sl * sl);
  const double M = a * (1 - e2) / (w * w * w), N = a / w;
  EXPECT_NEAR(c.at("north_m")[4], M * 0.0005 * M_PI / 180, 1e-3);
  EXPECT_NEAR(c.at("east_m")[4], N * std::cos(44.0 * M_PI / 180) * 0.001 * M_PI / 180, 1e-3);
  EXPECT_EQ(c.count("latitude_deg"), 0u);
}

TEST(MappedLog, ALongSilenceEndsARunAndAShortNaNIsBridged) {
  ScratchFolder d;
  std::string s;
  for (int k = 0; k <= 20; ++k) {
    if (k >= 8 && k <= 11) continue;  // a 5 s silence
    s += fmt::format("{0} D nav {1}\n{0} R nav 0\n{0} N nav 150\n", k, k == 3 ? "nan" : "50");
  }
  const std::string map =
      "format: alog\ngrid_s: 1\nmax_gap_s: 2\nchannels:\n  depth_m: {name: D, unit: m}\n"
      "  rudder_deg: {name: R, unit: deg}\n  rpm: {name: N, unit: rpm}\n";
  const MappedLog m = ReadMappedLog(d.Write("g.alog", s), d.Write("g.yaml", map), Theseus());
  ASSERT_EQ(m.log.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(m.log.runs[0].columns.at("t_s").back(), 7.0);
  EXPECT_DOUBLE_EQ(m.log.runs[1].columns.at("t_s").front(), 12.0);
  EXPECT_DOUBLE_EQ(m.log.runs[0].columns.at("depth_m")[3], 50.0);  // the NaN at 3 s bridged
  EXPECT_EQ(m.channels[0].rejected, 1u);
}

TEST(MappedLog, CsvWithTwoRatesEmptyCellsAndMilliseconds) {
  ScratchFolder d;
  std::string s = "time_ms,depth,prop,rud\n";
  for (int k = 0; k <= 10; ++k)
    s += fmt::format("{},{},{},0\n", 100 * k, k == 4 ? "NaN" : fmt::format("{}", 40 + 0.1 * k),
        k % 2 == 0 ? fmt::format("{}", 2.5 + 0.01 * k) : "");
  const std::string map =
      "format: csv\ntime_column: time_ms\ntime_unit: ms\ngrid_s: 0.1\nchannels:\n"
      "  depth_m: {name: depth, unit: m}\n  rpm: {name: prop, unit: rps}\n  rudder_deg: {name: rud, "
      "unit: deg}\n";
  const MappedLog m = ReadMappedLog(d.Write("c.csv", s), d.Write("c.yaml", map), Theseus());
  ASSERT_EQ(m.log.runs.size(), 1u);
  const auto& c = m.log.runs[0].columns;
  ASSERT_EQ(c.at("t_s").size(), 11u);
  EXPECT_NEAR(c.at("rpm")[3], 60 * 2.53, 1e-9);  // between the 0.2 s and 0.4 s samples
  EXPECT_NEAR(c.at("depth_m")[4], 40.4, 1e-9);   // the NaN cell interpolated over
}

TEST(MappedLogError, EachNamesTheFileTheLineAndTheVariable) {
  ScratchFolder d;
  const fs::path map = d.Write("t.yaml", Map());
  // A mapped value that is not a number.
  std::string bad = Alog();
  bad.replace(bad.find("iPressure 12\n") + 10, 2, "abc");
  std::string e = ErrorOf(d.Write("bad.alog", bad), map);
  EXPECT_NE(e.find("bad.alog:"), std::string::npos) << e;
  EXPECT_NE(e.find("DEPTH_FT"), std::string::npos) << e;
  EXPECT_NE(e.find("abc"), std::string::npos) << e;
  // A line with no value.
  e = ErrorOf(d.Write("short.alog", "0.0 DEPTH_FT\n"), map);
  EXPECT_NE(e.find("short.alog:1"), std::string::npos) << e;
  EXPECT_NE(e.find("TIME VARIABLE SOURCE VALUE"), std::string::npos) << e;
  // A unit of the wrong kind, a variable that never appears, half a position.
  const fs::path log = d.Write("t.alog", Alog());
  e = ErrorOf(log, d.Write("u.yaml", simauv::testing::Replace(Map(), "unit: ft", "unit: deg")));
  EXPECT_NE(e.find("u.yaml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("m, ft, km"), std::string::npos) << e;
  e = ErrorOf(log, d.Write("v.yaml", simauv::testing::Replace(Map(), "name: PITCH", "name: NAV_PITCH")));
  EXPECT_NE(e.find("NAV_PITCH"), std::string::npos) << e;
  EXPECT_NE(e.find("0 found"), std::string::npos) << e;
  e = ErrorOf(log, d.Write("l.yaml", Map("  latitude_deg: {name: LAT, unit: deg}\n")));
  EXPECT_NE(e.find("longitude_deg"), std::string::npos) << e;
  // Time going backwards, and a folder given as the log.
  e = ErrorOf(d.Write("back.alog", Alog() + "1.0 DEPTH_FT x 3\n"), map);
  EXPECT_NE(e.find("previous line"), std::string::npos) << e;
  e = ErrorOf(d.dir(), map);
  EXPECT_NE(e.find("a folder"), std::string::npos) << e;
}

}  // namespace
}  // namespace simauv
