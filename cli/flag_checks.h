// Range checks of numeric command-line flags, shared by every subcommand: a value that is not
// a finite number in the flag's range is refused, naming the flag, the value and what was
// expected ("--speed 0: expected a speed through the water in (0.05, 20) m/s"), exit 2.
// CLI11's own CLI::Range lets NaN through (every comparison with NaN is false): not used.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "missions/run_limits.h"

namespace simauv::cli {

/// A closed [lo, hi] or open (lo, hi) range of a flag's values, with what they are.
struct FlagRange {
  double lo, hi;
  std::string what;  ///< "a depth", "a speed through the water"
  std::string unit;  ///< "m", "m/s"; "" for a pure number
  bool open = false;
  bool whole = false;  ///< only whole numbers (counts, modes)

  /// "a depth in [0, 11000] m"
  std::string Expected() const;
  /// True if `text` is a finite number (whole if asked) inside the range.
  bool Accepts(double value) const;
};

/// A CLI11 validator for `range`: the value must parse fully as a finite number in range.
/// Its message reads `VALUE: expected ...`; main.cc prints it as `--flag VALUE: expected ...`.
CLI::Validator InRange(const FlagRange& range);

/// Throws InputError (exit 2) reading `--flag VALUE: expected ...` if `value` is out of
/// `range`: for flags whose values are parsed later (lists such as trim --speed 1.0:2.5:0.25).
void CheckFlagValue(const std::string& flag, double value, const FlagRange& range);

/// --max-memory-gb and --max-output-gb (missions/run_limits.h: the defaults and why).
struct ResourceFlags {
  double max_memory_gb = ResourceLimits{}.max_memory_bytes / 1e9;
  double max_output_gb = ResourceLimits{}.max_output_bytes / 1e9;
  double max_step_s = ResourceLimits{}.max_step_s;
  ResourceLimits Limits() const { return {max_memory_gb * 1e9, max_output_gb * 1e9, max_step_s}; }
};

/// Adds --max-memory-gb and --max-output-gb to `sub`, into `flags`.
void AddResourceFlags(CLI::App* sub, ResourceFlags* flags);
/// Adds --max-step-s (the longest uninterruptible solver step) to `sub`, into `flags`.
void AddStepLimitFlag(CLI::App* sub, ResourceFlags* flags);

/// CLI11's "--flag: VALUE: expected ..." (a failed InRange) as "--flag VALUE: expected ...";
/// other messages as they are.
std::string FlagMessage(const std::string& what);

// Ranges shared by several subcommands.
FlagRange StwRange();      ///< (0.05, 20) m/s, as TrimOptions::IsValid (core/trim.cc)
FlagRange DepthRange();    ///< [0, 11000] m: the deepest ocean
FlagRange DensityRange();  ///< [900, 1100] kg/m3: fresh water to brine
FlagRange ModeRange();     ///< control mode 1, 2 or 3
FlagRange CurrentRange();  ///< [-5, 5] m/s a component: beyond the strongest tidal races

}  // namespace simauv::cli
