// Small typed records of a schedule run and a study run, from closed-form models, for the
// I/O round trips and the report pages.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "missions/input_error.h"
#include "missions/schedule_io.h"
#include "missions/study_io.h"

namespace simauv::testing {

// The InputError `read` throws, or a test failure.
template <typename Read>
InputError InputErrorOf(Read read) {
  try {
    read();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "", "");
}

// Two legs of 100 km at 1.8 and 2.1 m/s through the water in a 0.2 m/s current (with, then
// against), 3.1 kW, the state of charge falling linearly.
inline ScheduleRecord SampleScheduleRecord() {
  ScheduleRecord r;
  r.problem_file = "two_legs.yaml";
  r.name = "two legs";
  r.vehicle = "Testfish";
  r.objective = "min_energy";
  r.solver = "ipopt";
  r.status = "optimal";
  r.message = "Ipopt: optimal";
  r.has_answer = true;
  r.solver_report.solver = "ipopt";
  r.solver_report.status = "Solve_Succeeded";
  r.solver_report.iterations = 17;
  r.solver_report.solve_wall_s = 0.25;
  r.solver_report.hessian = "exact";
  r.solver_report.scheme = "hermite-simpson";
  r.solver_report.nodes = 51;
  r.solver_report.variables = 204;
  r.solver_report.constraints = 150;
  r.solver_report.max_constraint_violation = 1e-9;
  r.budget_J = 300e3 * 3600;
  double t = 0, e = 0;
  for (int k = 0; k <= 50; ++k) {
    optimize::ScheduleNode n;
    const bool out = k < 25;
    n.leg = out ? 0 : 1;
    n.segment = n.leg;
    n.outbound = out;
    n.distance_m = 4000.0 * k;
    n.stw_mps = out ? 1.8 : 2.1;
    n.sog_mps = n.stw_mps + (out ? 0.2 : -0.2);
    n.rpm = 210;
    n.power_W = 3100;
    if (k > 0) t += 4000.0 / n.sog_mps, e += 3100 * 4000.0 / n.sog_mps;
    n.time_s = t;
    n.energy_J = e;
    n.soc = 1 - e / r.budget_J;
    n.depth_m = 50;
    n.heading_rad = out ? 0.5 : 0.5 + M_PI;
    r.nodes.push_back(n);
  }
  r.range_m = r.end_distance_m = r.nodes.back().distance_m;
  r.energy_J = r.electrical_energy_J = e;
  r.duration_s = t;
  r.final_soc = r.nodes.back().soc;
  r.defect.computed = true;
  r.defect.max_defect = 2e-7;
  r.defect.substeps = 400;
  r.constant.feasible = true;
  r.constant.stw_mps = 1.95;
  r.constant.range_m = r.range_m;
  r.constant.energy_J = 1.001 * e;
  r.constant.duration_s = 1.02 * t;
  r.gain_measure = "energy_fraction";
  r.gain_fraction = 1 - 1 / 1.001;
  optimize::FlightCheck f;
  f.ok = true;
  f.method = "closed loop";
  f.distance_m = r.range_m;
  f.predicted_energy_J = e;
  f.simulated_energy_J = 1.004 * e;
  f.energy_error = 0.004;
  f.integrator_steps = 12345;
  r.flight = f;
  r.notes = {"the hotel load is the vehicle's"};
  optimize::SegmentSummary a, b;
  a.leg = 0, a.from_m = 0, a.to_m = 100e3, a.stw_mps = 1.8, a.sog_mps = 2.0, a.rpm = 210,
  a.power_W = 3100;
  b = a;
  b.leg = 1, b.segment = 1, b.outbound = false, b.from_m = 100e3, b.to_m = 200e3, b.stw_mps = 2.1,
  b.sog_mps = 1.9;
  r.segments = {a, b};
  r.configuration = {{"vehicle_folder", "data/vehicles/testfish"}};
  return r;
}

// Battery power P(V) = 2041 + 145 V^3 W, no current: range = E V / P, endurance = E / P.
inline double SamplePower_W(double v) { return 2041 + 145 * v * v * v; }

inline void CruiseFiguresOf(endurance::CruiseFigures& q, double v, double P, double E, double route) {
  q.feasible = true;
  q.stw_mps = q.sog_mps = v;
  q.rpm = 110 * v;
  q.power_W = P;
  q.endurance_s = E / P;
  q.range_m = E * v / P;
  q.energy_per_m_J = P / v;
  q.route_energy_J = P / v * route;
  q.margin_J = E - q.route_energy_J;
  q.margin_fraction = q.margin_J / E;
  q.reaches_route = q.range_m >= route;
}

inline StudyCaseRecord SampleCase(int index, double kWh, double v, const std::string& choice) {
  StudyCaseRecord c;
  c.index = index;
  c.series = fmt::format("{:g} kWh", kWh);
  c.label = fmt::format("{:g} kWh, {:g} m/s", kWh, v);
  c.status = "ok";
  c.speed_choice = choice;
  c.stw_mps = v;
  c.conditions.capacity_J = c.conditions.effective_capacity_J = c.conditions.usable_J = kWh * 3.6e6;
  c.conditions.hotel_W = 2000;
  c.conditions.ballast.payload_kg = 0;
  const double P = SamplePower_W(v), E = kWh * 3.6e6, route = 450e3;
  CruiseFiguresOf(c.quick, v, P, E, route);
  c.optimal.ok = true;
  c.optimal.stw_mps = 1.917;
  c.optimal.energy_per_m_J = SamplePower_W(1.917) / 1.917;
  c.optimal.lower_mps = 0.3, c.optimal.upper_mps = 3.0;
  CruiseFiguresOf(c.at_optimal, 1.917, SamplePower_W(1.917), E, route);
  c.range_difference = NAN;
  return c;
}

inline StudyRecord SampleStudyRecord() {
  StudyRecord r;
  r.study = "test study";
  r.vehicle = "Testfish";
  r.status = "done";
  r.quick_model = "steady";
  r.route_length_m = 450e3;
  int k = 0;
  for (double kWh : {150.0, 250.0})
    for (double v : {1.0, 1.5, 2.0, 2.5}) r.case_records.push_back(SampleCase(k++, kWh, v, "fixed"));
  r.case_records.push_back(SampleCase(k++, 250, 1.917, "optimal"));
  // One confirmed case, its full simulation 1 % short of the quick range.
  StudyCaseRecord& c = r.case_records[6];
  c.confirm = true;
  endurance::FullSimulationFigures f;
  f.ok = true;
  f.stop_reason = "end of the window";
  f.range_m = 0.99 * c.quick.range_m;
  f.endurance_s = 0.99 * c.quick.endurance_s;
  f.energy_per_m_J = c.quick.energy_per_m_J / 0.99;
  f.power_W = c.quick.power_W;
  f.window_start_s = 300, f.window_end_s = 5300;
  f.simulated_s = 5300;
  c.full = f;
  c.range_difference = -0.01;
  r.cases = static_cast<int>(r.case_records.size());
  r.ok = r.cases;
  r.confirmed = 1;
  r.max_abs_range_difference = 0.01;
  endurance::DesignPointSummary d;
  d.stw_mps = 2.0;
  d.range_m = 450e3;
  for (const StudyCaseRecord& x : r.case_records)
    if (x.speed_choice == "fixed" && x.stw_mps == 2.0)
      d.at_design_speed.push_back({x.series, x.index, true, x.quick.range_m,
          x.quick.range_m >= d.range_m, x.quick.range_m / d.range_m - 1});
  r.design_point = d;
  const StudyCaseRecord* best = &r.case_records[0];
  for (const StudyCaseRecord& x : r.case_records)
    if (x.quick.range_m > best->quick.range_m) best = &x;
  r.longest_range =
      endurance::LongestRange{best->index, best->label, best->quick.range_m, best->stw_mps};
  r.configuration = {{"quick_model", "steady"}, {"route_length_km", 450.0}, {"cases", {1, 2}}};
  return r;
}

}  // namespace simauv::testing
