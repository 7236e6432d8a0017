// Internal to identify/: Gaussian priors on the solver variables as a Ceres cost.
#pragma once

#include <ceres/ceres.h>

#include <algorithm>
#include <vector>

namespace simauv::identify {

/// Residuals (s_k - m_k) / sigma_k over the listed indices of one parameter block of size np.
class PriorCost : public ceres::CostFunction {
 public:
  PriorCost(int np, std::vector<int> index, std::vector<double> mean, std::vector<double> sigma)
      : index_(std::move(index)), mean_(std::move(mean)), sigma_(std::move(sigma)), np_(np) {
    set_num_residuals(static_cast<int>(index_.size()));
    mutable_parameter_block_sizes()->push_back(np);
  }
  bool Evaluate(double const* const* p, double* r, double** J) const override {
    for (std::size_t i = 0; i < index_.size(); ++i) r[i] = (p[0][index_[i]] - mean_[i]) / sigma_[i];
    if (J && J[0]) {
      std::fill(J[0], J[0] + index_.size() * np_, 0.0);
      for (std::size_t i = 0; i < index_.size(); ++i) J[0][i * np_ + index_[i]] = 1.0 / sigma_[i];
    }
    return true;
  }

 private:
  std::vector<int> index_;
  std::vector<double> mean_, sigma_;
  int np_;
};

}  // namespace simauv::identify
