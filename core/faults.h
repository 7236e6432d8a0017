// Emergencies: faults a mission schedules (a jammed plane, a lost propeller or motor, a drop
// weight released, flooding, a pump failure, a stuck sensor), the control computer's own
// reaction (core/mission.cc applies both), and the saturation counts of a run.
//
// Mass changes (drop weight, flood) are point masses added to the hull's rigid body:
//   m' = m + dm,  r_g' = (m r_g + dm r) / m',  I_O' = I_O - dm S(r)^2,
// I_O the inertia about the body origin (I_O = I_G - m S(r_g)^2), so the rigid-body mass
// matrix M_RB, the weight and its moment all follow; the displaced volume does not change
// (a drop weight inside the envelope, flood water inside the hull).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/vehicle.h"

namespace simauv {

enum class FaultKind {
  kPlaneJam,       ///< planes run to an angle and stay there
  kPropellerLoss,  ///< thrust and torque fall to `fraction` (a blade lost)
  kMotorFailure,   ///< the motor gives no torque: the screw windmills down
  kDropWeight,     ///< `mass_kg` at `position_m` leaves the vehicle
  kFlood,          ///< water enters at `position_m` at `rate_kgps` until `until_kg`
  kPumpFailure,    ///< a ballast tank's pump stops: its fill freezes
  kSensorStuck,    ///< a measurement freezes at its value
};

/// `plane_jam`, `propeller_loss`, ...: the kind's name in mission files and outputs.
const char* FaultKindName(FaultKind kind);

enum class StuckSensor { kDepth, kPitch, kHeading, kSpeed };
const char* StuckSensorName(StuckSensor s);

/// One scheduled fault.  Only the fields of its kind are used.
struct Fault {
  FaultKind kind = FaultKind::kPlaneJam;
  double at_s = 0;
  std::string label;                    ///< what it hit, for outputs ("tail planes", "fore tank")
  std::vector<int> planes;              ///< plane_jam: the planes jammed
  std::vector<double> plane_angle_rad;  ///< plane_jam: each one's jam angle
  double fraction = 0;                  ///< propeller_loss: thrust and torque left, [0, 1)
  double mass_kg = 0;                   ///< drop_weight
  Vec3 position_m = Vec3::Zero();       ///< drop_weight, flood: body point
  double rate_kgps = 0, until_kg = 0;   ///< flood
  int tank = 0;                         ///< pump_failure: 0 fore, 1 aft
  StuckSensor sensor = StuckSensor::kDepth;
};

/// The control computer's emergency logic (control.yaml `emergency:`): any trigger fires
/// every action once, and they hold to the end of the run.
struct EmergencyPlan {
  bool defined = false;
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  // Triggers, on what the computer measures.
  double max_depth_m = kNever;    ///< measured depth below this
  double max_pitch_rad = kNever;  ///< |measured pitch| above this
  /// No thrust: the measured speed through the water below no_thrust_speed_mps for
  /// no_thrust_s seconds while the propeller is commanded to turn.
  double no_thrust_s = kNever;
  double no_thrust_speed_mps = 0;
  double leak_kg = kNever;  ///< the leak detector: flooded water above this
  // Actions.
  bool blow_tanks = false;  ///< empty both tanks at blow_rate_kgps (0: the pump rate)
  double blow_rate_kgps = 0;
  bool drop_weight = false;  ///< release drop_weight_kg at drop_weight_position_m
  double drop_weight_kg = 0;
  Vec3 drop_weight_position_m = Vec3::Zero();
  bool planes_full_rise = false;  ///< virtual sternplane full nose-up, bowplane full rise
  bool stop_propeller = false;    ///< rpm 0

  /// The actions as text: "blow_tanks, drop_weight".
  std::string ActionNames() const;
  bool IsValid(std::string* why) const;
};

/// A fault that fired, or the emergency reaction, in time order.
struct FaultEvent {
  double t_s = 0;
  std::string what;    ///< "plane_jam", ..., or "emergency"
  std::string detail;  ///< the fault's label, or the trigger and the actions run
};

/// Time and episodes at a limit, counted at every controller tick.
struct SaturationCount {
  std::string what;  ///< "plane tail_port_upper at stop", "motor torque limit", "fore tank empty"
  double time_s = 0;
  int episodes = 0;
};

/// Adds a point mass dm (kg; < 0 removes one) at body point r to the rigid body `m`.
/// @throws std::invalid_argument if the mass left would not be positive
void AddPointMass(MassT<double>* m, double dm_kg, const Vec3& r_m);

}  // namespace simauv
