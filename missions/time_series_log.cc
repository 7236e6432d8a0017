// The time-history columns, each a name, a precision and how to get it from a sample.
#include "missions/time_series_log.h"

#include <fmt/format.h>

#include <functional>
#include <iterator>
#include <cmath>
#include <numbers>

#include "core/battery.h"
#include "core/dynamics.h"
#include "core/units.h"

namespace simauv {
namespace {

using I = StateIndex;

// What every column of one row is computed from.
struct RowView {
  double t_s;
  const StateVector<double>& x;
  const ActuatorCommand& command;
  const DynamicsOutputs<double>& out;
  const MissionSample* mission;  // null in open loop
  Eigen::Vector3d euler;         // roll, pitch, yaw
  Eigen::Vector3d v_ground_N;
  GeoPoint geo;
};

struct Column {
  std::string name;
  int decimals;
  std::function<double(const RowView&)> value;
};

double Heading360(double yaw_rad) {
  const double h = yaw_rad * kDegPerRad;
  return h < 0 ? h + 360 : h;
}

std::vector<Column> Columns(const Vehicle& v, const PowerT& power, const TimeSeriesLayout& layout) {
  std::vector<Column> c = {
      {"t_s", 3, [](const RowView& r) { return r.t_s; }},
      {"north_m", 3, [](const RowView& r) { return r.x(I::kNorth); }},
      {"east_m", 3, [](const RowView& r) { return r.x(I::kEast); }},
      {"depth_m", 4, [](const RowView& r) { return r.x(I::kDown); }},
      {"roll_deg", 4, [](const RowView& r) { return r.euler(0) * kDegPerRad; }},
      {"pitch_deg", 4, [](const RowView& r) { return r.euler(1) * kDegPerRad; }},
      {"heading_deg", 4, [](const RowView& r) { return Heading360(r.euler(2)); }},
      {"u_mps", 5, [](const RowView& r) { return r.x(I::kU); }},
      {"v_mps", 5, [](const RowView& r) { return r.x(I::kV); }},
      {"w_mps", 5, [](const RowView& r) { return r.x(I::kW); }},
      {"p_dps", 5, [](const RowView& r) { return r.x(I::kP) * kDegPerRad; }},
      {"q_dps", 5, [](const RowView& r) { return r.x(I::kQ) * kDegPerRad; }},
      {"r_dps", 5, [](const RowView& r) { return r.x(I::kR) * kDegPerRad; }},
      {"sog_mps", 5, [](const RowView& r) { return r.v_ground_N.head<2>().norm(); }},
      {"stw_mps", 5, [](const RowView& r) { return r.x.segment<3>(I::kU).norm(); }},
      {"rpm", 3, [](const RowView& r) { return r.x(I::kPropN) * 60; }},
      {"rpm_cmd", 3, [](const RowView& r) { return r.command.rpm; }},
      {"thrust_N", 3, [](const RowView& r) { return r.out.thrust_N; }},
      {"shaft_power_W", 3, [](const RowView& r) { return r.out.shaft_power_W; }},
      {"electrical_power_W", 3, [](const RowView& r) { return r.out.electrical_power_W; }},
      {"energy_Wh", 5, [](const RowView& r) { return r.x(I::kEnergy) / 3600.0; }},
      {"soc", 6, [power](const RowView& r) { return StateOfCharge(power, r.x(I::kEnergy)); }},
      {"fore_kg", 3, [](const RowView& r) { return r.x(I::kFore); }},
      {"aft_kg", 3, [](const RowView& r) { return r.x(I::kAft); }},
  };
  for (std::size_t i = 0; i < v.planes.size(); ++i) {
    c.push_back({v.planes[i].name + "_deg", 4,
        [i](const RowView& r) { return r.x(I::kDelta + static_cast<int>(i)) * kDegPerRad; }});
    c.push_back({v.planes[i].name + "_cmd_deg", 4,
        [i](const RowView& r) { return r.command.plane_rad[i] * kDegPerRad; }});
  }
  if (layout.closed_loop) {
    const std::vector<Column> loop = {
        {"depth_sp_m", 4, [](const RowView& r) { return r.mission->set_points.depth_m; }},
        {"heading_sp_deg", 4,
            [](const RowView& r) { return Heading360(r.mission->set_points.heading_rad); }},
        {"pitch_sp_deg", 4,
            [](const RowView& r) { return r.mission->set_points.pitch_rad * kDegPerRad; }},
        {"sog_sp_mps", 5, [](const RowView& r) { return r.mission->set_points.sog_mps; }},
        {"rudder_deg", 4,
            [](const RowView& r) { return r.mission->virtual_command(kRudder) * kDegPerRad; }},
        {"sternplane_deg", 4,
            [](const RowView& r) { return r.mission->virtual_command(kSternplane) * kDegPerRad; }},
        {"bowplane_deg", 4,
            [](const RowView& r) { return r.mission->virtual_command(kBowplane) * kDegPerRad; }},
        {"roll_cmd_deg", 4,
            [](const RowView& r) { return r.mission->virtual_command(kRollCommand) * kDegPerRad; }},
        {"fore_cmd_kg", 3, [](const RowView& r) { return r.command.fore_fill_kg; }},
        {"aft_cmd_kg", 3, [](const RowView& r) { return r.command.aft_fill_kg; }},
        {"payload_kg", 3, [](const RowView& r) { return r.mission->payload_kg; }},
        {"cross_track_m", 3, [](const RowView& r) { return r.mission->cross_track_m; }},
        {"leg", 0, [](const RowView& r) { return static_cast<double>(r.mission->leg); }},
        {"distance_ground_m", 2, [](const RowView& r) { return r.mission->distance_ground_m; }},
        {"distance_water_m", 2, [](const RowView& r) { return r.mission->distance_water_m; }},
    };
    c.insert(c.end(), loop.begin(), loop.end());
  }
  if (layout.geographic) {
    c.push_back({"latitude_deg", 7, [](const RowView& r) { return r.geo.latitude_deg; }});
    c.push_back({"longitude_deg", 7, [](const RowView& r) { return r.geo.longitude_deg; }});
  }
  if (layout.navigation) {
    const std::vector<Column> nav = {
        {"nav_north_m", 3, [](const RowView& r) { return r.mission->nav_north_m; }},
        {"nav_east_m", 3, [](const RowView& r) { return r.mission->nav_east_m; }},
        {"nav_error_north_m", 3,
            [](const RowView& r) { return r.mission->nav_north_m - r.x(I::kNorth); }},
        {"nav_error_east_m", 3, [](const RowView& r) { return r.mission->nav_east_m - r.x(I::kEast); }},
        {"nav_error_m", 3,
            [](const RowView& r) {
              return std::hypot(
                  r.mission->nav_north_m - r.x(I::kNorth), r.mission->nav_east_m - r.x(I::kEast));
            }},
    };
    c.insert(c.end(), nav.begin(), nav.end());
  }
  return c;
}

void AppendHeader(const std::vector<Column>& columns, std::string* s) {
  for (std::size_t k = 0; k < columns.size(); ++k) s->append(k ? "," : "").append(columns[k].name);
  s->push_back('\n');
}

RowView MakeRow(const Environment& env, double t, const StateVector<double>& x,
    const ActuatorCommand& cmd, const DynamicsOutputs<double>& out, const MissionSample* mission,
    const LocalGeoFrame* frame) {
  const Eigen::Matrix3d R = RotationFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz));
  RowView row{t, x, cmd, out, mission,
      EulerFromQuaternion<double>(x(I::kQw), x(I::kQx), x(I::kQy), x(I::kQz)),
      R * x.segment<3>(I::kU) + env.current_N_mps, GeoPoint{}};
  if (frame) row.geo = frame->ToGeographic(x(I::kNorth), x(I::kEast));
  return row;
}

void AppendRow(const std::vector<Column>& columns, const Environment& env, double t,
    const StateVector<double>& x, const ActuatorCommand& cmd, const DynamicsOutputs<double>& out,
    const MissionSample* mission, const LocalGeoFrame* frame, std::string* s) {
  const RowView row = MakeRow(env, t, x, cmd, out, mission, frame);
  auto it = std::back_inserter(*s);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (k) s->push_back(',');
    fmt::format_to(it, "{:.{}f}", columns[k].value(row), columns[k].decimals);
  }
  s->push_back('\n');
}

}  // namespace

std::vector<std::string> TimeSeriesColumns(const Vehicle& vehicle, const TimeSeriesLayout& layout) {
  std::vector<std::string> names;
  for (const Column& c : Columns(vehicle, vehicle.power, layout)) names.push_back(c.name);
  return names;
}

std::string TimeSeriesCsv(
    const Vehicle& vehicle, const Environment& env, const SimulationResult& result) {
  const std::vector<Column> columns = Columns(vehicle, vehicle.power, {});
  std::string s;
  AppendHeader(columns, &s);
  for (const Sample& smp : result.samples)
    AppendRow(columns, env, smp.t_s, smp.x, smp.command, smp.out, nullptr, nullptr, &s);
  return s;
}

std::string TimeSeriesCsv(const Vehicle& vehicle, const Environment& env, const MissionResult& result,
    const LocalGeoFrame* frame) {
  const std::vector<Column> columns = Columns(vehicle, vehicle.power,
      {true, frame != nullptr, result.navigation_source == NavigationSource::kEstimated});
  std::string s;
  AppendHeader(columns, &s);
  for (const MissionSample& smp : result.samples)
    AppendRow(columns, env, smp.t_s, smp.x, smp.command, smp.out, &smp, frame, &s);
  return s;
}

TimeSeriesValues TimeSeriesColumnValues(const Vehicle& vehicle, const Environment& env,
    const MissionResult& result, const LocalGeoFrame* frame) {
  const std::vector<Column> columns = Columns(vehicle, vehicle.power,
      {true, frame != nullptr, result.navigation_source == NavigationSource::kEstimated});
  TimeSeriesValues v;
  for (const Column& c : columns) v.names.push_back(c.name);
  v.columns.assign(columns.size(), std::vector<double>(result.samples.size()));
  for (std::size_t j = 0; j < result.samples.size(); ++j) {
    const MissionSample& smp = result.samples[j];
    const RowView row = MakeRow(env, smp.t_s, smp.x, smp.command, smp.out, &smp, frame);
    for (std::size_t k = 0; k < columns.size(); ++k) v.columns[k][j] = columns[k].value(row);
  }
  return v;
}

CsvTable ReadTimeSeries(const std::filesystem::path& path) {
  CsvTable t = ReadCsvTable(path);
  t.Require("t_s");
  return t;
}

}  // namespace simauv
