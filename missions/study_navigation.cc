// The study's navigation mission flown once, its worlds replayed.
#include "missions/study_navigation.h"

#include <cmath>
#include <ctime>

#include "core/mission.h"
#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv {

endurance::NavigationRisk RunStudyNavigation(const endurance::NavigationUncertainty& u, int threads) {
  const MissionFile mf = ReadMission(u.mission);
  const Vehicle v = ReadVehicle(mf.vehicle_folder);
  ControllerGains gains = ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  MissionSpec spec = mf.spec;
  const NavigationSolutionSpec nav = spec.navigation_solution;
  spec.navigation_solution.source = NavigationSource::kTruth;
  TrueTrack track;
  const std::clock_t cpu0 = std::clock();
  const MissionResult flight = RunMission(v, gains, spec, mf.integrator, {}, track.Recorder());
  const std::clock_t cpu1 = std::clock();
  if (!flight.ok) {
    endurance::NavigationRisk failed;
    failed.spec = u;
    failed.mission_name = spec.name;
    failed.flight_ok = false;
    failed.flight_stop_reason = flight.stop_reason;
    failed.flight_message = flight.message;
    return failed;
  }
  endurance::NavigationRisk r = endurance::RunNavigationRisk(track, nav, u, threads);
  r.mission_name = spec.name;
  r.flight_stop_reason = flight.stop_reason;
  r.flight_cpu_s = static_cast<double>(cpu1 - cpu0) / CLOCKS_PER_SEC;
  r.replay_cpu_s = static_cast<double>(std::clock() - cpu1) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace simauv
