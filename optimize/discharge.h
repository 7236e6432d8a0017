// The optimiser's battery: the problem's BatterySpec as the core's battery discharge.
#pragma once

#include "core/battery.h"
#include "core/vehicle.h"
#include "optimize/speed_problem.h"

namespace simauv::optimize {

/// The battery as the optimiser sees it: core/battery.h BatteryDischarge (effective energies,
/// SOC = initial_soc - E / capacity_J for every law, optimize/README.md §1).
using DischargeModel = BatteryDischarge;
using simauv::DeratingFactor;

/// The discharge model of `spec`, taking capacity and initial SOC from the vehicle where
/// the spec leaves them unset; `start_soc` (< 0: the initial SOC) is the SOC at the plan's
/// start.  Assumes spec is valid (SpeedProblem::IsValid).
DischargeModel MakeDischargeModel(
    const BatterySpec& spec, const PowerT& vehicle_power, double start_soc);

}  // namespace simauv::optimize
