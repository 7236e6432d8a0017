// simauv derive: estimate a vehicle's hull derivatives and plane lift slopes from geometry.
#include <fmt/core.h>

#include <optional>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "core/units.h"
#include "core/derivative_estimate.h"
#include "missions/input_error.h"
#include "missions/vehicle_reader.h"

namespace simauv::cli {

namespace {

struct DeriveArgs {
  std::string vehicle;
  std::string out;
  bool json = false;
  double stw_mps = 2.0;
  double rho = kSeaWaterDensityKgpm3;
};

int RunDerive(const DeriveArgs& a) {
  // --out is checked (and locked) before the work and written whole or not at all.
  std::optional<RunFolder> run_folder;
  if (!a.out.empty()) run_folder.emplace(a.out);
  const auto folder = ResolveVehicle(a.vehicle);
  const Vehicle v = ReadVehicle(folder);
  const auto geometry = ReadHullGeometry(folder);
  if (!geometry)
    throw InputError((folder / "geometry.yaml").string(), 0, "",
        "no geometry.yaml in the vehicle folder",
        "a hull profile (docs/vehicle_format.md, geometry.yaml)");
  EstimateOptions opt;
  opt.rho_kgpm3 = a.rho;
  opt.stw_mps = a.stw_mps;
  const DerivativeEstimate est = EstimateDerivatives(*geometry, v.planes, opt);
  // The totals as flown (hull, stations, planes with the estimated slopes, ideal fluid), for
  // comparison with a published dimensional set such as Prestero's (2001).
  std::vector<PlaneT<double>> planes = v.planes;
  std::vector<double> rudder, sternplane;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    planes[i].lift_slope_per_rad = est.plane_lift_slope_per_rad[i];
    rudder.push_back(v.mixing[0](static_cast<int>(i), 0));
    sternplane.push_back(v.mixing[0](static_cast<int>(i), 1));
  }
  const std::vector<TotalDerivative> totals =
      TotalDerivatives(est.hull, planes, rudder, sternplane, a.rho, a.stw_mps);
  if (a.json) {
    fmt::print("{}", DerivativeEstimateJson(est, v, a.rho, &totals));
  } else {
    fmt::print("{}: derivatives estimated from geometry (L = {:.3f} m, rho = {:.0f} kg/m3)\n", v.name,
        est.hull.length_m, a.rho);
    fmt::print("{:<8} {:>13}  {}\n", "name", "prime", "method");
    for (int i = 0; i < kNumHullTerms; ++i) {
      const double c = est.hull.prime[i];
      if (c == 0.0) continue;
      const std::string name(kHullTerms[i].name);
      const auto it = est.method.find(name);
      fmt::print("{:<8} {:>13.6g}  {}\n", name, c, it == est.method.end() ? "" : it->second);
    }
    if (est.hull.friction_area_m2 > 0) {
      const auto it = est.method.find("friction_area_m2");
      fmt::print("{:<8} {:>13.6g}  {} (friction_area_m2, m^2; roughness {:g})\n", "friction",
          est.hull.friction_area_m2, it == est.method.end() ? "" : it->second,
          est.hull.friction_roughness);
    }
    for (std::size_t i = 0; i < v.planes.size(); ++i)
      fmt::print("plane {:<16} lift slope {:.3f} /rad (aspect ratio {:.2f})\n", v.planes[i].name,
          est.plane_lift_slope_per_rad[i], v.planes[i].aspect_ratio);
    fmt::print(
        "totals as Prestero (2001) tabulates them (SI, rad; u = {:g} m/s, mixing of mode '{}'):\n",
        a.stw_mps, v.mode_names[0]);
    for (const TotalDerivative& t : totals)
      fmt::print("  {:<7} {:>11.4g}  {}\n", t.name, t.value, t.method);
  }
  if (run_folder) {
    WriteHydrodynamicsYaml(est.hull, est.method, run_folder->staging() / "hydrodynamics.yaml");
    run_folder->Commit();
    if (!a.json) fmt::print("wrote {}\n", (run_folder->out() / "hydrodynamics.yaml").string());
  }
  return kDone;
}

}  // namespace

void RegisterDerive(CLI::App& app, Action* action) {
  auto a = std::make_shared<DeriveArgs>();
  CLI::App* sub = app.add_subcommand(
      "derive", "Estimate hull derivatives and plane lift slopes from the vehicle's geometry.yaml");
  sub->add_option("--vehicle", a->vehicle, "vehicle folder or built-in name")->required();
  sub->add_option("--out", a->out, "output folder: writes OUT/hydrodynamics.yaml");
  sub->add_flag("--json", a->json, "print the estimate as JSON");
  sub->add_option("--speed", a->stw_mps, "speed for Reynolds-number-dependent terms, m/s")
      ->capture_default_str()
      ->check(InRange(StwRange()));
  sub->add_option("--rho", a->rho, "water density, kg/m3")
      ->capture_default_str()
      ->check(InRange(DensityRange()));
  sub->callback([a, action] { *action = [a] { return RunDerive(*a); }; });
}

}  // namespace simauv::cli
