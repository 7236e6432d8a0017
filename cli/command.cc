// Shared pieces of the subcommands.
#include "cli/command.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "missions/input_error.h"
#include "missions/vehicle_locator.h"

namespace simauv::cli {

std::filesystem::path ResolveVehicle(const std::string& arg) {
  if (std::optional<std::filesystem::path> folder = FindVehicleFolder(arg)) return *folder;
  throw InputError("--vehicle", 0, "", "'" + arg + "' is neither a folder nor a built-in vehicle", VehicleExpectation());
}

std::vector<double> ParseValueList(const std::string& text, const std::string& option) {
  auto number = [&](const std::string& s) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || !std::isfinite(v))
      throw InputError(option, 0, "", "'" + s + "' in '" + text + "'", "a number, a list a,b,c or a range first:last:step");
    return v;
  };
  // Comma-separated items, each a number or a range first:last:step.
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.find(':') == std::string::npos) {
      out.push_back(number(item));
      continue;
    }
    std::vector<std::string> parts;
    std::stringstream ss(item);
    std::string p;
    while (std::getline(ss, p, ':')) parts.push_back(p);
    if (parts.size() != 3) throw InputError(option, 0, "", "'" + item + "'", "a range first:last:step");
    const double a = number(parts[0]), b = number(parts[1]), h = number(parts[2]);
    if (!(h > 0) || b < a)
      throw InputError(option, 0, "", "'" + item + "'", "a range first:last:step with last >= first and step > 0");
    const long n = std::lround(std::floor((b - a) / h + 1e-9));
    if (n > 10000) throw InputError(option, 0, "", "'" + item + "'", "at most 10000 values");
    for (long i = 0; i <= n; ++i) out.push_back(a + i * h);
  }
  if (out.empty()) throw InputError(option, 0, "", "empty value", "a number, a list a,b,c or a range first:last:step");
  return out;
}

}  // namespace simauv::cli
