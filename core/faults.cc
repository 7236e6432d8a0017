// Fault and emergency names, the emergency plan's checks, point-mass changes of the rigid body.
#include "core/faults.h"

#include <cmath>
#include <stdexcept>

#include "core/rigid_body.h"

namespace simauv {

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kPlaneJam:
      return "plane_jam";
    case FaultKind::kPropellerLoss:
      return "propeller_loss";
    case FaultKind::kMotorFailure:
      return "motor_failure";
    case FaultKind::kDropWeight:
      return "drop_weight_release";
    case FaultKind::kFlood:
      return "flood";
    case FaultKind::kPumpFailure:
      return "pump_failure";
    case FaultKind::kSensorStuck:
      return "sensor_stuck";
  }
  return "?";
}

const char* StuckSensorName(StuckSensor s) {
  switch (s) {
    case StuckSensor::kDepth:
      return "depth";
    case StuckSensor::kPitch:
      return "pitch";
    case StuckSensor::kHeading:
      return "heading";
    case StuckSensor::kSpeed:
      return "speed";
  }
  return "?";
}

std::string EmergencyPlan::ActionNames() const {
  std::string s;
  auto add = [&](bool on, const char* name) {
    if (on) s += (s.empty() ? "" : ", ") + std::string(name);
  };
  add(blow_tanks, "blow_tanks");
  add(drop_weight, "drop_weight");
  add(planes_full_rise, "planes_full_rise");
  add(stop_propeller, "stop_propeller");
  return s;
}

bool EmergencyPlan::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!defined) return true;
  if (!(max_depth_m > 0)) return fail("emergency max_depth_m must be positive");
  if (!(max_pitch_rad > 0)) return fail("emergency max_pitch must be positive");
  if (!(no_thrust_s > 0) || !(no_thrust_speed_mps >= 0))
    return fail("emergency no_thrust_s must be positive and its speed >= 0");
  if (!(leak_kg > 0)) return fail("emergency leak_kg must be positive");
  if (!(blow_rate_kgps >= 0)) return fail("emergency blow rate must be >= 0");
  if (drop_weight && !(drop_weight_kg > 0)) return fail("a drop weight needs a positive mass");
  if (ActionNames().empty()) return fail("an emergency section needs at least one action");
  return true;
}

void AddPointMass(MassT<double>* m, double dm_kg, const Vec3& r_m) {
  const double m0 = m->mass_kg, m1 = m0 + dm_kg;
  if (!(m1 > 0)) throw std::invalid_argument("AddPointMass: the mass left must be positive");
  const Eigen::Matrix3d s0 = Skew<double>(m->cg_m), sr = Skew<double>(r_m);
  const Eigen::Matrix3d inertia_origin = m->inertia_cg_kgm2 - m0 * s0 * s0 - dm_kg * sr * sr;
  const Vec3 cg1 = (m0 * m->cg_m + dm_kg * r_m) / m1;
  const Eigen::Matrix3d s1 = Skew<double>(cg1);
  m->mass_kg = m1;
  m->cg_m = cg1;
  m->inertia_cg_kgm2 = inertia_origin + m1 * s1 * s1;
}

}  // namespace simauv
