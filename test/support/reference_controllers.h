#pragma once
// Independent re-statements of what LC³ builds a step on, for property tests: the exact
// nullspace projector from a full SVD and the velocity sources (docs/controllers.md).
#include <Eigen/SVD>
#include <algorithm>

#include "lc3sim/control/lc3.h"

namespace lc3sim::test {

// N = I − Σ min(1, sᵢ²/s_ε²) vᵢvᵢᵀ = I − J⁺_ε J, from Eigen's JacobiSVD.
inline Eigen::MatrixXd ExactNullspaceProjector(const Eigen::MatrixXd& J, double threshold) {
  const Eigen::Index n = J.cols();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
  for (Eigen::Index i = 0; i < svd.singularValues().size(); ++i) {
    const double s = svd.singularValues()[i];
    const double weight = std::min(1.0, s * s / (threshold * threshold));
    N -= weight * svd.matrixV().col(i) * svd.matrixV().col(i).transpose();
  }
  return N;
}

// The velocity v a step of `parameters` builds on, given the measured q̇ and the previous
// command (none before the first step).
inline Eigen::VectorXd ExpectedStepVelocity(const control::Lc3Parameters& parameters,
                                            const Eigen::VectorXd& dq,
                                            const Eigen::VectorXd* previous_command) {
  using control::VelocitySource;
  if (parameters.velocity_source == VelocitySource::kMeasured || previous_command == nullptr)
    return dq;
  const Eigen::VectorXd& u = *previous_command;
  if (parameters.velocity_source == VelocitySource::kFiltered) {
    return u + parameters.velocity_filter_gain * (dq - u);
  }
  const double tol = parameters.velocity_tolerance;
  return dq + (u - dq).cwiseMax(-tol).cwiseMin(tol);
}

}  // namespace lc3sim::test
