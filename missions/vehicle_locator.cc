// Vehicle folder lookup: a path first, then the built-in data folder.
#include "missions/vehicle_locator.h"

#include <algorithm>
#include <cstdlib>

namespace simauv {

namespace fs = std::filesystem;

fs::path DataDirectory() {
  const char* env = std::getenv("SIMAUV_DATA_DIR");
  return env && *env ? fs::path(env) : fs::path(SIMAUV_DATA_DIR);
}

std::optional<fs::path> FindVehicleFolder(const std::string& name, const fs::path& base) {
  if (name.empty()) return std::nullopt;
  const fs::path given = base.empty() ? fs::path(name) : base / name;
  if (fs::is_directory(given)) return given;
  const fs::path builtin = DataDirectory() / "vehicles" / name;
  if (fs::is_directory(builtin)) return builtin;
  return std::nullopt;
}

std::vector<std::string> BuiltinVehicleNames() {
  std::vector<std::string> names;
  std::error_code ec;
  const fs::path dir = DataDirectory() / "vehicles";
  if (fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string VehicleExpectation() {
  std::string names;
  for (const std::string& n : BuiltinVehicleNames()) names += (names.empty() ? "" : ", ") + n;
  return "a vehicle folder or one of: " + names;
}

}  // namespace simauv
