// Inverse dynamics along the logged trajectory (identify/README.md, "Residual to physics").
#include "identify/inverse_dynamics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/rigid_body.h"
#include "identify/rigid_body_rk4.h"

namespace simauv::identify {

bool InverseDynamicsOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(window_s > 0)) return fail("window_s must be > 0");
  if (poly_order < 1 || poly_order > 4) return fail("poly_order must be 1 to 4");
  if (!(interval_s > 0)) return fail("interval_s must be > 0");
  return true;
}

InverseData SmoothTrajectory(const std::vector<LoggedRun>& runs, const Vehicle& vehicle,
    const SensorOffsets<double>& sensors, const InverseDynamicsOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("inverse dynamics: " + why);
  InverseData out;
  const Channel need[] = {kChU, kChV, kChW, kChP, kChQ, kChR, kChRoll, kChPitch, kChDepth};
  for (const LoggedRun& r : runs) {
    out.run_labels.push_back(r.label);
    for (Channel c : need)
      if (!r.Has(c)) {
        out.skipped = r.label + ": channel " + kChannelColumns[c] +
                      " not logged (inverse dynamics needs u v w p q r roll pitch depth)";
        out.samples.clear();
        return out;
      }
  }
  using I = StateIndex;
  const std::size_t np = vehicle.planes.size();
  for (std::size_t ri = 0; ri < runs.size(); ++ri) {
    const LoggedRun& r = runs[ri];
    const std::size_t n = r.size();
    if (n < 3) continue;
    std::vector<double> dts;
    for (std::size_t k = 1; k < n; ++k) dts.push_back(r.t_s[k] - r.t_s[k - 1]);
    std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
    const double dt = dts[dts.size() / 2];
    const double half = 0.5 * std::max(o.window_s, (o.poly_order + 2) * dt);
    // Columns: 9 rigid channels, planes, rpm, fore, aft, payload.
    const int nc = 9 + static_cast<int>(np) + 4;
    std::size_t a = 0;  // first sample of the window
    for (double tc = r.t_s.front() + half; tc <= r.t_s.back() - half + 1e-9; tc += o.interval_s) {
      while (a < n && r.t_s[a] < tc - half - 1e-9) ++a;
      std::size_t b = a;
      while (b < n && r.t_s[b] <= tc + half + 1e-9) ++b;
      const int m = static_cast<int>(b - a);
      if (m < o.poly_order + 2) continue;
      bool gap = false;
      for (std::size_t k = a + 1; k < b; ++k) gap = gap || r.t_s[k] - r.t_s[k - 1] > 3 * dt;
      if (gap || r.t_s[a] > tc - half + 1.5 * dt || r.t_s[b - 1] < tc + half - 1.5 * dt) continue;
      Eigen::MatrixXd V(m, o.poly_order + 1), Y(m, nc);
      for (int j = 0; j < m; ++j) {
        const std::size_t k = a + j;
        const double tau = r.t_s[k] - tc;
        double p = 1;
        for (int d = 0; d <= o.poly_order; ++d, p *= tau) V(j, d) = p;
        int c = 0;
        for (Channel ch : need) Y(j, c++) = r.y[ch][k];
        for (std::size_t i = 0; i < np; ++i) Y(j, c++) = r.plane_rad[i][k];
        Y(j, c++) = r.rpm[k];
        Y(j, c++) = r.fore_kg.empty() ? vehicle.mass.fore.initial_fill_kg : r.fore_kg[k];
        Y(j, c++) = r.aft_kg.empty() ? vehicle.mass.aft.initial_fill_kg : r.aft_kg[k];
        Y(j, c++) = r.payload_kg.empty() ? -1.0 : r.payload_kg[k];
      }
      const Eigen::MatrixXd C = V.colPivHouseholderQr().solve(Y);
      InverseSample s;
      s.run = static_cast<int>(ri);
      s.t_s = tc;
      s.x = StateVector<double>::Zero();
      for (int i = 0; i < 6; ++i) {
        s.x(I::kU + i) = C(0, i);
        s.nu_dot(i) = C(1, i);
      }
      const double roll = C(0, 6) - sensors.roll, pitch = C(0, 7) - sensors.pitch;
      s.x(I::kDown) = C(0, 8);
      s.x.segment<4>(I::kQw) = QuaternionFromEulerT<double>(roll, pitch, 0.0);
      int c = 9;
      for (std::size_t i = 0; i < np; ++i, ++c) {
        s.x(I::kDelta + static_cast<int>(i)) = C(0, c);
        s.cmd.plane_rad[i] = C(0, c);
      }
      s.x(I::kPropN) = C(0, c) / 60.0;
      s.cmd.rpm = C(0, c++);
      s.x(I::kFore) = C(0, c++);
      s.x(I::kAft) = C(0, c++);
      s.cmd.payload_kg = r.payload_kg.empty() ? -1.0 : C(0, c);
      out.samples.push_back(s);
    }
  }
  if (out.samples.empty() && out.skipped.empty()) out.skipped = "runs shorter than one smoothing window";
  return out;
}

Vec6T<double> ResidualWrench(const Vehicle& v, const InverseSample& s) {
  using I = StateIndex;
  const Environment env;
  const StateVector<double> xd = StateDerivative<double>(v, env, s.x, s.cmd);
  const double payload = s.cmd.payload_kg >= 0 ? s.cmd.payload_kg : v.mass.payload_kg;
  const MassProperties<double> mp = CombinedMass<double>(v, s.x(I::kFore), s.x(I::kAft), payload);
  const Mat6T<double> M =
      RigidBodyMassMatrix<double>(mp) + AddedMassMatrix<double>(v.hull, env.rho_kgpm3);
  return M * (s.nu_dot - xd.segment<6>(I::kU));
}

}  // namespace simauv::identify
