#pragma once
/// \file
/// Damped Jacobian pseudo-inverse J⁺ and nullspace projector N = I − J⁺J (SPEC §2.2).

#include <Eigen/Core>

#include "lc3sim/kinematics/chain.h"

namespace lc3sim::control {

using kinematics::Jacobian;

/// The two damped pseudo-inverses of the paper (and of its Fig. 3 timing comparison).
enum class PseudoInverseMethod {
  /// J⁺ = Jᵀ(JJᵀ + λ²I)⁻¹, solved with a Cholesky factorisation of the 6 × 6 matrix.
  kLu,
  /// J⁺ = Σ sᵢ / max(sᵢ², s_ε²) vᵢuᵢᵀ: damps only singular values below s_ε. Computed
  /// from the eigen-decomposition JJᵀ = U S² Uᵀ, which gives the same J⁺ = Jᵀ U D Uᵀ with
  /// D = diag(1 / max(sᵢ², s_ε²)) at a fraction of a full SVD's cost.
  kSvd,
};

/// "lu" or "svd".
const char* ToString(PseudoInverseMethod method);

/// Computes J⁺ (n × 6) for 6 × n Jacobians and projects onto the nullspace of J with
/// N = I − J⁺J; buffers sized once.
class DampedPseudoInverse {
 public:
  /// `damping` is λ (kLu), `singular_threshold` is s_ε (kSvd); the one in use must be > 0.
  /// Throws std::invalid_argument otherwise.
  DampedPseudoInverse(int dof, PseudoInverseMethod method, double damping,
                      double singular_threshold);

  /// Recomputes pinv() (and the J that ProjectOntoNullspace uses) for J (6 × n). Never
  /// allocates.
  void Compute(const Jacobian& J);

  const Eigen::MatrixXd& pinv() const { return pinv_; }  ///< J⁺ (n × 6)
  /// out = N v = v − J⁺(J v): O(6n), without forming the n × n matrix N (which would cost
  /// a 6n² product per step). `out` must not alias `v`. Never allocates.
  void ProjectOntoNullspace(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  PseudoInverseMethod method() const { return method_; }

 private:
  PseudoInverseMethod method_;
  double damping_;
  double singular_threshold_;
  Eigen::MatrixXd pinv_;
  Jacobian jacobian_;  // the J of the last Compute()
  Jacobian scratch_;   // 6 × n
};

}  // namespace lc3sim::control
