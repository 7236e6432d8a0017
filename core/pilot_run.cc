// The open-loop pilot run: trim, turn to the heading, SimulatePilot, summarise.
#include "core/pilot_run.h"

#include <sstream>
#include <stdexcept>

namespace simauv {

bool PilotRun::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(start_stw_mps > 0)) return fail("the start speed must be positive");
  if (!(depth_m >= 0)) return fail("the depth must be >= 0");
  if (control_mode < 0 || control_mode > 2) return fail("the control mode must be 0, 1 or 2");
  if (!(duration_s > 0)) return fail("the duration must be positive");
  if (!(output_interval_s > 0)) return fail("the output interval must be positive");
  if (schedule.t_s.size() != schedule.command.size())
    return fail("the schedule needs one command per time");
  return true;
}

PilotResult FlyPilot(const Vehicle& vehicle, const PilotRun& run, const IntegratorOptions& options) {
  std::string why;
  if (!run.IsValid(&why)) throw std::invalid_argument("pilot run: " + why);
  PilotResult r;
  TrimOptions to;
  to.stw_mps = run.start_stw_mps;
  to.depth_m = run.depth_m;
  to.control_mode = run.control_mode;
  r.trim = SolveTrim(vehicle, run.environment, to);
  if (!r.trim.converged) {
    r.status = PilotStatus::kTrimFailure;
    std::ostringstream m;
    m << "initial trim at " << run.start_stw_mps << " m/s failed: " << r.trim.message;
    r.message = m.str();
    r.summary.ok = false;
    r.summary.message = r.message;
    r.summary.stop_reason = "initial trim failed";
    return r;
  }
  StateVector<double> x0 = r.trim.state;
  using I = StateIndex;
  const Eigen::Vector3d e = EulerFromQuaternion<double>(x0(I::kQw), x0(I::kQx), x0(I::kQy), x0(I::kQz));
  x0.segment<4>(I::kQw) = QuaternionFromEuler(e(0), e(1), run.heading_rad);
  PilotSchedule schedule = run.schedule;
  if (schedule.t_s.empty()) {
    schedule.t_s = {0.0};
    schedule.command = {r.trim.command};
  }
  r.simulation = SimulatePilot(
      vehicle, run.environment, x0, schedule, run.duration_s, run.output_interval_s, options);
  if (!r.simulation.ok) {
    r.status = PilotStatus::kIntegratorFailure;
    r.message = r.simulation.message;
  }
  r.summary = SummarizePilot(vehicle, r.simulation);
  return r;
}

}  // namespace simauv
