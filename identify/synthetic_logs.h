// Synthetic trials logs: simauv's closed-loop simulation (RunMission, CVODE) of a vehicle that
// carries effects its declared file does not, sampled with seeded sensor noise.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/controller.h"
#include "core/vehicle.h"
#include "identify/trials_data.h"

namespace simauv::identify {

/// One run: a level leg at a speed, heading and depth, with a depth step down and back and a
/// heading change (excitation for the vertical and horizontal planes) and a speed change.
struct SyntheticRunSpec {
  double sog_mps = 2.0;  ///< speed-over-ground set point
  double heading_deg = 0;
  double depth_m = 50;
  double duration_s = 300;
  double depth_step_m = 5;       ///< at 20 % of the run, back at 60 %
  double heading_step_deg = 30;  ///< at 40 %
  double sog_step_mps = 0.3;     ///< at 75 %
};

struct SyntheticLogOptions {
  std::vector<SyntheticRunSpec> runs;
  /// Truth values of registry parameters (file units), e.g. {"cg_x", 0.005}: the effects the
  /// declared vehicle lacks.  Per-run parameters apply to every run; sensor offsets are added
  /// to the measurements.
  std::vector<std::pair<std::string, double>> truth;
  /// Measurement noise per channel (SI); 0: noise-free.
  std::array<double, kNumLogChannels> noise{};
  double plane_noise_rad = 0.05 / kDegPerRad;
  double rpm_noise = 0.2;
  double output_interval_s = 0.5;  ///< the controller runs at least this often
  unsigned long seed = 1;
  /// Per run (may be shorter than `runs`): explicit set points (t_s, depth_m, heading_deg,
  /// sog_mps), first at t = 0, replacing that run's steps when not empty (the manoeuvres of
  /// identify/separation.h).
  std::vector<std::vector<std::array<double, 4>>> schedules;

  bool IsValid(std::string* why) const;
};

/// Realistic sensor noise (SI): LBL/INS position 0.5 m, depth 0.02 m, roll and pitch 0.05 deg,
/// heading 0.1 deg, DVL velocity 0.01 m/s, rates 0.02 deg/s, speeds 0.02 m/s.
std::array<double, kNumLogChannels> RealisticNoise();

struct SyntheticLog {
  bool ok = false;
  std::string message;
  std::vector<LoggedRun> clean;  ///< noise-free truth (attitude with sensor offsets)
  std::vector<LoggedRun> runs;   ///< with noise
};

/// Flies every run closed loop with `gains` on the truth vehicle and samples it.
/// @throws std::invalid_argument for invalid options or an unknown parameter name
SyntheticLog MakeSyntheticLog(
    const Vehicle& declared, const ControllerGains& gains, const SyntheticLogOptions& options);

/// The clean runs with fresh noise of `seed` (for Monte Carlo over seeds on one truth).
std::vector<LoggedRun> AddNoise(
    const std::vector<LoggedRun>& clean, const SyntheticLogOptions& options, unsigned long seed);

/// The runs as a log CSV (the schema of missions/trials_reader.h), with a `run` column.
std::string LogCsv(
    const std::vector<LoggedRun>& runs, const Vehicle& vehicle, const std::string& comment);

}  // namespace simauv::identify
