#include "lc3sim/control/pseudo_inverse.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace lc3sim::control {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

const char* ToString(PseudoInverseMethod method) {
  return method == PseudoInverseMethod::kSvd ? "svd" : "lu";
}

DampedPseudoInverse::DampedPseudoInverse(int dof, PseudoInverseMethod method, double damping,
                                         double singular_threshold)
    : method_(method),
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
  if (method == PseudoInverseMethod::kSvd && !(singular_threshold > 0.0)) {
    throw std::invalid_argument("pseudo-inverse: singular_threshold s_ε must be > 0, got " +
                                std::to_string(singular_threshold));
  }
}

void DampedPseudoInverse::Compute(const Jacobian& J) {
  Matrix6d JJt;
  JJt.noalias() = J * J.transpose();
  if (method_ == PseudoInverseMethod::kLu) {
    // J⁺ = Jᵀ (JJᵀ + λ²I)⁻¹  ⇔  J⁺ᵀ = (JJᵀ + λ²I)⁻¹ J
    JJt.diagonal().array() += damping_ * damping_;
    const Eigen::LLT<Matrix6d> llt(JJt);
    scratch_ = J;
    llt.solveInPlace(scratch_);
    pinv_ = scratch_.transpose();
  } else {
    // JJᵀ = U S² Uᵀ  ⇒  J⁺ = Σ sᵢ/max(sᵢ², s_ε²) vᵢuᵢᵀ = Jᵀ U diag(1/max(sᵢ², s_ε²)) Uᵀ
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(JJt);
    const double floor = singular_threshold_ * singular_threshold_;
    const Eigen::Matrix<double, 6, 1> inverse =
        eigen.eigenvalues().cwiseMax(floor).cwiseInverse();
    Matrix6d W;
    W.noalias() = eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
    pinv_.noalias() = J.transpose() * W;
  }
  jacobian_ = J;
}

void DampedPseudoInverse::ProjectOntoNullspace(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  Eigen::Matrix<double, 6, 1> task;
  task.noalias() = jacobian_ * v;
  out = v;
  out.noalias() -= pinv_ * task;
}

}  // namespace lc3sim::control
