// The time-series fit: segments, the Jet functor through RK4, Ceres, and the statistics.
// The Jets' arithmetic: GCC leaves Eigen's unrolled 16- to 40-wide vector loops out of line
// (a call per Jet operation); forced inline, the effect search takes 0.6 of the CPU time
// (identify/README.md, Speed).  GCC only, and not under the sanitizers (whose -O1 build gains
// nothing by it).
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(EIGEN_STRONG_INLINE)
#define EIGEN_STRONG_INLINE inline __attribute__((always_inline))
#endif
#include "identify/log_fit.h"

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

#include "identify/prior_cost.h"
#include "identify/residual_analysis.h"
#include "identify/rigid_body_rk4.h"

namespace simauv::identify {

bool LogFitOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (!(segment_s > 0)) return fail("segment_s must be positive");
  if (!(rk4_step_s > 0 && rk4_step_s <= segment_s)) return fail("rk4_step_s must be in (0, segment_s]");
  if (sigma_passes < 1) return fail("sigma_passes must be >= 1");
  if (!(huber_k > 0)) return fail("huber_k must be positive");
  if (irls_passes < 1) return fail("irls_passes must be >= 1");
  if (max_iterations < 1) return fail("max_iterations must be >= 1");
  if (num_threads < 1) return fail("num_threads must be >= 1");
  for (double s : sigma)
    if (!std::isfinite(s)) return fail("channel sigmas must be finite (<= 0: estimate)");
  if (input_noise_draws < 0) return fail("input_noise_draws must be >= 0");
  if (!std::isfinite(rpm_noise) || !std::isfinite(plane_noise_rad))
    return fail("input noise sigmas must be finite (< 0: estimate)");
  return true;
}

namespace {

// Robust white-noise sigma of a series' high-frequency part: second differences of white
// noise have variance 6 sigma^2, a smooth signal's are near zero; the median absolute value
// ignores the few corners (a plane reaching its rate limit, a speed step).
double SecondDifferenceNoise(const std::vector<const std::vector<double>*>& series) {
  std::vector<double> d;
  for (const auto* x : series)
    for (std::size_t j = 2; j < x->size(); ++j)
      d.push_back(std::abs((*x)[j] - 2 * (*x)[j - 1] + (*x)[j - 2]));
  if (d.size() < 8) return 0.0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return 1.4826 * d[d.size() / 2] / std::sqrt(6.0);
}

}  // namespace

InputNoise EstimateInputNoise(const std::vector<LoggedRun>& runs) {
  InputNoise n;
  std::vector<const std::vector<double>*> rpm;
  std::size_t planes = 0;
  for (const LoggedRun& r : runs) rpm.push_back(&r.rpm), planes = std::max(planes, r.plane_rad.size());
  n.rpm = SecondDifferenceNoise(rpm);
  for (std::size_t i = 0; i < planes; ++i) {
    std::vector<const std::vector<double>*> x;
    for (const LoggedRun& r : runs)
      if (i < r.plane_rad.size()) x.push_back(&r.plane_rad[i]);
    n.plane_rad.push_back(SecondDifferenceNoise(x));
  }
  return n;
}

std::array<double, kNumLogChannels> DefaultChannelSigma() {
  std::array<double, kNumLogChannels> s{};
  s[kChNorth] = s[kChEast] = 1.0;
  s[kChDepth] = 0.05;
  s[kChRoll] = s[kChPitch] = 0.2 / kDegPerRad;
  s[kChHeading] = 0.5 / kDegPerRad;
  s[kChU] = s[kChV] = s[kChW] = 0.02;
  s[kChP] = s[kChQ] = s[kChR] = 0.1 / kDegPerRad;
  s[kChSog] = s[kChStw] = 0.05;
  return s;
}

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

struct Step {
  double h = 0;
  InputSample in0, mid, in1;
};

struct Segment {
  int run = 0;
  int first = 0, count = 0;  // samples [first, first + count)
  std::vector<Step> steps;   // nodes = steps + 1
  std::vector<int> node;     // per sample: node index
  std::vector<double> tau;   // per sample: position in the step after the node, [0, 1)
  std::array<double, 12> guess{};
  std::vector<int> fixed;  // start components not observed: held
  std::vector<int> channels;
  int num_residuals = 0;
};

}  // namespace

struct LogProblem::Impl {
  Vehicle vehicle;
  Environment env;
  std::vector<LoggedRun> runs;
  LogFitOptions opt;
  double tow_z = 0;
  std::vector<Segment> segs;
  long dropped = 0;
  /// Mid-time of all runs (the log's clock): a tide's reference time.
  double t_mid_s = 0;
  InputNoise input_noise;  ///< of the logged inputs (given or estimated model-free)

  InputSample InputAt(const LoggedRun& r, double t) const {
    const auto it = std::upper_bound(r.t_s.begin(), r.t_s.end(), t);
    std::size_t k = it == r.t_s.begin() ? 0 : static_cast<std::size_t>(it - r.t_s.begin()) - 1;
    if (k + 1 >= r.t_s.size()) k = r.t_s.size() >= 2 ? r.t_s.size() - 2 : 0;
    const double span = r.t_s.size() >= 2 ? r.t_s[k + 1] - r.t_s[k] : 1.0;
    const double f = r.t_s.size() >= 2 ? std::clamp((t - r.t_s[k]) / span, 0.0, 1.0) : 0.0;
    auto lerp = [&](const std::vector<double>& v) {
      return v.size() < 2 ? (v.empty() ? 0.0 : v[0]) : v[k] + f * (v[k + 1] - v[k]);
    };
    InputSample in;
    in.t_s = t;
    in.n_rps = lerp(r.rpm) / 60.0;
    for (std::size_t i = 0; i < r.plane_rad.size() && i < kMaxPlanes; ++i)
      in.plane_rad[i] = lerp(r.plane_rad[i]);
    in.fore_kg = r.fore_kg.empty() ? vehicle.mass.fore.initial_fill_kg : lerp(r.fore_kg);
    in.aft_kg = r.aft_kg.empty() ? vehicle.mass.aft.initial_fill_kg : lerp(r.aft_kg);
    in.payload_kg = r.payload_kg.empty() ? -1.0 : lerp(r.payload_kg);
    return in;
  }

  void Build() {
    double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo;
    for (const LoggedRun& r : runs)
      if (!r.t_s.empty()) t_lo = std::min(t_lo, r.t_s.front()), t_hi = std::max(t_hi, r.t_s.back());
    t_mid_s = std::isfinite(t_lo) ? 0.5 * (t_lo + t_hi) : 0.0;
    for (std::size_t ri = 0; ri < runs.size(); ++ri) {
      const LoggedRun& r = runs[ri];
      const std::size_t n = r.size();
      if (n < 3) throw std::invalid_argument(r.label + ": fewer than 3 samples");
      std::vector<double> dts;
      for (std::size_t k = 1; k < n; ++k) dts.push_back(r.t_s[k] - r.t_s[k - 1]);
      std::vector<double> sorted = dts;
      std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
      const double dt = sorted[sorted.size() / 2];
      int stride = 1, sub = 1;
      if (dt >= opt.rk4_step_s * 0.999) {
        sub = static_cast<int>(std::ceil(dt / opt.rk4_step_s - 1e-9));
      } else {
        stride = std::max(1, static_cast<int>(std::lround(opt.rk4_step_s / dt)));
      }
      const int per_seg_steps =
          std::max(1, static_cast<int>(std::floor(opt.segment_s / (dt * stride) + 1e-9)));
      std::vector<int> channels;
      for (int c = 0; c < kNumLogChannels; ++c)
        if (r.Has(static_cast<Channel>(c))) channels.push_back(c);
      if (channels.empty()) throw std::invalid_argument(r.label + ": no measured output channel");
      // Chunks of evenly spaced samples; a gap over 1.5 dt starts a new chunk.
      std::size_t a = 0;
      while (a < n) {
        std::size_t b = a;
        while (b + 1 < n && dts[b] <= 1.5 * dt) ++b;
        // Samples a..b evenly spaced: cut into segments of per_seg_steps * stride intervals.
        std::size_t s0 = a;
        while (s0 + stride <= b) {
          const std::size_t intervals =
              std::min<std::size_t>(per_seg_steps * stride, ((b - s0) / stride) * stride);
          Segment seg;
          seg.run = static_cast<int>(ri);
          seg.first = static_cast<int>(s0);
          seg.count = static_cast<int>(intervals + 1);
          seg.channels = channels;
          for (std::size_t k = 0; k < intervals; k += stride) {
            const double t0 = r.t_s[s0 + k], t1 = r.t_s[s0 + k + stride];
            for (int m = 0; m < sub; ++m) {
              const double ta = t0 + (t1 - t0) * m / sub, tb = t0 + (t1 - t0) * (m + 1) / sub;
              Step st;
              st.h = tb - ta;
              st.in0 = InputAt(r, ta);
              st.mid = InputAt(r, 0.5 * (ta + tb));
              st.in1 = InputAt(r, tb);
              seg.steps.push_back(st);
            }
          }
          for (std::size_t j = 0; j <= intervals; ++j) {
            const std::size_t k = std::min(j / stride, intervals / stride);
            const std::size_t nd = k * sub;
            double tau = 0;
            if (j % stride != 0) {
              const double t0 = r.t_s[s0 + k * stride], t1 = r.t_s[s0 + (k + 1) * stride];
              tau = (r.t_s[s0 + j] - t0) / (t1 - t0);
            }
            seg.node.push_back(static_cast<int>(nd));
            seg.tau.push_back(tau);
          }
          seg.num_residuals = seg.count * static_cast<int>(channels.size());
          // Start guess from the first sample.
          const std::size_t j = s0;
          auto val = [&](Channel c, double fallback) { return r.Has(c) ? r.y[c][j] : fallback; };
          const double u = val(kChU, val(kChStw, val(kChSog, 1.0)));
          seg.guess = {u, val(kChV, 0), val(kChW, 0), val(kChP, 0), val(kChQ, 0), val(kChR, 0),
              val(kChNorth, 0), val(kChEast, 0), val(kChDepth, 0), val(kChRoll, 0), val(kChPitch, 0),
              val(kChHeading, 0)};
          if (!r.Has(kChNorth)) seg.fixed.push_back(6);
          if (!r.Has(kChEast)) seg.fixed.push_back(7);
          if (!r.Has(kChDepth)) seg.fixed.push_back(8);
          segs.push_back(std::move(seg));
          s0 += intervals + 1;
        }
        dropped += static_cast<long>(b + 1 - s0);
        a = b + 1;
      }
    }
    if (segs.empty()) throw std::invalid_argument("the logs are too short for one segment");
  }
};

namespace {

// Residuals of one segment: (predicted - measured) / sigma, times the IRLS weight.
struct SegmentCost {
  const LogProblem::Impl* P;
  int seg;
  const std::vector<ParameterDef>* defs;
  std::vector<double> theta_const;  // used when the parameters are not a block
  bool theta_block;
  std::array<double, kNumLogChannels> inv_sigma;
  const std::vector<double>* weight;         // may be null
  const std::vector<Step>* steps = nullptr;  // inputs other than the segment's (perturbed)

  template <typename T>
  bool operator()(T const* const* p, T* res) const {
    const Segment& S = P->segs[seg];
    const std::vector<Step>& St = steps ? *steps : S.steps;
    const LoggedRun& run = P->runs[S.run];
    VehicleT<T> v = P->vehicle.template Cast<T>();
    // The current's reference time (a tide) is the logs' mid-time on the logs' clock, for the
    // tide's one current and for per-run currents alike (one model whatever the parameter set).
    EnvironmentT<T> env = P->env.AtTime(P->t_mid_s).template Cast<T>();
    SensorOffsets<T> off;
    const std::size_t np = defs->size();
    if (np > 0) {
      std::vector<T> th(np);
      for (std::size_t k = 0; k < np; ++k) th[k] = theta_block ? p[1][k] : T(theta_const[k]);
      ApplyParameters<T>(*defs, th.data(), S.run, P->tow_z, &v, &env, &off);
    }
    const T n_factor = T(1.0) / off.rpm_scale;  // true shaft speed = logged / tachometer scale
    const std::size_t nodes = St.size() + 1;
    std::vector<RigidState<T>> X(nodes), F(nodes);
    MassModelCache<T> mass;
    X[0] = RigidFromStart<T>(p[0]);
    for (std::size_t k = 0; k < St.size(); ++k) {
      const Step& st = St[k];
      F[k] = RigidDerivative<T>(v, env, X[k], st.in0, n_factor, &mass);
      X[k + 1] = Rk4Step<T>(v, env, X[k], F[k], st.in0, st.mid, st.in1, st.h, n_factor, &mass);
    }
    F[nodes - 1] = RigidDerivative<T>(v, env, X[nodes - 1], St.back().in1, n_factor, &mass);
    int r = 0;
    for (int j = 0; j < S.count; ++j) {
      const int nd = S.node[j];
      const double tau = S.tau[j];
      const RigidState<T> xs =
          tau == 0.0 ? X[nd] : Hermite<T>(X[nd], F[nd], X[nd + 1], F[nd + 1], St[nd].h, tau);
      const std::size_t sample = static_cast<std::size_t>(S.first + j);
      for (int c : S.channels) {
        T d = (c == kChSog ? PredictChannel<T>(c, xs, env.AtTime(run.t_s[sample]), off)
                           : PredictChannel<T>(c, xs, env, off)) -
              run.y[c][sample];
        if (c == kChHeading) {
          const double dv = ValueOf(d);
          d -= kTwoPi * std::round(dv / kTwoPi);
        }
        const double w = weight ? (*weight)[r] : 1.0;
        res[r] = d * (inv_sigma[c] * w);
        ++r;
      }
    }
    return true;
  }
};

template <int Stride>
ceres::CostFunction* MakeCost(SegmentCost* f, int num_residuals, int np_block) {
  auto* c = new ceres::DynamicAutoDiffCostFunction<SegmentCost, Stride>(f);
  c->AddParameterBlock(12);
  if (np_block > 0) c->AddParameterBlock(np_block);
  c->SetNumResiduals(num_residuals);
  return c;
}

ceres::CostFunction* MakeCostFor(SegmentCost* f, int num_residuals, int np_block) {
  const int total = 12 + np_block;
  if (total <= 16) return MakeCost<16>(f, num_residuals, np_block);
  if (total <= 24) return MakeCost<24>(f, num_residuals, np_block);
  return MakeCost<40>(f, num_residuals, np_block);
}

struct Accumulated {
  Eigen::MatrixXd S;
  Eigen::VectorXd g;
  Eigen::MatrixXd M;  ///< the sandwich's meat J~' Omega J~ (when asked for)
  /// The propagated meat: model-free output noise plus the input noise's draws (when asked).
  Eigen::MatrixXd M_prop;
};

// The row layout of the Jacobian for the sandwich covariance: per active segment its rows
// (sample-major, `channels` residuals per sample) and the AR(1) coefficient of each channel.
struct NoiseColour {
  std::vector<int> rows, channels;
  std::vector<std::vector<double>> phi;  // per active segment, per channel of the segment
  // The propagated covariance: per active segment and channel, the model-free output noise
  // as a variance in whitened units and its AR(1) coefficient; per active segment, the
  // whitened residual change of each input-noise draw (empty: none).
  std::vector<std::vector<double>> out_var, out_phi;
  std::vector<std::vector<std::vector<double>>> draws;
};

// Reduces the CRS Jacobian J (columns: 12 per active segment, then np parameters) and the
// residuals onto the parameter columns `keep`, eliminating the segment states.
// With `seg_run` (the run of each active segment, runs 0..nruns-1) non-null, `per_run`
// receives each run's own share (rows of its segments, its segments eliminated): they sum to
// the total, and the leave-one-run-out of effects.cc needs them without a second Jacobian.
Accumulated Reduce(const ceres::CRSMatrix& J, const std::vector<double>& res, int nseg,
    const std::vector<std::vector<int>>& fixed, const std::vector<int>& keep, int np,
    const std::vector<int>* seg_run = nullptr, int nruns = 0,
    std::vector<Accumulated>* per_run = nullptr, const NoiseColour* colour = nullptr) {
  const int p = static_cast<int>(keep.size());
  std::vector<int> pos(np, -1);
  for (int i = 0; i < p; ++i) pos[keep[i]] = i;
  std::vector<Eigen::Matrix<double, 12, 12>> A(nseg, Eigen::Matrix<double, 12, 12>::Zero());
  std::vector<Eigen::MatrixXd> B(nseg, Eigen::MatrixXd::Zero(12, p));
  std::vector<Eigen::Matrix<double, 12, 1>> ga(nseg, Eigen::Matrix<double, 12, 1>::Zero());
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(p, p);
  Eigen::VectorXd gb = Eigen::VectorXd::Zero(p);
  const int theta0 = 12 * nseg;
  if (per_run)
    per_run->assign(nruns, Accumulated{Eigen::MatrixXd::Zero(p, p), Eigen::VectorXd::Zero(p),
                               Eigen::MatrixXd(), Eigen::MatrixXd()});
  Eigen::Matrix<double, 12, 1> a;
  Eigen::VectorXd b(p);
  for (int row = 0; row < J.num_rows; ++row) {
    a.setZero();
    b.setZero();
    int seg = -1;
    for (int k = J.rows[row]; k < J.rows[row + 1]; ++k) {
      const int col = J.cols[k];
      if (col < theta0) {
        seg = col / 12;
        a(col % 12) = J.values[k];
      } else if (pos[col - theta0] >= 0) {
        b(pos[col - theta0]) = J.values[k];
      }
    }
    const double r = res[row];
    if (seg >= 0) {
      for (int f : fixed[seg]) a(f) = 0;
      A[seg].noalias() += a * a.transpose();
      B[seg].noalias() += a * b.transpose();
      ga[seg] += a * r;
    }
    C.noalias() += b * b.transpose();
    gb += b * r;
    if (per_run && seg >= 0) {
      Accumulated& q = (*per_run)[(*seg_run)[seg]];
      q.S.noalias() += b * b.transpose();
      q.g += b * r;
    }
  }
  Accumulated out;
  out.S = C;
  out.g = gb;
  std::vector<Eigen::Matrix<double, 12, 12>> Ainvs(colour ? nseg : 0);
  for (int s = 0; s < nseg; ++s) {
    Eigen::Matrix<double, 12, 12> As = A[s];
    for (int f : fixed[s]) As(f, f) = 1.0;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> es(As);
    const double lmax = std::max(es.eigenvalues()(11), 1e-300);
    Eigen::Matrix<double, 12, 12> Ainv = Eigen::Matrix<double, 12, 12>::Zero();
    for (int k = 0; k < 12; ++k)
      if (es.eigenvalues()(k) > 1e-12 * lmax)
        Ainv += es.eigenvectors().col(k) * es.eigenvectors().col(k).transpose() / es.eigenvalues()(k);
    if (colour) Ainvs[s] = Ainv;
    out.S.noalias() -= B[s].transpose() * Ainv * B[s];
    out.g.noalias() -= B[s].transpose() * (Ainv * ga[s]);
    if (per_run) {
      Accumulated& q = (*per_run)[(*seg_run)[s]];
      q.S.noalias() -= B[s].transpose() * Ainv * B[s];
      q.g.noalias() -= B[s].transpose() * (Ainv * ga[s]);
    }
  }
  out.S = 0.5 * (out.S + out.S.transpose());
  if (per_run)
    for (Accumulated& q : *per_run) q.S = 0.5 * (q.S + q.S.transpose());
  if (colour) {
    // Meat of the sandwich S^-1 M S^-1: the estimate's first-order change is S^-1 sum_t jt r_t
    // with jt = b - B' A^-1 a the row's parameter sensitivity with its segment's states
    // projected out.  With AR(1) noise of coefficient phi along each channel's samples,
    // Cov(r_t, r_s) = phi^|t-s|, so M = sum_t jt jt' + jt qt' + qt jt', qt = phi (q_{t-1} + j_{t-1}).
    out.M = Eigen::MatrixXd::Zero(p, p);
    out.M_prop = Eigen::MatrixXd::Zero(p, p);
    const bool prop = !colour->out_var.empty();
    int row = 0;
    for (int s = 0; s < nseg; ++s) {
      const Eigen::MatrixXd AB = Ainvs[s] * B[s];  // 12 x p
      const int nc = colour->channels[s];
      std::vector<Eigen::VectorXd> q(nc, Eigen::VectorXd::Zero(p)), prev(nc, Eigen::VectorXd::Zero(p));
      std::vector<Eigen::VectorXd> qo(nc, Eigen::VectorXd::Zero(p));
      const std::size_t nd = prop ? colour->draws[s].size() : 0;
      std::vector<Eigen::VectorXd> dk(nd, Eigen::VectorXd::Zero(p));
      Eigen::VectorXd jt(p);
      for (int i = 0; i < colour->rows[s]; ++i, ++row) {
        a.setZero();
        b.setZero();
        for (int k = J.rows[row]; k < J.rows[row + 1]; ++k) {
          const int col = J.cols[k];
          if (col < theta0) a(col % 12) = J.values[k];
          else if (pos[col - theta0] >= 0) b(pos[col - theta0]) = J.values[k];
        }
        for (int f : fixed[s]) a(f) = 0;
        const int ci = i % nc;
        jt.noalias() = b - AB.transpose() * a;
        q[ci] = colour->phi[s][ci] * (q[ci] + prev[ci]);
        out.M.noalias() += jt * jt.transpose() + jt * q[ci].transpose() + q[ci] * jt.transpose();
        if (prop) {
          // Output noise: the same AR(1) sum with the model-free phi and variance.
          qo[ci] = colour->out_phi[s][ci] * (qo[ci] + prev[ci]);
          out.M_prop.noalias() +=
              colour->out_var[s][ci] *
              (jt * jt.transpose() + jt * qo[ci].transpose() + qo[ci] * jt.transpose());
          for (std::size_t d = 0; d < nd; ++d) dk[d] += jt * colour->draws[s][d][i];
        }
        prev[ci] = jt;
      }
      // Input noise: E[d d'] per segment (the draws of different segments are independent,
      // so their cross terms vanish in expectation and are left out).
      for (std::size_t d = 0; d < nd; ++d) out.M_prop.noalias() += dk[d] * dk[d].transpose() / nd;
    }
  }
  return out;
}

// The whitened residual change of segment `k` under `draws` seeded draws of the input noise
// (white, per logged sample: rpm and each plane), the segment's start state and the
// parameters held at the fit's values: samples of S_u du, whose outer products average to
// S_u Q_u S_u' (the errors-in-variables part of the covariance).
std::vector<std::vector<double>> InputNoiseDraws(const LogProblem::Impl& P, int k,
    const std::vector<ParameterDef>* defs, const std::vector<double>& s,
    const std::array<double, 12>& x0, const std::array<double, kNumLogChannels>& inv_sigma, int draws) {
  const Segment& S = P.segs[k];
  const LoggedRun& r = P.runs[S.run];
  std::vector<std::vector<double>> out;
  const InputNoise& q = P.input_noise;
  bool any = q.rpm > 0;
  for (double v : q.plane_rad) any = any || v > 0;
  if (draws <= 0 || !any) return out;
  auto slice = [&](const std::vector<double>& v) {
    return v.size() < r.size() ? v
                               : std::vector<double>(v.begin() + S.first, v.begin() + S.first + S.count);
  };
  LoggedRun sub;
  sub.t_s = slice(r.t_s);
  sub.rpm = slice(r.rpm);
  for (const auto& pl : r.plane_rad) sub.plane_rad.push_back(slice(pl));
  sub.fore_kg = slice(r.fore_kg);
  sub.aft_kg = slice(r.aft_kg);
  sub.payload_kg = slice(r.payload_kg);
  auto steps_of = [&](const LoggedRun& in) {
    std::vector<Step> st = S.steps;
    for (Step& x : st) {
      x.in0 = P.InputAt(in, x.in0.t_s);
      x.mid = P.InputAt(in, x.mid.t_s);
      x.in1 = P.InputAt(in, x.in1.t_s);
    }
    return st;
  };
  SegmentCost f{&P, k, defs, s, false, inv_sigma, nullptr};
  const double* blocks[1] = {x0.data()};
  const std::vector<Step> base_steps = steps_of(sub);
  f.steps = &base_steps;
  std::vector<double> base(S.num_residuals), res(S.num_residuals);
  f(blocks, base.data());
  std::mt19937_64 rng(0x5eedULL + 7919ULL * static_cast<unsigned long long>(k));
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int d = 0; d < draws; ++d) {
    LoggedRun pert = sub;
    if (q.rpm > 0)
      for (double& v : pert.rpm) v += q.rpm * n01(rng);
    for (std::size_t i = 0; i < pert.plane_rad.size() && i < q.plane_rad.size(); ++i)
      if (q.plane_rad[i] > 0)
        for (double& v : pert.plane_rad[i]) v += q.plane_rad[i] * n01(rng);
    const std::vector<Step> st = steps_of(pert);
    f.steps = &st;
    f(blocks, res.data());
    for (int i = 0; i < S.num_residuals; ++i) res[i] -= base[i];
    out.push_back(res);
  }
  return out;
}

}  // namespace

LogProblem::LogProblem(const Vehicle& vehicle, const Environment& environment,
    std::vector<LoggedRun> runs, LogFitOptions options)
    : impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("log fit options: " + why);
  if (runs.empty()) throw std::invalid_argument("no log runs to fit");
  impl_->vehicle = vehicle;
  impl_->env = environment;
  impl_->runs = std::move(runs);
  impl_->opt = options;
  impl_->tow_z = TowPointZ(vehicle);
  impl_->Build();
  InputNoise& q = impl_->input_noise;
  q = EstimateInputNoise(impl_->runs);
  if (options.rpm_noise >= 0) q.rpm = options.rpm_noise;
  if (options.plane_noise_rad >= 0)
    for (double& v : q.plane_rad) v = options.plane_noise_rad;
}

LogProblem::~LogProblem() = default;
const std::vector<LoggedRun>& LogProblem::runs() const { return impl_->runs; }
const LogFitOptions& LogProblem::options() const { return impl_->opt; }
const Vehicle& LogProblem::vehicle() const { return impl_->vehicle; }

std::vector<ParameterDef> LogProblem::Expand(const std::vector<ParameterDef>& defs) const {
  std::vector<ParameterDef> out;
  for (const ParameterDef& d : defs) {
    if (!d.per_run || d.run >= 0) {
      out.push_back(d);
      continue;
    }
    for (std::size_t r = 0; r < impl_->runs.size(); ++r) {
      ParameterDef e = d;
      e.run = static_cast<int>(r);
      e.run_label = impl_->runs[r].label;
      out.push_back(e);
    }
  }
  return out;
}

// The fit itself (with optional IRLS weights per residual, concatenated over all segments).
static LogFitResult FitImpl(const LogProblem::Impl& P, const std::vector<ParameterDef>& defs,
    const LogFitState* start, const std::array<double, kNumLogChannels>& sigma,
    const std::vector<int>& runs_used_in, const std::vector<bool>& held_in,
    const std::vector<std::vector<double>>* weights, const std::vector<ParameterDef>* extra_for_score,
    ReducedInformation* score, bool solve = true, bool priors_in_information = true) {
  const auto wall0 = std::chrono::steady_clock::now();
  LogFitResult out;
  out.defs = defs;
  out.sigma = sigma;
  const int np = static_cast<int>(defs.size());
  std::vector<int> runs_used = runs_used_in;
  if (runs_used.empty())
    for (std::size_t r = 0; r < P.runs.size(); ++r) runs_used.push_back(static_cast<int>(r));
  auto run_active = [&](int r) {
    return std::find(runs_used.begin(), runs_used.end(), r) != runs_used.end();
  };
  std::vector<double> s(np, 0.0);
  if (start && static_cast<int>(start->s.size()) == np) s = start->s;
  std::vector<std::array<double, 12>> x0(P.segs.size());
  for (std::size_t k = 0; k < P.segs.size(); ++k)
    x0[k] = start && start->segment_x0.size() == P.segs.size() ? start->segment_x0[k] : P.segs[k].guess;
  std::vector<bool> free(np, true);
  for (int k = 0; k < np; ++k) {
    if (k < static_cast<int>(held_in.size()) && held_in[k]) free[k] = false;
    if (defs[k].per_run && !run_active(defs[k].run)) free[k] = false;
  }
  const bool any_free = std::find(free.begin(), free.end(), true) != free.end();
  std::array<double, kNumLogChannels> inv_sigma{};
  for (int c = 0; c < kNumLogChannels; ++c) inv_sigma[c] = sigma[c] > 0 ? 1.0 / sigma[c] : 0.0;

  std::vector<int> active;
  for (std::size_t k = 0; k < P.segs.size(); ++k)
    if (run_active(P.segs[k].run)) active.push_back(static_cast<int>(k));

  ceres::Problem::Options po;
  ceres::Problem problem(po);
  for (int k : active) {
    SegmentCost* f =
        new SegmentCost{&P, k, &out.defs, s, any_free, inv_sigma, weights ? &(*weights)[k] : nullptr};
    std::vector<double*> blocks = {x0[k].data()};
    if (any_free) blocks.push_back(s.data());
    problem.AddResidualBlock(
        MakeCostFor(f, P.segs[k].num_residuals, any_free ? np : 0), nullptr, blocks);
    if (!P.segs[k].fixed.empty())
      problem.SetManifold(x0[k].data(), new ceres::SubsetManifold(12, P.segs[k].fixed));
  }
  std::vector<int> pidx;
  std::vector<double> pmean, psig;
  if (any_free) {
    std::vector<int> held_idx;
    for (int k = 0; k < np; ++k)
      if (!free[k]) held_idx.push_back(k);
    if (!held_idx.empty()) problem.SetManifold(s.data(), new ceres::SubsetManifold(np, held_idx));
    for (int k = 0; k < np; ++k)
      if (free[k] && defs[k].prior) {
        pidx.push_back(k);
        pmean.push_back(defs[k].SFromFile(defs[k].prior->mean));
        psig.push_back(defs[k].prior->sigma / (defs[k].scale * defs[k].file_factor));
      }
    if (!pidx.empty()) problem.AddResidualBlock(new PriorCost(np, pidx, pmean, psig), nullptr, s.data());
    for (int k = 0; k < np; ++k)
      if (free[k] && defs[k].Bounded()) {
        if (std::isfinite(defs[k].lower)) problem.SetParameterLowerBound(s.data(), k, defs[k].SLower());
        if (std::isfinite(defs[k].upper)) problem.SetParameterUpperBound(s.data(), k, defs[k].SUpper());
      }
  }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = P.opt.max_iterations;
  so.num_threads = P.opt.num_threads;
  so.function_tolerance = 1e-9;
  so.parameter_tolerance = 1e-10;
  so.gradient_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  if (solve) {
    ceres::Solve(so, &problem, &summary);
    out.ok = summary.IsSolutionUsable() && std::isfinite(summary.final_cost);
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.message = summary.message;
    out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  } else {
    out.ok = true;
    out.message = "evaluated, not solved";
  }
  out.state.s = s;
  out.state.segment_x0 = x0;
  out.segments = static_cast<int>(active.size());
  out.dropped_samples = P.dropped;

  // Residuals (double) per segment, unweighted, for the statistics and the report.
  out.residuals.resize(runs_used.size());
  std::vector<int> run_slot(P.runs.size(), -1);
  for (std::size_t i = 0; i < runs_used.size(); ++i) {
    const LoggedRun& r = P.runs[runs_used[i]];
    run_slot[runs_used[i]] = static_cast<int>(i);
    RunResiduals& rr = out.residuals[i];
    rr.label = r.label;
    rr.t_s = r.t_s;
    for (int c = 0; c < kNumLogChannels; ++c)
      if (r.Has(static_cast<Channel>(c)))
        rr.r[c].assign(r.size(), std::numeric_limits<double>::quiet_NaN());
    double su = 0, srpm = 0, sd = 0, sc = 0, ss = 0;
    for (std::size_t j = 0; j < r.size(); ++j) {
      su += r.Has(kChU) ? r.y[kChU][j]
                        : (r.Has(kChStw) ? r.y[kChStw][j] : (r.Has(kChSog) ? r.y[kChSog][j] : 0.0));
      srpm += r.rpm[j];
      sd += r.Has(kChDepth) ? r.y[kChDepth][j] : 0.0;
      if (r.Has(kChHeading)) sc += std::cos(r.y[kChHeading][j]), ss += std::sin(r.y[kChHeading][j]);
    }
    const double n = static_cast<double>(r.size());
    rr.mean_stw_mps = su / n;
    rr.mean_rpm = srpm / n;
    rr.mean_depth_m = sd / n;
    rr.mean_heading_rad = std::atan2(ss, sc);
  }
  std::vector<std::vector<double>> whitened_series;
  std::array<std::vector<std::vector<double>>, kNumLogChannels> channel_series;
  std::array<double, kNumLogChannels> inv_unit{};
  for (int c = 0; c < kNumLogChannels; ++c) inv_unit[c] = sigma[c] > 0 ? 1.0 / sigma[c] : 0.0;
  out.chi2 = 0;
  out.n_residuals = 0;
  for (int k : active) {
    const Segment& S = P.segs[k];
    SegmentCost f{&P, k, &out.defs, s, false, inv_unit, nullptr};
    std::vector<double> res(S.num_residuals);
    const double* blocks[1] = {x0[k].data()};
    f(blocks, res.data());
    const int nc = static_cast<int>(S.channels.size());
    RunResiduals& rr = out.residuals[run_slot[S.run]];
    for (int ci = 0; ci < nc; ++ci) {
      const int c = S.channels[ci];
      std::vector<double> series;
      for (int j = 0; j < S.count; ++j) {
        const double w = res[j * nc + ci];
        series.push_back(w);
        rr.r[c][S.first + j] = w * sigma[c];
        out.chi2 += w * w;
        out.chi2_channel[c] += w * w;
        ++out.n_channel[c];
        ++out.n_residuals;
      }
      channel_series[c].push_back(series);
      whitened_series.push_back(std::move(series));
    }
  }
  out.run_stats.assign(runs_used.size(), {});
  std::array<double, kNumLogChannels> sum{}, sum2{};
  std::array<long, kNumLogChannels> cnt{};
  for (std::size_t i = 0; i < out.residuals.size(); ++i) {
    for (int c = 0; c < kNumLogChannels; ++c) {
      double a = 0, a2 = 0;
      long m = 0;
      for (double v : out.residuals[i].r[c])
        if (std::isfinite(v)) a += v, a2 += v * v, ++m;
      if (m > 0) out.run_stats[i][c] = {m, std::sqrt(a2 / m), a / m};
      sum[c] += a, sum2[c] += a2, cnt[c] += m;
    }
  }
  for (int c = 0; c < kNumLogChannels; ++c)
    if (cnt[c] > 0) out.stats[c] = {cnt[c], std::sqrt(sum2[c] / cnt[c]), sum[c] / cnt[c]};
  out.rho1 = PooledLag1(whitened_series);
  for (int c = 0; c < kNumLogChannels; ++c) out.rho1_channel[c] = PooledLag1(channel_series[c]);
  out.n_eff = EffectiveSampleSize(static_cast<double>(out.n_residuals), out.rho1);

  // Jacobian at the solution (no manifolds, every parameter a column) for the statistics.
  std::vector<ParameterDef> all = defs;
  std::vector<double> s_all = s;
  if (extra_for_score) {
    for (const auto& e : *extra_for_score) all.push_back(e), s_all.push_back(0.0);
  }
  const int na = static_cast<int>(all.size());
  std::vector<int> keep;
  for (int k = 0; k < na; ++k)
    if (k >= np ? (!all[k].per_run || run_active(all[k].run)) : free[k]) keep.push_back(k);
  Eigen::MatrixXd sandwich;    // covariance of the kept s with coloured residuals (fits only)
  Eigen::MatrixXd propagated;  // ... with model-free output noise and input noise (fits only)
  if (!keep.empty()) {
    ceres::Problem::Options eo_opts;
    ceres::Problem ep(eo_opts);
    std::vector<double*> blocks_order;
    std::vector<ceres::ResidualBlockId> rids;
    for (int k : active) {
      SegmentCost* f = new SegmentCost{&P, k, &all, s_all, true, inv_sigma, nullptr};
      rids.push_back(ep.AddResidualBlock(
          MakeCostFor(f, P.segs[k].num_residuals, na), nullptr, x0[k].data(), s_all.data()));
      blocks_order.push_back(x0[k].data());
    }
    blocks_order.push_back(s_all.data());
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks_order;
    eo.residual_blocks = rids;
    eo.num_threads = P.opt.num_threads;
    double cost = 0;
    std::vector<double> res;
    ceres::CRSMatrix J;
    ep.Evaluate(eo, &cost, &res, nullptr, &J);
    std::vector<std::vector<int>> fixed;
    for (int k : active) fixed.push_back(P.segs[k].fixed);
    // A fit (no candidate columns) also keeps each run's share of its information: the
    // approximate leave-one-run-out (effects.cc) needs exactly these, at this solution.
    std::vector<int> seg_run;
    for (int k : active) seg_run.push_back(P.segs[k].run);
    std::vector<Accumulated> per_run;
    const bool want_runs = !extra_for_score && solve && runs_used.size() == P.runs.size() &&
                           std::find(free.begin(), free.end(), false) == free.end();
    // The residuals' colour for the sandwich covariance of a fit: each channel's AR(1)
    // coefficient, its lag-1 autocorrelation at the solution (at least 0: never narrower
    // than white).
    NoiseColour colour;
    if (!extra_for_score) {
      for (int k : active) {
        const Segment& S = P.segs[k];
        colour.rows.push_back(S.num_residuals);
        colour.channels.push_back(static_cast<int>(S.channels.size()));
        std::vector<double> phi;
        for (int c : S.channels) phi.push_back(std::clamp(out.rho1_channel[c], 0.0, 0.99));
        colour.phi.push_back(phi);
      }
    }
    // The propagated covariance of a fit: each channel's model-free output noise (the
    // residual's short-lag variogram, whitened units), and the input noise's draws.
    const bool propagate = !extra_for_score && solve && P.opt.input_noise_draws > 0;
    if (propagate) {
      out.input_noise = P.input_noise;
      for (std::size_t i = 0; i < active.size(); ++i)
        colour.draws.push_back(InputNoiseDraws(
            P, active[i], &out.defs, s, x0[active[i]], inv_sigma, P.opt.input_noise_draws));
      // The input noise's response is slow: in the residual's variogram it reads as an AR(1)
      // of high phi and would be counted twice.  Its own variogram (the draws', pooled as the
      // residual's) is taken out first: E[D_k] = D_out,k + D_in,k, the two independent.
      constexpr int kLags = 10;
      std::array<std::vector<double>, kNumLogChannels> d_in_sum, d_in_cnt;
      for (auto& v : d_in_sum) v.assign(kLags + 1, 0.0);
      for (auto& v : d_in_cnt) v.assign(kLags + 1, 0.0);
      for (std::size_t i = 0; i < active.size(); ++i) {
        const Segment& S = P.segs[active[i]];
        const int nc = static_cast<int>(S.channels.size());
        for (const std::vector<double>& dr : colour.draws[i])
          for (int ci = 0; ci < nc; ++ci) {
            const int c = S.channels[ci];
            for (int k = 1; k <= kLags; ++k)
              for (int j = k; j < S.count; ++j) {
                const double e = dr[j * nc + ci] - dr[(j - k) * nc + ci];
                d_in_sum[c][k] += e * e;
                d_in_cnt[c][k] += 1;
              }
          }
      }
      std::array<double, kNumLogChannels> var{}, phi_out{};
      for (int c = 0; c < kNumLogChannels; ++c) {
        if (channel_series[c].empty()) continue;
        std::vector<double> D = Variogram(channel_series[c], kLags);
        if (!D.empty())
          for (int k = 1; k <= kLags; ++k)
            if (d_in_cnt[c][k] > 0) D[k] = std::max(0.0, D[k] - d_in_sum[c][k] / d_in_cnt[c][k]);
        const auto [sg, ph] = VariogramNoiseOf(D);
        // Too few samples for the variogram: the residual itself, white at its lag-1.
        var[c] = sg > 0 ? sg * sg : 1.0;
        phi_out[c] = sg > 0 ? ph : std::clamp(out.rho1_channel[c], 0.0, 0.99);
        out.noise_channel[c] = std::sqrt(var[c]) * sigma[c];
        out.noise_phi_channel[c] = phi_out[c];
      }
      for (std::size_t i = 0; i < active.size(); ++i) {
        std::vector<double> v, ph;
        for (int c : P.segs[active[i]].channels) v.push_back(var[c]), ph.push_back(phi_out[c]);
        colour.out_var.push_back(v);
        colour.out_phi.push_back(ph);
      }
    }
    Accumulated acc = Reduce(J, res, static_cast<int>(active.size()), fixed, keep, na,
        want_runs ? &seg_run : nullptr, static_cast<int>(P.runs.size()), want_runs ? &per_run : nullptr,
        extra_for_score ? nullptr : &colour);
    if (want_runs) {
      out.run_information.resize(P.runs.size());
      for (std::size_t r = 0; r < P.runs.size(); ++r) {
        ReducedInformation& ri = out.run_information[r];
        ri.S = Eigen::MatrixXd::Zero(na, na);
        ri.g = Eigen::VectorXd::Zero(na);
        for (std::size_t i = 0; i < keep.size(); ++i) {
          ri.g(keep[i]) = per_run[r].g(i);
          for (std::size_t j = 0; j < keep.size(); ++j) ri.S(keep[i], keep[j]) = per_run[r].S(i, j);
        }
      }
    }
    // Priors add their information to the parameters they bind.
    for (std::size_t i = 0; i < pidx.size() && priors_in_information; ++i) {
      const auto it = std::find(keep.begin(), keep.end(), pidx[i]);
      if (it != keep.end()) {
        const int q = static_cast<int>(it - keep.begin());
        acc.S(q, q) += 1.0 / (psig[i] * psig[i]);
        acc.g(q) += (s[pidx[i]] - pmean[i]) / (psig[i] * psig[i]);
      }
    }
    if (want_runs) {
      out.information.S = acc.S;
      out.information.g = acc.g;
    }
    if (score) {
      // Full-size information over all (defs + extra); held and inactive columns zero.
      score->S = Eigen::MatrixXd::Zero(na, na);
      score->g = Eigen::VectorXd::Zero(na);
      for (std::size_t i = 0; i < keep.size(); ++i) {
        score->g(keep[i]) = acc.g(i);
        for (std::size_t j = 0; j < keep.size(); ++j) score->S(keep[i], keep[j]) = acc.S(i, j);
      }
    }
    if (!extra_for_score) {
      std::vector<std::string> names;
      for (int k : keep) names.push_back(defs[k].Label());
      out.identifiability = AnalyseInformation(acc.S, names, P.opt.identifiability);
      // Sandwich covariance S^+ M S^+ (the priors' information is in S, not in M).
      const Eigen::MatrixXd& V = out.identifiability.covariance;
      if (V.rows() == acc.M.rows() && V.rows() > 0) sandwich = V * acc.M * V;
      if (V.rows() == acc.M_prop.rows() && V.rows() > 0 && !colour.out_var.empty()) {
        // The priors' residuals are unit-variance too: their information is in the meat.
        Eigen::MatrixXd Mp = acc.M_prop;
        for (std::size_t i = 0; i < pidx.size(); ++i) {
          const auto it = std::find(keep.begin(), keep.end(), pidx[i]);
          if (it != keep.end()) Mp(it - keep.begin(), it - keep.begin()) += 1.0 / (psig[i] * psig[i]);
        }
        propagated = V * Mp * V;
      }
    }
  }
  const double inflate =
      out.n_eff > 0 ? std::sqrt(static_cast<double>(out.n_residuals) / out.n_eff) : 1.0;
  for (int k = 0; k < np; ++k) {
    FittedParameter fp;
    fp.label = defs[k].Label();
    fp.unit = defs[k].unit;
    fp.initial = defs[k].FileValue(0.0);
    fp.value = defs[k].FileValue(s[k]);
    fp.prior = defs[k].prior;
    fp.at_bound =
        defs[k].Bounded() && (std::abs(s[k] - defs[k].SLower()) < 1e-9 * (1 + std::abs(s[k])) ||
                                 std::abs(s[k] - defs[k].SUpper()) < 1e-9 * (1 + std::abs(s[k])));
    const auto it = std::find(keep.begin(), keep.end(), k);
    if (it != keep.end() && !extra_for_score && out.identifiability.sigma.size() > 0) {
      const double sg = out.identifiability.sigma(it - keep.begin());
      fp.sigma = std::isfinite(sg) ? defs[k].FileSigma(sg) : std::numeric_limits<double>::infinity();
      fp.sigma_inflated = fp.sigma * inflate;
      const long q = it - keep.begin();
      const double sw = sandwich.rows() > q ? std::sqrt(std::max(0.0, sandwich(q, q))) : 0.0;
      // The coloured-noise (AR(1) per channel) sigma; never below the white one.
      fp.sigma_sandwich = std::isfinite(sg) ? std::max(fp.sigma, defs[k].FileSigma(sw)) : fp.sigma;
      if (propagated.rows() > q)
        fp.sigma_propagated = std::isfinite(sg)
                                  ? defs[k].FileSigma(std::sqrt(std::max(0.0, propagated(q, q))))
                                  : std::numeric_limits<double>::infinity();
      // The sigma the search, the report and the corrected folder use: the propagated one,
      // never below the pooled N_eff inflation (a guard should the variogram fall short).
      if (std::isfinite(fp.sigma_propagated))
        fp.sigma_inflated = std::max(fp.sigma_inflated, fp.sigma_propagated);
    }
    out.parameters.push_back(fp);
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

LogFitResult LogProblem::Fit(const std::vector<ParameterDef>& defs, const LogFitState* start,
    const std::array<double, kNumLogChannels>& sigma, const std::vector<int>& runs_used,
    const std::vector<bool>& held) const {
  return FitImpl(*impl_, defs, start, sigma, runs_used, held, nullptr, nullptr, nullptr);
}

ReducedInformation LogProblem::Score(const std::vector<ParameterDef>& defs, const LogFitState& at,
    const std::vector<ParameterDef>& extra, const std::array<double, kNumLogChannels>& sigma,
    const std::vector<int>& runs_used, bool with_priors) const {
  ReducedInformation info;
  LogFitState start = at;
  FitImpl(
      *impl_, defs, &start, sigma, runs_used, {}, nullptr, &extra, &info, /*solve=*/false, with_priors);
  return info;
}

LogFitResult LogProblem::FitWithNoise(
    const std::vector<ParameterDef>& defs, LogFitResult* before) const {
  const LogFitOptions& o = impl_->opt;
  std::array<double, kNumLogChannels> sigma = DefaultChannelSigma();
  for (int c = 0; c < kNumLogChannels; ++c)
    if (o.sigma[c] > 0) sigma[c] = o.sigma[c];
  auto reestimate = [&](const LogFitResult& r) {
    for (int c = 0; c < kNumLogChannels; ++c)
      if (!(o.sigma[c] > 0) && r.stats[c].n > 0 && r.stats[c].rms > 0) sigma[c] = r.stats[c].rms;
  };
  const std::vector<bool> all_held(defs.size(), true);
  LogFitResult b = Fit(defs, nullptr, sigma, {}, all_held);
  reestimate(b);
  b = Fit(defs, &b.state, sigma, {}, all_held);
  if (before) *before = b;
  if (defs.empty()) return b;
  LogFitResult r = Fit(defs, &b.state, sigma, {});
  for (int pass = 1; pass < o.sigma_passes && r.ok; ++pass) {
    reestimate(r);
    r = Fit(defs, &r.state, sigma, {});
  }
  if (o.robust && r.ok) {
    for (int pass = 0; pass < o.irls_passes; ++pass) {
      std::vector<std::vector<double>> w(impl_->segs.size());
      for (std::size_t k = 0; k < impl_->segs.size(); ++k) {
        const Segment& S = impl_->segs[k];
        const RunResiduals& rr = r.residuals[S.run];
        for (int j = 0; j < S.count; ++j)
          for (int c : S.channels) {
            const double z = std::abs(rr.r[c][S.first + j] / sigma[c]);
            w[k].push_back(z > o.huber_k ? std::sqrt(o.huber_k / z) : 1.0);
          }
      }
      r = FitImpl(*impl_, defs, &r.state, sigma, {}, {}, &w, nullptr, nullptr);
    }
  }
  return r;
}

}  // namespace simauv::identify
