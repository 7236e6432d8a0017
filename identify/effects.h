// Closing the loop: the candidate effects the model may lack, and the greedy search that adds
// one only when BIC (effective sample size) drops and leave-one-run-out prediction improves.
#pragma once

#include <string>
#include <vector>

#include "core/controller.h"
#include "identify/log_fit.h"
#include "identify/steady_fit.h"

namespace simauv::identify {

/// A candidate effect: registry parameters and the residual pattern it explains.
struct CandidateEffect {
  std::string name;                     ///< e.g. "longitudinal cg offset (static trim)"
  std::vector<std::string> parameters;  ///< registry names
  std::string signature;                ///< the physical signature, for the report
  bool for_steady = true;               ///< meaningful for steady tables
};

/// The library (identify/README.md, "Closing the loop").
const std::vector<CandidateEffect>& CandidateLibrary();

struct EffectSearchOptions {
  double bic_threshold = -10;   ///< accept only if BIC falls by more than this
  double min_significance = 3;  ///< |estimate| / inflated sigma of at least one parameter
  /// Materiality (logs): some channel's RMS must fall by at least this fraction.  With
  /// thousands of samples a 1 % change of a plane's effectiveness passes BIC and 3 sigma
  /// on a log that has no effect at all (the identifier's RK4 model is not the simulator's
  /// CVODE model); an effect worth adding explains a visible part of a residual.
  double min_rms_reduction = 0.05;
  int max_effects = 4;
  int tries_per_round = 3;        ///< candidates refit per round, best predicted first
  std::vector<std::string> only;  ///< candidate names or parameter names to consider (empty: all)

  bool IsValid(std::string* why) const;
};

/// One candidate considered in one round.
struct EffectDecision {
  int round = 0;
  std::string effect;
  double predicted_delta_bic = 0;  ///< from the score test (logs) or the refit (steady)
  double delta_bic = 0;
  double loo_before = 0, loo_after = 0;  ///< leave-one-run-out chi-square
  double significance = 0;
  bool refit = false, accepted = false;
  std::string reason;
};

/// An accepted effect with its evidence.
struct AddedEffect {
  std::string name;
  std::vector<FittedParameter> parameters;
  std::string signature;
  std::string evidence;  ///< the residual pattern it removed
  double delta_bic = 0, loo_before = 0, loo_after = 0;
};

struct LogEffectSearch {
  LogFitResult before;  ///< segment states only, reference parameters
  LogFitResult base;    ///< the requested refit
  LogFitResult final;   ///< with the accepted effects
  std::vector<AddedEffect> added;
  std::vector<EffectDecision> decisions;
  std::string folds;  ///< what the leave-one-out folds were
};

/// Fits `fit` (registry names, priors set) to the problem's runs, then searches the library.
LogEffectSearch SearchLogEffects(
    const LogProblem& problem, const std::vector<ParameterDef>& fit, const EffectSearchOptions& options);

struct SteadyEffectSearch {
  SteadyFitResult base, final;
  std::vector<AddedEffect> added;
  std::vector<EffectDecision> decisions;
};

/// The same search on steady rows (leave-one-row-out).
SteadyEffectSearch SearchSteadyEffects(const Vehicle& vehicle, const ControllerGains& gains,
    const std::vector<SteadyRun>& runs, const std::vector<ParameterDef>& fit,
    const SteadyFitOptions& fit_options, const EffectSearchOptions& options);

}  // namespace simauv::identify
