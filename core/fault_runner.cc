// Faults fired on the plant, the emergency reaction, the command overrides, saturation counts.
#include "core/fault_runner.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/dynamics.h"
#include "core/motor.h"
#include "core/units.h"

namespace simauv {

namespace {
using I = StateIndex;
constexpr double kTankEndKg = 0.01;  // within 10 g of an end counts as at it

// printf-style text (core has no formatting library).
template <typename... A>
std::string Text(const char* format, A... a) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a...);
  return buf;
}
}  // namespace

FaultRunner::FaultRunner(
    const Vehicle& vehicle, const EmergencyPlan& plan, std::vector<Fault> faults, double dt_s)
    : vehicle_(vehicle), plan_(plan), faults_(std::move(faults)), dt_s_(dt_s) {
  std::stable_sort(
      faults_.begin(), faults_.end(), [](const Fault& a, const Fault& b) { return a.at_s < b.at_s; });
  for (const PlaneT<double>& p : vehicle.planes)
    counters_.push_back({false, {"plane " + p.name + " at its stop", 0, 0}});
  counters_.push_back({false, {"motor at its torque limit", 0, 0}});
  for (const TankT* t : {&vehicle.mass.fore, &vehicle.mass.aft}) {
    counters_.push_back({false, {t->name + " tank empty", 0, 0}});
    counters_.push_back({false, {t->name + " tank full", 0, 0}});
  }
}

double FaultRunner::FloodedKg(double t) const {
  double kg = 0;
  for (const Fault* f : floods_) kg += std::clamp(f->rate_kgps * (t - f->at_s), 0.0, f->until_kg);
  return kg;
}

void FaultRunner::Rebuild(Vehicle* plant) const {
  MassT<double> m = vehicle_.mass;
  for (const auto& [kg, r] : released_) AddPointMass(&m, -kg, r);
  for (const Fault* f : floods_) {
    const double kg = std::clamp(f->rate_kgps * (flood_time_s_ - f->at_s), 0.0, f->until_kg);
    if (kg > 0) AddPointMass(&m, kg, f->position_m);
  }
  if (emergency_on_ && plan_.blow_tanks && plan_.blow_rate_kgps > 0)
    m.fore.fill_rate_kgps = m.aft.fill_rate_kgps = plan_.blow_rate_kgps;
  plant->mass = m;
}

bool FaultRunner::FireDue(double t, Vehicle* plant, std::vector<FaultEvent>* events) {
  bool restart = false;
  for (; next_ < faults_.size() && faults_[next_].at_s <= t + 1e-9; ++next_) {
    const Fault& f = faults_[next_];
    events->push_back({t, FaultKindName(f.kind), f.label});
    switch (f.kind) {
      case FaultKind::kPlaneJam:
        for (std::size_t k = 0; k < f.planes.size(); ++k)
          jam_rad_[static_cast<std::size_t>(f.planes[k])] = f.plane_angle_rad[k];
        break;
      case FaultKind::kPropellerLoss:
        plant->propulsion.thrust_factor *= f.fraction;
        plant->propulsion.torque_factor *= f.fraction;
        restart = true;
        break;
      case FaultKind::kMotorFailure:
        plant->propulsion.motor_torque_max_Nm = 0;
        plant->propulsion.motor_power_max_W = 0;
        restart = true;
        break;
      case FaultKind::kDropWeight:
        released_.emplace_back(f.mass_kg, f.position_m);
        Rebuild(plant);
        restart = true;
        break;
      case FaultKind::kFlood:
        floods_.push_back(&f);
        break;
      case FaultKind::kPumpFailure:
        pump_frozen_[static_cast<std::size_t>(f.tank)] = true;
        break;
      case FaultKind::kSensorStuck:
        stuck_pending_[static_cast<std::size_t>(f.sensor)] = true;
        break;
    }
  }
  return restart;
}

Measurements FaultRunner::Measured(Measurements m) {
  for (std::size_t s = 0; s < stuck_.size(); ++s) {
    if (!stuck_pending_[s]) continue;
    const auto sensor = static_cast<StuckSensor>(s);
    stuck_[s] = sensor == StuckSensor::kDepth     ? m.depth_m
                : sensor == StuckSensor::kPitch   ? m.pitch_rad
                : sensor == StuckSensor::kHeading ? m.heading_rad
                                                  : m.stw_mps;
    stuck_pending_[s] = false;
  }
  if (const auto& d = stuck_[static_cast<int>(StuckSensor::kDepth)]) {
    m.depth_m = *d;
    m.depth_rate_mps = 0;  // a frozen gauge, differentiated
  }
  if (const auto& p = stuck_[static_cast<int>(StuckSensor::kPitch)]) {
    m.pitch_rad = *p;
    m.q_radps = 0;
  }
  if (const auto& h = stuck_[static_cast<int>(StuckSensor::kHeading)]) {
    m.heading_rad = *h;
    m.r_radps = 0;
  }
  if (const auto& v = stuck_[static_cast<int>(StuckSensor::kSpeed)]) m.sog_mps = m.stw_mps = *v;
  return m;
}

bool FaultRunner::Emergency(double t, const Measurements& m, double rpm_command, Vehicle* plant,
    std::vector<FaultEvent>* events, SetPoints* sp) {
  bool restart = false;
  if (plan_.defined && !emergency_on_) {
    no_thrust_for_s_ =
        (rpm_command > 0 && m.stw_mps < plan_.no_thrust_speed_mps) ? no_thrust_for_s_ + dt_s_ : 0;
    std::string why;
    const double flooded = FloodedKg(t);
    if (m.depth_m > plan_.max_depth_m) why = Text("depth %.1f m > %.1f m", m.depth_m, plan_.max_depth_m);
    else if (std::abs(m.pitch_rad) > plan_.max_pitch_rad)
      why = Text("|pitch| %.1f deg > %.1f deg", std::abs(m.pitch_rad) * kDegPerRad,
          plan_.max_pitch_rad * kDegPerRad);
    else if (flooded > plan_.leak_kg)
      why = Text("leak: %.1f kg flooded > %.1f kg", flooded, plan_.leak_kg);
    else if (no_thrust_for_s_ >= plan_.no_thrust_s - 1e-9)
      why = Text("no thrust: speed %.2f m/s < %.2f m/s for %.0f s", m.stw_mps, plan_.no_thrust_speed_mps,
          no_thrust_for_s_);
    if (!why.empty()) {
      emergency_on_ = true;
      events->push_back({t, "emergency", why + "; actions: " + plan_.ActionNames()});
      if (plan_.drop_weight) released_.emplace_back(plan_.drop_weight_kg, plan_.drop_weight_position_m);
      Rebuild(plant);
      restart = true;
    }
  }
  if (emergency_on_) {
    sp->depth_m = 0;
    if (plan_.stop_propeller) {
      sp->speed_control = false;
      sp->rpm = 0;
    }
  }
  return restart;
}

void FaultRunner::Override(const Eigen::Matrix<double, kNumVirtualCommands, 1>& virtual_command,
    const ControllerGains& gains, ActuatorCommand* cmd) const {
  const std::size_t n = vehicle_.planes.size();
  if (emergency_on_) {
    if (plan_.blow_tanks) cmd->fore_fill_kg = cmd->aft_fill_kg = 0;
    if (plan_.stop_propeller) cmd->rpm = 0;
    if (plan_.planes_full_rise) {
      // Nose up (a negative sternplane, core/controller.h sign senses) and rise (a positive
      // bowplane), each at the virtual limit; rudder and roll stay the controller's.
      Eigen::Matrix<double, kNumVirtualCommands, 1> v = virtual_command;
      v(kSternplane) = -gains.virtual_limit_rad;
      v(kBowplane) = gains.virtual_limit_rad;
      const auto& mix = vehicle_.mixing[gains.mode];
      for (std::size_t i = 0; i < n; ++i) {
        const double pl = vehicle_.planes[i].max_deflection_rad;
        cmd->plane_rad[i] = std::clamp(mix.row(static_cast<int>(i)).dot(v), -pl, pl);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (jam_rad_[i]) cmd->plane_rad[i] = *jam_rad_[i];
  // A frozen pump holds its tank, unless the reaction blows it with air (a blow rate).
  const bool air_blow = emergency_on_ && plan_.blow_tanks && plan_.blow_rate_kgps > 0;
  if (pump_frozen_[0] && !air_blow) cmd->fore_fill_kg = -1;
  if (pump_frozen_[1] && !air_blow) cmd->aft_fill_kg = -1;
}

bool FaultRunner::UpdateMass(double t_mid, Vehicle* plant) {
  if (floods_.empty()) return false;
  const double kg = FloodedKg(t_mid);
  if (kg == flood_mass_kg_) return false;
  flood_mass_kg_ = kg;
  flood_time_s_ = t_mid;
  Rebuild(plant);
  return true;
}

void FaultRunner::Count(const Vehicle& plant, double rho_kgpm3, const StateVector<double>& x,
    const ActuatorCommand& held, double dt_s) {
  if (!(dt_s > 0)) return;
  const std::size_t n = plant.planes.size();
  for (std::size_t i = 0; i < n; ++i)
    counters_[i].Update(
        std::abs(held.plane_rad[i]) >= plant.planes[i].max_deflection_rad * (1 - 1e-9), dt_s);
  // The motor: the torque the shaft takes, 2 pi J n' + Q (Q of the screw as far as it is
  // in the water), against what the motor gives at its speed (core/motor.h).
  const PropulsionT<double>& pr = plant.propulsion;
  const Vec6T<double> nu = x.segment<6>(I::kU);
  PropellerLoad<double> load;
  PropellerWrench<double>(pr, x(I::kPropN), nu, rho_kgpm3, &load);
  const Eigen::Matrix3d R = RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  const Vec3 down_B = R.transpose().col(2);
  const double q = load.torque_Nm * PropellerImmersion<double>(pr, x(I::kDown), down_B);
  const double motor_torque =
      (2.0 * M_PI * pr.shaft_inertia_kgm2 * x(I::kPropNDot) + q) / (pr.gear_ratio * pr.gear_efficiency);
  const double available = MotorTorqueAvailable(pr, 2.0 * M_PI * x(I::kPropN) * pr.gear_ratio);
  counters_[n].Update(available > 0 && motor_torque >= 0.99 * available, dt_s);
  const double fill[2] = {x(I::kFore), x(I::kAft)};
  const double set[2] = {held.fore_fill_kg, held.aft_fill_kg};
  const TankT* tanks[2] = {&plant.mass.fore, &plant.mass.aft};
  for (int k = 0; k < 2; ++k) {
    const bool holding = set[k] < 0;
    counters_[n + 1 + 2 * k].Update(!holding && set[k] <= 0 && fill[k] <= kTankEndKg, dt_s);
    counters_[n + 2 + 2 * k].Update(
        !holding && set[k] >= tanks[k]->capacity_kg && fill[k] >= tanks[k]->capacity_kg - kTankEndKg,
        dt_s);
  }
}

std::vector<SaturationCount> FaultRunner::saturations() const {
  std::vector<SaturationCount> out;
  for (const Counter& c : counters_) out.push_back(c.count);
  return out;
}

}  // namespace simauv
