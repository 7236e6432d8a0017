// trim --json's one shape: the conditions and an array of rows, for one speed or many.
#include "missions/trim_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace simauv {
namespace {

TrimTable Table(const std::vector<double>& speeds) {
  TrimTable t;
  t.conditions.vehicle = "Testfish";
  t.conditions.control_mode = 0;
  t.conditions.battery_capacity_J = 100 * 3.6e6;
  t.conditions.initial_soc = 0.9;
  t.conditions.plane_names = {"upper"};
  for (double v : speeds) {
    TrimRow r;
    r.trim.converged = true;
    r.trim.stw_mps = v;
    r.trim.pitch_rad = 0.01;
    r.trim.plane_rad = {-0.02};
    r.trim.electrical_power_W = 2000 + 150 * v * v * v;
    r.has_endurance = true;
    r.endurance_s =
        t.conditions.battery_capacity_J * t.conditions.initial_soc / r.trim.electrical_power_W;
    r.range_m = r.endurance_s * v;
    t.rows.push_back(r);
  }
  return t;
}

TEST(TrimIo, OneSpeedAndManyHaveTheSameShape) {
  const nlohmann::json one = nlohmann::json::parse(TrimTableJson(Table({2.0})));
  const nlohmann::json two = nlohmann::json::parse(TrimTableJson(Table({1.5, 2.0})));
  ASSERT_TRUE(one.is_object());
  ASSERT_TRUE(one["rows"].is_array());
  EXPECT_EQ(one["rows"].size(), 1u);
  EXPECT_EQ(two["rows"].size(), 2u);
  EXPECT_EQ(one["conditions"], two["conditions"]);
  EXPECT_EQ(one["rows"][0], two["rows"][1]);
  EXPECT_EQ(one["conditions"]["control_mode"], 1);  // the command's 1..3
}

TEST(TrimIo, RowsCarryDegreesAndRangeAsEnduranceTimesSpeed) {
  const nlohmann::json j = nlohmann::json::parse(TrimTableJson(Table({1.5})));
  const nlohmann::json& r = j["rows"][0];
  EXPECT_NEAR(r["pitch_deg"].get<double>(), 0.01 * 180 / M_PI, 0.5e-4);
  EXPECT_NEAR(r["planes"]["upper_deg"].get<double>(), -0.02 * 180 / M_PI, 0.5e-4);
  // 90 kWh at 2506.25 W for 1.5 m/s: hours and km from the closed form.
  const double hours = 90e3 / 2506.25;
  EXPECT_NEAR(r["endurance_h"].get<double>(), hours, 0.5e-3);
  EXPECT_NEAR(r["range_km"].get<double>(), hours * 3.6 * 1.5, 0.5e-2);
  EXPECT_NEAR(j["conditions"]["battery_capacity_kWh"].get<double>(), 100, 1e-12);
}

}  // namespace
}  // namespace simauv
