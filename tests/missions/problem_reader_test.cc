// The problem file reader: the shipped examples read and validate; bad files name file, line, key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "missions/input_error.h"
#include "missions/problem_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(SIMAUV_DATA_DIR).parent_path() / "missions" / "theseus";

// A valid file to break one key at a time.
constexpr const char* kBase = R"(name: test
vehicle: minimal
objective: min_energy
stw_mps: {min: 0.5, max: 2.0}
battery:
  capacity_kWh: 2
  reserve_fraction: 0.1
  model: ideal
route:
  origin_km: [0, 0]
  legs:
    - name: one
      to_km: [3, 4]
      current_north_east_mps: [0.1, 0.0]
      hotel_W: 40
    - name: two
      length_km: 10
      current_profile:
        distance_km: [0, 5, 10]
        along_mps: [0, -0.2, 0]
      arrive_by_h: 20
)";

fs::path Write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "simauv_problem_reader_test";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return file;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Reads `text` and returns the InputError's message (empty if it read).
std::string ErrorOf(const std::string& name, const std::string& text) {
  try {
    ReadSpeedProblem(Write(name, text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemReader, EveryShippedExampleReadsAndValidates) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kExamples)) {
    if (e.path().extension() != ".yaml" || e.path().stem().string().rfind("problem_", 0) != 0) continue;
    SCOPED_TRACE(e.path().string());
    const SpeedProblemFile f = ReadSpeedProblem(e.path());
    std::string why;
    EXPECT_TRUE(f.problem.IsValid(&why)) << why;
    EXPECT_EQ(f.vehicle, "theseus");
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(ProblemReader, ConvertsUnitsAndResolvesWaypointsAndCurrents) {
  const SpeedProblemFile f = ReadSpeedProblem(Write("base", kBase));
  const optimize::SpeedProblem& p = f.problem;
  ASSERT_EQ(p.legs.size(), 2u);
  EXPECT_DOUBLE_EQ(p.legs[0].length_m, 5000.0);  // 3-4-5 km
  EXPECT_NEAR(p.legs[0].heading_rad, std::atan2(4.0, 3.0), 1e-12);
  // 0.1 m/s north on a heading of 53.13 deg: 0.06 along, -0.08 across (to port).
  EXPECT_NEAR(p.legs[0].current_along_mps, 0.06, 1e-12);
  EXPECT_NEAR(p.legs[0].current_cross_mps, -0.08, 1e-12);
  EXPECT_DOUBLE_EQ(p.legs[1].profile.distance_m[1], 5000.0);
  EXPECT_DOUBLE_EQ(p.legs[1].arrive_by_s, 20 * 3600.0);
  EXPECT_DOUBLE_EQ(p.battery.capacity_J, 2 * 3.6e6);
  EXPECT_DOUBLE_EQ(p.legs[0].hotel_W, 40.0);
  EXPECT_LT(p.legs[1].hotel_W, 0.0);  // the vehicle's
  std::string why;
  EXPECT_TRUE(p.IsValid(&why)) << why;
}

struct BadCase {
  const char* name;
  const char* from;
  const char* to;
  const char* message;  // the whole "FILE:LINE: key ..." tail after the file name
};

class ProblemReaderErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(ProblemReaderErrors, NameFileLineKeyValueAndExpectation) {
  const BadCase& c = GetParam();
  const fs::path file = Write(c.name, Replace(kBase, c.from, c.to));
  const std::string what = ErrorOf(c.name, Replace(kBase, c.from, c.to));
  ASSERT_FALSE(what.empty()) << "the file read without error";
  EXPECT_EQ(what, file.string() + c.message);
}

INSTANTIATE_TEST_SUITE_P(Cases, ProblemReaderErrors,
    ::testing::Values(BadCase{"misspelt_key", "objective: min_energy", "objectve: min_energy",
                          ":3: key 'objectve' = min_energy: expected the key 'objective' (is 'objectve' "
                          "a misspelling?), one of "
                          "max_range, min_energy, min_time, round_trip"},
        BadCase{"unknown_objective", "objective: min_energy", "objective: fastest",
            ":3: key 'objective' = fastest: expected one of max_range, min_energy, min_time, "
            "round_trip"},
        BadCase{"unknown_key", "  hotel_W: 40", "  hotel_W: 40\n      payload_kgs: 1",
            ":16: key 'route.legs[0].payload_kgs' = 1: expected a known key (did you mean "
            "'payload_kg'?)"},
        BadCase{"negative_length", "length_km: 10", "length_km: -10",
            ":17: key 'route.legs[1].length_km' = -10: expected a number > 0"},
        BadCase{"text_number", "length_km: 10", "length_km: ten",
            ":17: key 'route.legs[1].length_km' = ten: expected a number > 0, not text"},
        BadCase{"quantity", "capacity_kWh: 2", "capacity_kWh: {value: 2, source: paper}",
            ":6: key 'battery.capacity_kWh' = 2: expected a number > 0, a plain number (problem files "
            "take no "
            "{value, source} quantities)"},
        BadCase{"length_and_waypoint", "      to_km: [3, 4]", "      to_km: [3, 4]\n      length_km: 5",
            ":13: key 'route.legs[0].to_km' = [3, 4]: expected either length_km or to_km, not both"},
        BadCase{"no_length", "      length_km: 10\n", "",
            ":16: key 'route.legs[1].length_km' is missing: expected a leg length (length_km or to_km; "
            "only the "
            "last leg of a max_range problem may have neither)"},
        BadCase{"peukert_without_exponent", "model: ideal", "model: peukert",
            ":5: key 'battery.peukert_exponent' is missing: expected a number in [1, 2] (Peukert "
            "exponents lie in 1 "
            "to 2)"},
        BadCase{"exponent_for_ideal", "model: ideal", "model: ideal\n  peukert_exponent: 1.1",
            ":9: key 'battery.peukert_exponent' = 1.1: expected no such key for this model (only for "
            "model "
            "peukert)"},
        BadCase{"two_currents", "      hotel_W: 40", "      hotel_W: 40\n      current_along_mps: 0.2",
            ":14: key 'route.legs[0].current_north_east_mps' = [0.1, 0.0]: expected one way to give the "
            "current: "
            "current_along_mps/current_cross_mps, current_north_east_mps or current_profile"},
        BadCase{"profile_lengths", "along_mps: [0, -0.2, 0]", "along_mps: [0, -0.2]",
            ":20: key 'route.legs[1].current_profile.along_mps' = [0, -0.2]: expected a list as long as "
            "'distance_km' (3 numbers)"},
        BadCase{"profile_beyond_leg", "distance_km: [0, 5, 10]", "distance_km: [0, 5, 12]",
            ":19: key 'route.legs[1].current_profile.distance_km' = [0, 5, 12]: expected distances "
            "within the leg "
            "(its length is 10 km)"},
        BadCase{"window_order", "arrive_by_h: 20", "arrive_by_h: 20\n      arrive_after_h: 25",
            ":21: key 'route.legs[1].arrive_by_h' = 20: expected a time at or after arrive_after_h"},
        BadCase{"start_beyond", "arrive_by_h: 20\n", "arrive_by_h: 20\nstart:\n  distance_km: 16\n",
            ":23: key 'start.distance_km' = 16: expected a distance before the end of the route (15 "
            "km)"},
        BadCase{"round_trip_section", "arrive_by_h: 20\n",
            "arrive_by_h: 20\nround_trip:\n  return_payload_kg: 0\n",
            ":22: key 'round_trip' = {return_payload_kg: 0}: expected no round_trip section unless "
            "objective is "
            "round_trip"},
        BadCase{"speed_bounds", "stw_mps: {min: 0.5, max: 2.0}", "stw_mps: {min: 2.5, max: 2.0}",
            ":4: key 'stw_mps.max' = 2.0: expected a speed above min (2.5 m/s)"},
        BadCase{"old_speed_key", "stw_mps: {min: 0.5, max: 2.0}", "speed_mps: {min: 0.5, max: 2.0}",
            ":4: key 'speed_mps' = {min: 0.5, max: 2.0}: expected 'stw_mps' instead: key 'speed_mps' "
            "was "
            "renamed to 'stw_mps' (the bounds on the speed through the water)"},
        BadCase{"no_vehicle", "vehicle: minimal\n", "", ": key 'vehicle' is missing: expected text"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(ProblemReader, AMissingFileIsAnInputError) {
  EXPECT_THROW(ReadSpeedProblem("/nonexistent/problem.yaml"), InputError);
}

}  // namespace
}  // namespace simauv
