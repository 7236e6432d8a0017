// The closed-loop vehicle linearised about a steady trim, with the control computer's
// discrete loops at their own rate: modes, loop margins and free responses (issue 17).
//
// The map linearised is one controller tick of the real code: Measure, Controller::Update,
// then the plant integrated by the core's Integrator over the tick with the commands held.
// Its Jacobian is taken by central differences through that code, so the linear model
// holds exactly what the missions fly (zero-order hold, the sample delay, the plane rate
// limits, the set-point shapers, the integrators); nothing of the law or the dynamics is
// written a second time here.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/simulator.h"
#include "core/vehicle.h"

namespace simauv::design {

/// Where to linearise: steady straight flight at this speed and depth, heading north.
struct OperatingPoint {
  double stw_mps = 2.0;  ///< through the water (still water: also over ground)
  double depth_m = 50.0;
  double settle_s = 900.0;   ///< closed-loop flight from the trim to the loop's own equilibrium
  double min_damping = 0.3;  ///< oscillatory modes of the vehicle below this are a warning
  int margin_points = 3000;  ///< frequencies the margins are read on (fewer: a quicker check)
  bool IsValid(std::string* why) const;
};

/// Which physical motion a mode belongs to (by its participation factors).
enum class ModeKind { kSpeed, kDepthPitch, kHeading, kRoll, kActuator };
const char* ModeKindName(ModeKind kind);

struct Mode {
  std::complex<double> z;  ///< eigenvalue of the one-tick map
  std::complex<double> s;  ///< equivalent continuous root, log(z) / dt (1/s)
  double natural_frequency_radps = 0, damping_ratio = 1;
  double period_s = 0;         ///< 2 pi / Im(s); 0 for a real mode
  double time_constant_s = 0;  ///< -1 / Re(s); negative when the mode grows
  bool stable = true;          ///< |z| < 1
  ModeKind kind = ModeKind::kActuator;
  double participation = 0;  ///< the share of the dominant kind in the mode's participation
};

/// The one-tick map opened at one loop: x+ = A x + B w, y = C x.  w is what the plant is
/// given in that channel, y what the law computed; closing the loop is w = y.
struct OpenLoop {
  std::string name;  ///< rudder, sternplane, bowplane, roll, propeller
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
};

/// Gain and phase margins of one loop (loop gain L = -C (zI - A)^-1 B, z = exp(i w dt)).
/// Where L crosses the negative real axis with |L| < 1 the gain may rise by 1/|L| before the
/// loop goes unstable (the gain margin); with an open-loop-unstable plant it also crosses
/// with |L| > 1, and the gain may only fall by |L| (the lower gain margin).
struct LoopMargins {
  std::string name;
  double gain_margin_db = 0;  ///< +inf: no crossing with |L| < 1 below Nyquist
  double phase_crossover_radps = 0;
  double lower_gain_margin_db = 0;  ///< +inf: no crossing with |L| > 1
  double lower_crossover_radps = 0;
  double phase_margin_deg = 0;  ///< +inf: |L| never crosses 1
  double gain_crossover_radps = 0;
  int open_loop_unstable_poles = 0;  ///< of A (the rest of the loops closed)
};

/// The coordinates of the linear model (plant then controller memory), with units.
struct Coordinate {
  std::string name, unit;
  ModeKind kind;
};

struct Linearisation {
  OperatingPoint point;
  double dt_s = 0;
  bool settled = false;           ///< the closed loop reached an equilibrium in settle_s
  double settle_residual = 0;     ///< largest change of a coordinate over one tick at the end
  std::string settle_coordinate;  ///< which
  double pitch_rad = 0, rpm = 0;  ///< the equilibrium
  Eigen::Vector4d virtual_command = Eigen::Vector4d::Zero();  ///< the law's, at the equilibrium
  std::vector<Coordinate> coordinates;
  Eigen::VectorXd equilibrium;  ///< in the coordinates
  Eigen::MatrixXd A;            ///< closed loop, one tick
  /// What the coordinates leave out (north, east, tanks, energy drawn, unused integrators),
  /// as at the equilibrium: the base every tick of the map starts from.
  StateVector<double> base_state;
  Controller::Memory base_memory;
  ActuatorCommand base_command;
  std::vector<Mode> modes;  ///< one per real root or conjugate pair, slowest first
  std::vector<OpenLoop> open_loops;
  std::vector<LoopMargins> margins;
  std::vector<std::string> warnings;  ///< unstable modes, low damping, margins, no equilibrium
  std::vector<std::string> notes;     ///< modes no loop controls (e.g. a passive roll)
  bool stable = true;
};

/// Trims, settles the closed loop, and linearises it.  Throws std::invalid_argument for a
/// bad point or gains; a trim that does not converge or an integrator failure is a
/// std::runtime_error with the reason.
Linearisation Linearise(const Vehicle& vehicle, const ControllerGains& gains,
    const OperatingPoint& point, const Environment& env = {});

/// A free response from the equilibrium plus a disturbance (in the coordinates), ticks
/// long: by the linear model (deviation A^k d) and by the nonlinear closed loop (the same
/// ticks of the real code).  Rows are ticks 0..ticks, columns the coordinates' deviations.
struct FreeResponse {
  std::vector<double> t_s;
  Eigen::MatrixXd linear, nonlinear;
};
FreeResponse RespondFrom(const Vehicle& vehicle, const ControllerGains& gains, const Linearisation& lin,
    const Eigen::VectorXd& disturbance, int ticks, const Environment& env = {});

/// Index of a coordinate by name (-1 if absent).
int CoordinateIndex(const Linearisation& lin, const std::string& name);

/// Margins of an open loop from its frequency response between 1e-4 rad/s and Nyquist, on
/// `points` log-spaced frequencies (crossings interpolated linearly between them).
LoopMargins MarginsOf(const OpenLoop& loop, double dt_s, int points = 3000);

/// The modes of a one-tick map A (eigenvalues named by their participation factors), slowest
/// first; dead-beat roots (|z| < 1e-6) left out.
std::vector<Mode> ModesOf(
    const Eigen::MatrixXd& A, double dt_s, const std::vector<Coordinate>& coordinates);

/// The control law's error vector {dY} (core/controller.h: yaw, pitch, roll, their rates, depth,
/// depth rate) differentiated with respect to the coordinates at the equilibrium: row ch is
/// d dY_ch / dc, by central differences through the real law (Controller::Update with a unit
/// gain in that channel alone), so a change dG of [G] changes the closed loop by
/// sum_v B_v dG(v, :) D, with B_v the open loop v's input column (design/gain_design.h).
Eigen::MatrixXd ErrorRows(const Vehicle& vehicle, const ControllerGains& gains, const Linearisation& lin,
    const Environment& env = {});

}  // namespace simauv::design
