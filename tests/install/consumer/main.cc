// Trims the installed Theseus at 2 m/s through the water and prints the propeller rpm.
#include <cstdio>
#include <filesystem>

#include "core/trim.h"
#include "core/vehicle.h"
#include "missions/vehicle_reader.h"

int main() {
  const std::filesystem::path theseus =
      std::filesystem::path(SIMAUV_INSTALLED_DATA_DIR) / "vehicles" / "theseus";
  const simauv::Vehicle vehicle = simauv::ReadVehicle(theseus);
  simauv::TrimOptions options;
  options.stw_mps = 2.0;
  options.depth_m = 50.0;
  const simauv::TrimResult trim = simauv::SolveTrim(vehicle, simauv::Environment{}, options);
  if (!trim.converged) {
    std::fprintf(stderr, "trim failed: %s\n", trim.message.c_str());
    return 3;
  }
  std::printf("rpm %.6f\n", trim.rpm);
  return 0;
}
