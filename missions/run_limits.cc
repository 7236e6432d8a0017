// Resource estimates and limits (missions/run_limits.h).
#include "missions/run_limits.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/mission.h"
#include "missions/input_error.h"

namespace simauv {

namespace {

std::string Gb(double bytes) { return fmt::format("{:.3g} GB", bytes / 1e9); }

}  // namespace

ResourceEstimate EstimateTimeSeries(double duration_s, double interval_s, const std::string& request) {
  ResourceEstimate e;
  e.request = request;
  e.rows = interval_s > 0 ? std::floor(duration_s / interval_s) + 2 : INFINITY;
  // Both the samples and the CSV text grow by doubling: up to twice what they hold.
  e.memory_bytes = e.rows * 2.0 * (sizeof(MissionSample) + kTimeSeriesBytesPerRow);
  e.output_bytes = e.rows * kTimeSeriesBytesPerRow;
  return e;
}

ResourceEstimate EstimateCollocation(long nodes) {
  ResourceEstimate e;
  e.request = fmt::format("optimize: {} collocation nodes", nodes);
  e.rows = static_cast<double>(nodes);
  e.memory_bytes = kCollocationBaseBytes + kCollocationBytesPerNode * static_cast<double>(nodes);
  e.output_bytes = 200.0 * static_cast<double>(nodes);
  return e;
}

ResourceEstimate EstimateSlsqp(int variables, int constraints) {
  ResourceEstimate e;
  e.request =
      fmt::format("optimize --solver nlopt: {} variables, {} inequality rows", variables, constraints);
  const double n = variables + 1.0;
  e.memory_bytes = kSlsqpBaseBytes + kSlsqpBytesPerVariable2 * n * (n + constraints);
  e.step_s = kSlsqpStepSecondsPerVariable3 * n * n * n;
  e.output_bytes = 400.0 * n;  // schedule.csv: two rows a piece
  return e;
}

ResourceEstimate EstimateLogs(
    std::uintmax_t file_bytes, int parameters, bool mapped, const std::string& request) {
  ResourceEstimate e;
  e.request = request;
  const double bytes = static_cast<double>(file_bytes);
  e.memory_bytes = kLogBaseBytes + (mapped ? kMappedLogReadBytesPerByte : kLogReadBytesPerByte) * bytes +
                   kLogFitBytesPerByte * (12.0 + std::max(0, parameters)) / 12.0 * bytes;
  return e;
}

void CheckResourceLimits(const ResourceEstimate& e, const ResourceLimits& limits) {
  const std::string rows = e.rows > 0 ? fmt::format(" ({:.3g} rows)", e.rows) : "";
  if (!(e.memory_bytes <= limits.max_memory_bytes))
    throw InputError(e.request, 0, "",
        fmt::format("needs about {} of memory{}", Gb(e.memory_bytes), rows),
        fmt::format("at most {} (--max-memory-gb raises the limit)", Gb(limits.max_memory_bytes)));
  if (!(e.output_bytes <= limits.max_output_bytes))
    throw InputError(e.request, 0, "",
        fmt::format("would write about {} of files{}", Gb(e.output_bytes), rows),
        fmt::format("at most {} (--max-output-gb raises the limit)", Gb(limits.max_output_bytes)));
  if (!(e.step_s <= limits.max_step_s))
    throw InputError(e.request, 0, "",
        fmt::format(
            "one solver step takes about {:.3g} s, and a stop (Ctrl-C) is seen only between steps",
            e.step_s),
        fmt::format("at most {:.3g} s a step (--max-step-s raises the limit; fewer --pieces shrink it)",
            limits.max_step_s));
}

}  // namespace simauv
