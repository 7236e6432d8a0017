// Reads control.yaml: the control computer's gains, limits and set-point shaping.
#include "missions/control_reader.h"

#include <fmt/format.h>

#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/quantity_table.h"
#include "core/units.h"
#include "missions/input_error.h"
#include "missions/vehicle_reader.h"

namespace simauv {
namespace {

namespace fs = std::filesystem;
constexpr const char* kFile = "control.yaml";
// A control.yaml quantity of core/quantity_table.h: its leaf key, range and expectation
// from the table's row.
double TableNumber(MapReader& r, const char* key) {
  const QuantityRow& q = QuantityAt(kFile, key);
  return r.Number(q.key.substr(q.key.rfind('.') + 1), q.range, q.why);
}

std::string SourceNames() {
  std::string s;
  for (Source src : {Source::kPaper, Source::kPublic, Source::kEmpirical, Source::kCalibration,
           Source::kAssumption, Source::kDerived})
    s += (s.empty() ? "" : ", ") + std::string(SourceName(src));
  return s;
}

// The table's rows of the gain row `key` (`feedback.rudder`), in channel order.
std::vector<const QuantityRow*> GainRows(const std::string& key) {
  std::vector<const QuantityRow*> out;
  for (const QuantityRow& q : ControlQuantityRows())
    if (q.key == key) out.push_back(&q);
  return out;
}

// A gain row: a quantity whose value is kNumChannels numbers, each in its table row's range
// (the sign senses).  MapReader's quantity accessors take scalars and 3-vectors, so the
// {value, source, note} form is read here.
void ReadRow(MapReader& matrix, int row, GainMatrix* m, ProvenanceMap* provenance) {
  const char* key = kGainRowNames[row];
  const std::string what = fmt::format("a quantity {{value: [{} numbers: {}], source: ...}}",
      kNumChannels, "yaw, pitch, roll, yaw_rate, pitch_rate, roll_rate, depth, depth_rate");
  std::optional<MapReader> q;
  try {
    q.emplace(matrix.Sub(key));
  } catch (const InputError& e) {
    throw InputError(
        e.file(), e.line(), e.key(), e.value(), e.value().empty() ? what : what + ", not a bare value");
  }
  const std::vector<double> values = q->NumberList("value", kNumChannels);
  const std::string source = q->String("source");
  const std::optional<Source> parsed = ParseSource(source);
  if (!parsed) q->Fail("source", "one of " + SourceNames());
  const std::optional<std::string> note = q->OptionalString("note");
  q->Finish();
  const std::vector<const QuantityRow*> rows = GainRows(q->path());
  if (rows.size() != static_cast<std::size_t>(kNumChannels))
    throw std::logic_error("core/quantity_table: no rows for control.yaml " + q->path());
  for (int c = 0; c < kNumChannels; ++c) {
    const QuantityRow& e = *rows[c];
    if (!e.range.Contains(values[c]))
      matrix.Fail(key, fmt::format("{} in column {} ({}, {} = {} {})", e.range.Describe(), c,
                           kControlChannelNames[c], e.name, values[c], e.unit) +
                           (e.why.empty() ? "" : ": " + e.why));
    (*m)(row, c) = values[c];
  }
  if (provenance) {
    Provenance p;
    p.source = *parsed;
    p.note = note.value_or("");
    p.line = q->line();
    (*provenance)[q->path()] = p;
  }
}

// [G], [I] or [F]: `all_rows` requires every row; otherwise a missing row is zero.
GainMatrix ReadMatrix(MapReader& r, const char* key, bool all_rows, ProvenanceMap* provenance) {
  GainMatrix m = GainMatrix::Zero();
  std::optional<MapReader> sub;
  if (all_rows) {
    sub.emplace(r.Sub(key));
  } else {
    sub = r.OptionalSub(key);
    if (!sub) return m;
  }
  for (int row = 0; row < kNumVirtualCommands; ++row) {
    if (all_rows || sub->Has(kGainRowNames[row])) {
      ReadRow(*sub, row, &m, provenance);
    } else {
      sub->OptionalSub(kGainRowNames[row]);  // absent: asked for, so a misspelling is named
    }
  }
  sub->Finish();
  return m;
}

// The optional `emergency:` section (core/faults.h EmergencyPlan): triggers, actions (each
// a quantity whose value is true or false, so it has a source), and the drop weight.
void ReadEmergency(MapReader& e, const Vehicle& vehicle, EmergencyPlan* plan) {
  plan->defined = true;
  auto number = [&](MapReader& r, const char* key) -> std::optional<double> {
    const QuantityRow& q = QuantityAt(kFile, std::string("emergency.") + key);
    const std::optional<double> v = r.OptionalNumber(key, q.range, q.why);
    if (v) return *v / q.file_factor;
    return std::nullopt;
  };
  plan->max_depth_m = number(e, "max_depth_m").value_or(EmergencyPlan::kNever);
  plan->max_pitch_rad = number(e, "max_pitch_deg").value_or(EmergencyPlan::kNever);
  plan->no_thrust_s = number(e, "no_thrust_s").value_or(EmergencyPlan::kNever);
  plan->no_thrust_speed_mps = number(e, "no_thrust_speed_mps").value_or(0.0);
  if ((plan->no_thrust_s < EmergencyPlan::kNever) != e.Has("no_thrust_speed_mps"))
    e.Fail(e.Has("no_thrust_s") ? "no_thrust_speed_mps" : "no_thrust_s",
        "no_thrust_s and no_thrust_speed_mps together (how long the log may read below which speed)");
  plan->leak_kg = number(e, "leak_kg").value_or(EmergencyPlan::kNever);
  if (!e.Has("max_depth_m") && !e.Has("max_pitch_deg") && !e.Has("no_thrust_s") && !e.Has("leak_kg"))
    e.Fail("max_depth_m", "at least one trigger: max_depth_m, max_pitch_deg, no_thrust_s, leak_kg");
  MapReader a = e.Sub("actions");
  const std::vector<std::string> flag = {"false", "true"};
  auto action = [&](const char* key) { return a.Has(key) && a.Choice(key, flag) == 1; };
  plan->blow_tanks = action("blow_tanks");
  plan->drop_weight = action("drop_weight");
  plan->planes_full_rise = action("planes_full_rise");
  plan->stop_propeller = action("stop_propeller");
  a.Finish();
  if (plan->ActionNames().empty())
    e.Fail("actions",
        "at least one action true: blow_tanks, drop_weight, planes_full_rise, stop_propeller");
  plan->blow_rate_kgps = number(e, "blow_rate_kgps").value_or(0.0);
  if (plan->drop_weight) {
    if (!e.Has("drop_weight_kg"))
      e.Fail("drop_weight_kg", "the drop weight's mass (actions.drop_weight is true)");
    plan->drop_weight_kg = *number(e, "drop_weight_kg");
    if (!(plan->drop_weight_kg < vehicle.mass.mass_kg))
      e.Fail("drop_weight_kg", fmt::format("less than the vehicle's mass, {} kg", vehicle.mass.mass_kg));
    plan->drop_weight_position_m = e.Vector3("drop_weight_position_m");
  } else {
    for (const char* k : {"drop_weight_kg", "drop_weight_position_m"})
      if (e.Has(k)) e.Fail(k, "no drop weight unless actions.drop_weight is true");
  }
  e.Finish();
}

}  // namespace

ControllerGains ReadControllerGains(
    const fs::path& folder, const Vehicle& vehicle, ProvenanceMap* provenance) {
  MapReader r = OpenYamlMap(folder / kFile);
  ControllerGains g;
  g.rate_hz = TableNumber(r, "rate_hz");
  std::vector<std::string> modes(vehicle.mode_names.begin(), vehicle.mode_names.end());
  g.mode = r.Choice("mode", modes);
  ProvenanceMap rows;
  g.feedback = ReadMatrix(r, "feedback", true, &rows);
  g.integral = ReadMatrix(r, "integral", false, &rows);
  g.feedforward = ReadMatrix(r, "feedforward", false, &rows);
  g.pitch_correction_rad = TableNumber(r, "pitch_correction_deg") * kRadPerDeg;
  g.virtual_limit_rad = TableNumber(r, "virtual_limit_deg") * kRadPerDeg;
  g.integrator_limit = TableNumber(r, "integrator_limit");

  MapReader speed = r.Sub("speed");
  g.speed_kp_rpm_per_mps = TableNumber(speed, "speed.kp_rpm_per_mps");
  g.speed_ki_rpm_per_m = TableNumber(speed, "speed.ki_rpm_per_m");
  g.speed_kd_rpm_s_per_mps = TableNumber(speed, "speed.kd_rpm_s_per_mps");
  g.speed_integrator_limit_m = TableNumber(speed, "speed.integrator_limit_m");
  speed.Finish();

  MapReader limits = r.Sub("set_point_limits");
  g.depth_rate_limit_mps = TableNumber(limits, "set_point_limits.depth_rate_mps");
  g.heading_rate_limit_radps = TableNumber(limits, "set_point_limits.heading_rate_degps") * kRadPerDeg;
  g.speed_rate_limit_mps2 = TableNumber(limits, "set_point_limits.speed_rate_mps2");
  limits.Finish();
  if (std::optional<MapReader> e = r.OptionalSub("emergency")) ReadEmergency(*e, vehicle, &g.emergency);
  r.Finish();

  std::string why;
  if (!g.IsValid(&why))
    throw InputError(
        r.file(), 0, "", "", "controller gains that pass ControllerGains::IsValid (" + why + ")");
  if (provenance) {
    *provenance = r.provenance();
    provenance->insert(rows.begin(), rows.end());
  }
  return g;
}

ControllerGains ReadControllerGains(const fs::path& folder) {
  return ReadControllerGains(folder, ReadVehicle(folder));
}

}  // namespace simauv
