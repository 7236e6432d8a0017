// Re-integration of the time and energy ODE between the schedule's rows.
#include "optimize/reintegration.h"

#include <algorithm>
#include <cmath>

namespace simauv::optimize {

namespace {

struct Rates {
  double t = 0, e = 0;
};

struct Integrand {
  const PlanningProblem& plan;
  const SteadyModel& steady;
  const Segment& segment;
  double seg_start_m;  // route distance of the segment's local 0
  ControlInterpolation interp;
  double s_a, s_b, v_a, v_m, v_b;
  DefectReport* report;

  double Speed(double s) const {
    const double u = (s - s_a) / (s_b - s_a);
    switch (interp) {
      case ControlInterpolation::kLinear:
        return v_a + u * (v_b - v_a);
      case ControlInterpolation::kQuadratic:
        // Lagrange through (0, v_a), (1/2, v_m), (1, v_b).
        return v_a * 2 * (u - 0.5) * (u - 1) - v_m * 4 * u * (u - 1) + v_b * 2 * u * (u - 0.5);
      case ControlInterpolation::kPiecewiseConstant:
        return v_a;
    }
    return v_a;
  }

  Rates operator()(double s) const {
    const double V = Speed(s);
    double along = 0, cross = 0;
    segment.CurrentAt(s - seg_start_m, &along, &cross);
    const SteadyPoint sp = steady.At(V);
    ++report->substeps;
    const double P = sp.ElectricalPower(steady.vehicle(), segment.hotel_W);
    report->max_torque_violation_Nm =
        std::max(report->max_torque_violation_Nm, sp.motor_torque_Nm - sp.torque_available_Nm);
    report->max_power_violation_W =
        std::max(report->max_power_violation_W, P - plan.battery.power_ceiling_W);
    const double w = GroundSpeed<double>(V, along, cross);
    return {1.0 / w, plan.battery.Drain(P) / w};
  }
};

// Adaptive Simpson on the two rates at once.
void Simpson(const Integrand& f, double a, double b, Rates fa, Rates fm, Rates fb, Rates whole,
    double tol_t, double tol_e, int depth, Rates* sum) {
  const double m = 0.5 * (a + b), h = b - a;
  const Rates fl = f(0.5 * (a + m)), fr = f(0.5 * (m + b));
  const Rates left{h / 12 * (fa.t + 4 * fl.t + fm.t), h / 12 * (fa.e + 4 * fl.e + fm.e)};
  const Rates right{h / 12 * (fm.t + 4 * fr.t + fb.t), h / 12 * (fm.e + 4 * fr.e + fb.e)};
  const double dt = left.t + right.t - whole.t, de = left.e + right.e - whole.e;
  if (depth <= 0 || (std::abs(dt) <= 15 * tol_t && std::abs(de) <= 15 * tol_e)) {
    sum->t += left.t + right.t + dt / 15;
    sum->e += left.e + right.e + de / 15;
    return;
  }
  Simpson(f, a, m, fa, fl, fm, left, tol_t / 2, tol_e / 2, depth - 1, sum);
  Simpson(f, m, b, fm, fr, fb, right, tol_t / 2, tol_e / 2, depth - 1, sum);
}

}  // namespace

bool ReintegrationOptions::IsValid(std::string* why) const {
  if (!(relative_tolerance > 0) || max_depth < 1) {
    if (why) *why = "re-integration: tolerance > 0 and max_depth >= 1";
    return false;
  }
  return true;
}

DefectReport Reintegrate(const PlanningProblem& plan, const SteadyModel& steady,
    const Schedule& schedule, const ReintegrationOptions& options) {
  DefectReport rep;
  const std::vector<ScheduleNode>& nodes = schedule.nodes;
  if (nodes.size() < 2) return rep;
  rep.computed = true;
  const double e_scale = std::max({1.0, std::abs(plan.battery.budget_J), schedule.energy_J});
  const double t_scale = std::max(1.0, schedule.duration_s);
  Rates total;
  std::size_t i = 0;
  int interval = 0;
  int current_segment = -1;
  double seg_start = 0;
  while (i + 1 < nodes.size()) {
    const ScheduleNode& a = nodes[i];
    std::size_t j = i + 1;
    const ScheduleNode* mid = nullptr;
    if (nodes[j].midpoint) {
      mid = &nodes[j];
      ++j;
    }
    const ScheduleNode& b = nodes[j];
    if (a.segment != current_segment) {
      current_segment = a.segment;
      seg_start = a.distance_m;
    }
    if (a.segment != b.segment || !(b.distance_m > a.distance_m)) {
      i = j;  // a segment boundary (duplicated row) or a zero-length piece
      continue;
    }
    const Segment& seg = plan.segments[a.segment];
    const ControlInterpolation interp =
        schedule.interpolation == ControlInterpolation::kQuadratic && mid == nullptr
            ? ControlInterpolation::kLinear
            : schedule.interpolation;
    const Integrand f{plan, steady, seg, seg_start, interp, a.distance_m, b.distance_m, a.stw_mps,
        mid ? mid->stw_mps : 0.5 * (a.stw_mps + b.stw_mps), b.stw_mps, &rep};
    const double s_a = a.distance_m, s_b = b.distance_m, s_m = 0.5 * (s_a + s_b);
    const Rates fa = f(s_a), fm = f(s_m), fb = f(s_b);
    const Rates whole{
        (s_b - s_a) / 6 * (fa.t + 4 * fm.t + fb.t), (s_b - s_a) / 6 * (fa.e + 4 * fm.e + fb.e)};
    Rates sum;
    Simpson(f, s_a, s_b, fa, fm, fb, whole, options.relative_tolerance * std::abs(whole.t) + 1e-14,
        options.relative_tolerance * std::abs(whole.e) + 1e-14, options.max_depth, &sum);
    const double d_t = (b.time_s - a.time_s) - sum.t;
    const double d_e = (b.energy_J - a.energy_J) - sum.e;
    const double d = std::max(std::abs(d_t) / t_scale, std::abs(d_e) / e_scale);
    if (d > rep.max_defect) {
      rep.max_defect = d;
      rep.worst_interval = interval;
    }
    rep.max_time_defect_s = std::max(rep.max_time_defect_s, std::abs(d_t));
    rep.max_energy_defect_J = std::max(rep.max_energy_defect_J, std::abs(d_e));
    total.t += sum.t;
    total.e += sum.e;
    ++interval;
    i = j;
  }
  const ScheduleNode& first = nodes.front();
  const ScheduleNode& last = nodes.back();
  rep.end_time_drift_s = (last.time_s - first.time_s) - total.t;
  rep.end_energy_drift_J = (last.energy_J - first.energy_J) - total.e;
  rep.max_torque_violation_Nm = std::max(0.0, rep.max_torque_violation_Nm);
  rep.max_power_violation_W = std::max(0.0, rep.max_power_violation_W);
  return rep;
}

}  // namespace simauv::optimize
