// Shared pieces of the subcommands.
#include "cli/command.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/core.h>

#include <cstdio>
#include <exception>

#include "missions/input_error.h"
#include "missions/io_error.h"
#include "missions/quantity_reader.h"
#include "missions/stop_request.h"
#include "missions/vehicle_locator.h"

namespace simauv::cli {

int RunAction(const Action& action) {
  auto report = [](const char* kind, const std::exception& e, int code) {
    fmt::print(stderr, "simauv: {}: {}\n", kind, e.what());
    return code;
  };
  try {
    return action ? action() : kBadInput;
  } catch (const Interrupted& e) {
    fmt::print(stderr, "simauv: {}\n", e.what());
    return 128 + e.signal_number();
  } catch (const InputError& e) {
    return report("bad input", e, kBadInput);
  } catch (const std::invalid_argument& e) {
    return report("bad input", e, kBadInput);
  } catch (const NumericalFailure& e) {
    return report("numerical failure", e, kNumericalFailure);
  } catch (const IoError& e) {
    return report("I/O error", e, kIoError);
  } catch (const std::filesystem::filesystem_error& e) {
    return report("I/O error", e, kIoError);
  } catch (const std::exception& e) {
    fmt::print(stderr,
        "simauv: internal error: {}\nThis is a bug in simauv: please report it with the command line.\n",
        e.what());
    return kInternalError;
  }
}

namespace {

// "--name" for every long name of every option of `app` (help and version included).
std::vector<std::string> FlagNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options()) {
    for (const std::string& n : opt->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : opt->get_snames()) names.push_back("-" + n);
  }
  return names;
}

// The flag part of "--speed=2".
std::string FlagOf(const std::string& arg) { return arg.substr(0, arg.find('=')); }

}  // namespace

std::string Suggestions(const CLI::App& app) {
  std::string out;
  std::vector<const CLI::App*> given;
  for (const CLI::App* sub : app.get_subcommands()) given.push_back(sub);
  for (const CLI::App* sub : given) {
    const std::vector<std::string> names = FlagNames(*sub);
    for (const std::string& arg : sub->remaining(false)) {
      if (arg.size() < 2 || arg[0] != '-') continue;
      const std::string nearest = NearestName(FlagOf(arg), names);
      if (!nearest.empty())
        out += fmt::format(
            "simauv {}: unknown flag '{}': did you mean '{}'?\n", sub->get_name(), FlagOf(arg), nearest);
    }
  }
  std::vector<std::string> subcommands;
  for (const CLI::App* sub : app.get_subcommands({})) subcommands.push_back(sub->get_name());
  const std::vector<std::string> top_flags = FlagNames(app);
  for (const std::string& arg : app.remaining(false)) {
    const bool flag = arg.size() >= 2 && arg[0] == '-';
    const std::string nearest = NearestName(flag ? FlagOf(arg) : arg, flag ? top_flags : subcommands);
    if (nearest.empty() && !flag && given.empty()) {
      std::string known;
      for (const std::string& s : subcommands) known += (known.empty() ? "" : ", ") + s;
      out += fmt::format("simauv: unknown subcommand '{}': expected one of {}\n", arg, known);
      break;
    }
    if (nearest.empty() && flag && given.empty()) {
      out += fmt::format("simauv: unknown flag '{}' (see simauv --help)\n", FlagOf(arg));
      continue;
    }
    if (nearest.empty()) continue;
    out += flag ? fmt::format("simauv: unknown flag '{}': did you mean '{}'?\n", FlagOf(arg), nearest)
                : fmt::format("simauv: unknown subcommand '{}': did you mean '{}'?\n", arg, nearest);
    if (!given.empty() || !flag) break;  // a mistyped subcommand: the rest are its arguments
  }
  return out;
}

std::string BuiltinVehiclesFooter() {
  const std::vector<std::string> names = BuiltinVehicleNames();
  if (names.empty())
    return "Built-in vehicles: none found (set SIMAUV_DATA_DIR to a data folder with vehicles/).";
  // A folder without vehicle.yaml (e.g. geometry, hydrodynamics, planes and control only)
  // serves `derive`, but cannot be flown: it is not listed as a vehicle.
  const std::filesystem::path dir = DataDirectory() / "vehicles";
  std::string list, partial;
  for (const std::string& n : names) {
    std::string& into = std::filesystem::is_regular_file(dir / n / "vehicle.yaml") ? list : partial;
    into += (into.empty() ? "" : ", ") + n;
  }
  std::string out = "Built-in vehicles (--vehicle NAME): " + (list.empty() ? "none" : list);
  if (!partial.empty())
    out += "\n  partial folders (derive only: no vehicle.yaml, cannot be flown): " + partial;
  return out + "\n  in " + dir.string();
}

std::filesystem::path ResolveVehicle(const std::string& arg) {
  if (std::optional<std::filesystem::path> folder = FindVehicleFolder(arg)) return *folder;
  throw InputError("--vehicle", 0, "", "'" + arg + "' is neither a folder nor a built-in vehicle",
      VehicleExpectation());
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
      throw InputError(option, 0, "", "'" + s + "' in '" + text + "'",
          "a number, a list a,b,c or a range first:last:step");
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
      throw InputError(
          option, 0, "", "'" + item + "'", "a range first:last:step with last >= first and step > 0");
    const long n = std::lround(std::floor((b - a) / h + 1e-9));
    if (n > 10000) throw InputError(option, 0, "", "'" + item + "'", "at most 10000 values");
    for (long i = 0; i <= n; ++i) out.push_back(a + i * h);
  }
  if (out.empty())
    throw InputError(option, 0, "", "empty value", "a number, a list a,b,c or a range first:last:step");
  return out;
}

}  // namespace simauv::cli
