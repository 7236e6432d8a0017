// Inverse dynamics along the logged trajectory (identify/README.md, "Residual to physics").
#include "identify/inverse_dynamics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rigid_body.h"
#include "identify/rigid_body_rk4.h"

namespace simauv::identify {
namespace {

constexpr Channel kNeed[] = {kChU, kChV, kChW, kChP, kChQ, kChR, kChRoll, kChPitch, kChDepth};

// Savitzky-Golay value (parabola) of the body velocities at sample `k`, over +-half; the
// water-speed channels divided by the speed log's scale factor (measured = k_s true).
Vec6T<double> SmoothedNu(const LoggedRun& r, std::size_t k, double half, double speed_scale) {
  const Vec6T<double> unscale =
      (Vec6T<double>() << 1 / speed_scale, 1 / speed_scale, 1 / speed_scale, 1, 1, 1).finished();
  std::size_t a = k, b = k;
  while (a > 0 && r.t_s[a - 1] >= r.t_s[k] - half) --a;
  while (b + 1 < r.size() && r.t_s[b + 1] <= r.t_s[k] + half) ++b;
  Vec6T<double> out;
  const int m = static_cast<int>(b - a + 1);
  if (m < 4) {
    for (int i = 0; i < 6; ++i) out(i) = r.y[kChU + i][k];
    return out.cwiseProduct(unscale);
  }
  Eigen::MatrixXd V(m, 3), Y(m, 6);
  for (int j = 0; j < m; ++j) {
    const double tau = r.t_s[a + j] - r.t_s[k];
    V(j, 0) = 1;
    V(j, 1) = tau;
    V(j, 2) = tau * tau;
    for (int i = 0; i < 6; ++i) Y(j, i) = r.y[kChU + i][a + j];
  }
  const Eigen::MatrixXd C = V.colPivHouseholderQr().solve(Y);
  for (int i = 0; i < 6; ++i) out(i) = C(0, i);
  return out.cwiseProduct(unscale);
}

}  // namespace

bool InverseDynamicsOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(window_s > 0)) return fail("window_s must be > 0");
  if (!(interval_s > 0)) return fail("interval_s must be > 0");
  if (!(endpoint_window_s >= 0)) return fail("endpoint_window_s must be >= 0");
  return true;
}

InverseData SmoothTrajectory(const std::vector<LoggedRun>& runs, const Vehicle& vehicle,
    const SensorOffsets<double>& sensors, const InverseDynamicsOptions& o,
    const std::vector<std::array<std::vector<double>, kNumLogChannels>>* predicted) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("inverse dynamics: " + why);
  InverseData out;
  for (const LoggedRun& r : runs) {
    out.run_labels.push_back(r.label);
    for (Channel c : kNeed)
      if (!r.Has(c)) {
        out.skipped = r.label + ": channel " + kChannelColumns[c] +
                      " not logged (inverse dynamics needs u v w p q r roll pitch depth)";
        return out;
      }
  }
  using I = StateIndex;
  const std::size_t np = vehicle.planes.size();
  for (std::size_t ri = 0; ri < runs.size(); ++ri) {
    const LoggedRun& r = runs[ri];
    const std::size_t n = r.size();
    if (n < 3) continue;
    const auto* pred = predicted != nullptr && ri < predicted->size() ? &(*predicted)[ri] : nullptr;
    if (pred != nullptr)
      for (Channel ch : kNeed)
        if ((*pred)[ch].size() != n) pred = nullptr;
    std::vector<double> dts;
    for (std::size_t k = 1; k < n; ++k) dts.push_back(r.t_s[k] - r.t_s[k - 1]);
    std::vector<double> sorted = dts;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double dt = sorted[sorted.size() / 2];
    // The state at sample k, measured (offset = 0) or predicted (offset = the residual); the
    // sensors' scale factors taken out (measured = k true: speed log, depth sensor,
    // tachometer), as the fit's measurement equation puts them in.
    const double ks = sensors.speed_scale, kz = sensors.depth_scale, kn = sensors.rpm_scale;
    auto state = [&](std::size_t k, bool use_pred, StateVector<double>* x, ActuatorCommand* cmd) {
      auto y = [&](Channel ch) { return r.y[ch][k] + (use_pred ? (*pred)[ch][k] : 0.0); };
      *x = StateVector<double>::Zero();
      for (int i = 0; i < 6; ++i)
        (*x)(I::kU + i) = y(static_cast<Channel>(kChU + i)) / (i < 3 ? ks : 1.0);
      (*x)(I::kDown) = y(kChDepth) / kz;
      x->segment<4>(I::kQw) =
          QuaternionFromEulerT<double>(y(kChRoll) - sensors.roll, y(kChPitch) - sensors.pitch, 0.0);
      for (std::size_t i = 0; i < np; ++i) {
        (*x)(I::kDelta + static_cast<int>(i)) = r.plane_rad[i][k];
        cmd->plane_rad[i] = r.plane_rad[i][k];
      }
      (*x)(I::kPropN) = r.rpm[k] / kn / 60.0;
      cmd->rpm = r.rpm[k] / kn;
      (*x)(I::kFore) = r.fore_kg.empty() ? vehicle.mass.fore.initial_fill_kg : r.fore_kg[k];
      (*x)(I::kAft) = r.aft_kg.empty() ? vehicle.mass.aft.initial_fill_kg : r.aft_kg[k];
      cmd->payload_kg = r.payload_kg.empty() ? -1.0 : r.payload_kg[k];
      return x->allFinite();
    };
    const double half = 0.5 * o.endpoint_window_s;
    std::size_t a = 0;
    while (a < n && r.t_s[a] < r.t_s.front() + half) ++a;
    for (; a < n;) {
      std::size_t b = a;
      while (b + 1 < n && r.t_s[b + 1] <= r.t_s[a] + o.window_s + 0.5 * dt) ++b;
      if (r.t_s[b] < r.t_s[a] + o.window_s - 0.5 * dt || r.t_s[b] > r.t_s.back() - half) break;
      bool gap = false;
      for (std::size_t k = a + 1; k <= b; ++k) gap = gap || dts[k - 1] > 1.5 * dt;
      InverseSample s;
      s.run = static_cast<int>(ri);
      s.T = r.t_s[b] - r.t_s[a];
      s.t_s = 0.5 * (r.t_s[a] + r.t_s[b]);
      s.dnu = SmoothedNu(r, b, half, ks) - SmoothedNu(r, a, half, ks);
      bool ok = !gap && s.T > 0;
      s.has_pred = pred != nullptr;
      for (std::size_t k = a; k <= b && ok; ++k) {
        StateVector<double> x, xp;
        ActuatorCommand cmd;
        ok = state(k, false, &x, &cmd);
        if (s.has_pred) s.has_pred = state(k, true, &xp, &cmd);
        s.x.push_back(x);
        s.x_pred.push_back(s.has_pred ? xp : x);
        s.cmd.push_back(cmd);
        const double lo = k > a ? r.t_s[k] - r.t_s[k - 1] : 0.0,
                     hi = k < b ? r.t_s[k + 1] - r.t_s[k] : 0.0;
        s.w.push_back(0.5 * (lo + hi) / s.T);
      }
      if (ok && s.dnu.allFinite()) {
        if (!s.has_pred) s.x_pred = s.x;
        out.samples.push_back(std::move(s));
      }
      // Next window start: interval_s later.
      const double next = r.t_s[a] + o.interval_s;
      while (a < n && r.t_s[a] < next - 0.5 * dt) ++a;
    }
  }
  if (out.samples.empty() && out.skipped.empty()) out.skipped = "runs shorter than one window";
  return out;
}

Vec6T<double> ResidualWrench(const Vehicle& v, const InverseSample& s, bool predicted) {
  using I = StateIndex;
  const Environment env;
  const Mat6T<double> MA = AddedMassMatrix<double>(v.hull, env.rho_kgpm3);
  auto mass = [&](const StateVector<double>& x, const ActuatorCommand& cmd) {
    const double payload = cmd.payload_kg >= 0 ? cmd.payload_kg : v.mass.payload_kg;
    return Mat6T<double>(
        RigidBodyMassMatrix<double>(CombinedMass<double>(v, x(I::kFore), x(I::kAft), payload)) + MA);
  };
  const std::vector<StateVector<double>>& xs = predicted ? s.x_pred : s.x;
  const std::size_t mid = xs.size() / 2;
  Vec6T<double> tau = Vec6T<double>::Zero();
  for (std::size_t k = 0; k < xs.size(); ++k) {
    const StateVector<double> xd = StateDerivative<double>(v, env, xs[k], s.cmd[k]);
    tau += s.w[k] * (mass(xs[k], s.cmd[k]) * xd.segment<6>(I::kU));
  }
  return mass(xs[mid], s.cmd[mid]) * s.dnu / s.T - tau;
}

}  // namespace simauv::identify
