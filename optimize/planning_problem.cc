// Unrolls a SpeedProblem into segments: round trip, defaults, re-planning cut.
#include "optimize/planning_problem.h"

#include "optimize/steady_point.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace simauv::optimize {

void Segment::CurrentAt(double x, double* along_mps, double* cross_mps) const {
  const std::vector<double>& xs = current_x_m;
  if (xs.size() <= 1 || x <= xs.front()) {
    *along_mps = current_along_mps.front();
    *cross_mps = current_cross_mps.front();
    return;
  }
  if (x >= xs.back()) {
    *along_mps = current_along_mps.back();
    *cross_mps = current_cross_mps.back();
    return;
  }
  const std::size_t k = std::upper_bound(xs.begin(), xs.end(), x) - xs.begin();
  const double a = (x - xs[k - 1]) / (xs[k] - xs[k - 1]);
  *along_mps = current_along_mps[k - 1] + a * (current_along_mps[k] - current_along_mps[k - 1]);
  *cross_mps = current_cross_mps[k - 1] + a * (current_cross_mps[k] - current_cross_mps[k - 1]);
}

bool PlanningProblem::HasFree() const {
  for (const Segment& s : segments)
    if (s.free) return true;
  return false;
}

double PlanningProblem::FixedLength() const {
  double sum = 0;
  for (const Segment& s : segments)
    if (!s.free) sum += s.length_m;
  return sum;
}

double PlanningProblem::SpeedLowerBound(const Segment& segment, double x) const {
  double along = 0, cross = 0;
  segment.CurrentAt(x, &along, &cross);
  // Ground speed w = c + sqrt(V^2 - c_perp^2) >= w_min, and V^2 > c_perp^2 with a margin so
  // that the square root keeps a finite derivative.
  const double need = std::max(0.0, min_sog_mps - along);
  const double crab = std::abs(cross) * (1 + 1e-6) + 1e-6;
  return std::max({segment.stw_min_mps, std::sqrt(cross * cross + need * need), crab});
}

double PlanningProblem::SegmentSpeedLowerBound(const Segment& segment) const {
  double lo = SpeedLowerBound(segment, 0.0);
  for (double x : segment.current_x_m) lo = std::max(lo, SpeedLowerBound(segment, x));
  if (!segment.free) lo = std::max(lo, SpeedLowerBound(segment, segment.length_m));
  return lo;
}

namespace {

// One leg as a segment, outbound or on the way home.
Segment LegSegment(const Vehicle& vehicle, const SpeedProblem& problem, int index, bool outbound) {
  const Leg& leg = problem.legs[index];
  Segment s;
  s.leg = index;
  s.outbound = outbound;
  s.length_m = leg.open ? kInf : leg.length_m;
  s.free = leg.open;
  s.hotel_W = leg.hotel_W >= 0 ? leg.hotel_W : vehicle.power.hotel_W;
  s.payload_kg = leg.payload_kg >= 0 ? leg.payload_kg : vehicle.mass.payload_kg;
  if (!outbound && problem.return_payload_kg >= 0) s.payload_kg = problem.return_payload_kg;
  s.depth_m = leg.depth_m;
  s.heading_rad = outbound ? leg.heading_rad : std::remainder(leg.heading_rad + M_PI, 2 * M_PI);
  s.stw_min_mps = leg.stw_min_mps >= 0 ? leg.stw_min_mps : problem.stw_min_mps;
  s.stw_max_mps = leg.stw_max_mps >= 0 ? leg.stw_max_mps : problem.stw_max_mps;
  if (outbound) {
    s.arrive_after_s = leg.arrive_after_s;
    s.arrive_by_s = leg.arrive_by_s;
  }
  const double sign = outbound ? 1.0 : -1.0;
  if (leg.profile.empty()) {
    s.current_x_m = {0.0};
    s.current_along_mps = {sign * leg.current_along_mps};
    s.current_cross_mps = {sign * leg.current_cross_mps};
  } else {
    const CurrentProfile& p = leg.profile;
    const std::size_t n = p.distance_m.size();
    for (std::size_t k = 0; k < n; ++k) {
      // Home: local distance runs from the leg's end back to its start.
      const std::size_t j = outbound ? k : n - 1 - k;
      s.current_x_m.push_back(outbound ? p.distance_m[j] : leg.length_m - p.distance_m[j]);
      s.current_along_mps.push_back(sign * p.along_mps[j]);
      s.current_cross_mps.push_back(p.cross_mps.empty() ? 0.0 : sign * p.cross_mps[j]);
    }
  }
  return s;
}

// Drops the first `cut` metres of a segment (the re-planning start).
void CutFront(Segment* s, double cut) {
  if (std::isfinite(s->length_m)) s->length_m -= cut;
  if (s->ConstantCurrent()) return;
  Segment copy = *s;
  s->current_x_m.clear();
  s->current_along_mps.clear();
  s->current_cross_mps.clear();
  double a = 0, c = 0;
  copy.CurrentAt(cut, &a, &c);
  s->current_x_m.push_back(0.0);
  s->current_along_mps.push_back(a);
  s->current_cross_mps.push_back(c);
  for (std::size_t k = 0; k < copy.current_x_m.size(); ++k) {
    if (copy.current_x_m[k] <= cut) continue;
    s->current_x_m.push_back(copy.current_x_m[k] - cut);
    s->current_along_mps.push_back(copy.current_along_mps[k]);
    s->current_cross_mps.push_back(copy.current_cross_mps[k]);
  }
}

}  // namespace

PlanningProblem BuildPlanningProblem(const Vehicle& vehicle, const SpeedProblem& problem) {
  std::string why;
  if (!problem.IsValid(&why)) throw std::invalid_argument("speed problem: " + why);
  PlanningProblem plan;
  plan.vehicle = &vehicle;
  plan.env.rho_kgpm3 = problem.water_density_kgpm3;
  plan.min_sog_mps = problem.min_sog_mps;
  plan.time_limit_s = problem.time_limit_s;
  plan.start_time_s = problem.start.time_s;
  plan.start_distance_m = problem.start.distance_m;
  plan.battery = MakeDischargeModel(problem.battery, vehicle.power, problem.start.soc);

  std::vector<Segment> all;
  const int n = static_cast<int>(problem.legs.size());
  for (int i = 0; i < n; ++i) all.push_back(LegSegment(vehicle, problem, i, true));
  if (problem.objective == Objective::kRoundTrip)
    for (int i = n - 1; i >= 0; --i) all.push_back(LegSegment(vehicle, problem, i, false));

  // Re-planning: drop what lies behind the start.
  double behind = problem.start.distance_m;
  for (Segment& s : all) {
    if (behind <= 0) {
      plan.segments.push_back(s);
      continue;
    }
    if (behind < s.length_m) {
      CutFront(&s, behind);
      behind = 0;
      plan.segments.push_back(s);
    } else {
      behind -= s.length_m;
    }
  }
  switch (problem.objective) {
    case Objective::kMaxRange:
      plan.goal = Goal::kMaxRange;
      plan.energy_capped = true;
      plan.segments.back().free = true;
      plan.segments.back().ends_leg = false;
      plan.segments.back().arrive_after_s = -kInf;
      plan.segments.back().arrive_by_s = kInf;
      break;
    case Objective::kMinTime:
      plan.goal = Goal::kMinTime;
      plan.energy_capped = true;
      break;
    case Objective::kMinEnergy:
    case Objective::kRoundTrip:
      plan.goal = Goal::kMinEnergy;
      plan.energy_capped = false;
      break;
  }
  double v_lo = kInf, v_hi = 0;
  for (const Segment& s : plan.segments)
    v_lo = std::min(v_lo, s.stw_min_mps), v_hi = std::max(v_hi, s.stw_max_mps);
  plan.performance =
      std::make_shared<SteadyPerformance>(vehicle, plan.env, OptimiserSteadyOptions(v_lo, v_hi));
  return plan;
}

}  // namespace simauv::optimize
