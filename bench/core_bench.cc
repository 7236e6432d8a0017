// Core speed on the Theseus vehicle: one right-hand side, one trim solve, an open-loop run,
// and the whole 1996 Alert mission closed loop (issue 3's bar: 2 s).
#include <benchmark/benchmark.h>

#include "core/simulator.h"
#include "core/trim.h"
#include "core/mission.h"
#include "missions/control_reader.h"
#include "missions/mission_reader.h"
#include "missions/vehicle_reader.h"

namespace {

const simauv::Vehicle& Theseus() {
  static const simauv::Vehicle v =
      simauv::ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
  return v;
}

void BM_RightHandSide(benchmark::State& state) {
  const simauv::Vehicle& v = Theseus();
  simauv::Environment env;
  simauv::TrimOptions o;
  const simauv::TrimResult r = simauv::SolveTrim(v, env, o);
  simauv::StateVector<double> x = r.state;
  for (auto _ : state) {
    benchmark::DoNotOptimize(simauv::StateDerivative<double>(v, env, x, r.command));
  }
}
BENCHMARK(BM_RightHandSide);

void BM_TrimSolve(benchmark::State& state) {
  const simauv::Vehicle& v = Theseus();
  simauv::Environment env;
  simauv::TrimOptions o;
  o.stw_mps = 1.8;
  for (auto _ : state) benchmark::DoNotOptimize(simauv::SolveTrim(v, env, o));
}
BENCHMARK(BM_TrimSolve)->Unit(benchmark::kMicrosecond);

// One hour of open-loop flight from trim with a 1-degree sternplane step at 60 s, sampled at
// 1 Hz.  Reports simulated seconds per wall second.
void BM_OpenLoopHour(benchmark::State& state) {
  const simauv::Vehicle& v = Theseus();
  simauv::Environment env;
  simauv::TrimOptions o;
  const simauv::TrimResult r = simauv::SolveTrim(v, env, o);
  simauv::PilotSchedule s{{0.0, 60.0}, {r.command, r.command}};
  for (std::size_t i = 0; i < v.planes.size(); ++i)
    s.command[1].plane_rad[i] += v.mixing[0](i, simauv::kSternplane) * (M_PI / 180);
  double simulated = 0;
  long steps = 0;
  for (auto _ : state) {
    const simauv::SimulationResult res = simauv::SimulatePilot(v, env, r.state, s, 3600.0, 1.0);
    simulated += 3600.0;
    steps = res.stats.steps;
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["cvode_steps"] = steps;
}
BENCHMARK(BM_OpenLoopHour)->Unit(benchmark::kMillisecond);

// missions/theseus/alert_1996.yaml: 350 km out under the ice and back with the cable payload,
// waypoint mode, the 2 Hz control computer; the integrator's counters of the last run.
void BM_AlertMission(benchmark::State& state) {
  simauv::MissionFile mf =
      simauv::ReadMission(std::string(SIMAUV_DATA_DIR) + "/../missions/theseus/alert_1996.yaml");
  const simauv::Vehicle v = simauv::ReadVehicle(mf.vehicle_folder);
  simauv::ControllerGains gains = simauv::ReadControllerGains(mf.vehicle_folder, v);
  mf.controller.ApplyTo(&gains);
  simauv::MissionResult res;
  for (auto _ : state) res = simauv::RunMission(v, gains, mf.spec);
  const double t_end = res.samples.empty() ? 0.0 : res.samples.back().t_s;
  state.counters["sim_h"] = t_end / 3600;
  state.counters["cvode_steps"] = static_cast<double>(res.stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(res.stats.rhs_evals);
  state.counters["jacobians"] = static_cast<double>(res.stats.jacobian_evals);
  state.counters["ticks"] = static_cast<double>(res.controller_ticks);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(t_end * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AlertMission)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
