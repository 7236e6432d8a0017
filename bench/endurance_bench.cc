// Endurance studies: cases per second by the quick steady model and by the full closed-loop
// simulation, on 1 and 2 threads (items_per_second is cases per second).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "endurance/study_runner.h"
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

// The shipped study's shape: 5 batteries x 17 speeds (1.0-2.6 m/s) + the optimal speed each.
Study QuickStudy() {
  Study s;
  s.options.name = "bench";
  for (double kWh : {150.0, 200.0, 250.0, 300.0, 170.0}) {
    for (int i = 0; i <= 17; ++i) {
      CaseSpec c;
      c.capacity_kWh = kWh;
      c.hotel_W = 2000;
      if (i == 17) c.speed = SpeedChoice::kOptimal;
      else c.stw_mps = 1.0 + 0.1 * i;
      s.cases.push_back(c);
    }
  }
  return s;
}

// Confirmed cases at the study default: 300 s settling + 10 km measured (about 1.7 h flown at 2 m/s).
Study FullStudy() {
  Study s;
  s.options.name = "bench";
  for (double v : {1.6, 1.8, 2.0, 2.2}) {
    CaseSpec c;
    c.capacity_kWh = 250;
    c.hotel_W = 2000;
    c.stw_mps = v;
    c.confirm = true;
    s.cases.push_back(c);
  }
  return s;
}

void Run(benchmark::State& state, const Study& s) {
  const Theseus& t = Vehicle_();
  RunOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const StudyResult r = RunStudy(t.vehicle, t.gains, s, o);
    if (r.failed > 0) state.SkipWithError("a case failed");
    benchmark::DoNotOptimize(r.cases.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.cases.size()));
}

void BM_QuickModelCases(benchmark::State& state) { Run(state, QuickStudy()); }
void BM_FullSimulationCases(benchmark::State& state) { Run(state, FullStudy()); }

BENCHMARK(BM_QuickModelCases)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FullSimulationCases)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace
}  // namespace simauv::endurance

BENCHMARK_MAIN();
