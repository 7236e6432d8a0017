// CVODE integration of the vehicle dynamics.
#include "core/simulator.h"

#include "core/dual.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <cvode/cvode_ls.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace simauv {

const char* JacobianMethodName(JacobianMethod m) {
  return m == JacobianMethod::kExact ? "exact" : "differences";
}

bool IntegratorOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(relative_tolerance > 0 && relative_tolerance < 0.1))
    return fail("relative_tolerance must be in (0, 0.1)");
  for (double a : {abs_tol_velocity, abs_tol_position, abs_tol_quaternion, abs_tol_actuator,
           abs_tol_tank, abs_tol_energy}) {
    if (!(a > 0)) return fail("absolute tolerances must be positive");
  }
  if (!(max_step_s > 0)) return fail("max_step_s must be positive");
  if (max_steps_per_call < 1) return fail("max_steps_per_call must be at least 1");
  return true;
}

namespace {

// The mass model (combined mass, added mass, the factored 6 x 6 mass matrix) kept while the
// tank fills and the payload stay exactly the same: they change only during ballast moves
// and payload drops, so the Alert mission refactors it in a few per cent of its calls.
// Equal inputs give the same factors, so the right-hand side is bit for bit the same.
struct MassCache {
  bool valid = false;
  double fore_kg = 0, aft_kg = 0, payload_kg = 0;
  MassModel<double> model;

  const MassModel<double>& At(const Vehicle& v, double rho, double fore, double aft, double payload) {
    if (!valid || fore != fore_kg || aft != aft_kg || payload != payload_kg) {
      // The added mass and the planes' constants depend on neither: kept (bit for bit the
      // same numbers), the combined mass and the factors rebuilt.
      if (valid) {
        UpdateMassModel<double>(&model, v, fore, aft, payload);
      } else {
        model = MassModelAt<double>(v, rho, fore, aft, payload);
      }
      fore_kg = fore;
      aft_kg = aft;
      payload_kg = payload;
      valid = true;
    }
    return model;
  }
};

// The exact Jacobian's inputs: the vehicle with its refittable parameters as dual numbers
// (a constant conversion, kept until the vehicle changes).
using JacobianDual = Dual<StateIndex::kSize>;

struct DualVehicleCache {
  bool valid = false;
  VehicleT<JacobianDual> vehicle;

  const VehicleT<JacobianDual>& Of(const Vehicle& v) {
    if (!valid) {
      vehicle = v.Cast<JacobianDual>();
      valid = true;
    }
    return vehicle;
  }
};

struct RhsData {
  const Vehicle* vehicle = nullptr;
  const Environment* env = nullptr;
  const ActuatorCommand* command = nullptr;
  MassCache* mass = nullptr;
  DualVehicleCache* dual = nullptr;
  double relative_tolerance = 0;    // for ErrorWeights
  const double* abs_tol = nullptr;  // StateIndex::kSize entries
};

}  // namespace

struct Integrator::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  std::string last_error;
  bool initialised = false;
  MassCache mass;
  DualVehicleCache dual;
  // CVODE's user data, set once: it hands the same pointer to the error-weight function
  // (ErrorWeights), which it keeps from the first step after every (re)initialisation.
  RhsData data;

  ~Impl() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (abstol) N_VDestroy(abstol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {

int Rhs(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* d = static_cast<const RhsData*>(user_data);
  using I = StateIndex;
  Eigen::Map<const StateVector<double>> x(N_VGetArrayPointer(y));
  const MassModel<double>& mm = d->mass->At(
      *d->vehicle, d->env->rho_kgpm3, x(I::kFore), x(I::kAft), PayloadOf(*d->vehicle, *d->command));
  // A tide: the current at this time (StateDerivative reads current_N_mps).
  const StateVector<double> xd =
      d->env->HasCurrentRate()
          ? StateDerivative<double>(*d->vehicle, d->env->AtTime(t), x, *d->command, mm)
          : StateDerivative<double>(*d->vehicle, *d->env, x, *d->command, mm);
  if (!xd.allFinite()) return 1;  // recoverable: CVODE retries with a smaller step
  Eigen::Map<StateVector<double>>(N_VGetArrayPointer(ydot)) = xd;
  return 0;
}

// CVODE's error weights w_i = 1 / (rtol |y_i| + atol_i) (CVodeWFtolerances), in one pass:
// CVODE's own (cvEwtSetSV, for CVodeSVtolerances) makes four passes through the vector
// operations (|y|, the linear sum, the minimum, the inverse) at every step, 3 % of the
// Alert mission.  The same operations in the same order, so bit for bit the same weights;
// a tolerance rtol |y_i| + atol_i that is not positive fails as CVODE's does (-1: CVODE
// stops), and so does a NaN one (CVODE's minimum test would let a NaN through).
int ErrorWeights(N_Vector y, N_Vector ewt, void* user_data) {
  const auto* d = static_cast<const RhsData*>(user_data);
  const double* yd = N_VGetArrayPointer(y);
  double* w = N_VGetArrayPointer(ewt);
  for (int i = 0; i < StateIndex::kSize; ++i) {
    const double tol = d->relative_tolerance * std::fabs(yd[i]) + d->abs_tol[i];
    if (!(tol > 0)) return -1;
    w[i] = 1.0 / tol;
  }
  return 0;
}

// The exact Jacobian J = df/dx (CVodeSetJacFn): the same right-hand side as Rhs, evaluated
// once on dual numbers seeded with the identity (x_i = y_i + eps_i), so column j of J is
// the eps_j part of f.  The tank fills are duals too, so the mass model's dependence on
// them is differentiated with the rest.  The saturations and branches (tank rate limits,
// |.|, the free surface) take the derivative of the branch the state is on, as the
// integrator's right-hand side does; tests/core/simulator_test.cc compares it with central
// differences.
// Column-major into J (34 x 34); false if an entry is not finite.
bool JacobianInto(const VehicleT<JacobianDual>& v, const Vehicle& vd, const Environment& env_t,
    const double* y, const ActuatorCommand& cmd, double* J) {
  using I = StateIndex;
  StateVector<JacobianDual> x;
  for (int i = 0; i < I::kSize; ++i) x(i) = JacobianDual::Variable(y[i], i);
  const EnvironmentT<JacobianDual> env = env_t.Cast<JacobianDual>();
  const MassModel<JacobianDual> mm =
      MassModelAt<JacobianDual>(v, env_t.rho_kgpm3, x(I::kFore), x(I::kAft), PayloadOf(vd, cmd));
  const StateVector<JacobianDual> f = StateDerivative<JacobianDual>(v, env, x, cmd, mm);
  for (int i = 0; i < I::kSize; ++i) {
    if (!isfinite(f(i))) return false;
    for (int j = 0; j < I::kSize; ++j) J[j * I::kSize + i] = f(i).v(j);
  }
  return true;
}

int ExactJacobian(
    realtype t, N_Vector y, N_Vector, SUNMatrix jac, void* user_data, N_Vector, N_Vector, N_Vector) {
  const auto* d = static_cast<const RhsData*>(user_data);
  const Environment env = d->env->HasCurrentRate() ? d->env->AtTime(t) : *d->env;
  // Not finite: recoverable, CVODE retries with a smaller step.
  return JacobianInto(d->dual->Of(*d->vehicle), *d->vehicle, env, N_VGetArrayPointer(y), *d->command,
             SUNDenseMatrix_Data(jac))
             ? 0
             : 1;
}

// CVODE's Newton matrix I - gamma J is 34 x 34, stored dense: factored and solved here by a
// plain partial-pivoting LU (right-looking elimination on the column-major storage, visiting
// only the nonzero entries) instead of SUNDIALS' generic dense LU (35 % of a closed-loop
// mission in session 5) or Eigen's blocked PartialPivLU, whose panel and matrix-product
// kernels were 23 % of the Alert mission at this size.  CVODE still owns the matrix
// (SUNDenseMatrix) and fills it by its difference-quotient Jacobian.  The pivots are chosen
// as Eigen's (largest magnitude in the column); the rounding of the elimination differs, so
// the answers are not bit for bit those of Eigen's LU (bench/README.md, "Same answers";
// tests/core/simulator_test.cc holds the integrator to independent RK4 runs).
//
// The states are eliminated in an order that keeps the factors sparse (kEliminationOrder):
// first those no velocity depends on or that couple only to themselves and the velocities
// (positions, energy; each plane's rate then its angle; the shaft; the tanks), last the
// attitude and the velocities, which couple to everything.  A row of the velocities then
// lands in L and nothing fills in outside the last 10 x 10 block: on the Theseus Newton
// matrix at trim (204 nonzeros) 170 off-diagonal entries in the factors and 202 updates,
// against 277 and 886 in the states' own order, which also needed 9 row swaps (each plane's
// angle against its rate) where this order needs none.  The LU is of P M P^T, partial
// pivoting as before; the solve permutes b in and x out.
constexpr std::array<int, StateIndex::kSize> EliminationOrder() {
  using I = StateIndex;
  std::array<int, I::kSize> o{};
  int k = 0;
  for (int i : {I::kNorth, I::kEast, I::kDown, I::kEnergy}) o[k++] = i;
  for (int i = 0; i < kMaxPlanes; ++i) {
    o[k++] = I::kDeltaDot + i;
    o[k++] = I::kDelta + i;
  }
  for (int i : {I::kPropNDot, I::kPropN, I::kFore, I::kAft, I::kQw, I::kQx, I::kQy, I::kQz, I::kU, I::kV,
           I::kW, I::kP, I::kQ, I::kR})
    o[k++] = i;
  return o;
}
constexpr std::array<int, StateIndex::kSize> kEliminationOrder = EliminationOrder();
constexpr bool IsPermutation(const std::array<int, StateIndex::kSize>& o) {
  std::array<bool, StateIndex::kSize> seen{};
  for (int i : o) {
    if (i < 0 || i >= StateIndex::kSize || seen[i]) return false;
    seen[i] = true;
  }
  return true;
}
static_assert(IsPermutation(kEliminationOrder), "every state once");

struct FixedLu {
  static constexpr int n = StateIndex::kSize;
  double a[n * n];
  int piv[n];
  // The Newton matrix is mostly empty (about 200 of its 1156 entries: the north and east
  // positions and the energy drive nothing, the unused plane slots are idle, each actuator
  // couples only to itself and the velocities), and so are its factors (about 300 with the
  // fill-in).  The elimination and the solves visit only the entries that are not exactly
  // zero (a skipped term would subtract 0 and change nothing): the elimination per column,
  // the rows of L below the diagonal.
  int l_row[n * n], l_start[n + 1];
  // For the solves, the factors by rows, packed: row i of L (columns k < i, increasing) and
  // of U (columns k > i, decreasing), with U's diagonal.  A solve by rows accumulates each
  // b_i in a register, subtracting l_ik b_k (u_ik b_k) in the same order as the column
  // sweeps did (k up for L, down for U), so every nonzero result is bit for bit the same;
  // the column sweeps' skip of b_k = 0 (subtracting a zero) only settles the sign of a zero.
  int lr_col[n * n], lr_start[n + 1];
  int ur_col[n * n], ur_start[n + 1];
  double lr_val[n * n], ur_val[n * n], diag[n];
  int swaps[n], lrows[n], urows[n], uplain[n];
  int n_swaps = 0, n_lrows = 0, n_urows = 0, n_uplain = 0;

  bool Factor(const double* m) {
    // a = P m P^T: entry (i, j) of a is entry (o_i, o_j) of m (both column-major).
    const std::array<int, n>& o = kEliminationOrder;
    for (int j = 0; j < n; ++j) {
      const double* mj = m + o[j] * n;
      double* aj = a + j * n;
      for (int i = 0; i < n; ++i) aj[i] = mj[o[i]];
    }
    int nl = 0;
    for (int k = 0; k < n; ++k) {
      double* ck = a + k * n;
      int p = k;
      double best = std::fabs(ck[k]);
      for (int i = k + 1; i < n; ++i)
        if (std::fabs(ck[i]) > best) best = std::fabs(ck[p = i]);
      piv[k] = p;
      if (!(best > 0)) return false;
      if (p != k)
        for (int j = 0; j < n; ++j) std::swap(a[j * n + k], a[j * n + p]);
      const double inv = 1.0 / ck[k];
      l_start[k] = nl;
      for (int i = k + 1; i < n; ++i) {
        if (ck[i] == 0.0) continue;
        ck[i] *= inv;
        l_row[nl++] = i;
      }
      const int* rows = l_row + l_start[k];
      const int nrows = nl - l_start[k];
      if (nrows == 0) continue;
      for (int j = k + 1; j < n; ++j) {
        double* cj = a + j * n;
        const double f = cj[k];
        if (f == 0.0) continue;
        for (int r = 0; r < nrows; ++r) cj[rows[r]] -= ck[rows[r]] * f;
      }
    }
    l_start[n] = nl;
    // The row swaps of later columns moved entries of L: the rows are read off the factors.
    nl = 0;
    int nu = 0;
    for (int i = 0; i < n; ++i) {
      lr_start[i] = nl;
      for (int k = 0; k < i; ++k) {
        const double v = a[k * n + i];
        if (v != 0.0) {
          lr_val[nl] = v;
          lr_col[nl++] = k;
        }
      }
      ur_start[i] = nu;
      for (int k = n - 1; k > i; --k) {
        const double v = a[k * n + i];
        if (v != 0.0) {
          ur_val[nu] = v;
          ur_col[nu++] = k;
        }
      }
      diag[i] = a[i * n + i];
    }
    lr_start[n] = nl;
    ur_start[n] = nu;
    // What a solve visits: the row swaps made, the rows of L with entries, and the rows of U
    // with entries (the others only divide by their diagonal, which depends on nothing).
    // At trim 13 of L's 34 rows and 22 of U's have entries.
    n_swaps = n_lrows = n_urows = n_uplain = 0;
    for (int k = 0; k < n; ++k)
      if (piv[k] != k) swaps[n_swaps++] = k;
    for (int i = 0; i < n; ++i)
      if (lr_start[i + 1] > lr_start[i]) lrows[n_lrows++] = i;
    for (int i = n - 1; i >= 0; --i) {
      if (ur_start[i + 1] > ur_start[i]) {
        urows[n_urows++] = i;
      } else {
        uplain[n_uplain++] = i;
      }
    }
    return true;
  }

  void Solve(double* x) const {
    const std::array<int, n>& o = kEliminationOrder;
    double b[n];
    for (int i = 0; i < n; ++i) b[i] = x[o[i]];
    SolvePermuted(b);
    for (int i = 0; i < n; ++i) x[o[i]] = b[i];
  }

  void SolvePermuted(double* b) const {
    for (int s = 0; s < n_swaps; ++s) std::swap(b[swaps[s]], b[piv[swaps[s]]]);
    for (int q = 0; q < n_lrows; ++q) {  // unit lower triangle, rows increasing
      const int i = lrows[q];
      double acc = b[i];
      for (int r = lr_start[i]; r < lr_start[i + 1]; ++r) acc -= lr_val[r] * b[lr_col[r]];
      b[i] = acc;
    }
    for (int q = 0; q < n_uplain; ++q) b[uplain[q]] /= diag[uplain[q]];
    for (int q = 0; q < n_urows; ++q) {  // upper triangle, rows decreasing
      const int i = urows[q];
      double acc = b[i];
      for (int r = ur_start[i]; r < ur_start[i + 1]; ++r) acc -= ur_val[r] * b[ur_col[r]];
      b[i] = acc / diag[i];
    }
  }
};

// CVODE forms the Newton matrix from its saved Jacobian at every linear setup (copy, then
// A = -gamma A + I).  SUNDIALS' dense versions walk the columns element by element through
// their pointers (23 % of a 1000 s REMUS manoeuvre in perf); these do the same arithmetic on
// the contiguous column-major storage in one pass each, so the results are bit for bit the
// same.  Installed on CVODE's matrix and on its clones (the saved Jacobian).
using DenseMap = Eigen::Map<Eigen::Matrix<double, StateIndex::kSize, StateIndex::kSize>>;

int FastZero(SUNMatrix A) {
  DenseMap(SUNDenseMatrix_Data(A)).setZero();
  return SUNMAT_SUCCESS;
}

int FastCopy(SUNMatrix A, SUNMatrix B) {
  DenseMap(SUNDenseMatrix_Data(B)) = DenseMap(SUNDenseMatrix_Data(A));
  return SUNMAT_SUCCESS;
}

int FastScaleAddI(realtype c, SUNMatrix A) {
  DenseMap a(SUNDenseMatrix_Data(A));
  a *= c;
  a.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}

SUNMatrix FastClone(SUNMatrix A);

SUNMatrix NewFastDense(SUNContext ctx) {
  SUNMatrix A = SUNDenseMatrix(StateIndex::kSize, StateIndex::kSize, ctx);
  if (!A) return nullptr;
  A->ops->zero = FastZero;
  A->ops->copy = FastCopy;
  A->ops->scaleaddi = FastScaleAddI;
  A->ops->clone = FastClone;
  return A;
}

SUNMatrix FastClone(SUNMatrix A) { return NewFastDense(A->sunctx); }

SUNLinearSolver_Type LuType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }

int LuSetup(SUNLinearSolver S, SUNMatrix A) {
  auto* c = static_cast<FixedLu*>(S->content);
  // A zero pivot: recoverable, CVODE retries with a smaller step.
  if (!c->Factor(SUNDenseMatrix_Data(A))) return SUNLS_LUFACT_FAIL;
  return SUNLS_SUCCESS;
}

int LuSolve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
  auto* c = static_cast<FixedLu*>(S->content);
  double* xd = N_VGetArrayPointer(x);
  const double* bd = N_VGetArrayPointer(b);
  if (xd != bd) std::copy(bd, bd + StateIndex::kSize, xd);
  c->Solve(xd);
  return SUNLS_SUCCESS;
}

int LuFree(SUNLinearSolver S) {
  if (!S) return SUNLS_SUCCESS;
  delete static_cast<FixedLu*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return SUNLS_SUCCESS;
}

SUNLinearSolver NewFixedLu(SUNContext ctx) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) return nullptr;
  S->ops->gettype = LuType;
  S->ops->setup = LuSetup;
  S->ops->solve = LuSolve;
  S->ops->free = LuFree;
  S->content = new FixedLu;
  return S;
}

// SUNDIALS' serial vector operations as packaged (Debian's libsundials 6.4.1) are compiled
// without optimisation: every loop spills to the stack (perf annotate), and the weighted norm
// alone was 11 % of the Alert mission.  These do the same arithmetic element by element in
// the same order (the same special cases of N_VLinearSum, sums accumulated front to back; no
// FMA contraction on this target), so every result is bit for bit the same; they are
// installed on the integrator's vector before CVodeInit, whose clones copy them.
// Loop over the NV_LENGTH_S entries of serial vectors.
inline int Len(N_Vector v) { return static_cast<int>(NV_LENGTH_S(v)); }
inline double* Dat(N_Vector v) { return NV_DATA_S(v); }

void FastLinearSum(realtype a, N_Vector xv, realtype b, N_Vector yv, N_Vector zv) {
  const int n = Len(xv);
  const double* x = Dat(xv);
  const double* y = Dat(yv);
  double* z = Dat(zv);
  auto axpy = [n](double c, const double* p, double* q) {  // q <- c p + q
    if (c == 1.0) {
      for (int i = 0; i < n; ++i) q[i] += p[i];
    } else if (c == -1.0) {
      for (int i = 0; i < n; ++i) q[i] -= p[i];
    } else {
      for (int i = 0; i < n; ++i) q[i] += c * p[i];
    }
  };
  if (b == 1.0 && zv == yv) return axpy(a, x, z);
  if (a == 1.0 && zv == xv) return axpy(b, y, z);
  if (a == 1.0 && b == 1.0) {
    for (int i = 0; i < n; ++i) z[i] = x[i] + y[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (int i = 0; i < n; ++i) z[i] = x[i] - y[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (int i = 0; i < n; ++i) z[i] = y[i] - x[i];
    return;
  }
  if (a == 1.0 || b == 1.0) {  // z = c v1 + v2
    const bool ta = a == 1.0;
    const double c = ta ? b : a;
    const double* v1 = ta ? y : x;
    const double* v2 = ta ? x : y;
    for (int i = 0; i < n; ++i) z[i] = c * v1[i] + v2[i];
    return;
  }
  if (a == -1.0 || b == -1.0) {  // z = c v1 - v2
    const bool ta = a == -1.0;
    const double c = ta ? b : a;
    const double* v1 = ta ? y : x;
    const double* v2 = ta ? x : y;
    for (int i = 0; i < n; ++i) z[i] = c * v1[i] - v2[i];
    return;
  }
  if (a == b) {
    for (int i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
    return;
  }
  if (a == -b) {
    for (int i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
    return;
  }
  for (int i = 0; i < n; ++i) z[i] = (a * x[i]) + (b * y[i]);
}

void FastConst(realtype c, N_Vector zv) {
  double* z = Dat(zv);
  for (int i = 0, n = Len(zv); i < n; ++i) z[i] = c;
}

void FastProd(N_Vector xv, N_Vector yv, N_Vector zv) {
  const double *x = Dat(xv), *y = Dat(yv);
  double* z = Dat(zv);
  for (int i = 0, n = Len(xv); i < n; ++i) z[i] = x[i] * y[i];
}

void FastDiv(N_Vector xv, N_Vector yv, N_Vector zv) {
  const double *x = Dat(xv), *y = Dat(yv);
  double* z = Dat(zv);
  for (int i = 0, n = Len(xv); i < n; ++i) z[i] = x[i] / y[i];
}

void FastScale(realtype c, N_Vector xv, N_Vector zv) {
  const double* x = Dat(xv);
  double* z = Dat(zv);
  const int n = Len(xv);
  if (zv == xv) {
    for (int i = 0; i < n; ++i) z[i] *= c;
  } else if (c == 1.0) {
    for (int i = 0; i < n; ++i) z[i] = x[i];
  } else if (c == -1.0) {
    for (int i = 0; i < n; ++i) z[i] = -x[i];
  } else {
    for (int i = 0; i < n; ++i) z[i] = c * x[i];
  }
}

void FastAbs(N_Vector xv, N_Vector zv) {
  const double* x = Dat(xv);
  double* z = Dat(zv);
  for (int i = 0, n = Len(xv); i < n; ++i) z[i] = std::fabs(x[i]);
}

void FastInv(N_Vector xv, N_Vector zv) {
  const double* x = Dat(xv);
  double* z = Dat(zv);
  for (int i = 0, n = Len(xv); i < n; ++i) z[i] = 1.0 / x[i];
}

void FastAddConst(N_Vector xv, realtype b, N_Vector zv) {
  const double* x = Dat(xv);
  double* z = Dat(zv);
  for (int i = 0, n = Len(xv); i < n; ++i) z[i] = x[i] + b;
}

realtype FastWSqrSum(N_Vector xv, N_Vector wv) {
  const double *x = Dat(xv), *w = Dat(wv);
  double sum = 0.0;
  for (int i = 0, n = Len(xv); i < n; ++i) {
    const double p = x[i] * w[i];
    sum += p * p;
  }
  return sum;
}

realtype FastWrmsNorm(N_Vector xv, N_Vector wv) { return std::sqrt(FastWSqrSum(xv, wv) / Len(xv)); }

realtype FastMin(N_Vector xv) {
  const double* x = Dat(xv);
  double m = x[0];
  for (int i = 1, n = Len(xv); i < n; ++i)
    if (x[i] < m) m = x[i];
  return m;
}

void InstallFastVectorOps(N_Vector v) {
  v->ops->nvlinearsum = FastLinearSum;
  v->ops->nvconst = FastConst;
  v->ops->nvprod = FastProd;
  v->ops->nvdiv = FastDiv;
  v->ops->nvscale = FastScale;
  v->ops->nvabs = FastAbs;
  v->ops->nvinv = FastInv;
  v->ops->nvaddconst = FastAddConst;
  v->ops->nvwrmsnorm = FastWrmsNorm;
  v->ops->nvwsqrsumlocal = FastWSqrSum;
  v->ops->nvmin = FastMin;
  v->ops->nvminlocal = FastMin;
}

void ErrorHandler(int error_code, const char* module, const char* function, char* msg, void* eh_data) {
  auto* impl = static_cast<std::string*>(eh_data);
  *impl = std::string(module) + "::" + function + " (" + std::to_string(error_code) + "): " + msg;
}

}  // namespace

Integrator::Integrator(const Vehicle& vehicle, const Environment& env, IntegratorOptions options)
    : vehicle_(vehicle), env_(env), options_(options), impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options_.IsValid(&why)) throw std::invalid_argument("IntegratorOptions: " + why);
  x_.setZero();
  x_(StateIndex::kQw) = 1.0;
  if (SUNContext_Create(nullptr, &impl_->ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
  impl_->y = N_VNew_Serial(StateIndex::kSize, impl_->ctx);
  impl_->abstol = N_VNew_Serial(StateIndex::kSize, impl_->ctx);
  InstallFastVectorOps(impl_->y);
  InstallFastVectorOps(impl_->abstol);
  impl_->data = {&vehicle_, &env_, &command_, &impl_->mass, &impl_->dual, options_.relative_tolerance,
      N_VGetArrayPointer(impl_->abstol)};
  double* a = N_VGetArrayPointer(impl_->abstol);
  using I = StateIndex;
  for (int i = 0; i < I::kSize; ++i) {
    double tol = options_.abs_tol_actuator;
    if (i < I::kNorth) tol = options_.abs_tol_velocity;
    else if (i < I::kQw) tol = options_.abs_tol_position;
    else if (i < I::kDelta) tol = options_.abs_tol_quaternion;
    else if (i == I::kFore || i == I::kAft) tol = options_.abs_tol_tank;
    else if (i == I::kEnergy) tol = options_.abs_tol_energy;
    a[i] = tol;
  }
}

Integrator::~Integrator() = default;

void Integrator::Reset(double t, const StateVector<double>& x) {
  t_ = t;
  x_ = x;
  Eigen::Map<StateVector<double>>(N_VGetArrayPointer(impl_->y)) = x;
  if (!impl_->initialised) {
    impl_->mem = CVodeCreate(CV_BDF, impl_->ctx);
    CVodeInit(impl_->mem, Rhs, t, impl_->y);
    CVodeWFtolerances(impl_->mem, ErrorWeights);
    CVodeSetUserData(impl_->mem, &impl_->data);
    impl_->A = NewFastDense(impl_->ctx);
    impl_->LS = NewFixedLu(impl_->ctx);
    CVodeSetLinearSolver(impl_->mem, impl_->LS, impl_->A);
    if (options_.jacobian == JacobianMethod::kExact) CVodeSetJacFn(impl_->mem, ExactJacobian);
    CVodeSetErrHandlerFn(impl_->mem, ErrorHandler, &impl_->last_error);
    CVodeSetMaxStep(impl_->mem, options_.max_step_s);
    CVodeSetMaxNumSteps(impl_->mem, options_.max_steps_per_call);
    // A closed-loop mission stops CVODE at every controller tick (0.5 s on Theseus), one
    // step each, and Newton converges in one iteration from CVODE's predictor: the Jacobian
    // (34 right-hand sides by differences) is kept 2000 steps and the Newton matrix 100
    // (CVODE's defaults: 51 and 20).  The Alert mission: 204 instead of 1926 Jacobians and
    // 7 % less time than with 200 and 50 (bench/README.md, session 9), its answer within
    // CVODE's tolerance of the old one; the error test, not these, controls accuracy, and a
    // Newton convergence failure still forces a fresh Jacobian.
    CVodeSetJacEvalFrequency(impl_->mem, 2000);
    CVodeSetLSetupFrequency(impl_->mem, 100);
    impl_->initialised = true;
  } else {
    CVodeReInit(impl_->mem, t, impl_->y);
  }
}

void Integrator::VehicleChanged(bool restart) {
  impl_->mass.valid = false;
  impl_->dual.valid = false;
  if (restart && impl_->initialised) Reset(t_, x_);
}

AdvanceResult Integrator::AdvanceTo(double t_end) {
  AdvanceResult res;
  if (!impl_->initialised) Reset(t_, x_);
  if (t_end <= t_) {
    res.t_reached = t_;
    return res;
  }
  CVodeSetStopTime(impl_->mem, t_end);
  realtype t_out = t_;
  const int flag = CVode(impl_->mem, t_end, impl_->y, &t_out, CV_NORMAL);
  t_ = t_out;
  x_ = Eigen::Map<const StateVector<double>>(N_VGetArrayPointer(impl_->y));
  res.t_reached = t_;
  if (flag < 0) {
    res.ok = false;
    res.message = std::string("CVODE ") + CVodeGetReturnFlagName(flag) +
                  " at t = " + std::to_string(t_) + " s" +
                  (impl_->last_error.empty() ? "" : ": " + impl_->last_error);
  } else if (!x_.allFinite()) {
    res.ok = false;
    res.message = "state became non-finite at t = " + std::to_string(t_) + " s";
  }
  return res;
}

IntegratorStats Integrator::Stats() const {
  IntegratorStats s;
  if (!impl_->initialised) return s;
  CVodeGetNumSteps(impl_->mem, &s.steps);
  CVodeGetNumRhsEvals(impl_->mem, &s.rhs_evals);
  CVodeGetNumJacEvals(impl_->mem, &s.jacobian_evals);
  CVodeGetNumNonlinSolvIters(impl_->mem, &s.nonlinear_iters);
  CVodeGetNumErrTestFails(impl_->mem, &s.error_test_fails);
  CVodeGetNumNonlinSolvConvFails(impl_->mem, &s.convergence_fails);
  CVodeGetNumLinSolvSetups(impl_->mem, &s.linear_setups);
  CVodeGetNumLinRhsEvals(impl_->mem, &s.jacobian_rhs_evals);
  CVodeGetLastStep(impl_->mem, &s.last_step_s);
  return s;
}

StateJacobianMatrix StateJacobian(const Vehicle& vehicle, const Environment& env,
    const StateVector<double>& x, const ActuatorCommand& cmd) {
  StateJacobianMatrix J;
  if (!JacobianInto(vehicle.Cast<JacobianDual>(), vehicle, env, x.data(), cmd, J.data()))
    J.setConstant(std::numeric_limits<double>::quiet_NaN());
  return J;
}

DynamicsOutputs<double> EvaluateOutputs(const Vehicle& vehicle, const Environment& env,
    const StateVector<double>& x, const ActuatorCommand& cmd) {
  DynamicsOutputs<double> out;
  StateDerivative<double>(vehicle, env, x, cmd, &out);
  return out;
}

SimulationResult SimulatePilot(const Vehicle& vehicle, const Environment& env,
    const StateVector<double>& x0, const PilotSchedule& schedule, double duration_s,
    double output_interval_s, const IntegratorOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  if (schedule.t_s.empty() || schedule.t_s.size() != schedule.command.size())
    throw std::invalid_argument("PilotSchedule: needs one command per time, at least one");
  if (!(output_interval_s > 0)) throw std::invalid_argument("output interval must be positive");
  if (!(duration_s > 0)) throw std::invalid_argument("duration must be positive");
  SimulationResult result;
  Integrator integ(vehicle, env, options);
  integ.Reset(0.0, x0);
  std::size_t k = 0;
  auto command_at = [&](double t) {
    while (k + 1 < schedule.t_s.size() && schedule.t_s[k + 1] <= t + 1e-12) ++k;
    return schedule.command[k];
  };
  integ.SetCommand(command_at(0.0));
  result.samples.push_back(
      {0.0, x0, integ.command(), EvaluateOutputs(vehicle, env.AtTime(0.0), x0, integ.command())});
  const long n_out = static_cast<long>(std::ceil(duration_s / output_interval_s - 1e-9));
  for (long i = 1; i <= n_out; ++i) {
    const double t_next = std::min(duration_s, i * output_interval_s);
    // Stop at every schedule change inside the interval so the command switches exactly.
    while (k + 1 < schedule.t_s.size() && schedule.t_s[k + 1] < t_next - 1e-12) {
      const AdvanceResult r = integ.AdvanceTo(schedule.t_s[k + 1]);
      if (!r.ok) {
        result.ok = false;
        result.message = r.message;
        break;
      }
      integ.SetCommand(command_at(integ.time()));
    }
    if (!result.ok) break;
    const AdvanceResult r = integ.AdvanceTo(t_next);
    if (!r.ok) {
      result.ok = false;
      result.message = r.message;
      break;
    }
    integ.SetCommand(command_at(integ.time()));
    result.samples.push_back({integ.time(), integ.state(), integ.command(),
        EvaluateOutputs(vehicle, env.AtTime(integ.time()), integ.state(), integ.command())});
  }
  result.stats = integ.Stats();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return result;
}

StateVector<double> InitialState(
    const Vehicle& vehicle, double depth_m, double stw_mps, double rpm, double heading_rad) {
  using I = StateIndex;
  StateVector<double> x = StateVector<double>::Zero();
  x(I::kU) = stw_mps;
  x(I::kDown) = depth_m;
  const Eigen::Vector4d q = QuaternionFromEuler(0.0, 0.0, heading_rad);
  x.segment<4>(I::kQw) = q;
  x(I::kPropN) = rpm / 60.0;
  x(I::kFore) = vehicle.mass.fore.initial_fill_kg;
  x(I::kAft) = vehicle.mass.aft.initial_fill_kg;
  return x;
}

}  // namespace simauv
