// The effective configuration of a simulate run as JSON (gains, mission, integrator options).
#include "missions/run_configuration.h"

#include <numbers>

#include "core/quantity_table.h"
#include "core/units.h"
#include "missions/control_reader.h"
#include "missions/output_files.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json GainsJson(const ControllerGains& g, const Vehicle& v) {
  auto matrix = [](const GainMatrix& m) {
    json j;
    for (int r = 0; r < kNumVirtualCommands; ++r) {
      std::vector<double> row;
      for (int c = 0; c < kNumChannels; ++c) row.push_back(m(r, c));
      j[kGainRowNames[r]] = row;
    }
    return j;
  };
  return {{"rate_hz", g.rate_hz}, {"mode", v.mode_names[g.mode]}, {"mode_index", g.mode},
      {"channels",
          {"yaw", "pitch", "roll", "yaw_rate", "pitch_rate", "roll_rate", "depth", "depth_rate"}},
      {"feedback", matrix(g.feedback)}, {"integral", matrix(g.integral)},
      {"feedforward", matrix(g.feedforward)},
      {"pitch_correction_deg", g.pitch_correction_rad * kDegPerRad},
      {"virtual_limit_deg", g.virtual_limit_rad * kDegPerRad}, {"integrator_limit", g.integrator_limit},
      {"speed", {{"kp_rpm_per_mps", g.speed_kp_rpm_per_mps}, {"ki_rpm_per_m", g.speed_ki_rpm_per_m},
                    {"kd_rpm_s_per_mps", g.speed_kd_rpm_s_per_mps},
                    {"integrator_limit_m", g.speed_integrator_limit_m}}},
      {"set_point_limits", {{"depth_rate_mps", g.depth_rate_limit_mps},
                               {"heading_rate_degps", g.heading_rate_limit_radps * kDegPerRad},
                               {"speed_rate_mps2", g.speed_rate_limit_mps2}}}};
}

json SpecJson(const MissionFile& mf, const LocalGeoFrame* frame) {
  const MissionSpec& s = mf.spec;
  json j;
  j["name"] = s.name;
  j["navigation_mode"] = NavigationModeName(s.mode);
  j["start"] = {{"north_m", s.start_north_m}, {"east_m", s.start_east_m}, {"depth_m", s.start_depth_m},
      {"heading_deg", s.start_heading_rad * kDegPerRad}, {"stw_mps", s.start_stw_mps}};
  if (frame) {
    j["origin"] = {{"latitude_deg", frame->origin().latitude_deg},
        {"longitude_deg", frame->origin().longitude_deg},
        {"frame", "GeographicLib::LocalCartesian, WGS84, height 0; north = ENU y, east = ENU x"}};
    const GeoPoint p = frame->ToGeographic(s.start_north_m, s.start_east_m);
    j["start"]["latitude_deg"] = p.latitude_deg;
    j["start"]["longitude_deg"] = p.longitude_deg;
  }
  j["environment"] = {{"water_density_kgpm3", s.environment.rho_kgpm3},
      {"gravity_mps2", s.environment.gravity_mps2},
      {"kinematic_viscosity_m2ps", s.environment.kinematic_viscosity_m2ps},
      {"current_north_mps", s.environment.current_N_mps.x()},
      {"current_east_mps", s.environment.current_N_mps.y()}};
  for (const TimedSetPoints& t : s.schedule) {
    json e = {{"t_s", t.t_s}, {"depth_m", t.set_points.depth_m},
        {"heading_deg", t.set_points.heading_rad * kDegPerRad},
        {"pitch_deg", t.set_points.pitch_rad * kDegPerRad},
        {"roll_deg", t.set_points.roll_rad * kDegPerRad}};
    if (t.set_points.speed_control) e["sog_mps"] = t.set_points.sog_mps;
    else e["rpm"] = t.set_points.rpm;
    j["schedule"].push_back(e);
  }
  for (const Waypoint& w : s.waypoints) {
    json e = {
        {"north_m", w.north_m}, {"east_m", w.east_m}, {"depth_m", w.depth_m}, {"sog_mps", w.sog_mps}};
    if (frame) {
      const GeoPoint p = frame->ToGeographic(w.north_m, w.east_m);
      e["latitude_deg"] = p.latitude_deg;
      e["longitude_deg"] = p.longitude_deg;
    }
    j["waypoints"].push_back(e);
  }
  if (s.mode == NavigationMode::kWaypoint)
    j["guidance"] = {{"acceptance_radius_m", s.guidance.acceptance_radius_m},
        {"lookahead_m", s.guidance.lookahead_m}, {"integral_gain", s.guidance.integral_gain}};
  j["ballast"] = json::array();
  for (const BallastCommand& b : s.ballast) {
    json e = {{"t_s", b.t_s}};
    if (b.fore_kg >= 0) e["fore_kg"] = b.fore_kg;
    if (b.aft_kg >= 0) e["aft_kg"] = b.aft_kg;
    j["ballast"].push_back(e);
  }
  j["payload"] = {{"initial_kg", s.payload.initial_kg},
      {"rate_kg_per_km", s.payload.rate_kg_per_m * 1000},
      {"until_km", JsonNumber(s.payload.until_m / 1000)}, {"compensate", s.payload.compensate}};
  j["output_interval_s"] = s.output_interval_s;
  j["stop"] = {{"max_time_s", s.stop.max_time_s}, {"at_last_waypoint", s.stop.at_last_waypoint},
      {"battery_reserve_soc", s.stop.soc_reserve}, {"max_depth_m", JsonNumber(s.stop.max_depth_m)}};
  // Only when the mission asks (a truth run's configuration is as before).
  const NavigationSolutionSpec& n = s.navigation_solution;
  if (n.source == NavigationSource::kEstimated) {
    json nav = {{"source", NavigationSourceName(n.source)}, {"seed", n.seed},
        {"bottom_depth_m", JsonNumber(n.bottom_depth_m)},
        {"start_position_sigma_m", n.start_position_sigma_m}, {"gps", n.fixes.gps}};
    if (n.fixes.beacon)
      nav["beacon"] = {{"north_m", n.fixes.beacon_ned_m(0)}, {"east_m", n.fixes.beacon_ned_m(1)},
          {"depth_m", n.fixes.beacon_ned_m(2)}, {"range_m", n.fixes.beacon_range_m}};
    SensorSpec sensors = n.sensors;
    for (const QuantityRow& q : SensorQuantityRows())
      nav["sensors"][q.key] = SensorRef(sensors, q) * q.file_factor;
    j["navigation_solution"] = nav;
  }
  if (n.recovery)
    j["recovery"] = {{"north_m", n.recovery->north_m}, {"east_m", n.recovery->east_m},
        {"capture_radius_m", n.recovery->capture_radius_m}};
  return j;
}

json IntegratorOptionsJson(const IntegratorOptions& o) {
  return {{"relative_tolerance", o.relative_tolerance}, {"abs_tol_velocity", o.abs_tol_velocity},
      {"abs_tol_position", o.abs_tol_position}, {"abs_tol_quaternion", o.abs_tol_quaternion},
      {"abs_tol_actuator", o.abs_tol_actuator}, {"abs_tol_tank", o.abs_tol_tank},
      {"abs_tol_energy", o.abs_tol_energy}, {"max_step_s", o.max_step_s},
      {"max_steps_per_call", o.max_steps_per_call}, {"jacobian", JacobianMethodName(o.jacobian)}};
}

}  // namespace

json MissionConfigurationJson(const MissionRun& run) {
  return {{"mission_file", fs::absolute(run.mission.file).lexically_normal().string()},
      {"vehicle", run.mission.vehicle},
      {"vehicle_folder", fs::absolute(run.mission.vehicle_folder).lexically_normal().string()},
      {"controller", GainsJson(run.gains, run.vehicle)},
      {"mission", SpecJson(run.mission, run.frame ? &*run.frame : nullptr)},
      {"integrator_options", IntegratorOptionsJson(run.options)}};
}

json PilotConfigurationJson(const PilotInputs& a) {
  return {{"vehicle", a.vehicle}, {"pilot", a.pilot_file}, {"duration_s", a.duration_s},
      {"interval_s", a.interval_s}, {"start_stw_mps", a.start_stw_mps}, {"depth_m", a.depth_m},
      {"heading_deg", a.heading_deg}, {"mode", a.mode}, {"current_north_mps", a.current_north_mps},
      {"current_east_mps", a.current_east_mps}};
}

}  // namespace simauv
