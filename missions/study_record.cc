// The study record of a run: the report's figures with their names and the configuration as
// run (kept apart from study_io.cc, which needs no endurance code).
#include "core/units.h"
#include "missions/study_io.h"

namespace simauv {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace simauv::endurance;

json CaseSpecJson(const CaseSpec& c) {
  json j;
  j["capacity_kWh"] = c.capacity_kWh >= 0 ? json(c.capacity_kWh) : json("vehicle");
  j["capacity_fraction"] = c.capacity_fraction;
  j["temperature_factor"] = c.temperature_factor;
  j["hotel_W"] = c.hotel_W >= 0 ? json(c.hotel_W) : json("vehicle");
  j["stw_mps"] = c.speed == SpeedChoice::kFixed ? json(c.stw_mps) : json(SpeedChoiceName(c.speed));
  j["current_mps"] = c.current_mps;
  j["payload_kg"] = c.payload_kg >= 0 ? json(c.payload_kg) : json("vehicle");
  j["depth_m"] = c.depth_m;
  j["confirm"] = c.confirm;
  return j;
}

json ConfigurationJson(const StudyFile& sf, const Vehicle& v) {
  const Study& study = sf.study;
  const StudyOptions& o = study.options;
  json axes = json::array();
  for (const SweepAxis& a : study.axes) axes.push_back({{"name", a.name}, {"values", a.values}});
  json config = {{"study_file", fs::absolute(sf.file).lexically_normal().string()},
      {"vehicle", sf.vehicle},
      {"vehicle_folder", fs::absolute(sf.vehicle_folder).lexically_normal().string()},
      {"vehicle_defaults",
          {{"capacity_kWh", v.power.battery_capacity_J / kJPerKWh}, {"initial_soc", v.power.initial_soc},
              {"hotel_W", v.power.hotel_W}, {"payload_kg", v.mass.payload_kg}}},
      {"route_length_km", o.route_length_m / 1e3}, {"quick_model", QuickModelName(o.quick_model)},
      {"water_density_kgpm3", o.water_density_kgpm3},
      {"initial_soc", o.initial_soc >= 0 ? json(o.initial_soc) : json("vehicle")},
      {"reserve_fraction", o.reserve_fraction},
      {"stw_limits_mps", {{"min", o.stw_min_mps}, {"max", o.stw_max_mps}}},
      {"min_sog_mps", o.min_sog_mps}, {"payload_ballast", PayloadBallastName(o.payload_ballast)},
      {"confirmation",
          {{"settle_s", o.confirmation.settle_s}, {"length_km", o.confirmation.length_m / 1e3},
              {"output_interval_s", o.confirmation.output_interval_s},
              {"method",
                  "RunMission, pilot mode, heading north, speed-over-ground set point V + c; "
                  "energy per metre over the window after settling, scaled to the usable energy"}}},
      {"base", CaseSpecJson(study.base)}, {"axes", axes}, {"cases", json::array()}};
  for (const CaseSpec& c : study.cases) {
    json cj = CaseSpecJson(c);
    cj["label"] = c.label;
    config["cases"].push_back(cj);
  }
  return config;
}

StudyCaseRecord CaseRecord(const CaseResult& r) {
  StudyCaseRecord c;
  c.index = r.index;
  c.label = r.spec.label;
  c.series = r.spec.series;
  c.status = CaseStatusName(r.status);
  c.message = r.message;
  c.speed_choice = SpeedChoiceName(r.spec.speed);
  c.confirm = r.spec.confirm;
  c.stw_mps = r.stw_mps;
  c.conditions = r.conditions;
  c.quick = r.quick;
  c.optimal = r.optimal;
  c.at_optimal = r.at_optimal;
  c.schedule = r.schedule;
  c.full = r.full;
  c.range_difference = r.range_difference;
  return c;
}

}  // namespace

StudyRecord MakeStudyRecord(const StudyFile& file, const Vehicle& vehicle, const StudyReport& report) {
  const StudyResult& res = report.result;
  const StudyOptions& o = file.study.options;
  StudyRecord r;
  r.study = o.name;
  r.description = o.description;
  r.vehicle = vehicle.name;
  r.status = report.failed ? "failed" : "done";
  r.cases = static_cast<int>(res.cases.size());
  r.ok = res.ok, r.infeasible = res.infeasible, r.failed = res.failed, r.confirmed = res.confirmed;
  r.quick_model = QuickModelName(o.quick_model);
  r.route_length_m = o.route_length_m;
  r.design_point = report.design_point;
  r.longest_range = report.longest_range;
  r.max_abs_range_difference = res.max_abs_range_difference;
  for (const CaseResult& c : res.cases) r.case_records.push_back(CaseRecord(c));
  r.configuration = ConfigurationJson(file, vehicle);
  return r;
}

}  // namespace simauv
