// The gain-design aid (issue 17): given a natural frequency and damping per loop (heading,
// pitch, depth), new [G] gains by a small optimisation on the linear closed loop of
// design/closed_loop.h, checked by the exact linearisation and by step responses flown by the
// mission loop (core/mission.h) against the linear model's prediction.  design/README.md §6.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/mission.h"
#include "core/vehicle.h"
#include "design/closed_loop.h"

namespace simauv::design {

/// The loops the aid designs: each is the [G] columns of one error (and its rate).
enum class DesignLoop { kHeading, kPitch, kDepth };
inline constexpr int kNumDesignLoops = 3;
const char* DesignLoopName(DesignLoop loop);  ///< "heading", "pitch", "depth"

/// What one loop should do: its free response from an error returns like a second-order
/// system of this natural frequency and damping.  NaN: the default (design/README.md §6:
/// wn = 0.8, 1.5, 0.25 U/L for heading, pitch, depth; damping 0.7, 0.7, 0.8).
struct LoopTarget {
  double natural_frequency_radps = std::numeric_limits<double>::quiet_NaN();
  double damping_ratio = std::numeric_limits<double>::quiet_NaN();
};

struct DesignTargets {
  LoopTarget loops[kNumDesignLoops];
  double min_damping = 0.3;         ///< every mode a loop acts on, at least this damped
  double min_gain_margin_db = 6.0;  ///< every loop (and the lower margin of an unstable plant)
  double min_phase_margin_deg = 30.0;
  int max_evaluations = 600;  ///< of the linear model by the optimiser
  bool IsValid(std::string* why) const;
};

/// A second-order fit of a free response y(t) / y(0): natural frequency and damping.
struct SecondOrder {
  double natural_frequency_radps = 0, damping_ratio = 0;
  double rms_error = 0;  ///< of the fit, in units of the initial error
};

/// y(t) / y(0) of x'' + 2 zeta wn x' + wn^2 x = 0 from x(0) = 1, x'(0) = 0.
double SecondOrderFree(double wn, double zeta, double t_s);

/// The second-order response closest (least squares) to `y` / y[0] at times `t_s`.
SecondOrder FitSecondOrder(const std::vector<double>& t_s, const std::vector<double>& y);

/// One entry of [G] the design changed.
struct GainChange {
  int command = 0, channel = 0;  ///< row (VirtualCommand), column (ControlChannel)
  double before = 0, after = 0;
};

struct LoopResult {
  DesignLoop loop = DesignLoop::kHeading;
  bool designed = false;  ///< false: the control file closes no such loop (note says so)
  std::string note;
  double target_wn_radps = 0, target_zeta = 0;
  std::vector<GainChange> changes;
  /// The linear free response from an error, fitted by a second-order system, before and
  /// after (the exact linearisation of the proposed gains).
  SecondOrder before, after;
};

/// A set-point step flown by the mission loop and predicted by the linear model.
struct StepResponse {
  std::string loop;         ///< "depth" (m) or "heading" (rad)
  double step = 0;          ///< its size, in the loop's unit (small: the planes stay linear)
  double start_s = 0;       ///< when it was ordered in the mission
  std::vector<double> t_s;  ///< from the order, one per controller tick
  std::vector<double> linear, nonlinear;  ///< the error from the new set point
  SecondOrder fit_linear, fit_nonlinear;
  double overshoot_linear = 0, overshoot_nonlinear = 0;  ///< fractions of the step
  double max_difference = 0;  ///< largest |nonlinear - linear|, fraction of the step
};

struct GainDesign {
  ControllerGains gains;  ///< the proposal: the file's gains with the designed [G] entries
  bool converged = false;
  std::string message;  ///< the optimiser's stop (its evaluation limit says so)
  int evaluations = 0;
  double cost_before = 0, cost_after = 0;
  DesignTargets targets;  ///< with the defaults filled in
  std::vector<LoopResult> loops;
  Linearisation before, after;      ///< exact linearisations of the file's and the proposed gains
  std::vector<StepResponse> steps;  ///< depth and heading, by the proposed gains
  /// Floors the proposal sits on (within 1 dB, 3 deg or 0.03 of damping): where a target
  /// gave way to a floor, e.g. a directionally unstable hull's lower gain margin.
  std::vector<std::string> binding;
  double wall_time_s = 0;
};

/// Designs the gains at `point`.  @throws std::invalid_argument for bad targets or a point;
/// std::runtime_error when the closed loop cannot be linearised (no trim).
GainDesign DesignGains(const Vehicle& vehicle, const ControllerGains& gains, const OperatingPoint& point,
    const DesignTargets& targets, const Environment& env = {});

/// A depth step and a heading step flown by RunMission from the linearisation's equilibrium
/// (the set-point rate limits lifted so the order is a true step; each step small enough that
/// the linear model's largest virtual command stays below half its limit), against the linear
/// model's prediction from the same initial error.  Also what plain `simauv linearise --steps`
/// prints.
std::vector<StepResponse> StepResponses(const Vehicle& vehicle, const ControllerGains& gains,
    const Linearisation& lin, const Environment& env = {});

}  // namespace simauv::design
