// Where a vehicle named in a mission file or on the command line lives: a folder or a built-in name.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace simauv {

/// The data folder (vehicles/, reference/, trials/), first found of:
///  1. $SIMAUV_DATA_DIR if set and non-empty (so a user can always point at other data);
///  2. the installed share/simauv beside the running executable (bin/../share/simauv, from
///     /proc/self/exe), if it holds vehicles/;
///  3. the source tree's data/ (compiled in), only for an executable inside the build tree.
/// Empty if none applies (an installed library linked into another program: that program
/// passes folders, or sets SIMAUV_DATA_DIR, e.g. to the package's simauv_DATA_DIR).
std::filesystem::path DataDirectory();

/// The vehicle folder `name` stands for: `base / name` if that is a folder (`base` empty:
/// the working directory), else the built-in `DataDirectory() / "vehicles" / name`; nullopt
/// if neither exists.  Callers throw InputError with their own file and key.
std::optional<std::filesystem::path> FindVehicleFolder(
    const std::string& name, const std::filesystem::path& base = {});

/// The built-in vehicle names (folders of DataDirectory() / "vehicles"), sorted.
std::vector<std::string> BuiltinVehicleNames();

/// "a vehicle folder or one of: remus100, theseus", for InputError expectations.
std::string VehicleExpectation();

}  // namespace simauv
