// A tiny waypoint mission of the test vehicle (tests/data/vehicles/minimal), for tests that
// need a real flown run: 100 m north, a 2 m depth change and a right-angle turn, under a
// minute of flight.
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <string>

namespace simauv::testing {

inline std::string TinyMission() {
  return fmt::format(R"(name: tiny
vehicle: {}
origin: {{latitude_deg: 45.0, longitude_deg: -63.0}}
start: {{north_m: 0, east_m: 0, depth_m: 10, heading_deg: 0, stw_mps: 1.5}}
navigation:
  mode: waypoint
  acceptance_radius_m: 5
  lookahead_m: 10
  waypoints:
    - {{north_m: 100, east_m: 0, depth_m: 12, sog_mps: 1.5}}
    - {{north_m: 100, east_m: 60}}
output: {{interval_s: 1}}
stop: {{max_time_s: 300}}
)",
      (std::filesystem::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal").string());
}

}  // namespace simauv::testing
