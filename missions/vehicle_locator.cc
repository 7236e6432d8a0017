// Vehicle folder lookup: a path first, then the built-in data folder.
#include "missions/vehicle_locator.h"

#include <algorithm>
#include <cstdlib>
#include <system_error>

namespace simauv {

namespace fs = std::filesystem;

namespace {

// The running executable, from /proc/self/exe (Linux); empty where that does not exist.
fs::path ExecutablePath() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

bool Inside(const fs::path& path, const fs::path& folder) {
  const fs::path rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

fs::path DataDirectory() {
  if (const char* env = std::getenv("SIMAUV_DATA_DIR"); env && *env) return fs::path(env);
  const fs::path exe = ExecutablePath();
  std::error_code ec;
  if (!exe.empty()) {
    const fs::path installed = (exe.parent_path() / SIMAUV_DATA_FROM_BIN).lexically_normal();
    if (fs::is_directory(installed / "vehicles", ec)) return installed;
  }
  const fs::path build = fs::weakly_canonical(fs::path(SIMAUV_BUILD_DIR), ec);
  if (!exe.empty() && Inside(fs::weakly_canonical(exe, ec), build))
    return fs::path(SIMAUV_SOURCE_DATA_DIR);
  return {};
}

std::optional<fs::path> FindVehicleFolder(const std::string& name, const fs::path& base) {
  if (name.empty()) return std::nullopt;
  const fs::path given = base.empty() ? fs::path(name) : base / name;
  if (fs::is_directory(given)) return given;
  const fs::path data = DataDirectory();
  if (data.empty()) return std::nullopt;
  const fs::path builtin = data / "vehicles" / name;
  if (fs::is_directory(builtin)) return builtin;
  return std::nullopt;
}

std::vector<std::string> BuiltinVehicleNames() {
  std::vector<std::string> names;
  std::error_code ec;
  const fs::path data = DataDirectory();
  const fs::path dir = data / "vehicles";
  if (!data.empty() && fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string VehicleExpectation() {
  std::string names;
  for (const std::string& n : BuiltinVehicleNames()) names += (names.empty() ? "" : ", ") + n;
  if (names.empty()) return "a vehicle folder (no built-in vehicles found: set SIMAUV_DATA_DIR)";
  return "a vehicle folder or one of: " + names;
}

}  // namespace simauv
