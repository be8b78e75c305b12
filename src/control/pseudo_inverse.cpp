#include "lc3sim/control/pseudo_inverse.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

namespace lc3sim::control {

const char* ToString(PseudoInverseMethod method) {
  return method == PseudoInverseMethod::kSvd ? "svd" : "lu";
}

const char* ToString(NullspaceProjector projector) {
  return projector == NullspaceProjector::kExact ? "exact" : "damped";
}

DampedPseudoInverse::DampedPseudoInverse(int dof, PseudoInverseMethod method, double damping,
                                         double singular_threshold, NullspaceProjector projector)
    : method_(method),
      projector_(projector),
      damping_(damping),
      singular_threshold_(singular_threshold),
      pinv_(Eigen::MatrixXd::Zero(dof, 6)),
      jacobian_(Jacobian::Zero(6, dof)),
      scratch_(6, dof) {
  if (dof <= 0) throw std::invalid_argument("pseudo-inverse: dof must be positive");
  if (method == PseudoInverseMethod::kLu && !(damping > 0.0)) {
    throw std::invalid_argument("pseudo-inverse: damping λ must be > 0, got " +
                                std::to_string(damping));
  }
  const bool uses_threshold =
      method == PseudoInverseMethod::kSvd || projector == NullspaceProjector::kExact;
  if (uses_threshold && !(singular_threshold > 0.0)) {
    throw std::invalid_argument("pseudo-inverse: singular_threshold s_ε must be > 0, got " +
                                std::to_string(singular_threshold));
  }
}

// W = U diag(1/max(sᵢ², s_ε²)) Uᵀ from JJᵀ = U S² Uᵀ, so that Jᵀ W = J⁺_ε, the
// thresholded pseudo-inverse of the kSvd method.
void DampedPseudoInverse::ComputeThresholdedWeight(const Matrix6d& JJt) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(JJt);
  const double floor = singular_threshold_ * singular_threshold_;
  const Eigen::Matrix<double, 6, 1> inverse = eigen.eigenvalues().cwiseMax(floor).cwiseInverse();
  nullspace_weight_.noalias() =
      eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
}

void DampedPseudoInverse::Compute(const Jacobian& J) {
  Matrix6d JJt;
  JJt.noalias() = J * J.transpose();
  jacobian_ = J;
  well_conditioned_ = false;
  if (method_ == PseudoInverseMethod::kSvd) {
    // J⁺ = Σ sᵢ/max(sᵢ², s_ε²) vᵢuᵢᵀ = Jᵀ W; its N = I − J⁺J is already the exact one.
    ComputeThresholdedWeight(JJt);
    pinv_.noalias() = J.transpose() * nullspace_weight_;
    return;
  }
  // J⁺ = Jᵀ (JJᵀ + λ²I)⁻¹  ⇔  J⁺ᵀ = (JJᵀ + λ²I)⁻¹ J
  Matrix6d damped = JJt;
  damped.diagonal().array() += damping_ * damping_;
  const Eigen::LLT<Matrix6d> llt(damped);
  scratch_ = J;
  llt.solveInPlace(scratch_);
  pinv_ = scratch_.transpose();
  if (projector_ == NullspaceProjector::kDamped) return;

  // Exact projector. Where every singular value is ≥ s_ε, J⁺_ε = Jᵀ(JJᵀ)⁻¹, whose W comes
  // from an undamped Cholesky factor JJᵀ = LLᵀ at a fraction of an eigen-decomposition's
  // cost. That case is proved, not guessed: Σ 1/sᵢ² = trace((JJᵀ)⁻¹) = ‖L⁻¹‖_F², so
  // ‖L⁻¹‖_F² ≤ 1/s_ε² implies min sᵢ ≥ s_ε. Otherwise the eigen-decomposition thresholds.
  const Eigen::LLT<Matrix6d> undamped(JJt);
  if (undamped.info() == Eigen::Success) {
    const Matrix6d L_inverse = undamped.matrixL().solve(Matrix6d::Identity());
    if (L_inverse.squaredNorm() * singular_threshold_ * singular_threshold_ <= 1.0) {
      nullspace_weight_.noalias() = L_inverse.transpose() * L_inverse;
      well_conditioned_ = true;
      return;
    }
  }
  ComputeThresholdedWeight(JJt);
}

void DampedPseudoInverse::ProjectOntoNullspace(const Eigen::VectorXd& v,
                                               Eigen::VectorXd& out) const {
  Eigen::Matrix<double, 6, 1> task;
  task.noalias() = jacobian_ * v;
  out = v;
  if (method_ == PseudoInverseMethod::kLu && projector_ == NullspaceProjector::kExact) {
    // N v = v − Jᵀ W (J v)
    const Eigen::Matrix<double, 6, 1> weighted = nullspace_weight_ * task;
    out.noalias() -= jacobian_.transpose() * weighted;
    return;
  }
  out.noalias() -= pinv_ * task;  // N v = v − J⁺ (J v)
}

}  // namespace lc3sim::control
