// The speed-schedule question: names and validation.
#include "optimize/speed_problem.h"

#include <cmath>
#include <string>

namespace simauv::optimize {

namespace {

bool Fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

std::string LegName(const Leg& leg, std::size_t i) {
  return "leg " + std::to_string(i + 1) + (leg.name.empty() ? "" : " (" + leg.name + ")");
}

}  // namespace

const char* ObjectiveName(Objective objective) {
  switch (objective) {
    case Objective::kMaxRange:
      return "max_range";
    case Objective::kMinEnergy:
      return "min_energy";
    case Objective::kMinTime:
      return "min_time";
    case Objective::kRoundTrip:
      return "round_trip";
  }
  return "?";
}

const char* BatteryModelName(BatteryModel model) {
  switch (model) {
    case BatteryModel::kIdeal:
      return "ideal";
    case BatteryModel::kPeukert:
      return "peukert";
    case BatteryModel::kOcvResistance:
      return "ocv_resistance";
  }
  return "?";
}

bool SpeedProblem::IsValid(std::string* why) const {
  if (legs.empty()) return Fail(why, "the route has no legs");
  if (!(stw_min_mps > 0 && stw_max_mps > stw_min_mps && std::isfinite(stw_max_mps)))
    return Fail(why, "speed bounds need 0 < min < max (finite)");
  if (!(min_sog_mps > 0)) return Fail(why, "min_sog_mps must be > 0");
  if (!(time_limit_s > 0)) return Fail(why, "time_limit must be > 0");
  if (!(water_density_kgpm3 >= 900 && water_density_kgpm3 <= 1100))
    return Fail(why, "water density must be in [900, 1100] kg/m3");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const Leg& leg = legs[i];
    const std::string name = LegName(leg, i);
    if (leg.open) {
      if (i + 1 != legs.size() || objective != Objective::kMaxRange)
        return Fail(why, name + " is open-ended: only the last leg of a max_range problem may be");
      if (!leg.profile.empty()) return Fail(why, name + " is open-ended and has a current profile");
    } else if (!(leg.length_m > 0 && std::isfinite(leg.length_m))) {
      return Fail(why, name + " needs a length > 0");
    }
    if (!std::isfinite(leg.current_along_mps) || !std::isfinite(leg.current_cross_mps) ||
        !std::isfinite(leg.depth_m) || leg.depth_m < 0)
      return Fail(why, name + " has a non-finite current or a bad depth");
    const CurrentProfile& p = leg.profile;
    if (!p.empty()) {
      if (p.along_mps.size() != p.distance_m.size() ||
          (!p.cross_mps.empty() && p.cross_mps.size() != p.distance_m.size()))
        return Fail(why, name + ": the current profile's lists differ in length");
      if (p.distance_m.front() < 0 || p.distance_m.back() > leg.length_m * (1 + 1e-12))
        return Fail(why, name + ": the current profile must lie within the leg");
      for (std::size_t k = 1; k < p.distance_m.size(); ++k)
        if (!(p.distance_m[k] > p.distance_m[k - 1]))
          return Fail(why, name + ": the current profile distances must strictly increase");
    }
    const double lo = leg.stw_min_mps >= 0 ? leg.stw_min_mps : stw_min_mps;
    const double hi = leg.stw_max_mps >= 0 ? leg.stw_max_mps : stw_max_mps;
    if (!(lo > 0 && hi > lo && std::isfinite(hi)))
      return Fail(why, name + ": its speed bounds need 0 < min < max");
    if (!(leg.arrive_after_s <= leg.arrive_by_s))
      return Fail(why, name + ": arrive_after is later than arrive_by");
  }
  const BatterySpec& b = battery;
  if (b.capacity_J == 0 || !std::isfinite(b.capacity_J))
    return Fail(why, "battery capacity must be > 0");
  if (b.initial_soc == 0 || b.initial_soc > 1) return Fail(why, "initial SOC must be in (0, 1]");
  if (!(b.reserve_fraction >= 0 && b.reserve_fraction < 1))
    return Fail(why, "battery reserve must be in [0, 1)");
  if (!(b.max_power_W > 0)) return Fail(why, "battery max_power must be > 0");
  if (b.model == BatteryModel::kPeukert) {
    if (!(b.peukert_exponent >= 1 && b.peukert_exponent <= 2))
      return Fail(why, "Peukert exponent must be in [1, 2]");
    if (!(b.reference_power_W > 0 && std::isfinite(b.reference_power_W)))
      return Fail(why, "Peukert needs a reference power > 0");
  }
  if (b.model == BatteryModel::kOcvResistance) {
    if (!(b.open_circuit_V > 0 && b.resistance_ohm > 0 && std::isfinite(b.open_circuit_V) &&
            std::isfinite(b.resistance_ohm)))
      return Fail(why, "the OCV-resistance model needs open-circuit voltage > 0 and resistance > 0");
    if (!(b.power_ceiling_fraction > 0 && b.power_ceiling_fraction < 1))
      return Fail(why, "power ceiling fraction must be in (0, 1)");
  }
  const TemperatureDerating& d = b.derating;
  if (d.enabled) {
    if (d.temperature_C.empty() || d.temperature_C.size() != d.capacity_factor.size())
      return Fail(why, "temperature derating needs equal, non-empty lists");
    for (std::size_t k = 0; k < d.temperature_C.size(); ++k) {
      if (!(d.capacity_factor[k] > 0)) return Fail(why, "capacity factors must be > 0");
      if (k > 0 && !(d.temperature_C[k] > d.temperature_C[k - 1]))
        return Fail(why, "derating temperatures must strictly increase");
    }
  }
  if (!(start.distance_m >= 0)) return Fail(why, "the start distance must be >= 0");
  const bool open = legs.back().open;
  if (!open && !(start.distance_m < RouteLength()))
    return Fail(why, "the start distance is beyond the end of the route");
  if (start.soc == 0 || start.soc > 1) return Fail(why, "start SOC must be in (0, 1]");
  if (!std::isfinite(start.time_s)) return Fail(why, "start time must be finite");
  return true;
}

}  // namespace simauv::optimize
