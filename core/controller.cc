// The control computer: plane set-point law with anti-windup, speed feed-forward plus PID.
#include "core/controller.h"

#include <algorithm>
#include <cmath>

#include "core/dynamics.h"
#include "core/powering.h"

namespace simauv {

bool ControllerGains::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(rate_hz > 0 && rate_hz <= 1000)) return fail("rate_hz must be in (0, 1000]");
  if (mode < 0 || mode >= kNumControlModes) return fail("mode must be 0, 1 or 2");
  if (!feedback.allFinite() || !integral.allFinite() || !feedforward.allFinite())
    return fail("gains must be finite");
  if (!(virtual_limit_rad > 0)) return fail("virtual_limit_rad must be positive");
  if (!(integrator_limit > 0)) return fail("integrator_limit must be positive");
  if (!(depth_rate_limit_mps > 0 && heading_rate_limit_radps > 0 && speed_rate_limit_mps2 > 0))
    return fail("set-point rate limits must be positive");
  return emergency.IsValid(why);
}

double WrapAngle(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a < 0) a += 2 * M_PI;
  return a - M_PI;
}

Measurements Measure(const StateVector<double>& x, const Environment& env) {
  using I = StateIndex;
  const Eigen::Matrix3d R = RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  const Eigen::Vector3d vw = R * x.segment<3>(I::kU);
  const Eigen::Vector3d vg = vw + env.current_N_mps;
  Measurements m;
  m.depth_m = x(I::kDown);
  m.depth_rate_mps = vg(2);
  m.roll_rad = e(0);
  m.pitch_rad = e(1);
  m.heading_rad = e(2);
  m.p_radps = x(I::kP);
  m.q_radps = x(I::kQ);
  m.r_radps = x(I::kR);
  m.sog_mps = vg.head<2>().norm();
  m.stw_mps = vw.head<2>().norm();
  return m;
}

void SpeedFeedForward(const Vehicle& vehicle, const Environment& env, std::vector<double>* stw_mps,
    std::vector<double>* rpm) {
  Environment still = env;
  still.current_N_mps.setZero();
  stw_mps->clear();
  rpm->clear();
  stw_mps->push_back(0.0);
  rpm->push_back(0.0);
  const double rpm_max = vehicle.propulsion.motor_speed_max_rpm / vehicle.propulsion.gear_ratio;
  for (double v = 0.1; v < 15.0; v += 0.05) {
    double n = 0, p = 0;
    if (!SteadyPropellerSpeed(vehicle, still, v, &n, &p)) break;
    stw_mps->push_back(v);
    rpm->push_back(n * 60);
    if (n * 60 > rpm_max) break;
  }
}

Controller::Controller(const Vehicle& vehicle, ControllerGains gains, std::vector<double> ff_stw_mps,
    std::vector<double> ff_rpm)
    : vehicle_(vehicle), gains_(gains), ff_speed_(std::move(ff_stw_mps)), ff_rpm_(std::move(ff_rpm)) {
  std::string why;
  if (!gains_.IsValid(&why)) throw std::invalid_argument("controller gains: " + why);
  if (ff_speed_.size() < 2 || ff_speed_.size() != ff_rpm_.size())
    throw std::invalid_argument("controller: the feed-forward table needs at least two speeds");
}

double Controller::FeedForwardRpm(double v) const {
  if (v <= ff_speed_.front()) return ff_rpm_.front();
  if (v >= ff_speed_.back()) return ff_rpm_.back();
  const auto it = std::upper_bound(ff_speed_.begin(), ff_speed_.end(), v);
  const std::size_t k = static_cast<std::size_t>(it - ff_speed_.begin());
  const double f = (v - ff_speed_[k - 1]) / (ff_speed_[k] - ff_speed_[k - 1]);
  return ff_rpm_[k - 1] + f * (ff_rpm_[k] - ff_rpm_[k - 1]);
}

void Controller::Reset(const Measurements& m, const SetPoints& sp) {
  integral_.setZero();
  virt_.setZero();
  speed_integral_ = 0;
  have_last_speed_error_ = false;
  shaped_ = sp;
  // Shapers start where the vehicle is, so a mission's first set point is approached at
  // the set-point rate limits rather than as a step.
  shaped_.depth_m = m.depth_m;
  shaped_.heading_rad = m.heading_rad;
  shaped_.sog_mps = m.sog_mps;
}

void Controller::set_memory(const Memory& m) {
  integral_ = m.integral;
  speed_integral_ = m.speed_integral;
  last_speed_error_ = m.last_speed_error;
  have_last_speed_error_ = m.have_last_speed_error;
  shaped_ = m.shaped;
}

void Controller::Update(const Measurements& m, const SetPoints& sp, double dt, ActuatorCommand* cmd) {
  // Set-point shaping: rate-limited approach to the mission's set points.
  auto approach = [](double from, double to, double max_step) {
    return from + std::clamp(to - from, -max_step, max_step);
  };
  const double depth_before = shaped_.depth_m;
  shaped_.depth_m = approach(shaped_.depth_m, sp.depth_m, gains_.depth_rate_limit_mps * dt);
  // The shaped depth set point's own rate is the depth-rate set point.
  const double depth_rate_sp = dt > 0 ? (shaped_.depth_m - depth_before) / dt : 0.0;
  shaped_.heading_rad =
      WrapAngle(shaped_.heading_rad + std::clamp(WrapAngle(sp.heading_rad - shaped_.heading_rad),
                                          -gains_.heading_rate_limit_radps * dt,
                                          gains_.heading_rate_limit_radps * dt));
  shaped_.sog_mps = approach(shaped_.sog_mps, sp.sog_mps, gains_.speed_rate_limit_mps2 * dt);
  shaped_.pitch_rad = sp.pitch_rad;
  shaped_.roll_rad = sp.roll_rad;
  shaped_.speed_control = sp.speed_control;
  shaped_.rpm = sp.rpm;

  // {dY}: measured minus set point.
  Eigen::Matrix<double, kNumChannels, 1> dy;
  dy(kYaw) = WrapAngle(m.heading_rad - shaped_.heading_rad);
  dy(kPitch) = m.pitch_rad - shaped_.pitch_rad;
  dy(kRoll) = m.roll_rad - shaped_.roll_rad;
  dy(kYawRate) = m.r_radps;
  dy(kPitchRate) = m.q_radps;
  dy(kRollRate) = m.p_radps;
  dy(kDepth) = m.depth_m - shaped_.depth_m;
  dy(kDepthRate) = m.depth_rate_mps - depth_rate_sp;
  // {dYp}: the commanded set points.
  Eigen::Matrix<double, kNumChannels, 1> yp = Eigen::Matrix<double, kNumChannels, 1>::Zero();
  yp(kYaw) = shaped_.heading_rad;
  yp(kPitch) = shaped_.pitch_rad;
  yp(kRoll) = shaped_.roll_rad;
  yp(kDepth) = shaped_.depth_m;
  yp(kDepthRate) = depth_rate_sp;

  const GainMatrix& G = gains_.feedback;
  const GainMatrix& Ig = gains_.integral;
  Eigen::Matrix<double, kNumVirtualCommands, 1> bias =
      Eigen::Matrix<double, kNumVirtualCommands, 1>::Zero();
  bias(kSternplane) = -G(kSternplane, kPitch) * gains_.pitch_correction_rad;
  const Eigen::Matrix<double, kNumVirtualCommands, 1> without_integral =
      G * dy + gains_.feedforward * yp + bias;
  const double lim = gains_.virtual_limit_rad;

  // Anti-windup by conditional integration: a channel's error is integrated only if no
  // virtual command it feeds is saturated in the direction the integration would push.
  const Eigen::Matrix<double, kNumVirtualCommands, 1> trial = without_integral + Ig * integral_;
  for (int c = 0; c < kNumChannels; ++c) {
    bool allowed = true;
    for (int k = 0; k < kNumVirtualCommands; ++k) {
      if (Ig(k, c) == 0.0) continue;
      const double push = Ig(k, c) * dy(c);
      if ((trial(k) >= lim && push > 0) || (trial(k) <= -lim && push < 0)) allowed = false;
    }
    if (allowed)
      integral_(c) =
          std::clamp(integral_(c) + dy(c) * dt, -gains_.integrator_limit, gains_.integrator_limit);
  }
  virt_ = (without_integral + Ig * integral_).cwiseMax(-lim).cwiseMin(lim);

  Eigen::Matrix<double, kNumVirtualCommands, 1> applied = virt_;
  if (break_channel_ >= 0 && break_channel_ < kNumVirtualCommands)
    applied(break_channel_) = break_value_;
  const auto& mix = vehicle_.mixing[gains_.mode];
  for (std::size_t i = 0; i < vehicle_.planes.size(); ++i) {
    const double d = mix.row(static_cast<int>(i)).dot(applied);
    const double pl = vehicle_.planes[i].max_deflection_rad;
    cmd->plane_rad[i] = std::clamp(d, -pl, pl);
  }

  // Propeller: direct rpm, or feed-forward from the speed set point plus PID on SOG error.
  const double rpm_max = vehicle_.propulsion.motor_speed_max_rpm / vehicle_.propulsion.gear_ratio;
  if (!shaped_.speed_control) {
    cmd->rpm = std::clamp(shaped_.rpm, 0.0, rpm_max);
    ApplyRpmBreak(cmd);
    return;
  }
  const double e = shaped_.sog_mps - m.sog_mps;
  const double de = have_last_speed_error_ && dt > 0 ? (e - last_speed_error_) / dt : 0.0;
  last_speed_error_ = e;
  have_last_speed_error_ = true;
  // The feed-forward table is still-water rpm against speed through the water: look it up
  // at the through-water speed the SOG set point implies, set point minus the along-track
  // current the computer measures (SOG - STW); in still water that is the set point itself.
  const double ff = FeedForwardRpm(shaped_.sog_mps - (m.sog_mps - m.stw_mps));
  const double pd = gains_.speed_kp_rpm_per_mps * e + gains_.speed_kd_rpm_s_per_mps * de;
  const double trial_rpm = ff + pd + gains_.speed_ki_rpm_per_m * speed_integral_;
  if (!((trial_rpm >= rpm_max && e > 0) || (trial_rpm <= 0 && e < 0)))
    speed_integral_ = std::clamp(
        speed_integral_ + e * dt, -gains_.speed_integrator_limit_m, gains_.speed_integrator_limit_m);
  cmd->rpm = std::clamp(ff + pd + gains_.speed_ki_rpm_per_m * speed_integral_, 0.0, rpm_max);
  ApplyRpmBreak(cmd);
}

void Controller::ApplyRpmBreak(ActuatorCommand* cmd) {
  computed_rpm_ = cmd->rpm;
  if (break_channel_ == kBreakPropeller) cmd->rpm = break_value_;
}

}  // namespace simauv
