// Mission risk: seeded Monte Carlo cases of each study plan under the study's uncertainty,
// the range and energy distributions, the chance of keeping the reserve, and which inputs
// drive the spread (endurance/README.md §9).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/simulator.h"
#include "core/vehicle.h"
#include "endurance/study.h"
#include "endurance/study_runner.h"
#include "endurance/uncertainty.h"

namespace simauv::endurance {

/// A factor of the sensitivity analysis: one uncertain input, `dims` coordinates of the unit
/// hypercube from `first_dim` (a leg's current has two, the identified parameters one each,
/// taken together as one factor).
struct RiskFactor {
  std::string name;
  int first_dim = 0;
  int dims = 1;
};

/// The sampled inputs of an uncertainty: the factors, and the scalar values recorded per
/// sample (one per distribution, two per leg, one per identified parameter).
struct RiskInputs {
  std::vector<RiskFactor> factors;
  std::vector<std::string> scalars;  ///< names with units: `capacity_kWh`, `leg1_current_mps`
  int dims = 0;
};
RiskInputs DescribeInputs(const Uncertainty& u);

/// The point of the unit hypercube of sample `sample` in stream `stream` (0: the Monte Carlo
/// matrix A, 1: Saltelli's B): a std::mt19937_64 seeded from a SplitMix64 hash of (seed,
/// stream, sample) alone, so the sample does not depend on the thread or the rank running it.
std::vector<double> UnitSample(unsigned long long seed, int stream, int sample, int dims);

/// One evaluation: a plan under one sampled world.  All figures SI.
struct RiskSample {
  int plan = 0;               ///< the study case
  int block = 0;              ///< 0: A (the Monte Carlo sample), 1: B, 2 + f: A with factor f from B
  int sample = 0;             ///< index in the block
  bool evaluated = false;     ///< false: the plan itself was not feasible
  bool feasible = false;      ///< every leg can be flown at the plan's speed
  double range_m = 0;         ///< distance over ground until the usable energy is spent
  double route_energy_J = 0;  ///< +inf when a leg cannot be flown
  double usable_J = 0;
  bool reserve_kept = false;   ///< feasible and route energy <= usable (the reserve intact)
  std::vector<double> inputs;  ///< RiskInputs::scalars' values (block 0 only)
  // The full closed-loop mission (block 0, the first full_samples of a confirm plan).
  bool full_flown = false;
  bool full_ok = false;  ///< the mission flew (else a stop condition: failure, limits)
  double full_power_W = 0, full_range_m = 0, full_route_energy_J = 0;
  bool full_reserve_kept = false;

  /// A flat list of numbers (MPI gathers these) and back.
  std::vector<double> Pack() const;
  static RiskSample Unpack(const double* data, int inputs);
  static int PackedSize(int inputs) { return 16 + inputs; }
};

/// How RunRiskSamples runs: threads within this process, and this process's share of the
/// evaluations when several run the study (MPI ranks: evaluation g runs on rank g % ranks).
struct RiskRunOptions {
  int threads = 0;  ///< 0: all cores
  int rank = 0, ranks = 1;
  std::function<void(int, int)> progress;  ///< (done, total of this rank), under a lock
  IntegratorOptions integrator;
};

/// The evaluations of `study` (whose uncertainty is set) on this rank, in global order.
/// `plans` is the study's deterministic result (RunStudy): each plan's speed, conditions and
/// whether it is feasible.  Never throws for a valid study: a failed trim or mission is an
/// infeasible or stopped sample.
/// @throws std::invalid_argument if the study has no uncertainty or it is invalid
std::vector<RiskSample> RunRiskSamples(const Vehicle& vehicle, const ControllerGains& gains,
    const Study& study, const StudyResult& plans, const RiskRunOptions& options = {});

/// How many evaluations a study's risk analysis makes (all ranks).
long long RiskEvaluations(const Study& study);

/// A figure estimated from the samples, with its sampling error (one standard error).
struct Estimate {
  double value = 0;
  double error = 0;  ///< NaN where it cannot be estimated
};

/// The quantiles reported.
struct Quantiles {
  Estimate p5, p50, p95;
};

/// One plan's risk.
struct RiskPlan {
  int plan = 0;
  std::string label, series;
  double stw_mps = 0;
  bool evaluated = false;  ///< the plan was feasible; else nothing below is set
  int samples = 0;
  Estimate mean_range_m;
  double sd_range_m = 0;
  Quantiles range_m, route_energy_J;
  Estimate p_reserve_kept, p_stop;
  // Full closed-loop cases (full_samples of them).
  int full_samples = 0;
  Estimate full_p_reserve_kept, full_p_stop;
  Estimate full_over_quick_range;  ///< mean of full range / quick range - 1 over those cases
  // Which inputs drive the range's spread.
  std::vector<double> spearman;  ///< per RiskInputs::scalars: rank correlation with the range
  std::vector<Estimate> sobol_first, sobol_total;  ///< per factor (empty without `sobol`)
  /// Factor indices, most influential first: by first-order Sobol index with `sobol`, else by
  /// the largest |Spearman| of the factor's scalars.
  std::vector<int> ranking;
};

struct RiskResult {
  RiskInputs inputs;
  std::vector<RiskPlan> plans;
  long long evaluations = 0;
  int full_flights = 0;
};

/// The statistics of all samples (every rank's, any order) of `study`.
RiskResult SummarizeRisk(const Study& study, const StudyResult& plans, std::vector<RiskSample> samples);

}  // namespace simauv::endurance
