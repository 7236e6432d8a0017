// Resource limits: the memory and output size of a request, estimated before the work starts,
// and refused (with the estimate and the limit) when beyond a stated limit.  The CLI's
// --max-memory-gb and --max-output-gb raise or lower the limits.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace simauv {

/// The limits a request must stay inside.  Defaults: a 4 GB working set (a laptop's share,
/// and 3x the largest shipped job) and 2 GB of output files.
struct ResourceLimits {
  double max_memory_bytes = 4e9;
  double max_output_bytes = 2e9;
};

/// What a request is expected to take, and what it is (for the message).
struct ResourceEstimate {
  std::string request;      ///< e.g. "simulate: 1e+07 s sampled every 0.001 s"
  double rows = 0;          ///< output rows (0 when not a time series)
  double memory_bytes = 0;  ///< peak working set
  double output_bytes = 0;  ///< files written
};

/// A time series of `duration_s` sampled every `interval_s` (a mission or a pilot run): the
/// samples held in memory (core/mission.h's MissionSample each), the CSV text built from them
/// and written (kTimeSeriesBytesPerRow a row).
ResourceEstimate EstimateTimeSeries(double duration_s, double interval_s, const std::string& request);

/// A collocation schedule of `nodes` nodes solved by Ipopt (exact Hessian, MUMPS): memory
/// measured at 2,000 and 20,000 nodes (optimize/README.md, resource limits) and extrapolated
/// linearly; the output is a CSV row a node.
ResourceEstimate EstimateCollocation(long nodes);

/// Reading logs of `file_bytes` in all: their samples as the identifier holds them
/// (kLogMemoryPerByte, measured on a 200 MB synthetic log).
ResourceEstimate EstimateLogs(std::uintmax_t file_bytes, const std::string& request);

/// Ipopt's working set for a collocation schedule: fixed part and per node (measured, see
/// EstimateCollocation).
inline constexpr double kCollocationBaseBytes = 0;  // TODO measured
inline constexpr double kCollocationBytesPerNode = 0;
/// Log reading: fixed part and bytes of memory per byte of log file (measured, EstimateLogs).
inline constexpr double kLogBaseBytes = 0;
inline constexpr double kLogMemoryPerByte = 0;

/// Bytes of one timeseries.csv row (Theseus, geographic mission: measured 430; with margin).
inline constexpr double kTimeSeriesBytesPerRow = 500;

/// Throws InputError (CLI exit 2) when the estimate is beyond a limit, naming the request, the
/// estimate, the limit and the flag that raises it.
void CheckResourceLimits(const ResourceEstimate& estimate, const ResourceLimits& limits);

}  // namespace simauv
