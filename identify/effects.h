// Closing the loop: the candidate effects the model may lack, and the greedy search that adds
// one only when BIC (effective sample size) drops and leave-one-run-out prediction improves.
#pragma once

#include <functional>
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
  /// The parameters that must pass the significance and minimum-size rules (empty: any of
  /// them).  The tide's rates: its current with a zero rate is a steady current.
  std::vector<std::string> defining = {};
};

/// The library (identify/README.md, "Closing the loop").
const std::vector<CandidateEffect>& CandidateLibrary();

/// Minimum physical size of a candidate's parameter (registry name, file units, as a change
/// from the declared value) on `vehicle`: an effect smaller than this in every parameter is
/// not added, however significant (with thousands of samples a 0.01 mm cg shift can be "10
/// sigma" and mean nothing).  The sizes and their reasons are beside the library (effects.cc);
/// 0 for a name without one.
double MinimumEffectSize(const std::string& parameter, const Vehicle& vehicle);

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
  /// Confusable causes: two effects whose sensitivities on these runs have a canonical
  /// correlation above this cannot be told apart (report them).
  double confusable_correlation = 0.9;
  /// Leave-one-run-out by refitting (2 fits per run and model) rather than by its second-order
  /// approximation from each run's reduced information (effects.cc, the default: no refits).
  bool exact_loo = false;
  /// Called with one line of progress (round, candidate being refit); may be empty.
  std::function<void(const std::string&)> progress;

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
  /// In words where the values need it (the tide's rate and direction, a sensor scale factor
  /// in %); empty otherwise.
  std::string statement;
  double delta_bic = 0, loo_before = 0, loo_after = 0;
};

/// Two causes the runs cannot tell apart: an accepted effect and another candidate (or another
/// accepted effect) whose parameter sensitivities, with the segment states eliminated, are
/// nearly parallel.  identify/README.md, "Confusable causes".
struct Confusion {
  std::string effect;  ///< the accepted effect
  std::string other;   ///< the candidate it is confused with
  bool other_accepted = false;
  double correlation = 0;  ///< largest canonical correlation of the two sensitivity blocks
  std::string statement;   ///< in words, with the two signatures
  /// The run from the short list that adds the most information on the confused direction
  /// (filled by SuggestSeparatingRuns; empty when not computed).
  std::string manoeuvre;
  std::string parameter;  ///< the parameter whose predicted sigma is given (file units)
  std::string unit;
  double sigma_now = 0;   ///< fitted jointly with the effect on these runs
  double sigma_with = 0;  ///< the same, with the suggested run added
  std::vector<std::pair<std::string, double>> sigma_by_manoeuvre;  ///< every manoeuvre tried
};

struct LogEffectSearch {
  LogFitResult before;  ///< segment states only, reference parameters
  LogFitResult base;    ///< the requested refit
  LogFitResult final;   ///< with the accepted effects
  std::vector<AddedEffect> added;
  std::vector<EffectDecision> decisions;
  std::string folds;  ///< what the leave-one-out folds were
  std::vector<Confusion> confusions;
  /// A refit that stopped at its iteration limit, a parameter left at its start value.
  std::vector<std::string> warnings;
  bool converged = true;  ///< every fit kept in the result reached a tolerance
  /// Channel sigmas (SI) used in each round: re-estimated from the current fit's residuals
  /// after every accepted effect, never frozen at the base fit's misfit.
  std::vector<std::array<double, kNumLogChannels>> sigma_rounds;
};

/// Fits `fit` (registry names, priors set) to the problem's runs, then searches the library.
LogEffectSearch SearchLogEffects(
    const LogProblem& problem, const std::vector<ParameterDef>& fit, const EffectSearchOptions& options);

/// The confusable causes of a finished search (SearchLogEffects fills them): for every accepted
/// effect, every other library effect (or accepted one) whose sensitivity block on these runs
/// has a canonical correlation with its own of at least options.confusable_correlation.
std::vector<Confusion> FindConfusions(
    const LogProblem& problem, const LogEffectSearch& search, const EffectSearchOptions& options);

/// The leave-one-run-out chi-square of the search's acceptance rule for the fit `at` of `defs`
/// (at weights `sigma`): the sum over runs of the held-out run's whitened chi-square, with the
/// shared parameters fitted without it and its own segment states and per-run parameters refit.
/// `exact`: by those refits (2 x runs fits); else from the fit's information, one Gauss-Newton
/// step per fold (the search's default, EffectSearchOptions::exact_loo).  NaN with one run.
double LeaveOneRunOutChi2(const LogProblem& problem, const std::vector<ParameterDef>& defs,
    const LogFitResult& at, const std::array<double, kNumLogChannels>& sigma, bool exact);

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
