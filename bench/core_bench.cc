// Core speed on the Theseus vehicle: one right-hand side, one trim solve, an open-loop run.
#include <benchmark/benchmark.h>

#include "core/simulator.h"
#include "core/trim.h"
#include "missions/vehicle_reader.h"

namespace {

const simauv::Vehicle& Theseus() {
  static const simauv::Vehicle v = simauv::ReadVehicle(std::string(SIMAUV_DATA_DIR) + "/vehicles/theseus");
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
  o.speed_mps = 1.8;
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

}  // namespace

BENCHMARK_MAIN();
