// The navigation Monte Carlo: seeded worlds replayed over one flown track.
#include "endurance/navigation_risk.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/parallel_for.h"
#include "endurance/risk_statistics.h"

namespace simauv::endurance {

WilsonInterval Wilson(long k, long n, double z) {
  WilsonInterval w;
  if (n <= 0) return w;
  const double nn = static_cast<double>(n), p = k / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  w.lo = std::max(0.0, centre - half);
  w.hi = std::min(1.0, centre + half);
  return w;
}

namespace {

std::vector<WithinRadius> Within(const std::vector<double>& sorted, const std::vector<double>& radii) {
  std::vector<WithinRadius> out;
  for (double r : radii) {
    WithinRadius w;
    w.radius_m = r;
    w.worlds = static_cast<long>(sorted.size());
    w.hits = static_cast<long>(std::upper_bound(sorted.begin(), sorted.end(), r) - sorted.begin());
    w.p = static_cast<double>(w.hits) / static_cast<double>(w.worlds);
    w.interval = Wilson(w.hits, w.worlds);
    out.push_back(w);
  }
  return out;
}

// offset: the flight's true end minus the recovery point (north, east), when there is one.
void Summarise(NavigationScenario* s, const std::vector<double>& radii, const Eigen::Vector2d* offset) {
  std::vector<double> e;
  e.reserve(s->worlds.size());
  double fixes = 0;
  for (const NavigationReplay& w : s->worlds) {
    e.push_back(w.error_m);
    fixes += static_cast<double>(w.fixes);
  }
  const double n = static_cast<double>(e.size());
  double sum = 0;
  for (double v : e) sum += v;
  s->mean_error_m = sum / n;
  s->mean_fixes = fixes / n;
  std::sort(e.begin(), e.end());
  s->max_error_m = e.back();
  auto q = [&e](double a) {
    return Estimate{SortedQuantile(e, a), e.size() > 2 ? QuantileError(e, a) : NAN};
  };
  s->error_m.p5 = q(0.05);
  s->error_m.p50 = q(0.50);
  s->error_m.p95 = q(0.95);
  s->within = Within(e, radii);
  if (!offset) return;
  for (const NavigationReplay& w : s->worlds)
    s->end_to_recovery_m.push_back((*offset - Eigen::Vector2d(w.error_north_m, w.error_east_m)).norm());
  std::vector<double> d = s->end_to_recovery_m;
  std::sort(d.begin(), d.end());
  s->end_to_recovery_p50_m = {SortedQuantile(d, 0.5), d.size() > 2 ? QuantileError(d, 0.5) : NAN};
  s->captured = Within(d, radii);
}

}  // namespace

NavigationRisk RunNavigationRisk(const TrueTrack& track, const NavigationSolutionSpec& nav,
    const NavigationUncertainty& u, int threads) {
  if (track.empty()) throw std::invalid_argument("navigation risk: the mission's track is empty");
  std::string why;
  if (!u.IsValid(&why)) throw std::invalid_argument(why);
  if (!nav.IsValid(&why)) throw std::invalid_argument("navigation risk: " + why);
  NavigationRisk r;
  r.spec = u;
  if (r.spec.radii_m.empty() && nav.recovery) r.spec.radii_m.push_back(nav.recovery->capture_radius_m);
  if (r.spec.radii_m.empty())
    throw std::invalid_argument(
        "navigation risk: no capture radius (give radii_m, or a mission with a recovery point)");
  r.track_ticks = static_cast<long>(track.points().size());
  r.track_duration_s = track.points().back().t_s - track.points().front().t_s;
  r.track_length_m = track.LengthM();

  const int n = u.samples;
  for (int j = 0; j < n; ++j) {
    r.seeds.push_back(u.seed + static_cast<std::uint64_t>(j));
    r.errors.push_back(DrawSensorErrors(nav.sensors, r.seeds.back()));
  }
  const bool has_fixes = nav.fixes.beacon || nav.fixes.gps;
  NavigationScenario dr;
  dr.name = "dead reckoning";
  dr.worlds.resize(n);
  NavigationScenario fx;
  fx.name = "with fixes";
  fx.fixes = true;
  if (has_fixes) fx.worlds.resize(n);

  const int workers =
      threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  ParallelFor(n, workers, [&](int j) {
    NavigationSolutionSpec s = nav;
    s.source = NavigationSource::kEstimated;
    s.seed = r.seeds[j];
    s.errors = r.errors[j];
    if (has_fixes) fx.worlds[j] = ReplayNavigation(track, s);
    s.fixes = FixSources{};
    dr.worlds[j] = ReplayNavigation(track, s);
  });
  std::optional<Eigen::Vector2d> offset;
  if (nav.recovery) {
    const TrackPoint& end = track.points().back();
    offset = Eigen::Vector2d(end.kinematics[StateIndex::kNorth] - nav.recovery->north_m,
        end.kinematics[StateIndex::kEast] - nav.recovery->east_m);
    r.flight_end_to_recovery_m = offset->norm();
  }
  const Eigen::Vector2d* off = offset ? &*offset : nullptr;
  Summarise(&dr, r.spec.radii_m, off);
  r.scenarios.push_back(std::move(dr));
  if (has_fixes) {
    Summarise(&fx, r.spec.radii_m, off);
    r.scenarios.push_back(std::move(fx));
  }
  return r;
}

}  // namespace simauv::endurance
