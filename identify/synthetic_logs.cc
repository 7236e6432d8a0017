// Synthetic logs from RunMission with seeded noise.
#include "identify/synthetic_logs.h"

#include <fmt/format.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/mission.h"
#include "identify/parameter_registry.h"

namespace simauv::identify {

bool SyntheticLogOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (runs.empty()) return fail("at least one run");
  for (const auto& r : runs)
    if (!(r.sog_mps > 0.3 && r.duration_s > 10 && r.depth_m >= 0))
      return fail("runs need speed > 0.3 m/s, duration > 10 s, depth >= 0");
  if (!(output_interval_s > 0 && output_interval_s <= 10))
    return fail("output_interval_s must be in (0, 10]");
  for (double s : noise)
    if (!(s >= 0)) return fail("noise sigmas must be >= 0");
  return true;
}

std::array<double, kNumLogChannels> RealisticNoise() {
  std::array<double, kNumLogChannels> s{};
  s[kChNorth] = s[kChEast] = 0.5;
  s[kChDepth] = 0.02;
  s[kChRoll] = s[kChPitch] = 0.05 / kDegPerRad;
  s[kChHeading] = 0.1 / kDegPerRad;
  s[kChU] = s[kChV] = s[kChW] = 0.01;
  s[kChP] = s[kChQ] = s[kChR] = 0.02 / kDegPerRad;
  s[kChSog] = s[kChStw] = 0.02;
  return s;
}

SyntheticLog MakeSyntheticLog(
    const Vehicle& declared, const ControllerGains& gains_in, const SyntheticLogOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw std::invalid_argument("synthetic log: " + why);
  std::vector<ParameterDef> defs;
  std::vector<double> s;
  Environment env;
  SensorOffsets<double> off;
  for (const auto& [name, value] : o.truth) {
    ParameterDef d = ResolveParameter(name, declared);
    d.per_run = false;  // one truth value for every run
    defs.push_back(d);
    s.push_back(d.SFromFile(value));
  }
  Vehicle truth = declared;
  ApplyParameters<double>(defs, s.data(), -1, TowPointZ(declared), &truth, &env, &off);
  ControllerGains gains = gains_in;
  gains.rate_hz = std::max(gains.rate_hz, 1.0 / o.output_interval_s);

  SyntheticLog out;
  out.ok = true;
  for (std::size_t k = 0; k < o.runs.size(); ++k) {
    const SyntheticRunSpec& r = o.runs[k];
    MissionSpec m;
    m.name = fmt::format("synthetic run {}", k + 1);
    m.start_depth_m = r.depth_m;
    m.start_heading_rad = r.heading_deg / kDegPerRad;
    m.start_stw_mps = r.sog_mps;
    m.environment = env;
    m.mode = NavigationMode::kHeading;
    auto sp = [&](double t, double depth, double heading_deg, double speed) {
      TimedSetPoints ts;
      ts.t_s = t;
      ts.set_points.depth_m = depth;
      ts.set_points.heading_rad = heading_deg / kDegPerRad;
      ts.set_points.speed_control = true;
      ts.set_points.sog_mps = speed;
      return ts;
    };
    const double T = r.duration_s;
    m.schedule = {sp(0, r.depth_m, r.heading_deg, r.sog_mps),
        sp(0.2 * T, r.depth_m + r.depth_step_m, r.heading_deg, r.sog_mps),
        sp(0.4 * T, r.depth_m + r.depth_step_m, r.heading_deg + r.heading_step_deg, r.sog_mps),
        sp(0.6 * T, r.depth_m, r.heading_deg + r.heading_step_deg, r.sog_mps),
        sp(0.75 * T, r.depth_m, r.heading_deg + r.heading_step_deg, r.sog_mps + r.sog_step_mps)};
    if (k < o.schedules.size() && !o.schedules[k].empty()) {
      m.schedule.clear();
      for (const auto& row : o.schedules[k]) m.schedule.push_back(sp(row[0], row[1], row[2], row[3]));
    }
    m.output_interval_s = o.output_interval_s;
    m.stop.max_time_s = T;
    const MissionResult res = RunMission(truth, gains, m);
    if (!res.ok) {
      out.ok = false;
      out.message = fmt::format("run {}: {} ({})", k + 1, res.stop_reason, res.message);
      return out;
    }
    LoggedRun lr;
    lr.label = fmt::format("run {}", k + 1);
    const std::size_t np = truth.planes.size();
    lr.plane_rad.assign(np, {});
    for (int c = 0; c < kNumLogChannels; ++c) lr.y[c].reserve(res.samples.size());
    using I = StateIndex;
    for (const MissionSample& smp : res.samples) {
      const auto& x = smp.x;
      const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
      const Eigen::Matrix3d R =
          RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
      const Eigen::Vector3d vg = R * x.segment<3>(I::kU) + env.current_N_mps;
      lr.t_s.push_back(smp.t_s);
      const double y[kNumLogChannels] = {x(I::kNorth), x(I::kEast), x(I::kDown), e(0) + off.roll,
          e(1) + off.pitch, e(2) + off.heading, x(I::kU), x(I::kV), x(I::kW), x(I::kP), x(I::kQ),
          x(I::kR), vg.head<2>().norm(), x.segment<3>(I::kU).norm()};
      for (int c = 0; c < kNumLogChannels; ++c) lr.y[c].push_back(y[c]);
      for (std::size_t i = 0; i < np; ++i) lr.plane_rad[i].push_back(x(I::kDelta + static_cast<int>(i)));
      lr.rpm.push_back(x(I::kPropN) * 60.0);
      lr.fore_kg.push_back(x(I::kFore));
      lr.aft_kg.push_back(x(I::kAft));
    }
    for (double& h : lr.y[kChHeading]) h = std::fmod(h + 4 * M_PI, 2 * M_PI);
    out.clean.push_back(std::move(lr));
  }
  out.runs = AddNoise(out.clean, o, o.seed);
  return out;
}

std::vector<LoggedRun> AddNoise(
    const std::vector<LoggedRun>& clean, const SyntheticLogOptions& o, unsigned long seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<LoggedRun> out = clean;
  for (LoggedRun& r : out) {
    for (int c = 0; c < kNumLogChannels; ++c)
      for (double& v : r.y[c]) v += o.noise[c] * n01(rng);
    for (double& h : r.y[kChHeading]) h = std::fmod(h + 4 * M_PI, 2 * M_PI);
    for (auto& p : r.plane_rad)
      for (double& v : p) v += o.plane_noise_rad * n01(rng);
    for (double& v : r.rpm) v += o.rpm_noise * n01(rng);
  }
  return out;
}

std::string LogCsv(
    const std::vector<LoggedRun>& runs, const Vehicle& vehicle, const std::string& comment) {
  std::string s;
  std::string c = comment;
  std::size_t pos = 0;
  while (pos <= c.size()) {
    const std::size_t e = c.find('\n', pos);
    s += "# " + c.substr(pos, e == std::string::npos ? std::string::npos : e - pos) + "\n";
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  s += "t_s,run";
  for (int ch = 0; ch < kNumLogChannels; ++ch) s += std::string(",") + kChannelColumns[ch];
  for (const auto& p : vehicle.planes) s += "," + p.name + "_deg";
  s += ",rpm,fore_kg,aft_kg\n";
  static const int kDecimals[kNumLogChannels] = {2, 2, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3, 3};
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const LoggedRun& r = runs[k];
    for (std::size_t j = 0; j < r.size(); ++j) {
      s += fmt::format("{:.2f},{}", r.t_s[j], k + 1);
      for (int ch = 0; ch < kNumLogChannels; ++ch)
        s += r.Has(static_cast<Channel>(ch))
                 ? fmt::format(",{:.{}f}", r.y[ch][j] * kChannelFileFactor[ch], kDecimals[ch])
                 : ",0";
      for (const auto& p : r.plane_rad) s += fmt::format(",{:.3f}", p[j] * kDegPerRad);
      s += fmt::format(",{:.2f}", r.rpm[j]);
      s += fmt::format(",{:.2f},{:.2f}\n",
          r.fore_kg.empty() ? vehicle.mass.fore.initial_fill_kg : r.fore_kg[j],
          r.aft_kg.empty() ? vehicle.mass.aft.initial_fill_kg : r.aft_kg[j]);
    }
  }
  return s;
}

}  // namespace simauv::identify
