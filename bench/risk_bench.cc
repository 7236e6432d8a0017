// Risk studies (issue 16): Monte Carlo evaluations per second by the quick model (the shared
// steady table, and a direct trim per sample when the water density or the hydrodynamics are
// uncertain) and by the full closed-loop mission, on 1 and 2 threads (items_per_second).
// `mpirun -n 2` is timed end to end by bench/risk_mpi.sh.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "endurance/risk.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::endurance {
namespace {

namespace fs = std::filesystem;

struct Theseus {
  Vehicle vehicle = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  ControllerGains gains =
      ReadControllerGains(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus", vehicle);
};

const Theseus& Vehicle_() {
  static const Theseus t;
  return t;
}

// One plan at 2 m/s on the 450 km route; battery, hotel load and a two-leg current uncertain.
Study RiskStudy(int samples, bool density, int full) {
  Study s;
  s.options.name = "bench";
  s.options.reserve_fraction = 0.1;
  CaseSpec c;
  c.capacity_kWh = 250;
  c.hotel_W = 2000;
  c.stw_mps = 2.0;
  c.confirm = full > 0;
  s.cases.push_back(c);
  Uncertainty u;
  u.samples = samples;
  u.full_samples = full;
  Distribution cap;
  cap.cv = 0.02;
  u.capacity_kWh = cap;
  Distribution hotel;
  hotel.law = Law::kLognormal;
  hotel.cv = 0.1;
  u.hotel_W = hotel;
  if (density) {
    Distribution rho;
    rho.sd = 1.5;
    u.water_density_kgpm3 = rho;
  }
  u.legs = {{225e3, 0.15, 0.05, 3.14159, 0.7}, {225e3, 0.10, 0.05, 0.0, 1.0}};
  s.uncertainty = u;
  return s;
}

void Run(benchmark::State& state, const Study& s, int64_t items) {
  const Theseus& t = Vehicle_();
  RunOptions one;
  one.threads = 1;
  const StudyResult plans = RunStudy(t.vehicle, t.gains, s, one);  // not timed: the plan
  RiskRunOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const std::vector<RiskSample> r = RunRiskSamples(t.vehicle, t.gains, s, plans, o);
    benchmark::DoNotOptimize(r.data());
  }
  state.SetItemsProcessed(state.iterations() * items);
}

void BM_RiskQuickTableSamples(benchmark::State& state) { Run(state, RiskStudy(20000, false, 0), 20000); }
void BM_RiskQuickTrimSamples(benchmark::State& state) { Run(state, RiskStudy(2000, true, 0), 2000); }
// Items are the full missions (the quick evaluations beside them take under 0.1 %).
void BM_RiskFullMissionSamples(benchmark::State& state) { Run(state, RiskStudy(8, false, 8), 8); }

BENCHMARK(BM_RiskQuickTableSamples)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RiskQuickTrimSamples)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RiskFullMissionSamples)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace simauv::endurance

BENCHMARK_MAIN();
