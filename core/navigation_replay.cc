// The navigation replay: Navigator::Tick on recorded true states.
#include "core/navigation_replay.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace simauv {

void TrueTrack::Add(double t_s, const StateVector<double>& x, const Environment& env) {
  TrackPoint p;
  p.t_s = t_s;
  for (int i = 0; i < 13; ++i) p.kinematics[i] = x(StateIndex::kU + i);
  for (int i = 0; i < 3; ++i) p.current_N_mps[i] = env.current_N_mps(i);
  points_.push_back(p);
}

TickObserver TrueTrack::Recorder() {
  return [this](double t, const StateVector<double>& x, const Environment& env) { Add(t, x, env); };
}

StateVector<double> TrueTrack::State(std::size_t k) const {
  StateVector<double> x = StateVector<double>::Zero();
  for (int i = 0; i < 13; ++i) x(StateIndex::kU + i) = points_[k].kinematics[i];
  return x;
}

Environment TrueTrack::Water(std::size_t k) const {
  Environment env;
  for (int i = 0; i < 3; ++i) env.current_N_mps(i) = points_[k].current_N_mps[i];
  return env;
}

double TrueTrack::LengthM() const {
  double d = 0;
  for (std::size_t k = 1; k < points_.size(); ++k) {
    const auto& a = points_[k - 1].kinematics;
    const auto& b = points_[k].kinematics;
    d += std::hypot(
        b[StateIndex::kNorth] - a[StateIndex::kNorth], b[StateIndex::kEast] - a[StateIndex::kEast]);
  }
  return d;
}

NavigationReplay ReplayNavigation(const TrueTrack& track, const NavigationSolutionSpec& spec) {
  if (track.empty()) throw std::invalid_argument("navigation replay: the track is empty");
  std::string why;
  if (!spec.IsValid(&why)) throw std::invalid_argument("navigation replay: " + why);
  using I = StateIndex;
  const std::vector<TrackPoint>& pts = track.points();
  Navigator nav(spec, pts.front().kinematics[I::kNorth], pts.front().kinematics[I::kEast]);
  NavigationReplay r;
  double last_t = pts.front().t_s;
  StateVector<double> x = StateVector<double>::Zero();
  Environment env;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const TrackPoint& p = pts[k];
    for (int i = 0; i < 13; ++i) x(I::kU + i) = p.kinematics[i];
    for (int i = 0; i < 3; ++i) env.current_N_mps(i) = p.current_N_mps[i];
    nav.Tick(p.t_s, k == 0 ? 0.0 : p.t_s - last_t, x, env);
    last_t = p.t_s;
    const double en = nav.north_m() - p.kinematics[I::kNorth],
                 ee = nav.east_m() - p.kinematics[I::kEast];
    const double e = std::hypot(en, ee);
    if (e > r.max_error_m) r.max_error_m = e;
    r.error_north_m = en;
    r.error_east_m = ee;
    r.error_m = e;
  }
  r.fixes = nav.fixes();
  r.dead_reckoning_before_first_fix_m = nav.fixes() > 0 ? nav.first_fix_error_before_m() : 0.0;
  return r;
}

}  // namespace simauv
