// Dive-and-climb analysis by linear interpolation of depth crossings; level-flight means.
#include "core/manoeuvre_metrics.h"

#include <algorithm>
#include <cmath>

namespace simauv {

namespace {

// First time at or after t_from when depth crosses level going in direction sign (+1 down),
// with the horizontal track distance travelled up to then; false if it never does.
bool Crossing(const VerticalTrack& tr, const std::vector<double>& dist, double t_from, double level,
    int sign, double* t_cross, double* d_cross) {
  for (std::size_t k = 1; k < tr.t_s.size(); ++k) {
    if (tr.t_s[k] < t_from) continue;
    const double a = sign * (tr.depth_m[k - 1] - level), b = sign * (tr.depth_m[k] - level);
    if (a < 0 && b >= 0) {
      const double f = -a / (b - a);
      *t_cross = tr.t_s[k - 1] + f * (tr.t_s[k] - tr.t_s[k - 1]);
      *d_cross = dist[k - 1] + f * (dist[k] - dist[k - 1]);
      return true;
    }
  }
  return false;
}

}  // namespace

DiveClimbMetrics AnalyseDiveClimb(
    const VerticalTrack& tr, double dive_order_s, double climb_order_s, double upper_m, double lower_m) {
  DiveClimbMetrics m;
  const std::size_t n = tr.t_s.size();
  if (n < 3 || tr.depth_m.size() != n || tr.pitch_rad.size() != n || tr.north_m.size() != n ||
      tr.east_m.size() != n) {
    m.message = "the track needs at least 3 samples of t, depth, pitch, north, east";
    return m;
  }
  std::vector<double> dist(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
    dist[k] =
        dist[k - 1] + std::hypot(tr.north_m[k] - tr.north_m[k - 1], tr.east_m[k] - tr.east_m[k - 1]);
  double t6, d6, t12, d12, t12c, d12c, t6c, d6c;
  if (!Crossing(tr, dist, dive_order_s, upper_m, +1, &t6, &d6) ||
      !Crossing(tr, dist, t6, lower_m, +1, &t12, &d12)) {
    m.message = "the dive never crossed both " + std::to_string(upper_m) + " and " +
                std::to_string(lower_m) + " m";
    return m;
  }
  if (!Crossing(tr, dist, climb_order_s, lower_m, -1, &t12c, &d12c) ||
      !Crossing(tr, dist, t12c, upper_m, -1, &t6c, &d6c)) {
    m.message = "the climb never crossed both depths";
    return m;
  }
  const double dz = lower_m - upper_m;
  m.dive_rate_mps = -dz / (t12 - t6);
  m.climb_rate_mps = dz / (t6c - t12c);
  m.dive_trajectory_rad = -std::atan2(dz, d12 - d6);
  m.climb_trajectory_rad = std::atan2(dz, d6c - d12c);
  m.max_dive_pitch_rad = 0;
  m.max_climb_pitch_rad = 0;
  bool first_dive = true, first_climb = true;
  for (std::size_t k = 0; k < n; ++k) {
    if (tr.t_s[k] >= dive_order_s && tr.t_s[k] < climb_order_s) {
      m.max_dive_pitch_rad =
          first_dive ? tr.pitch_rad[k] : std::min(m.max_dive_pitch_rad, tr.pitch_rad[k]);
      first_dive = false;
    } else if (tr.t_s[k] >= climb_order_s) {
      m.max_climb_pitch_rad =
          first_climb ? tr.pitch_rad[k] : std::max(m.max_climb_pitch_rad, tr.pitch_rad[k]);
      first_climb = false;
    }
    if (k > 0) {
      const double rate = -(tr.depth_m[k] - tr.depth_m[k - 1]) / (tr.t_s[k] - tr.t_s[k - 1]);
      m.peak_descent_rate_mps = std::min(m.peak_descent_rate_mps, rate);
      m.peak_ascent_rate_mps = std::max(m.peak_ascent_rate_mps, rate);
    }
  }
  m.valid = true;
  return m;
}

void DiveClimbOrdersFromRun(
    const std::vector<MissionSample>& s, double* dive_order_s, double* climb_order_s) {
  // A set-point step smaller than this is the shaping's rounding, not an order.
  constexpr double kStepM = 1e-6;
  std::size_t k = 1;
  for (; k < s.size(); ++k)
    if (s[k].set_points.depth_m > s[k - 1].set_points.depth_m + kStepM) break;
  if (k >= s.size()) return;
  *dive_order_s = s[k - 1].t_s;
  for (++k; k < s.size(); ++k) {
    if (s[k].set_points.depth_m < s[k - 1].set_points.depth_m - kStepM) {
      *climb_order_s = s[k - 1].t_s;
      return;
    }
  }
}

DiveClimbAnalysis AnalyseDiveClimb(
    const std::vector<MissionSample>& samples, const DiveClimbRequest& request) {
  using I = StateIndex;
  DiveClimbAnalysis a;
  a.upper_m = request.upper_m;
  a.lower_m = request.lower_m;
  a.dive_order_s = request.dive_order_s.value_or(-1);
  a.climb_order_s = request.climb_order_s.value_or(-1);
  a.orders_from_run = !request.dive_order_s || !request.climb_order_s;
  if (a.orders_from_run) DiveClimbOrdersFromRun(samples, &a.dive_order_s, &a.climb_order_s);
  if (!(a.dive_order_s >= 0 && a.climb_order_s > a.dive_order_s)) {
    a.metrics.message = "the depth set point never went down and then up";
    return a;
  }
  VerticalTrack tr;
  for (const MissionSample& s : samples) {
    tr.t_s.push_back(s.t_s);
    tr.depth_m.push_back(s.x(I::kDown));
    tr.pitch_rad.push_back(
        EulerFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz))(1));
    tr.north_m.push_back(s.x(I::kNorth));
    tr.east_m.push_back(s.x(I::kEast));
  }
  a.metrics = AnalyseDiveClimb(tr, a.dive_order_s, a.climb_order_s, request.upper_m, request.lower_m);
  return a;
}

SteadyMeans AnalyseSteady(
    const std::vector<MissionSample>& samples, const Environment& env, const SteadyRequest& request) {
  using I = StateIndex;
  SteadyMeans m;
  m.from_s = request.from_s;
  m.to_s = request.to_s;
  for (const MissionSample& s : samples) {
    if (s.t_s < request.from_s || s.t_s > request.to_s) continue;
    const Eigen::Matrix3d R =
        RotationFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz));
    const Eigen::Vector3d v_ground_N = R * s.x.segment<3>(I::kU) + env.current_N_mps;
    ++m.samples;
    m.sog_mps += v_ground_N.head<2>().norm();
    m.stw_mps += s.x.segment<3>(I::kU).norm();
    m.rpm += s.x(I::kPropN) * 60;
    m.pitch_rad += EulerFromQuaternion<double>(s.x(I::kQw), s.x(I::kQx), s.x(I::kQy), s.x(I::kQz))(1);
    m.electrical_power_W += s.out.electrical_power_W;
  }
  if (m.samples > 0) {
    const double n = m.samples;
    m.sog_mps /= n;
    m.stw_mps /= n;
    m.rpm /= n;
    m.pitch_rad /= n;
    m.electrical_power_W /= n;
  }
  return m;
}

}  // namespace simauv
