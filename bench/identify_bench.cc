// Wall time to refit ten parameters from thirty minutes of 10 Hz logs (the bar: < 30 s).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "identify/effects.h"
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

// The whole effect search (issue 11, part 5: bar < 20 s on one core) on four runs of 7.5 min
// (30 min in all) at 10 Hz, the truth carrying a cg offset and a current its file lacks.
void BM_EffectSearchThirtyMinutes10HzFourRunsOneCore(benchmark::State& state) {
  const std::filesystem::path folder = std::filesystem::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  const Vehicle v = ReadVehicle(folder);
  const ControllerGains g = ReadControllerGains(folder, v);
  SyntheticLogOptions o;
  o.runs = {{1.5, 0, 50, 450}, {2.0, 90, 50, 450}, {1.8, 180, 50, 450}, {1.6, 270, 50, 450}};
  o.noise = RealisticNoise();
  o.output_interval_s = 0.1;  // 10 Hz
  o.truth = {{"cg_x", 0.004}, {"current_north_mps", 0.08}};
  const SyntheticLog log = MakeSyntheticLog(v, g, o);
  if (!log.ok) {
    state.SkipWithError(log.message.c_str());
    return;
  }
  LogFitOptions fo;
  fo.num_threads = 1;
  // SIMAUV_BENCH_INPUT_DRAWS=0: without the input-noise propagation (the cost of the draws).
  if (const char* d = std::getenv("SIMAUV_BENCH_INPUT_DRAWS")) fo.input_noise_draws = std::atoi(d);
  const LogProblem P(v, Environment{}, log.runs, fo);
  for (auto _ : state) {
    EffectSearchOptions eo;
    const auto t0 = std::chrono::steady_clock::now();
    if (std::getenv("SIMAUV_BENCH_PROGRESS"))
      eo.progress = [t0](const std::string& line) {
        std::fprintf(stderr, "%8.2f s  %s\n",
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), line.c_str());
      };
    const LogEffectSearch s = SearchLogEffects(P, {}, eo);
    if (std::getenv("SIMAUV_BENCH_PROGRESS"))
      std::fprintf(stderr, "%8.2f s  done\n",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::string added;
    for (const AddedEffect& e : s.added) added += (added.empty() ? "" : ", ") + e.name;
    state.counters["effects"] = static_cast<double>(s.added.size());
    state.counters["residuals"] = static_cast<double>(s.final.n_residuals);
    state.SetLabel("added: " + added);
  }
}
BENCHMARK(BM_EffectSearchThirtyMinutes10HzFourRunsOneCore)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
