// Trim over a list of speeds: one row per speed with the endurance and range the battery gives.
#pragma once

#include <string>
#include <vector>

#include "core/trim.h"
#include "core/vehicle.h"

namespace simauv {

/// The conditions every row of a trim table shares.
struct TrimConditions {
  std::string vehicle;
  double depth_m = 50.0;
  double water_density_kgpm3 = kSeaWaterDensityKgpm3;
  int control_mode = 0;  ///< 0, 1, 2
  std::string control_mode_name;
  double hotel_W = 0;
  double battery_capacity_J = 0;
  double initial_soc = 1;
  double motor_torque_max_Nm = 0;
  std::vector<std::string> plane_names;  ///< as TrimResult::plane_rad
};

/// One speed's trim, and what the battery gives at its electrical power.
struct TrimRow {
  TrimResult trim;
  bool has_endurance = false;  ///< a battery and a positive electrical power
  double endurance_s = 0;      ///< battery_capacity_J x initial_soc / electrical power
  double range_m = 0;          ///< endurance x speed through the water
};

struct TrimTable {
  TrimConditions conditions;
  std::vector<TrimRow> rows;  ///< in the order of the speeds asked

  bool AllConverged() const;
};

/// SolveTrim at each speed through the water (m/s), at `depth_m`, in control mode
/// `control_mode` (0, 1, 2), water density `rho_kgpm3`.  Failures to converge are in the
/// rows.  @throws std::invalid_argument for invalid trim options
TrimTable SolveTrimTable(const Vehicle& vehicle, const std::vector<double>& speeds_mps, double depth_m,
    int control_mode, double rho_kgpm3);

}  // namespace simauv
