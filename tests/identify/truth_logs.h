// Test support for identify/ on logs it did not make: the shipped Theseus folder, and seeded
// coloured (AR(1)) sensor noise added to noise-free flights by the test, not by identify's
// synthetic generator.
#pragma once

#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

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
