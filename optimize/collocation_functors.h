// The transcription's row functors, templated on the scalar (double, ceres::Jet, SecondOrder).
//
// Point rows (one set per collocation point): the propeller speed and electrical power of the
// trimmed steady model and the four smooth motor-limit rows of optimize/README.md §1, from
// core/steady_performance.h (the table of trims, interpolated C2).
// Interval rows: the trapezoidal or Hermite-Simpson defects of t and E over one interval.
// All inputs and rows are in the NLP's scaled units; the functors unscale internally.
#pragma once

#include <cmath>

#include "core/steady_performance.h"
#include "optimize/discharge.h"
#include "optimize/planning_problem.h"

namespace simauv::optimize {

inline constexpr int kPointRows = 6;     ///< propeller speed, power, 4 motor-limit rows
inline constexpr int kIntervalRows = 2;  ///< t and E defects

/// Motor limits of core/motor.h MotorTorqueAvailable, as the smooth rows need them.
struct MotorLimits {
  double torque_max_Nm = 0;
  double power_max_W = 0;
  double top_radps = 0;    ///< motor speed at which the available torque reaches zero
  double taper_radps = 0;  ///< 95 % of top: the linear taper starts here
  double gear_ratio = 1;
  double gear_efficiency = 1;

  static MotorLimits Of(const PropulsionT<double>& p) {
    MotorLimits m;
    m.torque_max_Nm = p.motor_torque_max_Nm;
    m.power_max_W = p.motor_power_max_W;
    m.top_radps = p.motor_speed_max_rpm * 2.0 * M_PI / 60.0;
    m.taper_radps = 0.95 * m.top_radps;
    m.gear_ratio = p.gear_ratio;
    m.gear_efficiency = p.gear_efficiency;
    return m;
  }
};

/// Scales of the point rows and their inputs.
struct PointScales {
  double stw_mps = 1.0;  ///< V = z0 * stw_mps
  double n_rps = 1.0;    ///< n = z1 * n_rps
  double power_W = 1.0;  ///< power row divisor (and P's scale)
};

/// rows[0] = (n - n_trim(V)) / n_s (= 0), rows[1] = P_el / P_s (the assembler subtracts
/// P / P_s), rows[2..5] the motor-limit rows (<= 1, <= 1, <= 0, <= 0) of optimize/README.md §1.
/// P_el = P_trim(V) + hotel / eta_dist, the motor torque is Q_trim(V): the table's splines.
template <typename T>
void PointRows(const SteadyPerformance& table, double distribution_efficiency, const MotorLimits& m,
    const PointScales& s, double hotel_W, const T& v_scaled, const T& n_scaled, T* rows) {
  const T V = v_scaled * s.stw_mps;
  const T n = n_scaled * s.n_rps;
  const SteadyPerformance::Values<T> trim = table.Evaluate<T>(V);
  rows[0] = (n - trim.n_rps) / s.n_rps;
  rows[1] = (trim.propulsion_power_W + hotel_W / distribution_efficiency) / s.power_W;
  const T& q = trim.motor_torque_Nm;
  const T w = n * (2.0 * M_PI * m.gear_ratio);  // motor speed
  const double taper = m.top_radps - m.taper_radps;
  rows[2] = q / m.torque_max_Nm;
  rows[3] = q * w / m.power_max_W;
  rows[4] = (q * taper - m.torque_max_Nm * (m.top_radps - w)) / (m.torque_max_Nm * taper);
  rows[5] = (q * w * taper - m.power_max_W * (m.top_radps - w)) / (m.power_max_W * taper);
}

/// Lower and upper bounds of the point rows (after the assembler's -P/P_s on row 1).
inline void PointRowBounds(double* lo, double* hi) {
  const double inf = kInf;
  const double l[kPointRows] = {0, 0, -inf, -inf, -inf, -inf};
  const double u[kPointRows] = {0, 0, 1, 1, 0, 0};
  for (int i = 0; i < kPointRows; ++i) {
    lo[i] = l[i];
    hi[i] = u[i];
  }
}

enum class Scheme { kTrapezoidal, kHermiteSimpson };

/// One interval's constants.  Local variables z, in this order:
/// [t_k, E_k, V_k, P_k, t_k1, E_k1, V_k1, P_k1] then [V_m, P_m] (Hermite-Simpson) then
/// [L_free] (free segment), all scaled.
struct IntervalData {
  Scheme scheme = Scheme::kTrapezoidal;
  bool free = false;
  double h_m = 0;                   ///< interval width (fixed segment)
  double h_per_free = 0;            ///< interval width per unit of scaled L_free (free segment)
  double along_mps[3] = {0, 0, 0};  ///< current at k, m, k+1
  double cross_mps[3] = {0, 0, 0};
  double speed_scale = 1, power_scale = 1, time_scale = 1, energy_scale = 1;
  double row_scale = 1;  ///< defects are multiplied by this (the interval count)
  const DischargeModel* battery = nullptr;

  int NumVariables() const { return 8 + (scheme == Scheme::kHermiteSimpson ? 2 : 0) + (free ? 1 : 0); }
};

/// out[0] = t defect, out[1] = E defect, both scaled (optimize/README.md §2).
template <typename T>
void IntervalDefects(const IntervalData& d, const T* z, T* out) {
  const bool hs = d.scheme == Scheme::kHermiteSimpson;
  const T h = d.free ? z[hs ? 10 : 8] * d.h_per_free : T(d.h_m);
  auto rates = [&](const T& v_scaled, const T& p_scaled, int where, T* ft, T* fe) {
    const T w = GroundSpeed<T>(v_scaled * d.speed_scale, d.along_mps[where], d.cross_mps[where]);
    *ft = 1.0 / w;
    *fe = d.battery->Drain<T>(p_scaled * d.power_scale) / w;
  };
  T ft0, fe0, ft1, fe1;
  rates(z[2], z[3], 0, &ft0, &fe0);
  rates(z[6], z[7], 2, &ft1, &fe1);
  T qt, qe;
  if (hs) {
    T ftm, fem;
    rates(z[8], z[9], 1, &ftm, &fem);
    qt = h * (ft0 + 4.0 * ftm + ft1) / 6.0;
    qe = h * (fe0 + 4.0 * fem + fe1) / 6.0;
  } else {
    qt = h * (ft0 + ft1) / 2.0;
    qe = h * (fe0 + fe1) / 2.0;
  }
  out[0] = d.row_scale * ((z[4] - z[0]) - qt / d.time_scale);
  out[1] = d.row_scale * ((z[5] - z[1]) - qe / d.energy_scale);
}

}  // namespace simauv::optimize
