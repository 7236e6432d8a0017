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

/// A collocation schedule of `nodes` nodes solved by Ipopt: kCollocationBytesPerNode a node
/// (linear in the nodes, as measured); the output is a CSV row (about 200 bytes) a node.
ResourceEstimate EstimateCollocation(long nodes);

/// Identifying from logs of `file_bytes` in all: kLogMemoryPerByte a byte of log.
ResourceEstimate EstimateLogs(std::uintmax_t file_bytes, const std::string& request);

/// Ipopt's working set for a collocation schedule (exact Hessian, MUMPS): max RSS measured
/// 44 MB at 2,000 nodes and 269 MB at 20,000 (problem_still_water), 115 MB at 10,000
/// (problem_alert_round_trip): 12.5 kB a node at most, here with 30 % margin.
inline constexpr double kCollocationBaseBytes = 20e6;
inline constexpr double kCollocationBytesPerNode = 16e3;
/// An identification from simauv CSV logs: max RSS 485 MB for a 20 MB log (2,000 runs of 300
/// s, --no-effects): 24 bytes a byte, here 25 (the samples, their segments and the fit's
/// residual blocks all scale with the log).
inline constexpr double kLogBaseBytes = 20e6;
inline constexpr double kLogMemoryPerByte = 25;

/// Bytes of one timeseries.csv row (Theseus, geographic mission: measured 430; with margin).
inline constexpr double kTimeSeriesBytesPerRow = 500;

/// Throws InputError (CLI exit 2) when the estimate is beyond a limit, naming the request, the
/// estimate, the limit and the flag that raises it.
void CheckResourceLimits(const ResourceEstimate& estimate, const ResourceLimits& limits);

}  // namespace simauv
