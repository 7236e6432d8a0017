// Speed-schedule optimiser: solve time and iterations against the node count, the Hessian
// choice, the back end, and the range gained over the best constant speed on the current cases.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "missions/problem_reader.h"
#include "missions/vehicle_reader.h"
#include "optimize/speed_optimizer.h"

namespace {

using namespace simauv;
using namespace simauv::optimize;
namespace fs = std::filesystem;

const fs::path kData(SIMAUV_DATA_DIR);
const fs::path kExamples = kData.parent_path() / "missions" / "theseus";

const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(kData / "vehicles" / "theseus");
  return v;
}

SpeedProblem Example(const char* name) { return ReadSpeedProblem(kExamples / name).problem; }

// Counters of one solve: the solver's own time and iterations, the figures of the answer.
void Report(benchmark::State& state, const Schedule& s) {
  state.counters["iterations"] = s.solver.iterations;
  state.counters["solver_s"] = s.solver.solve_wall_s;
  state.counters["nodes"] = s.solver.nodes;
  state.counters["variables"] = s.solver.variables;
  state.counters["optimal"] = s.status == PlanStatus::kOptimal ? 1 : 0;
  state.counters["range_km"] = s.range_m / 1000;
  state.counters["energy_kWh"] = s.energy_J / 3.6e6;
  state.counters["max_defect"] = s.defect.max_defect;
  if (s.constant.feasible) {
    state.counters["range_gain_pct"] = 100 * (s.range_m / s.constant.range_m - 1);
    state.counters["energy_saving_pct"] = 100 * (1 - s.energy_J / s.constant.energy_J);
  }
}

// Ipopt on the head-current max-range case against N; arg 1: 0 trapezoidal, 1 Hermite-Simpson;
// arg 2: 0 exact Hessian, 1 limited-memory.  The re-integration is left out of the timing.
void BM_IpoptNodes(benchmark::State& state) {
  const SpeedProblem p = Example("problem_head_current.yaml");
  OptimizeOptions o;
  o.collocation.nodes = static_cast<int>(state.range(0));
  o.collocation.scheme = state.range(1) ? Scheme::kHermiteSimpson : Scheme::kTrapezoidal;
  o.ipopt.hessian = state.range(2) ? HessianMode::kLimitedMemory : HessianMode::kExact;
  o.reintegrate = false;
  Schedule s;
  for (auto _ : state) s = OptimizeSpeedSchedule(Theseus(), p, o);
  Report(state, s);
}
BENCHMARK(BM_IpoptNodes)
    ->ArgNames({"N", "hermite_simpson", "lbfgs"})
    ->Args({100, 0, 0})
    ->Args({1000, 0, 0})
    ->Args({5000, 0, 0})
    ->Args({100, 1, 0})
    ->Args({1000, 1, 0})
    ->Args({5000, 1, 0})
    ->Args({1000, 0, 1})
    ->Args({1000, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_NloptPieces(benchmark::State& state) {
  const SpeedProblem p = Example("problem_head_current.yaml");
  OptimizeOptions o;
  o.solver = SolverKind::kNlopt;
  o.nlopt.pieces_per_segment = static_cast<int>(state.range(0));
  o.reintegrate = false;
  Schedule s;
  for (auto _ : state) s = OptimizeSpeedSchedule(Theseus(), p, o);
  Report(state, s);
}
BENCHMARK(BM_NloptPieces)->Arg(1)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond)->Iterations(3);

// The shipped cases: what the schedule gains over the best constant speed (range for
// max_range, energy for the round trip), Ipopt, 1000 nodes Hermite-Simpson, with re-integration.
void BM_Gain(benchmark::State& state, const char* example) {
  const SpeedProblem p = Example(example);
  OptimizeOptions o;
  o.collocation.nodes = 1000;
  Schedule s;
  for (auto _ : state) s = OptimizeSpeedSchedule(Theseus(), p, o);
  Report(state, s);
}
BENCHMARK_CAPTURE(BM_Gain, still_water, "problem_still_water.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Gain, head_current, "problem_head_current.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Gain, following_current, "problem_following_current.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Gain, alert_round_trip, "problem_alert_round_trip.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
