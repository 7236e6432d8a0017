// Steady level-flight trim by Powell's hybrid method.
#include "core/trim.h"

#include <unsupported/Eigen/NonLinearOptimization>
#include <cmath>
#include <stdexcept>

#include "core/motor.h"

namespace simauv {

bool TrimOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(stw_mps > 0.05 && stw_mps < 20)) return fail("stw_mps must be in (0.05, 20) m/s");
  if (!(depth_m >= 0)) return fail("depth_m must be >= 0");
  if (control_mode < 0 || control_mode >= kNumControlModes)
    return fail("control_mode must be 0, 1 or 2");
  if (!(tolerance > 0)) return fail("tolerance must be positive");
  return true;
}

namespace {

// Unknowns z = [n (rev/s), theta, sternplane, v (m/s), phi, rudder], scaled to order one.
constexpr int kN = 6;
const Eigen::Matrix<double, kN, 1> kScale =
    (Eigen::Matrix<double, kN, 1>() << 1.0, 0.05, 0.05, 0.05, 0.05, 0.05).finished();

struct TrimProblem {
  const Vehicle& vehicle;
  const Environment& env;
  const TrimOptions& opt;
  mutable int evaluations = 0;

  // Builds the state and command for the unknowns.
  void Build(
      const Eigen::Matrix<double, kN, 1>& z_scaled, StateVector<double>* x, ActuatorCommand* cmd) const {
    using I = StateIndex;
    const Eigen::Matrix<double, kN, 1> z = z_scaled.cwiseProduct(kScale);
    const double n = z(0), ds = z(2), v = z(3), dr = z(5);
    double theta = z(1), phi = z(4);
    if (opt.controller && HasIntegral(kPitch)) theta = opt.pitch_set_point_rad;
    if (opt.controller && HasIntegral(kRoll)) phi = opt.roll_set_point_rad;
    // Level flight: the NED vertical velocity vanishes; |v_r| = U.
    const double U = opt.stw_mps;
    const double a = std::tan(theta) / std::cos(phi), b = std::tan(phi);
    const double A = 1 + a * a, B = -2 * a * b * v, C = v * v * (1 + b * b) - U * U;
    const double disc = std::max(0.0, B * B - 4 * A * C);
    const double u = (-B + std::sqrt(disc)) / (2 * A);
    const double w = a * u - b * v;
    *x = StateVector<double>::Zero();
    (*x)(I::kU) = u;
    (*x)(I::kV) = v;
    (*x)(I::kW) = w;
    (*x)(I::kDown) = opt.depth_m;
    x->segment<4>(I::kQw) = QuaternionFromEuler(phi, theta, 0.0);
    (*x)(I::kPropN) = n;
    (*x)(I::kFore) = opt.fore_fill_kg >= 0 ? opt.fore_fill_kg : vehicle.mass.fore.initial_fill_kg;
    (*x)(I::kAft) = opt.aft_fill_kg >= 0 ? opt.aft_fill_kg : vehicle.mass.aft.initial_fill_kg;
    Eigen::Matrix<double, kNumVirtualCommands, 1> virt;
    int mode = opt.control_mode;
    if (opt.controller) {
      virt = ClosedLoopCommands(z);
      mode = opt.controller->mode;
    } else {
      virt << dr, ds, opt.bowplane_rad, opt.roll_command_rad;
    }
    const auto& mix = vehicle.mixing[mode];
    *cmd = ActuatorCommand{};
    cmd->rpm = n * 60.0;
    cmd->fore_fill_kg = (*x)(I::kFore);
    cmd->aft_fill_kg = (*x)(I::kAft);
    cmd->payload_kg = opt.payload_kg;
    for (std::size_t i = 0; i < vehicle.planes.size(); ++i) {
      const double d = mix.row(i).dot(virt);
      cmd->plane_rad[i] = d;
      (*x)(I::kDelta + i) = d;
    }
  }

  bool HasIntegral(int channel) const {
    return opt.controller && opt.controller->integral.col(channel).cwiseAbs().sum() > 0;
  }

  // The controller's steady virtual commands.  Unknown slots: 1 pitch (or its integral),
  // 2 depth error (or its integral), 4 roll (or its integral), 5 yaw error (or its integral).
  Eigen::Matrix<double, kNumVirtualCommands, 1> ClosedLoopCommands(
      const Eigen::Matrix<double, kN, 1>& z, const StateVector<double>* /*x*/ = nullptr) const {
    const ControllerGains& g = *opt.controller;
    Eigen::Matrix<double, kNumChannels, 1> dy = Eigen::Matrix<double, kNumChannels, 1>::Zero(), in = dy;
    auto slot = [&](int channel, double value, double error_if_p) {
      if (HasIntegral(channel)) {
        in(channel) = value;
      } else {
        dy(channel) = error_if_p;
      }
    };
    slot(kPitch, z(1), z(1) - opt.pitch_set_point_rad);
    slot(kRoll, z(4), z(4) - opt.roll_set_point_rad);
    slot(kDepth, z(2), z(2));
    slot(kYaw, z(5), z(5));
    Eigen::Matrix<double, kNumChannels, 1> yp = Eigen::Matrix<double, kNumChannels, 1>::Zero();
    yp(kPitch) = opt.pitch_set_point_rad;
    yp(kRoll) = opt.roll_set_point_rad;
    Eigen::Matrix<double, kNumVirtualCommands, 1> bias =
        Eigen::Matrix<double, kNumVirtualCommands, 1>::Zero();
    bias(kSternplane) = -g.feedback(kSternplane, kPitch) * g.pitch_correction_rad;
    return g.feedback * dy + g.integral * in + g.feedforward * yp + bias;
  }

  int operator()(const Eigen::VectorXd& z, Eigen::VectorXd& f) const {
    ++evaluations;
    StateVector<double> x;
    ActuatorCommand cmd;
    Build(z, &x, &cmd);
    const StateVector<double> xd = StateDerivative<double>(vehicle, env, x, cmd);
    f = xd.segment<6>(StateIndex::kU);
    // Scale angular accelerations to the size of linear ones over the vehicle length.
    f.tail<3>() *= vehicle.hull.length_m;
    return f.allFinite() ? 0 : -1;
  }
};

}  // namespace

TrimResult SolveTrim(const Vehicle& vehicle, const Environment& env, const TrimOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("trim: " + why);
  TrimProblem problem{vehicle, env, options};
  Eigen::VectorXd z = Eigen::VectorXd::Zero(kN);
  const double D = ValueOf(vehicle.propulsion.diameter_m);
  const double w = ValueOf(vehicle.propulsion.wake_fraction);
  z(0) = options.stw_mps * (1 - w) / (0.6 * D) / kScale(0);  // J about 0.6 as a start
  Eigen::HybridNonLinearSolver<TrimProblem> solver(problem);
  solver.parameters.xtol = 1e-12;
  solver.parameters.maxfev = 2000;
  solver.diag.setConstant(kN, 1.0);
  solver.useExternalScaling = true;
  const int status = solver.hybrd1(z, options.tolerance);

  TrimResult r;
  StateVector<double> x;
  ActuatorCommand cmd;
  problem.Build(z, &x, &cmd);
  Eigen::VectorXd f(kN);
  problem(z, f);
  r.residual_norm = f.norm();
  r.evaluations = problem.evaluations;
  r.converged = r.residual_norm < 1e-6 && x.allFinite() && x(StateIndex::kPropN) > 0;
  switch (status) {
    case Eigen::HybridNonLinearSolverSpace::RelativeErrorTooSmall:
      r.message = "converged";
      break;
    case Eigen::HybridNonLinearSolverSpace::TooManyFunctionEvaluation:
      r.message = "too many function evaluations";
      break;
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressJacobian:
    case Eigen::HybridNonLinearSolverSpace::NotMakingProgressIterations:
      r.message = "not making progress";
      break;
    default:
      r.message = "solver status " + std::to_string(status);
  }
  if (!r.converged && r.message == "converged")
    r.message = "stopped with residual " + std::to_string(r.residual_norm);
  if (r.converged) r.message = "converged";

  const Eigen::Matrix<double, kN, 1> zs = z.cwiseProduct(kScale);
  DynamicsOutputs<double> out;
  StateDerivative<double>(vehicle, env, x, cmd, &out);
  const PropulsionT<double>& p = vehicle.propulsion;
  r.stw_mps = options.stw_mps;
  r.rpm = zs(0) * 60.0;
  const Eigen::Vector3d eul = EulerFromQuaternion<double>(
      x(StateIndex::kQw), x(StateIndex::kQx), x(StateIndex::kQy), x(StateIndex::kQz));
  r.roll_rad = eul(0);
  r.pitch_rad = eul(1);
  r.sway_mps = zs(3);
  if (options.controller) {
    const Eigen::Matrix<double, kNumVirtualCommands, 1> virt = problem.ClosedLoopCommands(zs);
    r.rudder_rad = virt(kRudder);
    r.sternplane_rad = virt(kSternplane);
    r.bowplane_rad = virt(kBowplane);
    r.roll_command_rad = virt(kRollCommand);
    r.depth_error_m = problem.HasIntegral(kDepth) ? 0.0 : zs(2);
    r.heading_error_rad = problem.HasIntegral(kYaw) ? 0.0 : zs(5);
  } else {
    r.sternplane_rad = zs(2);
    r.rudder_rad = zs(5);
    r.bowplane_rad = options.bowplane_rad;
    r.roll_command_rad = options.roll_command_rad;
  }
  for (std::size_t i = 0; i < vehicle.planes.size(); ++i) r.plane_rad.push_back(cmd.plane_rad[i]);
  r.thrust_N = out.thrust_N;
  r.drag_N = out.thrust_N * (1.0 - p.thrust_deduction);
  r.advance_ratio = out.advance_ratio;
  r.KT = out.KT;
  r.KQ = out.KQ;
  r.propeller_efficiency = out.KQ > 0 ? out.advance_ratio * out.KT / (2 * M_PI * out.KQ) : 0.0;
  r.hull_efficiency = (1.0 - p.thrust_deduction) / (1.0 - p.wake_fraction);
  r.propeller_torque_Nm = out.propeller_torque_Nm;
  r.motor_torque_Nm = out.propeller_torque_Nm / (p.gear_ratio * p.gear_efficiency);
  r.motor_rpm = r.rpm * p.gear_ratio;
  r.shaft_power_W = out.shaft_power_W;
  r.electrical_power_W = out.electrical_power_W;
  r.motor_limited =
      r.motor_torque_Nm > MotorTorqueAvailable(p, r.motor_rpm * 2 * M_PI / 60.0) * (1 + 1e-9) ||
      r.motor_rpm > p.motor_speed_max_rpm;
  r.state = x;
  r.command = cmd;
  return r;
}

}  // namespace simauv
