// Residual to physics, beyond the fixed list: the force and moment residual of the fitted
// model along the logged motion (identify/inverse_dynamics.h), regressed on a dictionary of
// physically named terms, selected sparsely (BIC, leave-one-run-out), stated physically and
// refit by output error.  identify/README.md, "Residual to physics".
#pragma once

#include <array>
#include <string>
#include <vector>

#include "identify/inverse_dynamics.h"
#include "identify/log_fit.h"

namespace simauv::identify {

inline constexpr const char* kDofNames[6] = {"X", "Y", "Z", "K", "M", "N"};
inline constexpr const char* kDofUnits[6] = {"N", "N", "N", "N m", "N m", "N m"};

struct TermSearchOptions {
  InverseDynamicsOptions smoothing;
  /// Registry names (identify/parameter_registry.h) whose force columns form the dictionary;
  /// empty: DefaultTermDictionary(vehicle).  Names the fit already holds are left out.
  std::vector<std::string> dictionary;
  bool generic_terms = true;    ///< also a constant and a time-linear force per DOF (no parameter)
  double bic_threshold = -10;   ///< the selected set must lower BIC (N_eff) by more than this
  double min_significance = 3;  ///< |coefficient| / sigma (N_eff-inflated) of each selected term
  /// Each selected term must explain this fraction of some DOF's whitened residual sum of
  /// squares (materiality, as the fixed-list search's 5 % RMS rule).
  double min_explained = 0.05;
  /// Two terms whose whitened force columns correlate beyond this are reported as a
  /// confusable pair when swapping them changes BIC by less than `swap_bic`.
  double confusable_correlation = 0.9;
  double swap_bic = 10;
  int max_terms = 4;
  bool refit = true;  ///< refit the fit's parameters plus the selected ones by output error
  /// When no set passes in the force domain, refit the top-ranked stepwise term by output
  /// error and keep it if that fit accepts it (the rules below).
  bool screen_by_output_error = true;
  /// The output-error refit must lower BIC (N_eff) by more than bic_threshold, lower some
  /// channel's RMS by this fraction, and leave each new parameter min_significance sigmas
  /// from its declared value; otherwise every selected term is rejected.
  double min_rms_reduction = 0.05;

  bool IsValid(std::string* why) const;
};

/// The registry names searched by default for `vehicle`: propeller thrust and torque factors,
/// hull compression, net weight, cg x and y, each plane group's effectiveness and zero offset,
/// the crossflow scale and the standard-submarine hull terms (u|u|, uv, ur, uw, uq, v|v|,
/// w|w|, q|q|, r|r|, u^2 asymmetry, ...).
std::vector<std::string> DefaultTermDictionary(const Vehicle& vehicle);

/// A candidate set of the selection path.
struct TermSupport {
  std::vector<std::string> terms;
  double bic = 0, loo = 0;  ///< BIC (N_eff) and leave-one-run-out whitened sum of squares
  std::string source;       ///< "stepwise" or "thresholded"
};

/// A selected term with its physical statement.
struct SelectedTerm {
  std::string term;       ///< registry name, or "constant Y" / "time-linear Z" (generic)
  std::string parameter;  ///< registry name refit by output error; empty for generic terms
  std::string unit;
  double declared = 0;          ///< file units (the fitted vehicle's value)
  double value = 0, sigma = 0;  ///< from the force regression, file units, sigma N_eff-inflated
  double refit_value = 0, refit_sigma = 0;  ///< after the output-error refit (if refit)
  double explained = 0;                     ///< largest fraction of one DOF's residual it explains
  std::string statement;                    ///< "the bow planes' lift is 0.71 +- 0.03 of the declared"
  std::vector<std::string> confusable;      ///< "Xuu (correlation 0.99, delta BIC +2.1)"
};

struct TermSearch {
  bool ran = false;
  std::string skipped;  ///< why the stage did not run (a channel not logged, ...)
  int samples = 0;
  double n_eff = 0, rho1 = 0;
  std::array<double, 6> sigma{};       ///< whitening scale per DOF (N, N m)
  std::array<double, 6> rms_before{};  ///< residual wrench RMS per DOF, declared terms only
  std::array<double, 6> rms_after{};   ///< with the selected terms
  std::vector<std::string> dictionary;
  std::vector<TermSupport> path;
  double bic_empty = 0, loo_empty = 0;
  std::vector<SelectedTerm> selected;
  std::vector<std::string> rejected;  ///< terms of the best support dropped, with the rule
  // Output-error refit.
  bool screened = false;  ///< the term came from the output-error screen, not the force-domain BIC
  bool refit = false, refit_ok = false, refit_converged = false;
  double refit_delta_bic = 0;  ///< output-error BIC (N_eff) of the refit against the fit
  std::string refit_message;
  int refit_iterations = 0;
  std::array<ChannelStats, kNumLogChannels> stats_before{}, stats_after{};
  std::vector<FittedParameter> refit_parameters;
  std::vector<ParameterDef> refit_defs;
  std::vector<double> refit_s;
  double wall_s = 0;
};

/// Runs the stage after an output-error fit `fit` of `problem` (the fixed-list search's final
/// fit, or any fit): residual wrench with the fitted values, dictionary regression, selection,
/// statements and (options.refit) the output-error refit with the selected parameters added.
/// @throws std::invalid_argument for invalid options or an unknown dictionary name
TermSearch SearchResidualTerms(
    const LogProblem& problem, const LogFitResult& fit, const TermSearchOptions& options);

}  // namespace simauv::identify
