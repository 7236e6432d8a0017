// Core speed on the Theseus vehicle: one right-hand side, one trim solve, an open-loop run,
// the whole 1996 Alert mission closed loop (issue 13's bar: 1 s) and a 1000 s REMUS 100
// manoeuvre (issue 13: 20 000 x real time).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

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

// One exact Jacobian (the right-hand side on dual numbers): compare with 34 right-hand sides.
void BM_ExactJacobian(benchmark::State& state) {
  const simauv::Vehicle& v = Theseus();
  simauv::Environment env;
  simauv::TrimOptions o;
  const simauv::TrimResult r = simauv::SolveTrim(v, env, o);
  for (auto _ : state) benchmark::DoNotOptimize(simauv::StateJacobian(v, env, r.state, r.command));
}
BENCHMARK(BM_ExactJacobian)->Unit(benchmark::kMicrosecond);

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
  simauv::IntegratorOptions options = mf.integrator;
  options.jacobian = static_cast<simauv::JacobianMethod>(state.range(0));
  state.SetLabel(simauv::JacobianMethodName(options.jacobian));
  for (auto _ : state) res = simauv::RunMission(v, gains, mf.spec, options);
  const double t_end = res.samples.empty() ? 0.0 : res.samples.back().t_s;
  state.counters["sim_h"] = t_end / 3600;
  state.counters["cvode_steps"] = static_cast<double>(res.stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(res.stats.rhs_evals);
  state.counters["jacobians"] = static_cast<double>(res.stats.jacobian_evals);
  state.counters["jacobian_rhs_evals"] = static_cast<double>(res.stats.jacobian_rhs_evals);
  state.counters["newton_fails"] = static_cast<double>(res.stats.convergence_fails);
  state.counters["ticks"] = static_cast<double>(res.controller_ticks);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(t_end * state.iterations(), benchmark::Counter::kIsRate);
}
// Argument: the Jacobian (0 CVODE's differences, 1 exact on dual numbers).
BENCHMARK(BM_AlertMission)->Unit(benchmark::kSecond)->Iterations(3)->Arg(0)->Arg(1);

// bench/missions/remus100_depth_heading_1000s.yaml: 1000 s of REMUS 100 depth and heading
// steps under its 10 Hz control computer, fast fins (15 rad/s) on a 1.6 m vehicle (issue 13:
// 20 000 x real time).  SIMAUV_REMUS_MISSION=FILE flies another mission file instead (e.g.
// one naming a hand-completed vehicle folder before data/vehicles/remus100 can fly); the
// bench says why it skipped when the mission or its vehicle cannot be read.
void BM_RemusManoeuvre(benchmark::State& state) {
  const char* env_file = std::getenv("SIMAUV_REMUS_MISSION");
  const std::string file =
      env_file ? std::string(env_file)
               : std::string(SIMAUV_BENCH_DIR) + "/missions/remus100_depth_heading_1000s.yaml";
  simauv::MissionFile mf;
  simauv::Vehicle v;
  simauv::ControllerGains gains;
  try {
    mf = simauv::ReadMission(file);
    v = simauv::ReadVehicle(mf.vehicle_folder);
    gains = simauv::ReadControllerGains(mf.vehicle_folder, v);
  } catch (const std::exception& e) {
    state.SkipWithError((std::string("cannot fly ") + file + ": " + e.what()).c_str());
    return;
  }
  mf.controller.ApplyTo(&gains);
  simauv::MissionResult res;
  simauv::IntegratorOptions options = mf.integrator;
  options.jacobian = static_cast<simauv::JacobianMethod>(state.range(0));
  state.SetLabel(simauv::JacobianMethodName(options.jacobian));
  for (auto _ : state) res = simauv::RunMission(v, gains, mf.spec, options);
  const double t_end = res.samples.empty() ? 0.0 : res.samples.back().t_s;
  state.counters["sim_s"] = t_end;
  state.counters["jacobians"] = static_cast<double>(res.stats.jacobian_evals);
  state.counters["jacobian_rhs_evals"] = static_cast<double>(res.stats.jacobian_rhs_evals);
  state.counters["newton_fails"] = static_cast<double>(res.stats.convergence_fails);
  state.counters["cvode_steps"] = static_cast<double>(res.stats.steps);
  state.counters["error_test_fails"] = static_cast<double>(res.stats.error_test_fails);
  state.counters["linear_setups"] = static_cast<double>(res.stats.linear_setups);
  state.counters["rhs_evals"] = static_cast<double>(res.stats.rhs_evals);
  state.counters["ticks"] = static_cast<double>(res.controller_ticks);
  state.counters["sim_s_per_wall_s"] =
      benchmark::Counter(t_end * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RemusManoeuvre)->Unit(benchmark::kMillisecond)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();
