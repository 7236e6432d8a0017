// An endurance study as asked: the options, the base conditions and the expanded cases.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/units.h"
#include "endurance/uncertainty.h"

namespace simauv::endurance {

/// How a case's transit speed is chosen (endurance/README.md §2).
enum class SpeedChoice {
  kFixed,     ///< CaseSpec::stw_mps
  kOptimal,   ///< the speed of least energy per metre over the ground (1-D search)
  kSchedule,  ///< the optimiser's max-range schedule (optimize/speed_optimizer.h)
};
/// The file spellings: a number (`fixed` in outputs), `optimal`, `schedule`.
const char* SpeedChoiceName(SpeedChoice choice);

/// Which steady model gives P(V).
enum class QuickModel {
  kSteady,  ///< core/powering.h SteadyPropellerSpeed: zero incidence, planes at zero
  kTrim,    ///< core/trim.h SolveTrim closed loop, payload and ballast included
};
/// `steady`, `trim`.
const char* QuickModelName(QuickModel model);

/// What the tanks do with a payload's in-water weight.
enum class PayloadBallast {
  kUncompensated,  ///< the tanks keep the vehicle's fill: the vehicle flies heavy
  kCompensated,    ///< the tanks pump out the payload's mass, split to keep the cg
};
/// `uncompensated`, `compensated`.
const char* PayloadBallastName(PayloadBallast ballast);

/// One case's conditions.  Negative capacity, hotel and payload mean "the vehicle's".
struct CaseSpec {
  std::string label;                ///< axis values joined, or the file's label
  std::string series;               ///< the label without the speed axis: one line in a plot
  double capacity_kWh = -1;         ///< nominal (rated) capacity; < 0: the vehicle's
  double capacity_fraction = 1.0;   ///< state of health, (0, 1]
  double temperature_factor = 1.0;  ///< cold-water capacity derating, (0, 1.2]
  double hotel_W = -1;              ///< < 0: the vehicle's power.hotel_W
  SpeedChoice speed = SpeedChoice::kFixed;
  double stw_mps = 2.0;      ///< through the water, kFixed only
  double current_mps = 0.0;  ///< along-track, > 0 following
  double payload_kg = -1;    ///< in-water payload mass; < 0: the vehicle's
  double depth_m = 50.0;
  bool confirm = false;  ///< also fly it by the full simulation

  /// False with the reason for a value out of its range (the ranges of §6).
  bool IsValid(std::string* why) const;
};

/// The shortened full simulation of a confirmed case (endurance/README.md §3).
struct ConfirmOptions {
  double settle_s = 300.0;  ///< flown before the measurement window
  double length_m = 10e3;   ///< over ground, measured
  double output_interval_s = 10.0;

  bool IsValid(std::string* why) const;
};

/// The point the design was sized for, marked in the report.
struct DesignPoint {
  double stw_mps = 0;
  double range_m = 0;
};

/// Options of the whole study.  Negative initial_soc means the vehicle's.
struct StudyOptions {
  std::string name;
  std::string description;
  double route_length_m = 450e3;  ///< the route whose end margin is reported
  std::optional<DesignPoint> design_point;
  QuickModel quick_model = QuickModel::kSteady;
  double water_density_kgpm3 = kSeaWaterDensityKgpm3;
  double initial_soc = -1;        ///< < 0: the vehicle's power.initial_soc
  double reserve_fraction = 0.0;  ///< of capacity, kept back
  double stw_min_mps = 0.3;       ///< the optimal-speed search and the optimiser
  double stw_max_mps = 3.0;
  double min_sog_mps = 0.05;
  PayloadBallast payload_ballast = PayloadBallast::kUncompensated;
  ConfirmOptions confirmation;

  bool IsValid(std::string* why) const;
};

/// One axis of the sweep as written, for the record (summary.json) and the report.
struct SweepAxis {
  std::string name;                 ///< a case key or a grouped axis's name
  std::vector<std::string> values;  ///< each value's label
};

/// The study: its options and the cases to run, in order.
struct Study {
  StudyOptions options;
  CaseSpec base;                ///< the conditions every case starts from
  std::vector<SweepAxis> axes;  ///< the sweep, outermost first
  std::vector<CaseSpec> cases;  ///< the sweep's product, then the explicit cases
  /// The risk analysis (endurance/README.md §9): each case is a plan flown under it.
  std::optional<Uncertainty> uncertainty;

  /// False with the reason for invalid options, no cases, or an invalid case (named).
  bool IsValid(std::string* why) const;
};

}  // namespace simauv::endurance
