// Empirical estimate of the hull derivatives and plane lift slopes from geometry.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/vehicle.h"

namespace simauv {

/// Axisymmetric hull profile in the body frame (origin at the body reference point).
struct HullGeometry {
  std::vector<double> x_m;              ///< stations, strictly monotonic (nose first or tail first)
  std::vector<double> diameter_m;       ///< local diameter at each station, >= 0
  double length_m = 0;                  ///< reference length L for the primes (overall length)
  double crossflow_cd = 1.1;            ///< 2-D crossflow drag coefficient of a hull section
  double axial_cd = -1;                 ///< if > 0, overrides Hoerner's axial drag estimate
  double roughness_allowance = 0.0004;  ///< added to ITTC-57 Cf (appendages, roughness)
};

/// Options of the estimate.
struct EstimateOptions {
  double rho_kgpm3 = kSeaWaterDensityKgpm3;
  double stw_mps = 2.0;  ///< speed at which Reynolds-dependent terms are taken
  double nu_m2ps = kSeaWaterKinematicViscosityM2ps;  ///< kinematic viscosity (15 C seawater)
  /// Roll inertia of the vehicle (kg m^2).  Used only when no plane spans the hull: then
  /// Kpdot = -0.3 Ixx (Fossen, PythonVehicleSimulator torpedo.py).  0: Kpdot stays zero.
  double ixx_kgm2 = 0.0;
};

/// Lamb's (1932) added-mass coefficients of a prolate spheroid: X_udot = -k1 m,
/// Y_vdot = Z_wdot = -k2 m, M_qdot = N_rdot = -k_prime I_y (m, I_y of the displaced fluid).
struct LambAddedMass {
  double k1 = 0;
  double k2 = 0;
  double k_prime = 0;
};

/// Lamb's k1, k2, k' for the prolate spheroid of length `length_m` (2a) and diameter
/// `diameter_m` (2b), docs: shared/reference/hydrodynamics.md section 2.
/// Throws std::invalid_argument unless 0 < diameter_m < length_m.
LambAddedMass LambCoefficients(double length_m, double diameter_m);

/// Lift slope (per rad) of one plane on the hull: DATCOM-style
/// c_La = [1/(2 pi a0) + 1/(pi AR_e)]^-1 with a0 = 0.9 and AR_e = 2 AR, the hull acting as
/// a reflection plane.  `aspect_ratio` is the geometric span^2 / area of the exposed panel.
/// Throws std::invalid_argument unless aspect_ratio > 0.
double PlaneLiftSlope(double aspect_ratio);

/// Pure-motion values of a hull's crossflow-drag integral (core/hull_forces.h,
/// CrossflowDragWrench, trapezoid rule), dimensional SI, as a Prestero-style derivative set
/// would list them: Y = Yvv v|v|, M = Mww w|w|, Y = Yrr r|r|, M = Mqq q|q|.  By axisymmetry
/// Zww = Yvv, Nvv = -Mww, Zqq = -Yrr, Nrr = Mqq.
struct CrossflowIntegrals {
  double Yvv_kgpm = 0;  ///< -1/2 rho int cd D dx
  double Mww_kg = 0;    ///< +1/2 rho int cd D x dx
  double Yrr_kgm = 0;   ///< -1/2 rho int cd D x|x| dx
  double Mqq_kgm2 = 0;  ///< -1/2 rho int cd D |x|^3 dx
};
/// Integrates `hull`'s stations (station_x_m, station_diameter_m, station_cd,
/// crossflow_scale) at density `rho_kgpm3`.
CrossflowIntegrals IntegrateCrossflow(const HullT<double>& hull, double rho_kgpm3);

/// Geometry and intermediate numbers of an estimate (SI), for reports and notes.
struct EstimateDiagnostics {
  double profile_length_m = 0;  ///< extent of the stations
  double max_diameter_m = 0;
  double nose_x_m = 0;           ///< largest station x (the nose end)
  double volume_m3 = 0;          ///< int pi R^2 dx of the piecewise-linear profile
  double centroid_x_m = 0;       ///< volume centroid: the envelope's centre of buoyancy
  double wetted_area_m2 = 0;     ///< 2 pi int R sqrt(1 + R'^2) dx
  double frontal_area_m2 = 0;    ///< pi D_max^2 / 4
  LambAddedMass lamb;            ///< of the spheroid with the profile's length and D_max
  double reynolds = 0;           ///< U l / nu on the profile length
  double friction_cf = 0;        ///< ITTC-57 + roughness allowance
  double form_factor = 0;        ///< Hoerner 1 + 60 (d/l)^3 + 0.0025 (l/d)
  double axial_cd = 0;           ///< axial drag coefficient on the frontal area
  double body_lift_per_rad = 0;  ///< Hoerner c_ydbeta on d^2, per rad
  double body_lift_cp_x_m = 0;   ///< body-lift centre of pressure, 0.65 l aft of the nose
  /// Dimensional added-mass integrals of the strip theory (kg, kg m, kg m^2):
  /// heave section added mass m_h, sway m_s, roll inertia m_p per unit length.
  double int_mh = 0, int_x_mh = 0, int_x2_mh = 0;
  double int_ms = 0, int_x_ms = 0, int_x2_ms = 0;
  double int_mp = 0;
};

/// The estimate: a hull whose derivatives are primes per core/hull_coefficients.h, each
/// plane's lift slope, and for every nonzero coefficient the method that gave it.
struct DerivativeEstimate {
  HullT<double> hull;
  std::vector<double> plane_lift_slope_per_rad;  ///< in the order of `planes`
  /// Coefficient name (SNAME, as in kHullTerms) -> method note, for every nonzero derivative
  /// and for the deliberate zeros (rate derivatives, crossflow quadratics, notes starting
  /// "zero:"); also "crossflow" for the stations and "lift_slope:<plane name>".
  std::map<std::string, std::string> method;
  EstimateDiagnostics diagnostics;
};

/// Estimates the bare-hull derivatives (added mass by strip theory, axial friction drag by
/// ITTC-57 x Hoerner's form factor on the wetted area, as the speed-dependent friction model
/// of HullT unless geometry.axial_cd is given (then a constant Xuu), viscous body lift and its
/// rate derivatives Zq, Mq, Yr, Nr at the local crossflow of its centre of pressure, crossflow
/// drag stations) and each plane's lift slope (DATCOM-style
/// with the hull as reflection plane).  The plane geometry is read from `planes`
/// (position, dihedral, area, aspect ratio); their lift slope fields are ignored.
/// Each plane is a panel of span b = sqrt(AR S) and chord S / b, its chord from 1/4 chord
/// ahead of position_m to 3/4 chord behind (position_m is the centre of pressure), root on
/// the hull at the local radius.  The velocity derivatives exclude the Kirchhoff coupling
/// (the dynamics derive it from M_A) and the planes (modelled one by one); the crossflow
/// stations are the profile stations in increasing x.
/// Throws std::invalid_argument, naming the field and value, on malformed geometry
/// (unequal lists, fewer than 2 stations, negative or non-finite diameter, non-monotonic x,
/// L <= 0), planes (area or aspect ratio <= 0) or options (rho, speed, nu <= 0).
DerivativeEstimate EstimateDerivatives(const HullGeometry& geometry,
    const std::vector<PlaneT<double>>& planes, const EstimateOptions& options);

/// One derivative of a Prestero-style (2001) dimensional set: the total the model exerts as
/// the dynamics fly it (hull terms, crossflow stations, planes, ideal-fluid coupling).
struct TotalDerivative {
  std::string name;    ///< Prestero's name, e.g. "M_uq", "Y_uudr", "Z_wdot"
  double value = 0;    ///< SI: kg, kg m, kg m^2, kg/m, ... (force = value x monomial)
  std::string method;  ///< how it was taken from the model
};

/// The totals of a hull and its planes as Prestero (2001) tabulates them (SI, angles in
/// rad), for comparison with a published set.  Every term is taken from the force
/// functions the dynamics integrate (core/hull_forces.h, core/hydroplanes.h):
///  * acceleration terms: -M_A entries;
///  * u x terms (Y_uv, Z_uw, M_uw, N_uv, Y_ur, Z_uq, M_uq, N_ur): central differences of the
///    hull derivative terms + planes - C_A(nu) nu at surge speed `u_mps`, divided by u;
///  * fin terms (Y_uudr, Z_uuds, M_uuds, N_uudr): central differences in the virtual rudder
///    and sternplane commands (`rudder_mix`, `sternplane_mix`: deflection of each plane per
///    unit command, a column of the vehicle's mixing), divided by u^2;
///  * quadratic terms (Y_vv, Z_ww, M_ww, N_vv, Y_rr, Z_qq, M_qq, N_rr, K_pp): the pure motion
///    at unit speed and u = 0: crossflow stations and quadratic hull terms + planes;
///  * ideal-fluid products (X_wq, X_qq, X_vr, X_rr, Y_wp, Y_pq, Z_vp, Z_rp, M_vp, M_rp, N_wp,
///    N_pq): mixed differences of -C_A(nu) nu;
///  * X_uu: the hull's axial drag at `u_mps` (friction model or Xuu) / u^2, planes excluded.
/// Throws std::invalid_argument if a mixing column's length differs from planes.size() or
/// u_mps <= 0.
std::vector<TotalDerivative> TotalDerivatives(const HullT<double>& hull,
    const std::vector<PlaneT<double>>& planes, const std::vector<double>& rudder_mix,
    const std::vector<double>& sternplane_mix, double rho_kgpm3, double u_mps,
    double nu_m2ps = kSeaWaterKinematicViscosityM2ps);

}  // namespace simauv
