// The speed-schedule question as asked: route, battery, objective, bounds, windows, start.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/battery.h"
#include "core/units.h"

namespace simauv::optimize {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// What the schedule optimises (optimize/README.md §1).
enum class Objective { kMaxRange, kMinEnergy, kMinTime, kRoundTrip };

/// The battery laws and derating are the core's (core/battery.h).
using simauv::BatteryModel;
using simauv::TemperatureDerating;

/// The file spellings `max_range`, `min_energy`, `min_time`, `round_trip`.
const char* ObjectiveName(Objective objective);
/// `ideal`, `peukert`, `ocv_resistance`.
const char* BatteryModelName(BatteryModel model);

/// Current varying along a leg: piecewise linear in the distance from the leg's start.
struct CurrentProfile {
  std::vector<double> distance_m;  ///< strictly increasing, from 0 to at most the leg length
  std::vector<double> along_mps;   ///< along-track, > 0 following
  std::vector<double> cross_mps;   ///< cross-track (either side), same length

  bool empty() const { return distance_m.empty(); }
};

/// One leg of the route.  Negative values mean "the vehicle's" or "the problem's".
struct Leg {
  std::string name;
  double length_m = 0;  ///< > 0, or 0 with `open` for an open-ended last max_range leg
  bool open = false;
  double heading_rad = 0;  ///< over the ground, from the waypoints (informational)
  double depth_m = 50;     ///< for the 6-DOF check only
  double current_along_mps = 0;
  double current_cross_mps = 0;
  CurrentProfile profile;                     ///< if not empty, replaces the two constants
  double hotel_W = -1;                        ///< < 0: the vehicle's power.hotel_W
  double payload_kg = -1;                     ///< < 0: the vehicle's payload (6-DOF check only)
  double stw_min_mps = -1, stw_max_mps = -1;  ///< < 0: the problem's bounds
  double arrive_after_s = -kInf;              ///< window on reaching the leg's end, mission time
  double arrive_by_s = kInf;
};

struct BatterySpec {
  double capacity_J = -1;       ///< < 0: the vehicle's power.battery_capacity_J
  double initial_soc = -1;      ///< < 0: the vehicle's power.initial_soc
  double reserve_fraction = 0;  ///< of capacity, kept unused
  BatteryModel model = BatteryModel::kIdeal;
  double peukert_exponent = 1.0;
  double reference_power_W = 0;  ///< Peukert: the discharge power the capacity is rated at
  double open_circuit_V = 0;     ///< OCV-R
  double resistance_ohm = 0;
  double power_ceiling_fraction = 0.95;  ///< of E_oc^2 / 4R
  double max_power_W = kInf;             ///< any model
  TemperatureDerating derating;
};

/// Re-planning: where along the route and with what charge the plan starts.
struct ReplanStart {
  double distance_m = 0;  ///< along the route (round trip: along out and back)
  double soc = -1;        ///< < 0: the battery's initial_soc
  double time_s = 0;      ///< mission time at the start
};

/// The whole question.  Validate with IsValid before use.
struct SpeedProblem {
  std::string name;
  std::vector<Leg> legs;
  BatterySpec battery;
  Objective objective = Objective::kMaxRange;
  double stw_min_mps = 0.3;
  double stw_max_mps = 4.0;  ///< the motor limits may lower it
  double min_sog_mps = 0.05;
  double time_limit_s = kInf;     ///< the finish (round trip: home) by then
  double return_payload_kg = -1;  ///< round trip: payload on the way home; < 0 as outbound
  double water_density_kgpm3 = kSeaWaterDensityKgpm3;
  ReplanStart start;

  /// False with the reason for inconsistent or unphysical values (e.g. an open leg that is
  /// not the last leg of a max_range problem, a start beyond the route's end).
  bool IsValid(std::string* why) const;
  /// Sum of the fixed leg lengths (m); a round trip counts out and back.
  double RouteLength() const {
    double sum = 0;
    for (const Leg& leg : legs) sum += leg.open ? 0.0 : leg.length_m;
    return objective == Objective::kRoundTrip ? 2 * sum : sum;
  }
};

}  // namespace simauv::optimize
