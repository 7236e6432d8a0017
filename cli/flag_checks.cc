// Range checks of numeric command-line flags (cli/flag_checks.h).
#include "cli/flag_checks.h"

#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <regex>

#include "missions/input_error.h"

namespace simauv::cli {

std::string FlagRange::Expected() const {
  std::string s = fmt::format("{}{} in {}{:g}, {:g}{}", whole ? "a whole number: " : "", what,
      open ? "(" : "[", lo, hi, open ? ")" : "]");
  return unit.empty() ? s : s + " " + unit;
}

bool FlagRange::Accepts(double v) const {
  if (!std::isfinite(v)) return false;
  if (whole && v != std::floor(v)) return false;
  return open ? (v > lo && v < hi) : (v >= lo && v <= hi);
}

CLI::Validator InRange(const FlagRange& range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        const bool number = end != begin && *end == '\0';
        if (number && range.Accepts(v)) return {};
        return fmt::format("{}: expected {}", text.empty() ? "''" : text, range.Expected());
      },
      range.Expected());
}

void CheckFlagValue(const std::string& flag, double value, const FlagRange& range) {
  if (range.Accepts(value)) return;
  throw InputError(fmt::format("{} {:g}", flag, value), 0, "", "", range.Expected());
}

std::string FlagMessage(const std::string& what) {
  static const std::regex kFlagValue("^(-[-A-Za-z0-9_]+): (.*: expected .*)$");
  return std::regex_replace(what, kFlagValue, "$1 $2", std::regex_constants::format_first_only);
}

// The range TrimOptions::IsValid (core/trim.cc) accepts (open at both ends), so a speed the
// trim would refuse is refused here, naming the flag.
void AddResourceFlags(CLI::App* sub, ResourceFlags* flags) {
  sub->add_option("--max-memory-gb", flags->max_memory_gb,
         "refuse a request whose estimated memory is above this, GB")
      ->capture_default_str()
      ->check(InRange({0.001, 1e6, "a memory limit", "GB"}));
  sub->add_option("--max-output-gb", flags->max_output_gb,
         "refuse a request whose estimated output files are above this, GB")
      ->capture_default_str()
      ->check(InRange({0.001, 1e6, "an output limit", "GB"}));
}

void AddStepLimitFlag(CLI::App* sub, ResourceFlags* flags) {
  sub->add_option("--max-step-s", flags->max_step_s,
         "refuse a solve whose estimated longest uninterruptible step is above this, s")
      ->capture_default_str()
      ->check(InRange({0.001, 1e6, "a step time limit", "s"}));
}

FlagRange StwRange() { return {0.05, 20.0, "a speed through the water", "m/s", true}; }
FlagRange DepthRange() { return {0.0, 11000.0, "a depth", "m"}; }
FlagRange DensityRange() { return {900.0, 1100.0, "a water density", "kg/m3"}; }
FlagRange CurrentRange() { return {-5.0, 5.0, "a current component", "m/s"}; }
FlagRange ModeRange() { return {1, 3, "a control mode", "", false, true}; }

}  // namespace simauv::cli
