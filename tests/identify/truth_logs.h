// Test support for identify/ on logs it did not make: the shipped Theseus folder, and seeded
// coloured (AR(1)) sensor noise added to noise-free flights by the test, not by identify's
// synthetic generator.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mission.h"
#include "core/units.h"
#include "identify/trials_data.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::identify::test {

inline const std::filesystem::path& TheseusFolder() {
  static const std::filesystem::path p = std::filesystem::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus";
  return p;
}
inline const Vehicle& Theseus() {
  static const Vehicle v = ReadVehicle(TheseusFolder());
  return v;
}
inline const ControllerGains& Gains() {
  static const ControllerGains g = ReadControllerGains(TheseusFolder(), Theseus());
  return g;
}

/// Four legs on four headings at two speeds (1.5/2.0/1.5/2.0 m/s, 0/90/180/270 deg), each with a
/// 5 m depth step, a 30 deg heading step and a 0.3 m/s speed step, flown closed loop by
/// RunMission in `water` and sampled at 2 Hz (noise-free).  Leg k starts at `k (seconds + gap_s)`
/// on the log's clock (t_s), and the water's tide, if any, is referred to that clock: its
/// current_reference_time_s is a clock time.
inline std::vector<LoggedRun> FlyFourLegs(
    const Vehicle& truth, const Environment& water, double seconds, double gap_s = 0) {
  struct Leg {
    double stw_mps, heading_deg;
  };
  const std::vector<Leg> legs = {{1.5, 0}, {2.0, 90}, {1.5, 180}, {2.0, 270}};
  std::vector<LoggedRun> out;
  for (std::size_t k = 0; k < legs.size(); ++k) {
    const double t0 = static_cast<double>(k) * (seconds + gap_s);
    MissionSpec m;
    m.name = "leg";
    m.start_depth_m = 50;
    m.start_heading_rad = legs[k].heading_deg / kDegPerRad;
    m.start_stw_mps = legs[k].stw_mps;
    m.environment = water;
    m.environment.current_reference_time_s = water.current_reference_time_s - t0;  // mission time
    m.mode = NavigationMode::kHeading;
    auto sp = [&](double t, double depth, double dpsi_deg, double dspeed) {
      TimedSetPoints ts;
      ts.t_s = t;
      ts.set_points.depth_m = depth;
      ts.set_points.heading_rad = (legs[k].heading_deg + dpsi_deg) / kDegPerRad;
      ts.set_points.speed_control = true;
      ts.set_points.sog_mps = legs[k].stw_mps + dspeed;
      return ts;
    };
    const double T = seconds;
    m.schedule = {sp(0, 50, 0, 0), sp(0.2 * T, 55, 0, 0), sp(0.4 * T, 55, 30, 0), sp(0.6 * T, 50, 30, 0),
        sp(0.75 * T, 50, 30, 0.3)};
    m.output_interval_s = 0.5;
    m.stop.max_time_s = T;
    ControllerGains g = Gains();
    g.rate_hz = std::max(g.rate_hz, 2.0);
    const MissionResult res = RunMission(truth, g, m);
    if (!res.ok) throw std::runtime_error("FlyFourLegs: " + res.message);
    LoggedRun lr;
    lr.label = "leg " + std::to_string(k + 1);
    lr.plane_rad.assign(truth.planes.size(), {});
    using I = StateIndex;
    for (const MissionSample& s : res.samples) {
      const auto& x = s.x;
      const Eigen::Vector3d e = EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
      const Eigen::Matrix3d R =
          RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
      const Eigen::Vector3d vg = R * x.segment<3>(I::kU) + m.environment.AtTime(s.t_s).current_N_mps;
      lr.t_s.push_back(t0 + s.t_s);
      const double y[kNumLogChannels] = {x(I::kNorth), x(I::kEast), x(I::kDown), e(0), e(1),
          std::fmod(e(2) + 4 * M_PI, 2 * M_PI), x(I::kU), x(I::kV), x(I::kW), x(I::kP), x(I::kQ),
          x(I::kR), vg.head<2>().norm(), x.segment<3>(I::kU).norm()};
      for (int c = 0; c < kNumLogChannels; ++c) lr.y[c].push_back(y[c]);
      for (std::size_t i = 0; i < truth.planes.size(); ++i)
        lr.plane_rad[i].push_back(x(I::kDelta + static_cast<int>(i)));
      lr.rpm.push_back(x(I::kPropN) * 60.0);
      lr.fore_kg.push_back(x(I::kFore));
      lr.aft_kg.push_back(x(I::kAft));
    }
    out.push_back(std::move(lr));
  }
  return out;
}

/// AR(1) noise with coefficient `phi` per sample and stationary `sigma` per channel added to
/// every logged output (heading wrapped to [0, 2 pi)), white noise of `plane_sigma_rad` on the
/// logged plane angles and 0.2 rpm on the shaft speed; one seeded stream, channel by channel.
inline std::vector<LoggedRun> WithAr1Noise(std::vector<LoggedRun> runs, double phi,
    const std::array<double, kNumLogChannels>& sigma, double plane_sigma_rad, unsigned long seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double innov = std::sqrt(1 - phi * phi);
  for (LoggedRun& r : runs) {
    for (int c = 0; c < kNumLogChannels; ++c) {
      double e = sigma[c] * n01(rng);
      for (double& v : r.y[c]) {
        v += e;
        e = phi * e + innov * sigma[c] * n01(rng);
      }
    }
    for (double& h : r.y[kChHeading]) h = std::fmod(h + 4 * M_PI, 2 * M_PI);
    for (auto& p : r.plane_rad)
      for (double& v : p) v += plane_sigma_rad * n01(rng);
    for (double& v : r.rpm) v += 0.2 * n01(rng);
  }
  return runs;
}

}  // namespace simauv::identify::test
