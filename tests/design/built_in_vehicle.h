// A built-in vehicle folder and its control file, read as the design tests use them.
#pragma once

#include <filesystem>
#include <string>

#include "core/controller.h"
#include "core/vehicle.h"
#include "missions/control_reader.h"
#include "missions/vehicle_reader.h"

namespace simauv::design {

struct Loaded {
  Vehicle vehicle;
  ControllerGains gains;
};

inline Loaded Load(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::path(SIMAUV_DATA_DIR) / "vehicles" / name;
  Loaded l{ReadVehicle(folder), {}};
  l.gains = ReadControllerGains(folder, l.vehicle);
  return l;
}

}  // namespace simauv::design
