// Reads sensors.yaml section by section, each number by its quantity-table row.
#include "missions/sensor_reader.h"

#include <map>
#include <string>
#include <vector>

#include "core/quantity_table.h"
#include "missions/input_error.h"

namespace simauv {

namespace fs = std::filesystem;

bool HasSensorsFile(const fs::path& folder) { return fs::exists(folder / "sensors.yaml"); }

SensorSpec ReadSensors(const fs::path& folder, ProvenanceMap* provenance) {
  MapReader r = OpenYamlMap(folder / "sensors.yaml");
  SensorSpec spec;
  // The table's rows by section, in table order.
  std::vector<std::string> sections;
  std::map<std::string, std::vector<const QuantityRow*>> rows;
  for (const QuantityRow& q : SensorQuantityRows()) {
    const std::string section = q.key.substr(0, q.key.find('.'));
    if (rows.find(section) == rows.end()) sections.push_back(section);
    rows[section].push_back(&q);
  }
  for (const std::string& section : sections) {
    const bool required = section == "attitude" || section == "dvl";
    std::optional<MapReader> sub;
    if (required) sub.emplace(r.Sub(section));
    else sub = r.OptionalSub(section);
    if (!sub) continue;
    for (const QuantityRow* q : rows[section]) {
      const std::string leaf = q->key.substr(q->key.find('.') + 1);
      SensorRef(spec, *q) = sub->Number(leaf, q->range, q->why) / q->file_factor;
    }
    sub->Finish();
  }
  r.Finish();
  std::string why;
  if (!spec.IsValid(&why))
    throw InputError(r.file(), 0, "", "", "sensor figures that pass SensorSpec::IsValid (" + why + ")");
  if (provenance) *provenance = r.provenance();
  return spec;
}

}  // namespace simauv
