// The laws of the uncertain inputs: resolution at a plan's value, inverse CDFs, checks.
#include "endurance/uncertainty.h"

#include <cmath>
#include <cstdio>

#include "endurance/risk_statistics.h"

namespace simauv::endurance {

namespace {

bool Fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

// Log-space parameters of a lognormal with mean m > 0 and sd s.
void LogParameters(double m, double s, double* mu, double* sigma) {
  const double s2 = std::log1p((s / m) * (s / m));
  *sigma = std::sqrt(s2);
  *mu = std::log(m) - 0.5 * s2;
}

// The probability interval [Phi(a), Phi(b)] of a truncation [lo, hi] in standard units.
void Mass(double lo_z, double hi_z, double* p_lo, double* p_hi) {
  *p_lo = std::isfinite(lo_z) ? NormalCdf(lo_z) : (lo_z > 0 ? 1.0 : 0.0);
  *p_hi = std::isfinite(hi_z) ? NormalCdf(hi_z) : (hi_z > 0 ? 1.0 : 0.0);
}

}  // namespace

const char* LawName(Law law) {
  switch (law) {
    case Law::kNormal:
      return "normal";
    case Law::kUniform:
      return "uniform";
    case Law::kLognormal:
      return "lognormal";
  }
  return "?";
}

Distribution Distribution::Centered(double plan_value) const {
  Distribution d = *this;
  if (std::isnan(d.mean)) d.mean = plan_value;
  if (!std::isnan(d.cv)) d.sd = d.cv * std::abs(d.mean);
  return d;
}

double Distribution::StdDev() const {
  if (law == Law::kUniform) return (max - min) / std::sqrt(12.0);
  return sd;
}

double Distribution::Quantile(double u) const {
  switch (law) {
    case Law::kUniform:
      return min + u * (max - min);
    case Law::kNormal: {
      if (!(sd > 0)) return mean;
      double p_lo = 0, p_hi = 1;
      Mass((min - mean) / sd, (max - mean) / sd, &p_lo, &p_hi);
      return mean + sd * NormalQuantile(p_lo + u * (p_hi - p_lo));
    }
    case Law::kLognormal: {
      if (!(sd > 0)) return mean;
      double mu = 0, sigma = 0;
      LogParameters(mean, sd, &mu, &sigma);
      const double lo = min > 0 ? (std::log(min) - mu) / sigma : -INFINITY;
      const double hi = std::isfinite(max) ? (std::log(max) - mu) / sigma : INFINITY;
      double p_lo = 0, p_hi = 1;
      Mass(lo, hi, &p_lo, &p_hi);
      return std::exp(mu + sigma * NormalQuantile(p_lo + u * (p_hi - p_lo)));
    }
  }
  return mean;
}

bool Distribution::IsValid(std::string* why) const {
  char buf[200];
  if (law == Law::kUniform) {
    if (!std::isfinite(min) || !std::isfinite(max) || !(max > min))
      return Fail(why, "a uniform law needs finite min < max");
    return true;
  }
  if (!(sd >= 0) && std::isnan(cv)) return Fail(why, "sd (or cv) must be >= 0");
  if (!std::isnan(cv) && !(cv >= 0)) return Fail(why, "cv must be >= 0");
  if (!(max > min)) return Fail(why, "min must be below max");
  if (std::isnan(mean)) return true;  // resolved per plan (Centered), checked then
  if (!std::isfinite(mean)) return Fail(why, "the mean must be finite");
  if (law == Law::kLognormal && !(mean > 0)) return Fail(why, "a lognormal law needs a mean > 0");
  const double s = std::isnan(cv) ? sd : cv * std::abs(mean);
  if (s > 0 && law == Law::kNormal) {
    double p_lo = 0, p_hi = 1;
    Mass((min - mean) / s, (max - mean) / s, &p_lo, &p_hi);
    if (!(p_hi - p_lo > 1e-9)) {
      std::snprintf(buf, sizeof buf, "the truncation [%g, %g] leaves the law (mean %g, sd %g) no mass",
          min, max, mean, s);
      return Fail(why, buf);
    }
  }
  if (s == 0 && (mean < min || mean > max)) return Fail(why, "the mean must lie in [min, max]");
  return true;
}

bool NavigationUncertainty::IsValid(std::string* why) const {
  if (mission.empty()) return Fail(why, "navigation: a mission file is needed");
  if (samples < 1 || samples > 10000000) return Fail(why, "navigation: samples must be in [1, 1e7]");
  for (double r : radii_m)
    if (!(r > 0) || !std::isfinite(r)) return Fail(why, "navigation: radii must be positive");
  return true;
}

bool Uncertainty::IsValid(std::string* why) const {
  if (samples < 2 || samples > 10000000) return Fail(why, "samples must be in [2, 1e7]");
  if (full_samples < 0 || full_samples > samples)
    return Fail(why, "full_samples must be in [0, samples]");
  const std::pair<const char*, const std::optional<Distribution>*> laws[] = {
      {"capacity_kWh", &capacity_kWh}, {"capacity_fraction", &capacity_fraction},
      {"temperature_factor", &temperature_factor}, {"hotel_W", &hotel_W},
      {"water_density_kgpm3", &water_density_kgpm3}};
  for (const auto& [name, law] : laws) {
    std::string w;
    if (*law && !(*law)->IsValid(&w)) return Fail(why, std::string(name) + ": " + w);
  }
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const RouteLeg& l = legs[i];
    if (!(l.length_m > 0) || !(l.current_mps >= 0) || !(l.current_sd_mps >= 0) ||
        !(l.direction_sd_rad >= 0))
      return Fail(why, "legs[" + std::to_string(i) + "]: length > 0, current and spreads >= 0 expected");
  }
  if (navigation && !navigation->IsValid(why)) return false;
  if (identified) {
    const IdentifiedParameters& p = *identified;
    const std::size_t n = p.names.size();
    if (p.value.size() != n || p.sigma.size() != n || p.correlation.size() != n)
      return Fail(why, "identified: names, values, sigmas and correlation differ in size");
    for (std::size_t i = 0; i < n; ++i) {
      if (p.correlation[i].size() != n) return Fail(why, "identified: the correlation is not square");
      if (!(p.sigma[i] >= 0) || !std::isfinite(p.sigma[i]))
        return Fail(why, "identified: " + p.names[i] + " has no finite sigma");
    }
  }
  return true;
}

}  // namespace simauv::endurance
