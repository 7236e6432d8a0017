// What identify/ fits: logged time series (inputs and measured outputs) and steady-run rows.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "core/units.h"
#include "core/vehicle.h"

namespace simauv::identify {

/// Measured output channels of a time-series log, SI inside (rad, rad/s, m, m/s).
enum Channel {
  kChNorth = 0,
  kChEast,
  kChDepth,
  kChRoll,
  kChPitch,
  kChHeading,
  kChU,
  kChV,
  kChW,
  kChP,
  kChQ,
  kChR,
  kChSog,
  kChStw,
  kNumLogChannels
};

/// The log column of each channel (file units: deg, deg/s, m, m/s); missions/trials_reader.h
/// reads these names.
inline constexpr const char* kChannelColumns[kNumLogChannels] = {"north_m", "east_m", "depth_m",
    "roll_deg", "pitch_deg", "heading_deg", "u_mps", "v_mps", "w_mps", "p_dps", "q_dps", "r_dps",
    "sog_mps", "stw_mps"};
/// Short channel names for reports (the column without its unit).
inline constexpr const char* kChannelNames[kNumLogChannels] = {
    "north", "east", "depth", "roll", "pitch", "heading", "u", "v", "w", "p", "q", "r", "sog", "stw"};
/// File unit per SI unit of each channel (degrees per radian for angles and rates).
inline constexpr double kChannelFileFactor[kNumLogChannels] = {
    1, 1, 1, kDegPerRad, kDegPerRad, kDegPerRad, 1, 1, 1, kDegPerRad, kDegPerRad, kDegPerRad, 1, 1};
inline constexpr const char* kChannelUnits[kNumLogChannels] = {
    "m", "m", "m", "deg", "deg", "deg", "m/s", "m/s", "m/s", "deg/s", "deg/s", "deg/s", "m/s", "m/s"};

/// One run of a time-series log: uniform-ish samples of inputs and measured outputs.
struct LoggedRun {
  std::string label;                                   ///< e.g. "trials.csv run 3", for reports
  std::vector<double> t_s;                             ///< strictly increasing
  std::array<std::vector<double>, kNumLogChannels> y;  ///< SI; an empty vector: not logged
  std::vector<std::vector<double>> plane_rad;          ///< [plane][sample]: each plane's deflection
  std::vector<double> rpm;                             ///< propeller rev/min
  std::vector<double> fore_kg, aft_kg, payload_kg;     ///< empty: the vehicle's value
  std::vector<int> line;                               ///< file line of each sample (0 if synthetic)

  std::size_t size() const { return t_s.size(); }
  bool Has(Channel c) const { return !y[c].empty(); }
};

/// Builds a run from the columns of a log in file units, as missions/trials_reader.h returns
/// them: `t_s`, `rpm`, the channels' columns, per-plane `<plane>_deg` or the virtual
/// commands `rudder_deg`, `sternplane_deg`, `bowplane_deg`, `roll_cmd_deg` (mixed with the
/// vehicle's `mode`), `fore_kg`, `aft_kg`, `payload_kg`.  `line` may be empty.
/// @throws std::invalid_argument if t_s, rpm or every plane input is missing, or the
///         columns differ in length
/// The columns are taken by value: a caller that moves them in (missions/log_inputs.cc) gives
/// their storage to the run (converted in place) instead of copying it.
LoggedRun LoggedRunFromColumns(std::string label, std::map<std::string, std::vector<double>> columns,
    const Vehicle& vehicle, int mode, std::vector<int> line = {});

/// One steady, straight, level run (or the mean of many): SI inside; a sigma <= 0 means
/// "not given" (estimated from the residuals, or assumed, as the report says).
struct SteadyRun {
  std::string label;
  double sog_setpoint_mps = 0;
  double stw_mps = 0, stw_sigma_mps = 0;  ///< achieved speed (taken as through the water)
  double rpm = 0, rpm_sigma = 0;
  bool has_pitch = false, has_roll = false;
  double pitch_rad = 0, pitch_sigma_rad = 0;
  double roll_rad = 0, roll_sigma_rad = 0;
  double depth_m = 50, heading_rad = 0;
  int line = 0;
};

/// Builds a steady run from a row of a steady-run table in file units (column names of
/// missions/trials_reader.h: sog_setpoint_mps, stw_mps, stw_sigma_mps, rpm, rpm_sigma,
/// pitch_deg, pitch_sigma_deg, roll_deg, roll_sigma_deg, depth_m, heading_deg).
/// @throws std::invalid_argument if stw_mps (or sog_setpoint_mps) or rpm is missing
SteadyRun SteadyRunFromValues(std::string label, const std::map<std::string, double>& row, int line = 0);

}  // namespace simauv::identify
