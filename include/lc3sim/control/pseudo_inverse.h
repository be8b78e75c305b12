#pragma once
/// \file
/// Damped Jacobian pseudo-inverse J⁺ and the nullspace projector N (docs/controllers.md,
/// "Pseudo-inverse" and "Nullspace projector").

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

/// How the nullspace projector N is formed.
enum class NullspaceProjector {
  /// N = I − J⁺J with the task's J⁺ (the paper, §I-B). With the kLu J⁺ this is not a
  /// projector onto the nullspace: J N = λ²(JJᵀ + λ²I)⁻¹ J ≠ 0, so nullspace motion
  /// moves the task and a closed loop settles off its target.
  kDamped,
  /// N = I − J⁺_ε J with J⁺_ε the thresholded pseudo-inverse of kSvd at s_ε: J N = 0
  /// wherever every singular value of J is ≥ s_ε, ‖J N‖ ≤ (2/3√3) s_ε ≈ 0.385 s_ε near a
  /// singularity; N is symmetric with eigenvalues in [0, 1] and continuous in J. With
  /// kSvd it is the same matrix as kDamped.
  kExact,
};

/// "damped" or "exact".
const char* ToString(NullspaceProjector projector);

/// Computes J⁺ (n × 6) for 6 × n Jacobians and projects onto the nullspace of J; buffers
/// sized once.
class DampedPseudoInverse {
 public:
  /// `damping` is λ (kLu), `singular_threshold` is s_ε (kSvd, and kExact projection); the
  /// ones in use must be > 0. Throws std::invalid_argument otherwise.
  DampedPseudoInverse(int dof, PseudoInverseMethod method, double damping,
                      double singular_threshold,
                      NullspaceProjector projector = NullspaceProjector::kDamped);

  /// Recomputes pinv() and the projector for J (6 × n). Never allocates. Throws
  /// std::invalid_argument (naming the function, the expected and the given size) for a
  /// J of another width than the dof n (a size compare; the controllers' Step() checks
  /// their inputs before they get here).
  void Compute(const Jacobian& J);

  const Eigen::MatrixXd& pinv() const { return pinv_; }  ///< J⁺ (n × 6)
  /// out = N v, in O(6n) without forming the n × n matrix N: v − J⁺(J v) for kDamped,
  /// v − Jᵀ W (J v) with W = U diag(1/max(sᵢ², s_ε²)) Uᵀ for kExact; exactly zero where
  /// that projector is the zero matrix (see has_empty_nullspace()). `out` must not alias
  /// `v`. Never allocates. Throws std::invalid_argument, as Compute() does, unless `v` and
  /// `out` both have n entries.
  void ProjectOntoNullspace(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  PseudoInverseMethod method() const { return method_; }
  NullspaceProjector projector() const { return projector_; }
  /// How the last Compute() formed the kExact projector of kLu (docs/controllers.md,
  /// "Nullspace projector").
  enum class ProjectorRoute {
    kNone,                ///< no exact projector (kDamped, or kSvd whose N is already exact)
    kCholesky,            ///< every singular value ≥ s_ε, proved by a Cholesky factorisation
    kSmallEigenpairs,     ///< singular values below s_ε: W from their eigenpairs
    kEigenDecomposition,  ///< W thresholded through the eigen-decomposition of JJᵀ (where
                          ///< the eigenpair iteration did not settle)
  };
  ProjectorRoute last_projector_route() const { return route_; }
  /// True when the thresholded projector of the last Compute() is the zero matrix: a J of
  /// at most 6 joints (kSvd, or kLu with kExact) with every one of its singular values
  /// ≥ s_ε, where I − J⁺_ε J = 0 and computing it would leave only rounding (1e-15).
  bool has_empty_nullspace() const { return empty_nullspace_; }

 private:
  using Matrix6d = Eigen::Matrix<double, 6, 6>;
  void ComputeThresholdedWeight(const Matrix6d& JJt);
  // W below s_ε: from the small eigenpairs, else the eigen-decomposition. `JJt_inverse`:
  // (JJᵀ)⁻¹ where an undamped factorisation already gave it (else nullptr).
  bool ComputeWeightFromSmallEigenpairs(const Matrix6d& JJt, const Matrix6d* JJt_inverse);
  void ComputeExactWeight(const Matrix6d& JJt, const Matrix6d* JJt_inverse);

  PseudoInverseMethod method_;
  NullspaceProjector projector_;
  double damping_;
  double singular_threshold_;
  ProjectorRoute route_ = ProjectorRoute::kNone;
  bool empty_nullspace_ = false;
  Eigen::MatrixXd pinv_;
  Matrix6d nullspace_weight_ = Matrix6d::Zero();  // W of kExact on kEigenDecomposition's route
  Matrix6d weight_factor_ = Matrix6d::Zero();     // L with W = L⁻ᵀL⁻¹ on the other routes
  Jacobian jacobian_;                             // the J of the last Compute()
  Jacobian scratch_;                              // 6 × n
};

/// The task-priority maps of a task the joints left cannot carry (docs/controllers.md,
/// "Where the joints left cannot carry the task"): with J_B = J with the columns of the
/// excluded joints zeroed, J_p and J_w its linear and angular rows,
///
///     linear()  = (I − A⁺ J_w) J_p⁺,  J_p⁺ = J_pᵀ (J_p J_pᵀ + λ² I)⁻¹   (n × 3)
///     angular() = A⁺ = Aᵀ (A Aᵀ + λ² I)⁻¹,  A = J_w N_p                 (n × 3)
///     N_p = I − J_pᵀ W J_p,  W = U diag(1/max(σᵢ², s_ε²)) Uᵀ,  J_p J_pᵀ = U diag(σᵢ²) Uᵀ
///
/// The position first: angular() moves the tool's orientation where J_p cannot see it
/// (J_p A⁺ = 0 wherever every σᵢ ≥ s_ε), and linear() moves the position as J_p⁺ does with
/// its own turn of the tool taken back as far as A reaches. An excluded joint's rows of both
/// are 0. Buffers sized once; Compute() never allocates.
class PriorityPseudoInverse {
 public:
  /// `damping` λ and `singular_threshold` s_ε as DampedPseudoInverse's, both > 0 (not
  /// checked here: the controller that owns this has checked them).
  PriorityPseudoInverse(int dof, double damping, double singular_threshold);
  /// `excluded`: n flags, true for the joints the maps must not move.
  void Compute(const Jacobian& J, const Eigen::Array<bool, Eigen::Dynamic, 1>& excluded);
  const Eigen::MatrixXd& linear() const { return linear_; }    ///< (n × 3)
  const Eigen::MatrixXd& angular() const { return angular_; }  ///< (n × 3)

 private:
  double damping_;
  double singular_threshold_;
  Jacobian jacobian_;                                     // J_B
  Eigen::MatrixXd linear_, angular_;                      // the maps
  Eigen::Matrix<double, 3, Eigen::Dynamic> orientation_;  // A = J_w N_p (3 × n)
};

}  // namespace lc3sim::control
