// Tests of the mission-file reader: values and units, the geographic plane, and one message
// per kind of bad input.
#include "missions/mission_reader.h"

#include <GeographicLib/Geodesic.hpp>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/hull_forces.h"
#include "core/units.h"
#include "missions/input_error.h"
#include "missions/vehicle_reader.h"
#include "tests/missions/scratch_folder.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
using testing::LineOf;
using testing::Replace;
using testing::ScratchFolder;

constexpr double kRad = std::numbers::pi / 180.0;
// LocalGeoFrame's tangent plane departs from the geodesic by s^3 / (6 R^2): 4 mm at 10 km.
constexpr double kPlaneVsGeodesicM = 1.0;
// The inverse map is iterated to micrometres; a millimetre allows for the rounding of
// the degrees printed into the file.
constexpr double kRoundTripM = 1e-3;

std::string Fixture() { return (fs::path(SIMAUV_TEST_DATA_DIR) / "vehicles" / "minimal").string(); }

std::string PilotMission() {
  return fmt::format(R"(name: pilot_test
description: "a mission of every pilot-mode key"
vehicle: {}
controller: {{rate_hz: 4, mode: no_roll}}
start: {{north_m: 10, east_m: -5, depth_m: 10, heading_deg: 90, stw_mps: 1.5}}
environment:
  water_density_kgpm3: 1020
  kinematic_viscosity_m2ps: 1.83e-6
  current: {{speed_mps: 0.2, towards_deg: 90}}
navigation:
  mode: pilot
  schedule:
    - {{t_s: 0, depth_m: 10, heading_deg: 90, sog_mps: 1.5}}
    - {{t_s: 30, depth_m: 12, pitch_deg: 2}}
    - {{t_s: 60, depth_m: 10, rpm: 900}}
ballast:
  - {{t_s: 0, fore_kg: 0.4}}
  - {{t_s: 20, fore_kg: 0.5, aft_kg: 0.6}}
output: {{interval_s: 0.5}}
stop: {{max_time_s: 90, battery_reserve_soc: 0.2, max_depth_m: 50}}
analysis:
  dive_climb: {{}}
  steady: {{from_s: 10}}
)",
      Fixture());
}

// A waypoint `distance_m` from the start on `azimuth_deg`, as GeographicLib's geodesic.
GeoPoint Geodesic(const GeoPoint& from, double azimuth_deg, double distance_m) {
  GeoPoint p;
  GeographicLib::Geodesic::WGS84().Direct(
      from.latitude_deg, from.longitude_deg, azimuth_deg, distance_m, p.latitude_deg, p.longitude_deg);
  return p;
}

const GeoPoint kStart{45.0, -63.0};

std::string WaypointMission() {
  const GeoPoint far = Geodesic(kStart, 60, 10000);
  return fmt::format(R"(name: waypoint_test
vehicle: {}
start: {{latitude_deg: {}, longitude_deg: {}, depth_m: 5, heading_deg: 0, stw_mps: 1.5}}
navigation:
  mode: waypoint
  waypoints:
    - {{latitude_deg: {:.10f}, longitude_deg: {:.10f}, depth_m: 8, sog_mps: 1.5}}
    - {{north_m: 0, east_m: 0, sog_mps: 1.2}}
  acceptance_radius_m: 10
  lookahead_m: 15
  integral_gain: 0
payload: {{initial_kg: 0.5, until_km: 2}}
stop: {{max_time_h: 1, at_last_waypoint: false}}
)",
      Fixture(), kStart.latitude_deg, kStart.longitude_deg, far.latitude_deg, far.longitude_deg);
}

TEST(MissionReader, PilotMissionReadsWithUnitsConverted) {
  ScratchFolder scratch;
  const fs::path file = scratch.Write("m.yaml", PilotMission());
  const MissionFile mf = ReadMission(file);
  const MissionSpec& s = mf.spec;
  EXPECT_EQ(s.name, "pilot_test");
  EXPECT_EQ(mf.vehicle_folder, fs::path(Fixture()));
  EXPECT_EQ(mf.controller.rate_hz, 4.0);
  EXPECT_EQ(mf.controller.mode, 1) << "no_roll is the second mode";
  EXPECT_FALSE(mf.origin) << "a north/east start without an origin is not geographic";
  EXPECT_EQ(s.start_north_m, 10);
  EXPECT_EQ(s.start_east_m, -5);
  EXPECT_DOUBLE_EQ(s.start_heading_rad, 90 * kRad);
  EXPECT_EQ(s.environment.rho_kgpm3, 1020);
  EXPECT_EQ(s.environment.kinematic_viscosity_m2ps, 1.83e-6);
  EXPECT_NEAR(s.environment.current_N_mps.x(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.environment.current_N_mps.y(), 0.2) << "towards east";
  EXPECT_EQ(s.mode, NavigationMode::kPilot);
  ASSERT_EQ(s.schedule.size(), 3u);
  EXPECT_EQ(s.schedule[1].set_points.depth_m, 12);
  EXPECT_DOUBLE_EQ(s.schedule[1].set_points.heading_rad, 90 * kRad) << "inherited";
  EXPECT_DOUBLE_EQ(s.schedule[1].set_points.pitch_rad, 2 * kRad);
  EXPECT_TRUE(s.schedule[1].set_points.speed_control);
  EXPECT_EQ(s.schedule[1].set_points.sog_mps, 1.5) << "inherited";
  EXPECT_FALSE(s.schedule[2].set_points.speed_control);
  EXPECT_EQ(s.schedule[2].set_points.rpm, 900);
  ASSERT_EQ(s.ballast.size(), 2u);
  EXPECT_EQ(s.ballast[0].fore_kg, 0.4);
  EXPECT_EQ(s.ballast[0].aft_kg, -1) << "not given: hold";
  EXPECT_EQ(s.payload.initial_kg, 1.0) << "no payload block: the vehicle's own payload";
  EXPECT_EQ(s.payload.rate_kg_per_m, 0);
  EXPECT_EQ(s.output_interval_s, 0.5);
  EXPECT_EQ(s.stop.max_time_s, 90);
  EXPECT_EQ(s.stop.soc_reserve, 0.2);
  EXPECT_EQ(s.stop.max_depth_m, 50);
  ASSERT_TRUE(mf.dive_climb);
  EXPECT_EQ(mf.dive_climb->dive_order_s, 30.0) << "from the schedule's first deeper entry";
  EXPECT_EQ(mf.dive_climb->climb_order_s, 60.0);
  EXPECT_EQ(mf.dive_climb->upper_m, 6.0);
  ASSERT_TRUE(mf.steady);
  EXPECT_EQ(mf.steady->from_s, 10.0);
  EXPECT_TRUE(std::isinf(mf.steady->to_s));
}

// The mission's water sets the Reynolds number of the hull's friction drag: Theseus's
// axial drag (the ITTC-57 line times the calibrated friction area) in the pilot mission's
// 1.83e-6 m^2/s (sea water near 0 C) against the default 1.19e-6 (15 C), at 2 m/s, equals
// the ratio of the line's coefficients worked by hand; the default is unchanged when the
// mission does not give the key.
TEST(MissionReader, FrictionDragFollowsTheMissionsViscosity) {
  ScratchFolder scratch;
  const MissionSpec cold = ReadMission(scratch.Write("cold.yaml", PilotMission())).spec;
  const MissionSpec plain = ReadMission(scratch.Write("plain.yaml", WaypointMission())).spec;
  EXPECT_EQ(plain.environment.kinematic_viscosity_m2ps, kSeaWaterKinematicViscosityM2ps);
  const Vehicle theseus = ReadVehicle(fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
  Vec6T<double> nu = Vec6T<double>::Zero();
  nu(0) = 2.0;
  const auto drag = [&](const Environment& env) {
    return -FrictionDragWrench<double>(theseus.hull, env.rho_kgpm3, env.kinematic_viscosity_m2ps, nu)(
               0) /
           env.rho_kgpm3;
  };
  const auto cf = [&](double nu_m2ps) {
    const double re = 2.0 * theseus.hull.length_m / nu_m2ps;
    return 0.075 / std::pow(std::log10(re) - 2, 2) + theseus.hull.friction_roughness;
  };
  const double expected = cf(1.83e-6) / cf(kSeaWaterKinematicViscosityM2ps);
  // 1e-5: the friction line is held below Re 1e5 (kFrictionReFloor), 2e-7 of C_F at Re 1e7.
  EXPECT_NEAR(drag(cold.environment) / drag(plain.environment), expected, 1e-5);
  EXPECT_GT(expected, 1.04) << "cold water: about 5 % more friction drag";
}

TEST(MissionReader, GeographicWaypointRoundTripsThroughTheLocalPlane) {
  ScratchFolder scratch;
  const MissionFile mf = ReadMission(scratch.Write("m.yaml", WaypointMission()));
  const MissionSpec& s = mf.spec;
  ASSERT_TRUE(mf.origin);
  EXPECT_EQ(mf.origin->latitude_deg, kStart.latitude_deg) << "the start is the origin";
  EXPECT_EQ(s.start_north_m, 0.0);
  EXPECT_EQ(s.start_east_m, 0.0);
  ASSERT_EQ(s.waypoints.size(), 2u);
  const Waypoint& w = s.waypoints[0];

  const GeoPoint far = Geodesic(kStart, 60, 10000);
  double s12 = 0, azi1 = 0, azi2 = 0;
  GeographicLib::Geodesic::WGS84().Inverse(
      kStart.latitude_deg, kStart.longitude_deg, far.latitude_deg, far.longitude_deg, s12, azi1, azi2);
  EXPECT_NEAR(std::hypot(w.north_m, w.east_m), s12, kPlaneVsGeodesicM);
  EXPECT_NEAR(std::atan2(w.east_m, w.north_m) / kRad, azi1, 0.01) << "north = ENU y, east = ENU x";

  const GeoPoint back = LocalGeoFrame(*mf.origin).ToGeographic(w.north_m, w.east_m);
  double miss = 0;
  GeographicLib::Geodesic::WGS84().Inverse(
      far.latitude_deg, far.longitude_deg, back.latitude_deg, back.longitude_deg, miss);
  EXPECT_LT(miss, kRoundTripM);

  EXPECT_EQ(w.depth_m, 8);
  EXPECT_EQ(s.waypoints[1].depth_m, 8) << "inherited";
  EXPECT_EQ(s.waypoints[1].sog_mps, 1.2);
  EXPECT_EQ(s.guidance.acceptance_radius_m, 10);
  EXPECT_EQ(s.guidance.integral_gain, 0);
  EXPECT_EQ(s.payload.initial_kg, 0.5);
  EXPECT_DOUBLE_EQ(s.payload.rate_kg_per_m, 0.5 / 2000) << "evenly over until_km";
  EXPECT_EQ(s.stop.max_time_s, 3600);
  EXPECT_FALSE(s.stop.at_last_waypoint);
}

TEST(MissionReader, VehicleFolderIsRelativeToTheMissionFile) {
  ScratchFolder scratch;
  scratch.Copy(Fixture(), "vehicles/mine");
  const fs::path file = scratch.Write(
      "missions/m.yaml", Replace(PilotMission(), "vehicle: " + Fixture(), "vehicle: ../vehicles/mine"));
  EXPECT_EQ(ReadMission(file).vehicle_folder, scratch.dir() / "missions" / "../vehicles/mine");
}

TEST(MissionReader, BuiltinVehicleName) {
  ScratchFolder scratch;
  // Theseus has other modes and larger tanks than the fixture.
  std::string text = Replace(PilotMission(), "vehicle: " + Fixture(), "vehicle: theseus");
  text = Replace(text, ", mode: no_roll", "");
  text = Replace(text, "{t_s: 0, fore_kg: 0.4}", "{t_s: 0, fore_kg: 100}");
  text = Replace(text, "fore_kg: 0.5, aft_kg: 0.6", "fore_kg: 120, aft_kg: 125");
  EXPECT_EQ(ReadMission(scratch.Write("m.yaml", text)).vehicle_folder,
      fs::path(SIMAUV_DATA_DIR) / "vehicles" / "theseus");
}

// --- One test per kind of bad input: the whole message is the specification. ----------

// The message reading `text` throws, and the `FILE:LINE: ` prefix of the line of `marker`.
struct Outcome {
  std::string message, at;
};
Outcome Read(const std::string& text, const std::string& marker) {
  ScratchFolder scratch;
  const fs::path file = scratch.Write("m.yaml", text);
  Outcome o{"no error", file.string() + ":" + std::to_string(LineOf(text, marker)) + ": "};
  try {
    ReadMission(file);
  } catch (const InputError& e) {
    o.message = e.what();
  }
  return o;
}

// `from` replaced by `to` in the pilot mission; the prefix is of the line of `to`.
Outcome ReadPilotEdited(const std::string& from, const std::string& to, std::string marker = {}) {
  const std::string text = Replace(PilotMission(), from, to);
  return Read(text, marker.empty() ? to : marker);
}

TEST(MissionReaderError, UnknownKeyNamesTheNearest) {
  const Outcome o = ReadPilotEdited("output: {interval_s: 0.5}", "ouput: {interval_s: 0.5}");
  EXPECT_EQ(o.message,
      o.at + "key 'ouput' = {interval_s: 0.5}: expected a known key (did you mean 'output'?)");
}

TEST(MissionReaderError, MisspeltOptionalBlockIsNamed) {
  const std::string text = Replace(
      WaypointMission(), "payload: {initial_kg: 0.5, until_km: 2}", "balast: [{t_s: 0, fore_kg: 0.5}]");
  const Outcome o = Read(text, "balast:");
  EXPECT_EQ(o.message,
      o.at + "key 'balast' = [{t_s: 0, fore_kg: 0.5}]: expected a known key (did you mean 'ballast'?)");
}

TEST(MissionReaderError, UnknownKeyInAListEntry) {
  const Outcome o =
      ReadPilotEdited("{t_s: 30, depth_m: 12, pitch_deg: 2}", "{t_s: 30, depth_m: 12, pitch: 2}");
  EXPECT_EQ(o.message,
      o.at + "key 'navigation.schedule[1].pitch' = 2: expected a known key (did you mean 'pitch_deg'?)");
}

TEST(MissionReaderError, MissingKeyPointsAtTheLookAlike) {
  const Outcome o = ReadPilotEdited("east_m: -5, depth_m: 10, heading_deg: 90, stw_mps: 1.5}",
      "east_m: -5, depth_m: 10, heading_deg: 90, stw: 1.5}", "start: {north_m");
  EXPECT_EQ(o.message,
      o.at +
          "key 'start.stw_mps' is missing: expected a number in (0.05, 10] (through the water; "
          "the vehicle starts trimmed at it) (is 'stw' on line " +
          std::to_string(LineOf(PilotMission(), "start: {north_m")) + " a misspelling?)");
}

// Speeds name their frame: a file with the old key is refused by name, not read.
TEST(MissionReaderError, TheOldSpeedKeysAreRefusedWithTheirNewNames) {
  Outcome o = ReadPilotEdited(
      "heading_deg: 90, stw_mps: 1.5}", "heading_deg: 90, speed_mps: 1.5}", "start: {north_m");
  EXPECT_EQ(o.message, o.at +
                           "key 'start.speed_mps' = 1.5: expected 'stw_mps' instead: key 'speed_mps' "
                           "was renamed to 'stw_mps' (the start speed through the water)");
  o = ReadPilotEdited("{t_s: 0, depth_m: 10, heading_deg: 90, sog_mps: 1.5}",
      "{t_s: 0, depth_m: 10, heading_deg: 90, speed_mps: 1.5}");
  EXPECT_EQ(o.message, o.at +
                           "key 'navigation.schedule[0].speed_mps' = 1.5: expected 'sog_mps' instead: "
                           "key 'speed_mps' was renamed to 'sog_mps' (the speed-over-ground set point)");
}

TEST(MissionReaderError, TextForANumber) {
  const Outcome o = ReadPilotEdited("{interval_s: 0.5}", "{interval_s: half}");
  EXPECT_EQ(o.message, o.at + "key 'output.interval_s' = half: expected a number > 0, not text");
}

TEST(MissionReaderError, QuantityWhereAPlainNumberIsExpected) {
  const Outcome o =
      ReadPilotEdited("{interval_s: 0.5}", "{interval_s: {value: 0.5, source: assumption}}");
  EXPECT_EQ(o.message,
      o.at +
          "key 'output.interval_s' = {value: 0.5, source: assumption}: expected a number > 0, "
          "not a mapping");
}

TEST(MissionReaderError, OutOfRange) {
  const Outcome o = ReadPilotEdited("battery_reserve_soc: 0.2", "battery_reserve_soc: 20");
  EXPECT_EQ(o.message,
      o.at + "key 'stop.battery_reserve_soc' = 20: expected a number in [0, 1) (state of charge)");
}

TEST(MissionReaderError, ViscosityInTheWrongUnit) {
  // 1.19 is the sea-water value in mm^2/s (centistokes): the key's unit is m^2/s.
  const Outcome o =
      ReadPilotEdited("kinematic_viscosity_m2ps: 1.83e-6", "kinematic_viscosity_m2ps: 1.19");
  EXPECT_EQ(
      o.message, o.at +
                     "key 'environment.kinematic_viscosity_m2ps' = 1.19: expected a number in [6e-07, "
                     "2e-06] (water between -2 and 40 C in m^2/s (sea water at 15 C: 1.19e-6, the "
                     "default))");
}

MissionFile ReadMissionText(const std::string& text) {
  ScratchFolder scratch;
  return ReadMission(scratch.Write("m.yaml", text));
}

// The `integrator:` block replaces the defaults it names and keeps the others; a mission
// without it runs at the defaults (the pilot mission above has none).
TEST(MissionReader, IntegratorBlockOverridesOnlyTheTolerancesItNames) {
  const IntegratorOptions defaults;
  EXPECT_EQ(ReadMissionText(PilotMission()).integrator.abs_tol_actuator, defaults.abs_tol_actuator);
  const MissionFile mf = ReadMissionText(Replace(PilotMission(), "output: {interval_s: 0.5}",
      "output: {interval_s: 0.5}\nintegrator: {abs_tol_actuator: 0.01, relative_tolerance: 1e-7}"));
  EXPECT_EQ(mf.integrator.abs_tol_actuator, 0.01);
  EXPECT_EQ(mf.integrator.relative_tolerance, 1e-7);
  EXPECT_EQ(mf.integrator.abs_tol_velocity, defaults.abs_tol_velocity);
  EXPECT_EQ(mf.integrator.max_step_s, defaults.max_step_s);
}

TEST(MissionReaderError, IntegratorToleranceOutOfRange) {
  const Outcome o = ReadPilotEdited("output: {interval_s: 0.5}",
      "output: {interval_s: 0.5}\nintegrator: {abs_tol_actuator: 0}", "integrator:");
  EXPECT_EQ(o.message, o.at + "key 'integrator.abs_tol_actuator' = 0: expected a number in (0, 1e+06]");
}

// `jacobian:` picks CVODE's Jacobian: differences (the default) or exact; anything else is
// named with what is expected.
TEST(MissionReader, IntegratorJacobianIsExactOrDifferences) {
  EXPECT_EQ(ReadMissionText(PilotMission()).integrator.jacobian, JacobianMethod::kDifferences);
  const MissionFile mf = ReadMissionText(Replace(PilotMission(), "output: {interval_s: 0.5}",
      "output: {interval_s: 0.5}\nintegrator: {jacobian: exact}"));
  EXPECT_EQ(mf.integrator.jacobian, JacobianMethod::kExact);
  const Outcome o = ReadPilotEdited("output: {interval_s: 0.5}",
      "output: {interval_s: 0.5}\nintegrator: {jacobian: analytic}", "integrator:");
  EXPECT_NE(o.message.find("integrator.jacobian"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("analytic"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("exact"), std::string::npos) << o.message;
}

TEST(MissionReader, TideRatePerHourBecomesSiAboutItsReferenceTime) {
  const std::string text = Replace(PilotMission(), "current: {speed_mps: 0.2, towards_deg: 90}",
      "current: {north_mps: 0.1, east_mps: 0, rate_north_mps_per_h: -0.36, reference_time_s: 600}");
  ScratchFolder scratch;
  const fs::path file = scratch.Write("tide.yaml", text);
  const MissionSpec s = ReadMission(file).spec;
  EXPECT_DOUBLE_EQ(s.environment.current_rate_N_mps2.x(), -0.36 / 3600.0) << "per hour -> per s";
  EXPECT_EQ(s.environment.current_rate_N_mps2.y(), 0.0);
  EXPECT_EQ(s.environment.current_reference_time_s, 600);
  // 0.1 m/s at 600 s, falling 0.36 m/s per hour: 0.1 + 1e-4 * 600 = 0.16 m/s at t = 0.
  EXPECT_NEAR(s.environment.AtTime(0).current_N_mps.x(), 0.16, 1e-12);
}

TEST(MissionReaderError, TideRateOutOfRange) {
  const Outcome o = ReadPilotEdited("current: {speed_mps: 0.2, towards_deg: 90}",
      "current: {speed_mps: 0.2, towards_deg: 90, rate_east_mps_per_h: 4}");
  EXPECT_EQ(o.message, o.at +
                           "key 'environment.current.rate_east_mps_per_h' = 4: expected a number in "
                           "[-2.5, 2.5] (a tide's rate)");
}

TEST(MissionReaderError, BothAlternatives) {
  const Outcome o = ReadPilotEdited(
      "{t_s: 60, depth_m: 10, rpm: 900}", "{t_s: 60, depth_m: 10, rpm: 900, sog_mps: 2}");
  EXPECT_EQ(o.message,
      o.at +
          "key 'navigation.schedule[2].rpm' = 900: expected either sog_mps (a speed-over-ground "
          "set point) or rpm (a direct propeller command), not both");
}

TEST(MissionReaderError, NeitherAlternativeOnTheFirstEntry) {
  const Outcome o = ReadPilotEdited(
      "{t_s: 0, depth_m: 10, heading_deg: 90, sog_mps: 1.5}", "{t_s: 0, depth_m: 10, heading_deg: 90}");
  EXPECT_EQ(o.message, o.at +
                           "key 'navigation.schedule[0].sog_mps' is missing: expected sog_mps (a "
                           "speed-over-ground set point) or rpm (a direct propeller command)");
}

TEST(MissionReaderError, TimesMustIncrease) {
  const Outcome o =
      ReadPilotEdited("{t_s: 60, depth_m: 10, rpm: 900}", "{t_s: 30, depth_m: 10, rpm: 900}");
  EXPECT_EQ(o.message,
      o.at + "key 'navigation.schedule[2].t_s' = 30: expected a time after the previous entry's 30 s");
}

TEST(MissionReaderError, ScheduleStartsAtZero) {
  const Outcome o =
      ReadPilotEdited("{t_s: 0, depth_m: 10, heading_deg: 90", "{t_s: 5, depth_m: 10, heading_deg: 90");
  EXPECT_EQ(o.message,
      o.at +
          "key 'navigation.schedule[0].t_s' = 5: expected 0: the first entry holds from the start, "
          "t_s = 0");
}

TEST(MissionReaderError, UnknownVehicle) {
  const Outcome o = ReadPilotEdited("vehicle: " + Fixture(), "vehicle: nautilus");
  EXPECT_EQ(
      o.message.rfind(o.at + "key 'vehicle' = nautilus: expected a vehicle folder or one of: ", 0), 0u)
      << o.message;
  EXPECT_NE(o.message.find("theseus"), std::string::npos);
  EXPECT_NE(o.message.find("(a folder is relative to the mission file)"), std::string::npos);
}

TEST(MissionReaderError, UnknownControlMode) {
  const Outcome o = ReadPilotEdited("mode: no_roll", "mode: trials");
  EXPECT_EQ(o.message,
      o.at +
          "key 'controller.mode' = trials: expected one of the modes of minimal: normal, no_roll, "
          "stern_depth");
}

TEST(MissionReaderError, UnknownNavigationMode) {
  const Outcome o = ReadPilotEdited("mode: pilot", "mode: autopilot");
  EXPECT_EQ(
      o.message, o.at + "key 'navigation.mode' = autopilot: expected one of pilot, heading, waypoint");
}

TEST(MissionReaderError, WaypointsInPilotMode) {
  const Outcome o =
      ReadPilotEdited("  schedule:\n", "  waypoints: []\n  schedule:\n", "  waypoints: []");
  EXPECT_EQ(o.message,
      o.at +
          "key 'navigation.waypoints' = []: expected no waypoints in pilot mode (they belong to "
          "navigation mode: waypoint)");
}

TEST(MissionReaderError, LatitudeInALocalMission) {
  const std::string text = Replace(WaypointMission(), "start: {latitude_deg: 45, longitude_deg: -63,",
      "start: {north_m: 0, east_m: 0,");
  const Outcome o = Read(text, "    - {latitude_deg:");
  const std::string latitude = fmt::format("{:.10f}", Geodesic(kStart, 60, 10000).latitude_deg);
  EXPECT_EQ(
      o.message, o.at + "key 'navigation.waypoints[0].latitude_deg' = " + latitude +
                     ": expected north_m and east_m: the mission is not geographic (give the start as "
                     "latitude_deg and longitude_deg, or an origin)");
}

TEST(MissionReaderError, BallastAboveCapacity) {
  const Outcome o = ReadPilotEdited("{t_s: 0, fore_kg: 0.4}", "{t_s: 0, fore_kg: 1.4}");
  EXPECT_EQ(o.message,
      o.at + "key 'ballast[0].fore_kg' = 1.4: expected a number in [0, 1] (the fore tank holds 1 kg)");
}

TEST(MissionReaderError, PayloadTheTanksCannotCompensate) {
  const std::string text = Replace(WaypointMission(), "initial_kg: 0.5", "initial_kg: 2");
  const Outcome o = Read(text, "payload:");
  EXPECT_EQ(o.message,
      o.at +
          "key 'payload.initial_kg' = 2: expected a payout the tanks can compensate: paying out "
          "2.0 kg fills the fore tank from 0.5 to 1.8 kg (capacity 1.0) and the aft tank from 0.5 "
          "to 1.2 kg (capacity 1.0); empty the tanks at t_s = 0 in `ballast` or set compensate: false");
}

TEST(MissionReaderError, NotABoolean) {
  const std::string text =
      Replace(WaypointMission(), "at_last_waypoint: false", "at_last_waypoint: maybe");
  const Outcome o = Read(text, "stop:");
  EXPECT_EQ(o.message, o.at + "key 'stop.at_last_waypoint' = maybe: expected true or false");
}

TEST(MissionReaderError, DiveClimbNeedsOrders) {
  std::string text =
      Replace(PilotMission(), "{t_s: 30, depth_m: 12, pitch_deg: 2}", "{t_s: 30, depth_m: 10}");
  const Outcome o = Read(text, "dive_climb: {}");
  EXPECT_EQ(
      o.message, o.at +
                     "key 'analysis.dive_climb.dive_order_s' is missing: expected dive_order_s and "
                     "climb_order_s, or a schedule whose depth set point goes down and then up");
}

TEST(MissionReaderError, YamlSyntax) {
  // yaml-cpp finds the unclosed mapping on the line after it.
  const Outcome o =
      ReadPilotEdited("output: {interval_s: 0.5}", "output: {interval_s: 0.5", "stop: {max_time_s");
  EXPECT_EQ(o.message, o.at + "expected valid YAML (yaml-cpp: end of map flow not found, column 5)");
}

// --- A start or an order the mission's own stop condition contradicts (issue 14). --------

TEST(MissionReaderError, StartBelowTheStopsMaxDepth) {
  const Outcome o = ReadPilotEdited("max_depth_m: 50}", "max_depth_m: 8}");
  EXPECT_EQ(o.message, o.at +
                           "key 'stop.max_depth_m' = 8: expected a depth below the start's depth_m = "
                           "10 m (the run would fail at its first step)");
}

TEST(MissionReaderError, StartAtTheStopsMaxDepth) {
  const Outcome o = ReadPilotEdited("max_depth_m: 50}", "max_depth_m: 10}");
  EXPECT_NE(o.message.find("key 'stop.max_depth_m' = 10: expected a depth below the start's"),
      std::string::npos)
      << o.message;
}

TEST(MissionReaderError, ScheduleOrdersPastTheStopsMaxDepth) {
  const Outcome o = ReadPilotEdited("max_depth_m: 50}", "max_depth_m: 11}");
  EXPECT_EQ(o.message, o.at +
                           "key 'stop.max_depth_m' = 11: expected a depth below every depth set "
                           "point (navigation.schedule[1].depth_m = 12 m orders the vehicle past it)");
}

TEST(MissionReaderError, WaypointPastTheStopsMaxDepth) {
  const std::string text = Replace(WaypointMission(), "at_last_waypoint: false", "max_depth_m: 6");
  const Outcome o = Read(text, "stop:");
  EXPECT_EQ(o.message, o.at +
                           "key 'stop.max_depth_m' = 6: expected a depth below every waypoint "
                           "(navigation.waypoints[0].depth_m = 8 m orders the vehicle past it)");
}

TEST(MissionReaderError, ReserveAtOrAboveTheStartCharge) {
  // tests/data/vehicles/minimal/power.yaml: initial_soc 0.95
  const Outcome o = ReadPilotEdited("battery_reserve_soc: 0.2", "battery_reserve_soc: 0.95");
  EXPECT_EQ(o.message, o.at +
                           "key 'stop.battery_reserve_soc' = 0.95: expected a reserve below the "
                           "vehicle's initial state of charge 0.95 (power.yaml initial_soc): the run "
                           "would stop at its first step");
}

TEST(MissionReaderError, ScheduleEntryAfterTheStopTime) {
  const Outcome o = ReadPilotEdited("max_time_s: 90", "max_time_s: 45");
  EXPECT_EQ(o.message, o.at +
                           "key 'stop.max_time_s' = 45: expected a time after every schedule entry "
                           "(navigation.schedule[2].t_s = 60 s would never be flown; max_time is 45 s)");
}

TEST(MissionReaderError, BallastOrderAfterTheStopTime) {
  const Outcome o = ReadPilotEdited("{t_s: 20, fore_kg: 0.5", "{t_s: 95, fore_kg: 0.5", "stop:");
  EXPECT_EQ(o.message, o.at +
                           "key 'stop.max_time_s' = 90: expected a time after every ballast order "
                           "(ballast[1].t_s = 95 s would never be carried out; max_time is 90 s)");
}

}  // namespace
}  // namespace simauv
