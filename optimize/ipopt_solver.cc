// Ipopt back end: the TNLP adapter of CollocationProblem and the explicit option set.
#include "optimize/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "core/stop_request.h"

namespace simauv::optimize {

namespace {

constexpr double kIpoptInf = 1e20;  // beyond nlp_{lower,upper}_bound_inf (1e19): no bound

const char* StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown";
}

// The TNLP over a CollocationProblem.  Evaluations are stateless (the problem is
// reentrant), so new_x needs no cache here; every eval_* returns the problem's verdict,
// false outside the model's domain, so that Ipopt cuts the step.
class CollocationTnlp : public Ipopt::TNLP {
 public:
  explicit CollocationTnlp(const CollocationProblem& p) : p_(p) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
      IndexStyleEnum& index_style) override {
    n = p_.NumVariables();
    m = p_.NumConstraints();
    nnz_jac_g = p_.JacobianNonzeros();
    nnz_h_lag = p_.HessianNonzeros();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
      Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    p_.Bounds(x_l, x_u, g_l, g_u);
    auto clip = [](Ipopt::Number* v, int k) {
      for (int i = 0; i < k; ++i) v[i] = std::clamp(v[i], -kIpoptInf, kIpoptInf);
    };
    clip(x_l, n);
    clip(x_u, n);
    clip(g_l, m);
    clip(g_u, m);
    return true;
  }

  // May be called more than once; always the same guess.
  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
      Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (init_z || init_lambda) return false;  // no warm start offered
    if (init_x) p_.InitialPoint(x);
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    return p_.Objective(x, &f);
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    return p_.ObjectiveGradient(x, g);
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    return p_.Constraints(x, g);
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
      Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {
      p_.JacobianStructure(rows, cols);
      return true;
    }
    return p_.JacobianValues(x, values);
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
      const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* rows, Ipopt::Index* cols,
      Ipopt::Number* values) override {
    if (values == nullptr) {
      p_.HessianStructure(rows, cols);
      return true;
    }
    return p_.HessianValues(x, obj_factor, lambda, values);
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
      const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m, const Ipopt::Number* g,
      const Ipopt::Number*, Ipopt::Number obj_value, const Ipopt::IpoptData*,
      Ipopt::IpoptCalculatedQuantities*) override {
    x_.assign(x, x + n);
    g_.assign(g, g + m);
    objective_ = obj_value;
  }

  // Every iteration: false (SIGINT / SIGTERM received, core/stop_request.h) stops Ipopt with
  // User_Requested_Stop; SolveIpopt then throws Interrupted.
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
      Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
      Ipopt::Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    return StopSignal() == 0;
  }

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& g() const { return g_; }
  double objective() const { return objective_; }

 private:
  const CollocationProblem& p_;
  std::vector<double> x_, g_;
  double objective_ = 0;
};

// Largest bound or row violation of x (scaled units).
double MaxViolation(const CollocationProblem& p, const std::vector<double>& x) {
  const int n = p.NumVariables(), m = p.NumConstraints();
  std::vector<double> xl(n), xu(n), gl(m), gu(m), g(m);
  p.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  double worst = 0;
  for (int i = 0; i < n; ++i) worst = std::max({worst, xl[i] - x[i], x[i] - xu[i]});
  if (!p.Constraints(x.data(), g.data())) return kInf;
  for (int i = 0; i < m; ++i) worst = std::max({worst, gl[i] - g[i], g[i] - gu[i]});
  return worst;
}

}  // namespace

bool IpoptSettings::IsValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why) *why = text;
    return false;
  };
  if (!(tol > 0 && acceptable_tol >= tol)) return fail("ipopt: need 0 < tol <= acceptable_tol");
  if (!(constr_viol_tol > 0)) return fail("ipopt: constr_viol_tol must be > 0");
  if (max_iter < 1 || acceptable_iter < 0) return fail("ipopt: max_iter >= 1, acceptable_iter >= 0");
  if (!(max_cpu_time_s > 0)) return fail("ipopt: max_cpu_time must be > 0");
  if (limited_memory_max_history < 1) return fail("ipopt: limited_memory_max_history >= 1");
  return true;
}

IpoptOutcome SolveIpopt(const CollocationProblem& problem, const IpoptSettings& settings) {
  std::string why;
  if (!settings.IsValid(&why)) throw std::invalid_argument(why);
  IpoptOutcome out;
  SolverReport& r = out.report;
  r.solver = "ipopt";
  r.hessian = settings.hessian == HessianMode::kExact ? "exact" : "limited-memory";
  r.scheme = SchemeName(problem.options().scheme);
  r.nodes = problem.NumNodes();
  r.variables = problem.NumVariables();
  r.constraints = problem.NumConstraints();
  r.jacobian_nonzeros = problem.JacobianNonzeros();
  r.hessian_nonzeros = settings.hessian == HessianMode::kExact ? problem.HessianNonzeros() : 0;

  // No console journal: the library never prints.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  app->RethrowNonIpoptException(true);
  Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
  o->SetIntegerValue("print_level", 0);
  o->SetStringValue("sb", "yes");
  o->SetStringValue("print_user_options", "no");
  o->SetStringValue("linear_solver", "mumps");
  o->SetStringValue(
      "hessian_approximation", settings.hessian == HessianMode::kExact ? "exact" : "limited-memory");
  o->SetIntegerValue("limited_memory_max_history", settings.limited_memory_max_history);
  o->SetNumericValue("tol", settings.tol);
  o->SetNumericValue("acceptable_tol", settings.acceptable_tol);
  o->SetIntegerValue("acceptable_iter", settings.acceptable_iter);
  o->SetNumericValue("constr_viol_tol", settings.constr_viol_tol);
  o->SetIntegerValue("max_iter", settings.max_iter);
  o->SetNumericValue("max_cpu_time", settings.max_cpu_time_s);
  o->SetStringValue("honor_original_bounds", "yes");
  // No bound relaxation: the budget bound on E is active at a max-range optimum, and the
  // final projection onto the original bounds would otherwise move E(end) by 1e-8 of its
  // scale after convergence, leaving that much defect in the last interval.
  o->SetNumericValue("bound_relax_factor", 0.0);
  o->SetStringValue("nlp_scaling_method", "none");
  o->SetStringValue("mu_strategy", settings.adaptive_mu ? "adaptive" : "monotone");
  o->SetStringValue("fixed_variable_treatment", "make_parameter");

  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status != Ipopt::Solve_Succeeded) {
    out.message = std::string("Ipopt initialisation failed: ") + StatusName(status);
    r.status = StatusName(status);
    return out;
  }
  Ipopt::SmartPtr<CollocationTnlp> tnlp = new CollocationTnlp(problem);
  const auto t0 = std::chrono::steady_clock::now();
  status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(tnlp)));
  ThrowIfStopRequested();  // stopped by the intermediate callback (or during the last iteration)
  r.solve_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = StatusName(status);
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (Ipopt::IsValid(stats)) {
    r.iterations = stats->IterationCount();
    Ipopt::Index obj = 0, con = 0, grad = 0, jac = 0, hess = 0;
    stats->NumberOfEvaluations(obj, con, grad, jac, hess);
    r.evaluations = con;
    Ipopt::Number dual = 0, constr = 0, compl_ = 0, kkt = 0;
    stats->Infeasibilities(dual, constr, compl_, kkt);
    r.dual_infeasibility = dual;
    r.primal_infeasibility = constr;
  }
  out.x = tnlp->x();
  r.objective = tnlp->objective();
  if (!out.x.empty()) r.max_constraint_violation = MaxViolation(problem, out.x);
  switch (status) {
    case Ipopt::Solve_Succeeded:
      out.status = PlanStatus::kOptimal;
      out.message = "Ipopt: optimal (Solve_Succeeded)";
      break;
    case Ipopt::Solved_To_Acceptable_Level:
      out.status = PlanStatus::kAcceptable;
      out.message = "Ipopt: solved to acceptable level only (tolerance " +
                    std::to_string(settings.acceptable_tol) + ", not " + std::to_string(settings.tol) +
                    ")";
      break;
    default:
      out.status = PlanStatus::kSolverFailure;
      out.message = std::string("Ipopt stopped without a solution: ") + StatusName(status);
      break;
  }
  return out;
}

}  // namespace simauv::optimize
