// The speed schedule that holds: backoff on the energy budget from a quick Monte Carlo.
#include "endurance/chance_plan.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/parallel_for.h"
#include "core/stop_request.h"
#include "endurance/risk_statistics.h"
#include "optimize/flight_check.h"

namespace simauv::endurance {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct World {
  double capacity_factor = 1, hotel_factor = 1;
  std::vector<double> along, cross;
};

World DrawWorld(const ChanceConstraint& c, int legs, int stream, int j) {
  const std::vector<double> u = UnitSample(c.seed, stream, j, 2 + 2 * legs);
  World w;
  Distribution cap;
  cap.sd = c.capacity_sd;
  cap.mean = 1;
  cap.min = 0.5;
  cap.max = 1.5;
  w.capacity_factor = cap.Quantile(u[0]);
  Distribution hotel;
  hotel.law = Law::kLognormal;
  hotel.mean = 1;
  hotel.sd = c.hotel_cv;
  w.hotel_factor = hotel.Quantile(u[1]);
  for (int i = 0; i < legs; ++i) {
    w.along.push_back(c.current_sd_mps * NormalQuantile(u[2 + 2 * i]));
    w.cross.push_back(c.current_sd_mps * NormalQuantile(u[3 + 2 * i]));
  }
  return w;
}

double Integrate(const optimize::Schedule& s, const Vehicle& v, double hotel_factor,
    const std::vector<double>* along, const std::vector<double>* cross) {
  const double eta = v.power.distribution_efficiency;
  double e = 0;
  auto per_metre = [&](const optimize::ScheduleNode& n) {
    const int leg = n.leg;
    // On the way home the track is reversed: the same water current reverses along-track.
    const double sign = n.outbound ? 1.0 : -1.0;
    const double ca = n.current_along_mps +
                      (along && leg < static_cast<int>(along->size()) ? sign * (*along)[leg] : 0);
    const double cx =
        n.current_cross_mps + (cross && leg < static_cast<int>(cross->size()) ? (*cross)[leg] : 0);
    const double V = n.stw_mps;
    if (std::abs(cx) >= V) return kInf;
    const double w = std::sqrt(V * V - cx * cx) + ca;
    if (!(w > 0)) return kInf;
    const double P = n.power_W - n.hotel_W / eta + hotel_factor * n.hotel_W / eta;
    return P / w;
  };
  for (std::size_t k = 1; k < s.nodes.size(); ++k) {
    const double ds = s.nodes[k].distance_m - s.nodes[k - 1].distance_m;
    if (!(ds > 0)) continue;
    e += 0.5 * (per_metre(s.nodes[k - 1]) + per_metre(s.nodes[k])) * ds;
  }
  return e;
}

// Margins usable - route energy of a schedule over the samples of one stream.
std::vector<double> Margins(const optimize::Schedule& s, const Vehicle& v, const ChanceConstraint& c,
    int legs, double usable_J, int stream, double energy_scale = 1.0) {
  std::vector<double> m(c.samples);
  for (int j = 0; j < c.samples; ++j) {
    const World w = DrawWorld(c, legs, stream, j);
    const double e = ScheduleEnergyIn(s, v, w.hotel_factor, w.along, w.cross);
    m[j] = w.capacity_factor * usable_J - energy_scale * e;
  }
  return m;
}

Estimate Kept(const std::vector<double>& margins) {
  int k = 0;
  for (double x : margins) k += x >= 0 ? 1 : 0;
  const double n = static_cast<double>(margins.size());
  const double p = k / n;
  return {p, std::sqrt(p * (1 - p) / n)};
}

}  // namespace

bool ChanceConstraint::IsValid(std::string* why) const {
  auto fail = [why](const char* t) {
    if (why) *why = t;
    return false;
  };
  if (!(probability > 0 && probability < 1)) return fail("probability must be in (0, 1)");
  if (samples < 10 || samples > 10000000) return fail("samples must be in [10, 1e7]");
  if (!(capacity_sd >= 0 && capacity_sd < 0.5)) return fail("capacity_sd must be in [0, 0.5)");
  if (!(hotel_cv >= 0 && hotel_cv < 2)) return fail("hotel_cv must be in [0, 2)");
  if (!(current_sd_mps >= 0 && current_sd_mps < 5)) return fail("current_sd_mps must be in [0, 5)");
  if (max_iterations < 1 || max_iterations > 100) return fail("max_iterations must be in [1, 100]");
  if (!(tolerance > 0 && tolerance < 0.5)) return fail("tolerance must be in (0, 0.5)");
  return true;
}

double ScheduleEnergyIn(const optimize::Schedule& schedule, const Vehicle& vehicle, double hotel_factor,
    const std::vector<double>& along_mps, const std::vector<double>& cross_mps) {
  const double nominal = Integrate(schedule, vehicle, 1.0, nullptr, nullptr);
  const double here = Integrate(schedule, vehicle, hotel_factor, &along_mps, &cross_mps);
  if (!std::isfinite(here)) return kInf;
  return nominal > 0 ? schedule.energy_J * here / nominal : here;
}

ChancePlanResult PlanWithChanceConstraint(const Vehicle& vehicle, const optimize::SpeedProblem& problem,
    const optimize::PlanOptions& options, const ChanceConstraint& chance) {
  std::string why;
  if (!chance.IsValid(&why)) throw std::invalid_argument("chance: " + why);
  ChancePlanResult r;
  const int legs = static_cast<int>(problem.legs.size());
  optimize::SpeedProblem p = problem;
  const double reserve0 = problem.battery.reserve_fraction;
  double usable = 0, per_reserve = 0;  // the budget, and the effective capacity (J per unit reserve)
  double backoff = 0;
  for (int it = 0; it < chance.max_iterations; ++it) {
    BackoffStep step;
    step.backoff_J = backoff;
    p.battery.reserve_fraction = reserve0 + (per_reserve > 0 ? backoff / per_reserve : 0);
    step.reserve_fraction = p.battery.reserve_fraction;
    if (p.battery.reserve_fraction >= 1) {
      r.message = "the backoff the Monte Carlo asks for leaves no energy to plan with";
      r.steps.push_back(step);
      break;
    }
    ThrowIfStopRequested();
    r.plan = optimize::PlanSchedule(vehicle, p, options);
    ThrowIfStopRequested();  // the optimiser or its flight stopped early: not an answer
    const optimize::Schedule& s = r.plan.schedule;
    if (it == 0) {
      usable = s.budget_J;
      const double soc0 = problem.start.soc >= 0             ? problem.start.soc
                          : problem.battery.initial_soc >= 0 ? problem.battery.initial_soc
                                                             : vehicle.power.initial_soc;
      per_reserve = usable / std::max(1e-9, soc0 - reserve0);
      r.nominal_budget_J = usable;
    }
    step.answered =
        s.status == optimize::PlanStatus::kOptimal || s.status == optimize::PlanStatus::kAcceptable;
    if (!step.answered) {
      r.message = "the optimiser gave no schedule at a backoff of " + std::to_string(backoff / 3.6e6) +
                  " kWh: " + s.message;
      r.steps.push_back(step);
      break;
    }
    // With a flight check, the route energy the closed loop draws (the schedule's x the
    // flight's ratio): the quick model leaves out the controller's pitch and oscillation.
    const double scale = r.plan.flight && r.plan.flight->ok ? 1 + r.plan.flight->energy_error : 1.0;
    std::vector<double> m = Margins(s, vehicle, chance, legs, usable, 0, scale);
    step.p_kept = Kept(m);
    std::sort(m.begin(), m.end());
    const double q = SortedQuantile(m, 1 - chance.probability);
    step.margin_quantile_J = q;
    r.steps.push_back(step);
    r.backoff_J = backoff;
    r.p_kept_design = step.p_kept;
    r.ok = q >= -chance.tolerance * usable;
    const bool settled = std::abs(q) <= chance.tolerance * usable || (backoff == 0 && q >= 0);
    if (settled) {
      r.converged = true;
      break;
    }
    // Least energy (min_energy, round_trip): the schedule does not move with the budget, so
    // no backoff can help; the probability is the route's.
    if (problem.objective == optimize::Objective::kMinEnergy ||
        problem.objective == optimize::Objective::kRoundTrip) {
      r.message =
          "a least-energy schedule does not depend on the budget: no backoff can raise its probability";
      break;
    }
    if (!std::isfinite(q)) {
      r.message = "a sampled current cannot be stemmed at the schedule's speeds";
      break;
    }
    // A schedule with slack (a speed limit binds, not the budget) does not move until the
    // budget reaches its energy: start the step from there.
    const double next = std::max(0.0, std::max(backoff, usable - scale * s.energy_J) - q);
    backoff = next;
  }
  if (!r.converged && r.message.empty())
    r.message = "the backoff did not settle in " + std::to_string(chance.max_iterations) + " iterations";
  if (r.steps.empty() || !r.steps.back().answered) {
    r.ok = false;
    r.p_kept_design = r.p_kept_check = {
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    return r;
  }
  std::vector<double> check = Margins(r.plan.schedule, vehicle, chance, legs, usable, 1);
  r.p_kept_check = Kept(check);
  // With a flight check: the same samples with the route energy scaled by the closed-loop
  // flight's energy over the schedule's (one flight of the nominal world, not a flight per sample).
  if (chance.full_samples > 0) {
    if (!options.gains)
      throw std::invalid_argument("chance.full_samples needs the vehicle's controller (--fly)");
    const auto t0 = std::chrono::steady_clock::now();
    const int n = chance.full_samples;
    std::vector<double> margin(n);
    std::vector<char> failed(n, 0);
    const optimize::Schedule& base = r.plan.schedule;
    optimize::SpeedProblem solved = p;  // the environment the optimiser planned in
    Environment env;
    env.rho_kgpm3 = solved.water_density_kgpm3;
    auto sample = [&](int j) {
      const World w = DrawWorld(chance, legs, 1, j);
      optimize::Schedule s = base;
      for (optimize::ScheduleNode& node : s.nodes) {
        const double sign = node.outbound ? 1.0 : -1.0;
        node.hotel_W *= w.hotel_factor;
        if (node.leg < legs) {
          node.current_along_mps += sign * w.along[node.leg];
          node.current_cross_mps += w.cross[node.leg];
        }
      }
      const optimize::FlightCheck f =
          optimize::FlyScheduleWithController(vehicle, *options.gains, env, r.plan.battery, s);
      failed[j] = f.ok ? 0 : 1;
      margin[j] = f.ok ? w.capacity_factor * usable - f.simulated_energy_J : -kInf;
    };
    int threads =
        chance.threads > 0 ? chance.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, n);
    ParallelFor(n, threads, sample);  // Interrupted at SIGINT / SIGTERM
    r.full_samples = n;
    for (char c : failed) r.full_failed += c;
    r.p_kept_full = Kept(margin);
    r.full_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (r.plan.flight && r.plan.flight->ok) {
    r.full_energy_error = r.plan.flight->energy_error;
    std::vector<double> m =
        Margins(r.plan.schedule, vehicle, chance, legs, usable, 1, 1 + r.full_energy_error);
    r.p_kept_flown = Kept(m);
  }
  return r;
}

}  // namespace simauv::endurance
