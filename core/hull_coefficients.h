// The standard-submarine-equation hull derivatives: SNAME names, prime scaling, monomials.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace simauv {

/// Degree of freedom a derivative acts in, in the order of the body wrench [X Y Z K M N].
enum class Dof { kX = 0, kY = 1, kZ = 2, kK = 3, kM = 4, kN = 5 };

/// The velocity monomial a derivative multiplies (u v w p q r are through-water body values).
enum class Monomial {
  kAccel,  // acceleration derivative: enters the added-mass matrix, not the force sum
  kUU,
  kVV,
  kWW,
  kPP,
  kQQ,
  kRR,
  kRP,
  kVR,
  kWQ,
  kPQ,
  kQR,
  kWP,
  kWR,
  kVW,
  kVP,
  kUAbsU,
  kPAbsP,
  kVAbsV,
  kWAbsW,
  kQAbsQ,
  kRAbsR,
  kUAbsW,
  kUStar,  // u^2: asymmetry terms Y*, Z*, K*, M*, N*
  kUV,
  kUW,
  kUP,
  kUQ,
  kUR
};

/// One derivative of the Feldman (1979) form.  The dimensional force is
/// 0.5 rho L^lpow c' monomial, lpow = 2 + (number of angular-rate or time-derivative factors),
/// plus one for moments.  For acceleration terms `accel_index` is the column of the
/// velocity vector [u v w p q r] whose derivative the term multiplies.
struct HullTerm {
  std::string_view name;
  Dof dof;
  Monomial monomial;
  int lpow;
  int accel_index;  // -1 unless monomial == kAccel
};

// Index constants into HullCoefficients::prime, in the order of kHullTerms.
// clang-format off
inline constexpr std::array<HullTerm, 78> kHullTerms = {{
  // Added mass (14): the acceleration derivatives.
  {"Xudot", Dof::kX, Monomial::kAccel, 3, 0},
  {"Yvdot", Dof::kY, Monomial::kAccel, 3, 1},
  {"Ypdot", Dof::kY, Monomial::kAccel, 4, 3},
  {"Yrdot", Dof::kY, Monomial::kAccel, 4, 5},
  {"Zwdot", Dof::kZ, Monomial::kAccel, 3, 2},
  {"Zqdot", Dof::kZ, Monomial::kAccel, 4, 4},
  {"Kvdot", Dof::kK, Monomial::kAccel, 4, 1},
  {"Kpdot", Dof::kK, Monomial::kAccel, 5, 3},
  {"Krdot", Dof::kK, Monomial::kAccel, 5, 5},
  {"Mwdot", Dof::kM, Monomial::kAccel, 4, 2},
  {"Mqdot", Dof::kM, Monomial::kAccel, 5, 4},
  {"Nvdot", Dof::kN, Monomial::kAccel, 4, 1},
  {"Npdot", Dof::kN, Monomial::kAccel, 5, 3},
  {"Nrdot", Dof::kN, Monomial::kAccel, 5, 5},
  // Axial force (9).
  {"Xuu",  Dof::kX, Monomial::kUAbsU, 2, -1},
  {"Xvv",  Dof::kX, Monomial::kVV, 2, -1},
  {"Xww",  Dof::kX, Monomial::kWW, 2, -1},
  {"Xqq",  Dof::kX, Monomial::kQQ, 4, -1},
  {"Xrr",  Dof::kX, Monomial::kRR, 4, -1},
  {"Xpp",  Dof::kX, Monomial::kPP, 4, -1},
  {"Xrp",  Dof::kX, Monomial::kRP, 4, -1},
  {"Xvr",  Dof::kX, Monomial::kVR, 3, -1},
  {"Xwq",  Dof::kX, Monomial::kWQ, 3, -1},
  // Lateral force (12).
  {"Ystar", Dof::kY, Monomial::kUStar, 2, -1},
  {"Yv",    Dof::kY, Monomial::kUV, 2, -1},
  {"Yr",    Dof::kY, Monomial::kUR, 3, -1},
  {"Yp",    Dof::kY, Monomial::kUP, 3, -1},
  {"Yvw",   Dof::kY, Monomial::kVW, 2, -1},
  {"Ywp",   Dof::kY, Monomial::kWP, 3, -1},
  {"Ywr",   Dof::kY, Monomial::kWR, 3, -1},
  {"Ypq",   Dof::kY, Monomial::kPQ, 4, -1},
  {"Yqr",   Dof::kY, Monomial::kQR, 4, -1},
  {"Yvabsv", Dof::kY, Monomial::kVAbsV, 2, -1},
  {"Yrabsr", Dof::kY, Monomial::kRAbsR, 4, -1},
  {"Ypabsp", Dof::kY, Monomial::kPAbsP, 4, -1},
  // Normal force (12).
  {"Zstar", Dof::kZ, Monomial::kUStar, 2, -1},
  {"Zw",    Dof::kZ, Monomial::kUW, 2, -1},
  {"Zq",    Dof::kZ, Monomial::kUQ, 3, -1},
  {"Zabsw", Dof::kZ, Monomial::kUAbsW, 2, -1},
  {"Zvv",   Dof::kZ, Monomial::kVV, 2, -1},
  {"Zvp",   Dof::kZ, Monomial::kVP, 3, -1},
  {"Zvr",   Dof::kZ, Monomial::kVR, 3, -1},
  {"Zpp",   Dof::kZ, Monomial::kPP, 4, -1},
  {"Zrr",   Dof::kZ, Monomial::kRR, 4, -1},
  {"Zrp",   Dof::kZ, Monomial::kRP, 4, -1},
  {"Zwabsw", Dof::kZ, Monomial::kWAbsW, 2, -1},
  {"Zqabsq", Dof::kZ, Monomial::kQAbsQ, 4, -1},
  // Roll moment (10).
  {"Kstar", Dof::kK, Monomial::kUStar, 3, -1},
  {"Kv",    Dof::kK, Monomial::kUV, 3, -1},
  {"Kp",    Dof::kK, Monomial::kUP, 4, -1},
  {"Kr",    Dof::kK, Monomial::kUR, 4, -1},
  {"Kvw",   Dof::kK, Monomial::kVW, 3, -1},
  {"Kwp",   Dof::kK, Monomial::kWP, 4, -1},
  {"Kwr",   Dof::kK, Monomial::kWR, 4, -1},
  {"Kpq",   Dof::kK, Monomial::kPQ, 5, -1},
  {"Kqr",   Dof::kK, Monomial::kQR, 5, -1},
  {"Kpabsp", Dof::kK, Monomial::kPAbsP, 5, -1},
  // Pitch moment (10).
  {"Mstar", Dof::kM, Monomial::kUStar, 3, -1},
  {"Mw",    Dof::kM, Monomial::kUW, 3, -1},
  {"Mq",    Dof::kM, Monomial::kUQ, 4, -1},
  {"Mabsw", Dof::kM, Monomial::kUAbsW, 3, -1},
  {"Mvv",   Dof::kM, Monomial::kVV, 3, -1},
  {"Mvp",   Dof::kM, Monomial::kVP, 4, -1},
  {"Mpp",   Dof::kM, Monomial::kPP, 5, -1},
  {"Mrr",   Dof::kM, Monomial::kRR, 5, -1},
  {"Mwabsw", Dof::kM, Monomial::kWAbsW, 3, -1},
  {"Mqabsq", Dof::kM, Monomial::kQAbsQ, 5, -1},
  // Yaw moment (11).
  {"Nstar", Dof::kN, Monomial::kUStar, 3, -1},
  {"Nv",    Dof::kN, Monomial::kUV, 3, -1},
  {"Nr",    Dof::kN, Monomial::kUR, 4, -1},
  {"Np",    Dof::kN, Monomial::kUP, 4, -1},
  {"Nvw",   Dof::kN, Monomial::kVW, 3, -1},
  {"Nwp",   Dof::kN, Monomial::kWP, 4, -1},
  {"Nwr",   Dof::kN, Monomial::kWR, 4, -1},
  {"Npq",   Dof::kN, Monomial::kPQ, 5, -1},
  {"Nqr",   Dof::kN, Monomial::kQR, 5, -1},
  {"Nvabsv", Dof::kN, Monomial::kVAbsV, 3, -1},
  {"Nrabsr", Dof::kN, Monomial::kRAbsR, 5, -1},
}};
// clang-format on

inline constexpr int kNumHullTerms = static_cast<int>(kHullTerms.size());

/// Index of the named derivative in kHullTerms, or nullopt if the name is not a known one.
constexpr std::optional<int> HullTermIndex(std::string_view name) {
  for (int i = 0; i < kNumHullTerms; ++i) {
    if (kHullTerms[i].name == name) return i;
  }
  return std::nullopt;
}

/// Index of a name known at compile time; fails to compile for an unknown name.
consteval int HullIdx(std::string_view name) {
  for (int i = 0; i < kNumHullTerms; ++i) {
    if (kHullTerms[i].name == name) return i;
  }
  throw "unknown hull derivative";
}

/// The monomial's value for body velocities nu = [u v w p q r] (through the water).
template <typename T>
T EvalMonomial(Monomial m, const T& u, const T& v, const T& w, const T& p, const T& q, const T& r) {
  using std::abs;
  switch (m) {
    case Monomial::kUU:
      return u * u;
    case Monomial::kVV:
      return v * v;
    case Monomial::kWW:
      return w * w;
    case Monomial::kPP:
      return p * p;
    case Monomial::kQQ:
      return q * q;
    case Monomial::kRR:
      return r * r;
    case Monomial::kRP:
      return r * p;
    case Monomial::kVR:
      return v * r;
    case Monomial::kWQ:
      return w * q;
    case Monomial::kPQ:
      return p * q;
    case Monomial::kQR:
      return q * r;
    case Monomial::kWP:
      return w * p;
    case Monomial::kWR:
      return w * r;
    case Monomial::kVW:
      return v * w;
    case Monomial::kVP:
      return v * p;
    case Monomial::kUAbsU:
      return u * abs(u);
    case Monomial::kPAbsP:
      return p * abs(p);
    case Monomial::kVAbsV:
      return v * abs(v);
    case Monomial::kWAbsW:
      return w * abs(w);
    case Monomial::kQAbsQ:
      return q * abs(q);
    case Monomial::kRAbsR:
      return r * abs(r);
    case Monomial::kUAbsW:
      return u * abs(w);
    case Monomial::kUStar:
      return u * u;
    case Monomial::kUV:
      return u * v;
    case Monomial::kUW:
      return u * w;
    case Monomial::kUP:
      return u * p;
    case Monomial::kUQ:
      return u * q;
    case Monomial::kUR:
      return u * r;
    case Monomial::kAccel:
      break;
  }
  return T(0.0);
}

}  // namespace simauv
