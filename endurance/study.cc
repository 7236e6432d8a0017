// The study's names and validity checks.
#include "endurance/study.h"

#include <cmath>

namespace simauv::endurance {

namespace {

bool Fail(std::string* why, const std::string& s) {
  if (why) *why = s;
  return false;
}

}  // namespace

const char* SpeedChoiceName(SpeedChoice choice) {
  switch (choice) {
    case SpeedChoice::kFixed:
      return "fixed";
    case SpeedChoice::kOptimal:
      return "optimal";
    case SpeedChoice::kSchedule:
      return "schedule";
  }
  return "?";
}

const char* QuickModelName(QuickModel model) {
  switch (model) {
    case QuickModel::kSteady:
      return "steady";
    case QuickModel::kTrim:
      return "trim";
  }
  return "?";
}

const char* PayloadBallastName(PayloadBallast ballast) {
  switch (ballast) {
    case PayloadBallast::kUncompensated:
      return "uncompensated";
    case PayloadBallast::kCompensated:
      return "compensated";
  }
  return "?";
}

bool CaseSpec::IsValid(std::string* why) const {
  if (!(capacity_kWh < 0 || (capacity_kWh > 0 && std::isfinite(capacity_kWh))))
    return Fail(why, "capacity_kWh must be > 0 (or < 0 for the vehicle's)");
  if (!(capacity_fraction > 0 && capacity_fraction <= 1))
    return Fail(why, "capacity_fraction must be in (0, 1]");
  if (!(temperature_factor > 0 && temperature_factor <= 1.2))
    return Fail(why, "temperature_factor must be in (0, 1.2]");
  if (!std::isfinite(hotel_W)) return Fail(why, "hotel_W must be finite");
  if (speed == SpeedChoice::kFixed && !(stw_mps > 0.05 && stw_mps <= 10))
    return Fail(why, "stw_mps must be in (0.05, 10] m/s");
  if (!(std::abs(current_mps) <= 5)) return Fail(why, "current_mps must be in [-5, 5] m/s");
  if (!std::isfinite(payload_kg)) return Fail(why, "payload_kg must be finite");
  if (!(depth_m >= 0 && depth_m <= 11000)) return Fail(why, "depth_m must be in [0, 11000] m");
  return true;
}

bool ConfirmOptions::IsValid(std::string* why) const {
  if (!(settle_s >= 0 && settle_s <= 1e6)) return Fail(why, "settle_s must be in [0, 1e6] s");
  if (!(length_m >= 10 && length_m <= 1e7))
    return Fail(why, "the measured length must be in [10 m, 10000 km]");
  if (!(output_interval_s > 0 && output_interval_s <= 600))
    return Fail(why, "output_interval_s must be in (0, 600] s");
  return true;
}

bool StudyOptions::IsValid(std::string* why) const {
  if (!(route_length_m > 0 && std::isfinite(route_length_m)))
    return Fail(why, "the route length must be > 0");
  if (design_point && !(design_point->stw_mps > 0 && design_point->range_m > 0))
    return Fail(why, "the design point's speed and range must be > 0");
  if (!(water_density_kgpm3 >= 900 && water_density_kgpm3 <= 1100))
    return Fail(why, "the water density must be in [900, 1100] kg/m3");
  if (!(initial_soc < 0 || (initial_soc > 0 && initial_soc <= 1)))
    return Fail(why, "initial_soc must be in (0, 1] (or < 0 for the vehicle's)");
  if (!(reserve_fraction >= 0 && reserve_fraction < 1))
    return Fail(why, "reserve_fraction must be in [0, 1)");
  if (!(stw_min_mps > 0.05 && stw_max_mps > stw_min_mps && stw_max_mps <= 10))
    return Fail(why, "the speed limits must satisfy 0.05 < min < max <= 10 m/s");
  if (!(min_sog_mps > 0)) return Fail(why, "the least ground speed must be > 0");
  return confirmation.IsValid(why);
}

bool Study::IsValid(std::string* why) const {
  if (!options.IsValid(why)) return false;
  if (cases.empty()) return Fail(why, "the study has no cases");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::string w;
    if (!cases[i].IsValid(&w))
      return Fail(why, "case " + std::to_string(i) + " (" + cases[i].label + "): " + w);
  }
  if (uncertainty) {
    std::string w;
    if (!uncertainty->IsValid(&w)) return Fail(why, "uncertainty: " + w);
  }
  return true;
}

}  // namespace simauv::endurance
