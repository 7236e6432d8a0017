// Wall time to refit ten parameters from thirty minutes of 10 Hz logs (the bar: < 30 s).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "identify/log_fit.h"
#include "identify/synthetic_logs.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace {

using namespace simauv;
using namespace simauv::identify;

void BM_RefitTenParametersThirtyMinutes10Hz(benchmark::State& state) {
  const std::filesystem::path folder = std::filesystem::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains g = ReadControllerGains(folder, v);
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, 600}, {2.0, 120, 50, 600}, {1.8, 240, 50, 600}};  // 3 x 10 min = 30 min
  o.noise = RealisticNoise();
  o.output_interval_s = 0.1;  // 10 Hz
  o.truth = {{"Xuu", -0.0013}, {"cg_x", 0.004}, {"Zw", -0.024}};
  const SyntheticLog log = MakeSyntheticLog(v, g, o);
  if (!log.ok) {
    state.SkipWithError(log.message.c_str());
    return;
  }
  const char* names[] = {
      "Xuu", "Zw", "Mw", "Yv", "Nv", "Mq", "Nr", "cg_x", "tail.lift_slope", "bow.lift_slope"};
  std::vector<ParameterDef> defs;
  for (const char* n : names) defs.push_back(ResolveParameter(n, v));
  const LogProblem P(v, Environment{}, log.runs, LogFitOptions{});
  for (auto _ : state) {
    const LogFitResult r = P.Fit(defs, nullptr, o.noise);
    if (!r.ok) state.SkipWithError(r.message.c_str());
    state.counters["iterations"] = r.iterations;
    state.counters["residuals"] = static_cast<double>(r.n_residuals);
    state.counters["cond"] = r.identifiability.condition_number;
    state.SetLabel("weakest: " + r.identifiability.weakest_combination);
  }
}
BENCHMARK(BM_RefitTenParametersThirtyMinutes10Hz)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
