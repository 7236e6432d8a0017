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
  /// The longest a step that cannot be interrupted may take (s): SIGINT and SIGTERM are seen
  /// between steps, so this bounds how long a stop can take (optimize --max-step-s).
  double max_step_s = 10;
};

/// What a request is expected to take, and what it is (for the message).
struct ResourceEstimate {
  std::string request;      ///< e.g. "simulate: 1e+07 s sampled every 0.001 s"
  double rows = 0;          ///< output rows (0 when not a time series)
  double memory_bytes = 0;  ///< peak working set
  double output_bytes = 0;  ///< files written
  double step_s = 0;        ///< the longest step that cannot be interrupted (0: not estimated)
};

/// A time series of `duration_s` sampled every `interval_s` (a mission or a pilot run): the
/// samples held in memory (core/mission.h's MissionSample each), the CSV text built from them
/// and written (kTimeSeriesBytesPerRow a row).
ResourceEstimate EstimateTimeSeries(double duration_s, double interval_s, const std::string& request);

/// A collocation schedule of `nodes` nodes solved by Ipopt: kCollocationBytesPerNode a node
/// (linear in the nodes, as measured); the output is a CSV row (about 200 bytes) a node.
ResourceEstimate EstimateCollocation(long nodes);

/// A reduced speed schedule of `variables` speeds and `constraints` inequality rows solved by
/// NLopt's SLSQP (optimize/nlopt_solver.h ReducedNloptSize): its dense workspace
/// (kSlsqpBytesPerVariable2 a variable squared) and one QP step (the stop flag is seen only
/// between evaluations: kSlsqpStepSecondsPerVariable3 a variable cubed).
ResourceEstimate EstimateSlsqp(int variables, int constraints);

/// Identifying from logs of `file_bytes` in all, fitting `parameters` besides the segment
/// start states: the runs as read (kLogReadBytesPerByte; through a mapping file,
/// `mapped`, kMappedLogReadBytesPerByte) and the fit (kLogFitBytesPerByte x (12 +
/// parameters) / 12: the Jacobian has 12 + p entries a residual).
ResourceEstimate EstimateLogs(
    std::uintmax_t file_bytes, int parameters, bool mapped, const std::string& request);

/// Ipopt's working set for a collocation schedule (exact Hessian, MUMPS): max RSS measured
/// 44 MB at 2,000 nodes and 269 MB at 20,000 (problem_still_water), 115 MB at 10,000
/// (problem_alert_round_trip): 12.5 kB a node at most, here with 30 % margin.
inline constexpr double kCollocationBaseBytes = 20e6;
inline constexpr double kCollocationBytesPerNode = 16e3;
/// An identification from simauv CSV logs (missions/README.md, "Reading logs"), measured with
/// /usr/bin/time -v on the shipped log repeated (160 B of text a sample of 25 columns):
/// - reading (StreamTrialsLog into LoggedRun, one pass, one copy): max RSS growth 71.0,
///   141.8 and 282.4 MB for 50, 100 and 200 MB of log, 1.41 B a byte (the runs' 24 doubles
///   and a line number a sample are 1.22); here 1.8.  Before session 8 (a CsvTable of rows,
///   then columns, then the runs): 3.45 B a byte.
/// - the fit (identify/log_fit.cc): Ceres' block-sparse Jacobian during the solve and the
///   CRSMatrix of the statistics, 14 channels x (12 + p) entries a sample, the LogProblem's
///   own copy of the runs and its RK4 steps: 487 MB peak for a 20.2 MB log (2,080 segments,
///   --no-effects, p = 0), 23.4 B a byte in all, so 22 for the fit; here 24.
inline constexpr double kLogBaseBytes = 20e6;
inline constexpr double kLogReadBytesPerByte = 1.8;
/// Through a mapping file (ReadMappedLog): each mapped value's time, value and line (20 B)
/// until resampled, then the grid a channel at a time: max RSS growth 156.6 MB for the 51 MB
/// CSV above with continuous time and an identity mapping (3.06 B a byte; 5.45 before
/// session 8), 24.0 MB for a 52 MB alog (the shipped one repeated: 0.46 B a byte; 0.87
/// before); here 4.
inline constexpr double kMappedLogReadBytesPerByte = 4;
inline constexpr double kLogFitBytesPerByte = 24;

/// SLSQP (NLopt 2.7.1, Kraft's LSQ on the dense (n + 1)-square system): max RSS grows as
/// the variables squared, 65 B a variable squared measured (15 MB at 60 variables, 20.3 MB
/// at 300, 38.6 MB at 600 and 110 MB at 1,200: Alert round trip, 6 segments, --pieces 10,
/// 50, 100, 200), here 85 B (30 % margin) a variable times (variables + rows).  A QP step
/// (Householder and NNLS) costs about n^3: CPU seconds per evaluation measured 1.1e-9 n^3 at
/// 300, 1.3e-9 at 600 and 1.9e-9 at 1,200 variables (load 5-7 on 2 cores: the wall time was
/// up to 5 times the CPU time), here 4e-9 n^3 CPU seconds a step (n = variables + 1).
inline constexpr double kSlsqpBaseBytes = 20e6;
inline constexpr double kSlsqpBytesPerVariable2 = 85;
inline constexpr double kSlsqpStepSecondsPerVariable3 = 4e-9;

/// Bytes of one timeseries.csv row (Theseus, geographic mission: measured 430; with margin).
inline constexpr double kTimeSeriesBytesPerRow = 500;

/// Throws InputError (CLI exit 2) when the estimate is beyond a limit, naming the request, the
/// estimate, the limit and the flag that raises it (--max-memory-gb, --max-output-gb,
/// --max-step-s).
void CheckResourceLimits(const ResourceEstimate& estimate, const ResourceLimits& limits);

}  // namespace simauv
