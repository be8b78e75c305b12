#include "lc3sim/control/pseudo_inverse.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lc3sim/common/decimal.h"
#include "parameter_checks.h"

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
  internal::RequireKnown("pseudo-inverse", "method", method, PseudoInverseMethod::kSvd);
  internal::RequireKnown("pseudo-inverse", "nullspace projector", projector,
                         NullspaceProjector::kExact);
  // Both checked even where the method does not use one, as a scenario file checks them:
  // a bad value is a mistake however this controller is set up.
  if (!(damping > 0.0) || !std::isfinite(damping)) {
    throw std::invalid_argument("pseudo-inverse: damping λ must be finite and > 0, got " +
                                ShortestDecimal(damping));
  }
  if (!(singular_threshold > 0.0) || !std::isfinite(singular_threshold)) {
    throw std::invalid_argument(
        "pseudo-inverse: singular_threshold s_ε must be finite and > 0, got " +
        ShortestDecimal(singular_threshold));
  }
}

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Compute() and ProjectOntoNullspace() on sizes other than the dof: a J of another width
// was silently taken (pinv() resized, an allocation), a v or out of another size was read
// or written past its end. One compare each; the message only on a mismatch.
void RequireSize(const char* function, const char* what, Eigen::Index given,
                 Eigen::Index expected) {
  if (given == expected) return;
  throw std::invalid_argument(std::string("DampedPseudoInverse::") + function + ": " + what +
                              " has " + std::to_string(given) + " entries, expected " +
                              std::to_string(expected) + " (the dof)");
}

// The Cholesky solves of the LU pseudo-inverse, B ← L⁻¹ B and B ← L⁻ᵀ B for the 6 × 6
// lower factor L and B (6 × cols), written out for six rows. Eigen solves a matrix
// right-hand side with its blocked kernel (panels of four rows, the rest by a GEMM
// update), whose set-up costs more than the whole 6 × 7 solve; these do the same
// operations in the same order (multiplying by the reciprocal of each pivot, each panel's
// update of the rows below summed as one product), so the results are bit for bit those
// of Eigen::LLT::solveInPlace and of the triangular solve of the identity (with SSE2,
// this build's target; shipped batch traces unchanged). With kLowerRhs, B is lower
// triangular (the identity, for L⁻¹): the entries of each column above its diagonal are
// 0 and stay +0 throughout (0 · a, b − 0 · L and sums of such zeros are +0 or leave b as
// it is), so they are skipped with the same bits, at less than half the operations.
// 1 / L(i, i): what both solves multiply by, computed once for the pair.
using PivotReciprocals = std::array<double, 6>;
PivotReciprocals ReciprocalsOf(const Matrix6d& L) {
  PivotReciprocals a;
  for (int i = 0; i < 6; ++i) a[i] = 1.0 / L(i, i);
  return a;
}

template <bool kLowerRhs = false, typename Rhs>
void ForwardSubstitute(const Matrix6d& L, const PivotReciprocals& a, Rhs& B) {
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    double* b = &B(0, j);
    const int first = kLowerRhs ? static_cast<int>(j) : 0;  // the first row that can be ≠ 0
    for (int i = first; i < 4; ++i) {  // first panel, rows 0–3: column-oriented
      b[i] *= a[i];
      for (int r = i + 1; r < 4; ++r) b[r] -= b[i] * L(r, i);
    }
    for (int r = 4; r < 6; ++r) {  // rows 4–5 updated by the panel as one product
      double sum = 0.0;
      for (int k = first; k < 4; ++k) sum += L(r, k) * b[k];
      b[r] -= sum;
    }
    b[4] *= a[4];  // second panel, rows 4–5
    b[5] -= b[4] * L(5, 4);
    b[5] *= a[5];
  }
}

template <typename Rhs>
void BackwardSubstitute(const Matrix6d& L, const PivotReciprocals& a, Rhs& B) {
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    double* b = &B(0, j);
    for (int i = 5; i >= 2; --i) {  // first panel, rows 5–2: row-oriented
      double sum = 0.0;
      for (int k = i + 1; k < 6; ++k) sum += L(k, i) * b[k];
      b[i] = (b[i] - sum) * a[i];
    }
    for (int r = 0; r < 2; ++r) {  // rows 0–1 updated by the panel as one product
      double sum = 0.0;
      for (int k = 2; k < 6; ++k) sum += L(k, r) * b[k];
      b[r] -= sum;
    }
    b[1] *= a[1];  // second panel, rows 1–0
    b[0] = (b[0] - L(1, 0) * b[1]) * a[0];
  }
}

// B ← (LLᵀ)⁻¹ B.
template <typename Rhs>
void SolveWithFactor(const Matrix6d& L, Rhs& B) {
  const PivotReciprocals a = ReciprocalsOf(L);
  ForwardSubstitute(L, a, B);
  BackwardSubstitute(L, a, B);
}

// L⁻¹ of a lower 6 × 6 factor, ForwardSubstitute(L, I).
Matrix6d InvertLowerFactor(const Matrix6d& L) {
  Matrix6d X = Matrix6d::Identity();
  ForwardSubstitute<true>(L, ReciprocalsOf(L), X);
  return X;
}

// XᵀX for a lower-triangular 6 × 6 X: (XᵀX)_ij = Σ_{k ≥ max(i, j)} X_ki X_kj, the lower
// triangle summed and mirrored (56 multiplications instead of the general product's 216).
Matrix6d GramOfLower(const Matrix6d& X) {
  Matrix6d G;
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
    for (int i = j; i < 6; ++i) {
      double sum = 0.0;
#pragma GCC unroll 6
      for (int k = i; k < 6; ++k) sum += X(k, i) * X(k, j);
      G(i, j) = sum;
      G(j, i) = sum;
    }
  }
  return G;
}

// P² for a symmetric 6 × 6 P: the lower triangle (P²)_ij = Σ_k P_ik P_kj = P.col(i) ·
// P.col(j), i ≥ j, summed and mirrored (126 multiplications instead of 216). GramOfLower()
// with its sums run over every k would compute the same, but its scalar sums cost 95 ns
// more per eigenpair than these vectorised dot products (interleaved harness, UR10 and
// Baxter states), and GramOfLower() keeps its own order: the Cholesky route's W is in
// every recorded trace to the bit.
Matrix6d SquareOfSymmetric(const Matrix6d& P) {
  Matrix6d S;
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
#pragma GCC unroll 6
    for (int i = j; i < 6; ++i) {
      const double sum = P.col(i).dot(P.col(j));
      S(i, j) = sum;
      S(j, i) = sum;
    }
  }
  return S;
}

// The Cholesky factor A = LLᵀ of a symmetric 6 × 6 A (lower triangle of L; its strict
// upper triangle is left as it was), column by column; false where a pivot is not > 0,
// i.e. A is not positive definite (what Eigen::LLT reports as NumericalIssue). Written out
// for six rows: Eigen's unblocked kernel takes ~570 instructions and ~8 mispredicted
// branches for this size, this about a third of that. Used for the exact projector's
// factorisations only; the damped pseudo-inverse keeps Eigen's (DLS's bits unchanged).
bool CholeskyFactor(const Matrix6d& A, Matrix6d& L) {
  // fully unrolled (the inner trip counts depend on j): loop exits were most of the
  // mispredicted branches of a rolled version
#pragma GCC unroll 6
  for (int j = 0; j < 6; ++j) {
    double pivot = A(j, j);
#pragma GCC unroll 6
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k);
    if (!(pivot > 0.0)) return false;  // also false for NaN
    const double diagonal = std::sqrt(pivot);
    L(j, j) = diagonal;
    const double inverse = 1.0 / diagonal;
#pragma GCC unroll 6
    for (int i = j + 1; i < 6; ++i) {
      double sum = A(i, j);
#pragma GCC unroll 6
      for (int k = 0; k < j; ++k) sum -= L(i, k) * L(j, k);
      L(i, j) = sum * inverse;
    }
  }
  return true;
}

}  // namespace

// W = U diag(1/max(sᵢ², s_ε²)) Uᵀ from JJᵀ = U S² Uᵀ, so that Jᵀ W = J⁺_ε, the
// thresholded pseudo-inverse of the kSvd method. With n ≤ 6 joints the nullspace is empty
// exactly where J's n singular values, the n largest eigenvalues of JJᵀ (the others are
// 0), are all ≥ s_ε.
void DampedPseudoInverse::ComputeThresholdedWeight(const Matrix6d& JJt) {
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(JJt);
  const double floor = singular_threshold_ * singular_threshold_;
  const Eigen::Matrix<double, 6, 1> inverse = eigen.eigenvalues().cwiseMax(floor).cwiseInverse();
  nullspace_weight_.noalias() =
      eigen.eigenvectors() * inverse.asDiagonal() * eigen.eigenvectors().transpose();
  const Eigen::Index n = jacobian_.cols();
  empty_nullspace_ = n <= 6 && eigen.eigenvalues()[6 - n] >= floor;  // ascending order
}

namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The most squarings of M = (A + μI)⁻¹ before the Rayleigh-quotient iteration: 2⁶ = 64
/// steps of inverse iteration on every vector at once; and the most Rayleigh-quotient
/// steps (each gains about three times the digits).
constexpr int kSquarings = 6;
/// The squaring stops early where M's powers are rank one but for this share of their
/// trace (the column's error is about that share; rounding is 6e-16).
constexpr double kRankOne = 1e-15;
/// The shift μ = this · trace(A) of the inverse iteration's A + μI: positive definite
/// (the rounding of A is 1e-16 of its trace), of condition at most 1e6, and small enough
/// that M's ratio (ρ₁ + μ)/(ρ₂ + μ) is that of A's eigenvalues themselves.
constexpr double kInverseShift = 1e-6;
constexpr int kRayleighSteps = 5;
/// An eigenpair (ρ, u) is taken when ‖JJᵀu − ρu‖ ≤ this · trace(JJᵀ).
constexpr double kEigenpairResidual = 1e-14;

double Residual(const Matrix6d& A, const Vector6d& u, double rho) {
  return (A * u - rho * u).norm();
}

// Every eigenvalue of the symmetric A is above `floor` exactly when A − floor·I is positive
// definite, i.e. when its Cholesky factorisation succeeds: one factorisation, no
// eigenvalues.
bool EigenvaluesAbove(const Matrix6d& A, double floor) {
  Matrix6d shifted = A;
  shifted.diagonal().array() -= floor;
  Matrix6d L;
  return CholeskyFactor(shifted, L);
}

// For a J of n < 6 columns: every one of its n singular values is > √floor exactly when
// the n × n JᵀJ − floor·I is positive definite; EigenvaluesAbove() decides it on JᵀJ
// padded to 6 × 6 with floor + 1 on the rest of the diagonal (eigenvalues 1 above the
// floor, which change nothing). The Gram matrix is summed in plain loops: no heap memory.
bool ColumnSingularValuesAbove(const Jacobian& J, double floor) {
  const Eigen::Index n = J.cols();
  Matrix6d gram = Matrix6d::Zero();
  gram.diagonal().setConstant(floor + 1.0);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = j; i < n; ++i) gram(i, j) = gram(j, i) = J.col(i).dot(J.col(j));
  }
  return EigenvaluesAbove(gram, floor);
}

// The smallest eigenpair (ρ, u) of a symmetric positive semi-definite A, to a residual
// ‖Au − ρu‖ ≤ tolerance: inverse iteration with A + μI (positive definite) heads for the
// smallest eigenvalue, a Rayleigh-quotient iteration settles on it to rounding where it
// has not yet. False when it does not settle.
//
// The inverse iteration runs on the explicit inverse M = (A + μI)⁻¹ = L⁻ᵀL⁻¹, squared up
// to k times: M^(2^k) = Σ μᵢ^(2^k) uᵢuᵢᵀ tends to u₁u₁ᵀ (times a scale) at the rate
// ((ρ₁ + μ)/(ρ₂ + μ))^(2^k), i.e. 2^k steps of inverse iteration in k products of
// independent multiply-adds, where each step of the iteration proper is two dependent
// triangular solves and a normalisation. Its column of the largest diagonal entry is u₁
// times (u₁)ᵢ with (u₁)ᵢ² ≥ 1/6, so no start vector is needed (one without a component
// along u₁ would find another eigenvector), and where ρ₁ is a repeated eigenvalue the
// column lies in its eigenspace, itself an eigenvector.
//
// `inverse`: M where the caller has one ((JJᵀ)⁻¹, μ = 0, from the 7-joint route's undamped
// factorisation), else nullptr.
bool SmallestEigenpair(const Matrix6d& A, const Matrix6d* inverse, double tolerance, Vector6d& u,
                       double& rho) {
  Matrix6d power;
  if (inverse) {
    power = *inverse;
  } else {
    Matrix6d shifted = A;
    shifted.diagonal().array() += kInverseShift * A.trace();
    Matrix6d L;
    if (!CholeskyFactor(shifted, L)) return false;
    power = GramOfLower(InvertLowerFactor(L));
  }
  for (int k = 0; k < kSquarings; ++k) {
    power /= power.trace();  // trace 1 (Σ μᵢ = 1) before each product: entries stay ≤ 1
    // ‖P‖_F² = Σ μᵢ² ≤ μ₁: at 1 − ε, P is u₁u₁ᵀ but for ε, and so is its column
    if (1.0 - power.squaredNorm() <= kRankOne) break;
    power = SquareOfSymmetric(power);
  }
  Eigen::Index column = 0;
  power.diagonal().maxCoeff(&column);
  u = power.col(column).normalized();
  rho = u.dot(A * u);
  double residual = Residual(A, u, rho);
  for (int k = 0; k < kRayleighSteps && !(residual <= tolerance); ++k) {
    Matrix6d shifted = A;
    shifted.diagonal().array() -= rho;
    const Vector6d next = Eigen::PartialPivLU<Matrix6d>(shifted).solve(u);
    const double norm = next.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) break;  // ρ is an eigenvalue to rounding
    u = next / norm;
    rho = u.dot(A * u);
    residual = Residual(A, u, rho);
  }
  return residual <= tolerance;
}

}  // namespace

// Near a singularity JJᵀ has a few eigenvalues below s_ε² (one, usually). With those
// eigenpairs (ρᵢ, uᵢ), W = (JJᵀ + Σ (s_ε² − ρᵢ) uᵢuᵢᵀ)⁻¹ is U diag(1/max(sᵢ², s_ε²)) Uᵀ,
// from a few 6 × 6 factorisations instead of an eigen-decomposition. They are found one
// at a time, the smallest first, each then lifted to 2 s_ε² in a deflated matrix, until a
// Cholesky factorisation of the deflated matrix − s_ε²I proves no eigenvalue below s_ε²
// is left. An error δu of u moves the lifted matrix by (s_ε² − ρ)·2‖δu‖ ≤ 2‖residual‖
// (δu ≤ residual / gap, and s_ε² − ρ ≤ the gap to the next eigenvalue above s_ε²), so W
// is as accurate as the residuals allow however close the eigenvalues are; W is kept as
// the Cholesky factor of the lifted matrix. False when an iteration does not settle on an
// eigenvalue below s_ε² (the eigen-decomposition then).
bool DampedPseudoInverse::ComputeWeightFromSmallEigenpairs(const Matrix6d& JJt,
                                                           const Matrix6d* JJt_inverse) {
  const double floor = singular_threshold_ * singular_threshold_;
  const double tolerance = kEigenpairResidual * JJt.trace();
  Matrix6d deflated = JJt;  // the eigenvalues found so far moved to 2 s_ε²
  Matrix6d lifted = JJt;    // … and to s_ε²
  // A zero row of J (a task row left free: TaskAxes::kPosition) is a zero row and column
  // of JJᵀ, whose eigenpair (0, e_i) is known exactly: lifted here, without iterating.
  bool zero_rows = false;
  for (int i = 0; i < 6; ++i) {
    if (JJt(i, i) == 0.0) {
      deflated(i, i) = 2.0 * floor;
      lifted(i, i) = floor;
      zero_rows = true;
    }
  }
  // an eigenvalue of `deflated` is below s_ε² (so on entry, unless only zero rows were)
  bool below = !zero_rows || !EigenvaluesAbove(deflated, floor);
  for (int found = 0; found < 6 && below; ++found) {
    Vector6d u;
    double rho = 0.0;
    // the first pair's inverse iteration may start from (JJᵀ)⁻¹, the deflated ones not
    const Matrix6d* start = found == 0 && !zero_rows ? JJt_inverse : nullptr;
    if (!SmallestEigenpair(deflated, start, tolerance, u, rho) || !(rho < floor)) {
      return false;
    }
    deflated.noalias() += (2.0 * floor - rho) * u * u.transpose();
    lifted.noalias() += (floor - rho) * u * u.transpose();
    below = !EigenvaluesAbove(deflated, floor);
  }
  // W = lifted⁻¹, applied through this factor (ProjectOntoNullspace())
  return !below && CholeskyFactor(lifted, weight_factor_);
}

void DampedPseudoInverse::ComputeExactWeight(const Matrix6d& JJt, const Matrix6d* JJt_inverse) {
  if (ComputeWeightFromSmallEigenpairs(JJt, JJt_inverse)) {
    route_ = ProjectorRoute::kSmallEigenpairs;
    return;
  }
  ComputeThresholdedWeight(JJt);
  route_ = ProjectorRoute::kEigenDecomposition;
}

void DampedPseudoInverse::Compute(const Jacobian& J) {
  RequireSize("Compute", "J's column count", J.cols(), pinv_.rows());
  Matrix6d JJt;
  JJt.noalias() = J * J.transpose();
  jacobian_ = J;
  route_ = ProjectorRoute::kNone;
  empty_nullspace_ = false;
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
  const Matrix6d L = llt.matrixL();
  scratch_ = J;
  SolveWithFactor(L, scratch_);
  pinv_ = scratch_.transpose();
  if (projector_ == NullspaceProjector::kDamped) return;

  // Exact projector of a J of n ≤ 6 joints: N_ε = 0 exactly where every one of its n
  // singular values is > s_ε; no W is needed then (ProjectOntoNullspace() returns zeros).
  // One Cholesky factorisation decides it: of JJᵀ − s_ε²I for n = 6; for n < 6 of the
  // n × n JᵀJ − s_ε²I, since JJᵀ's 6 − n zero eigenvalues are no nullspace of J. Near a
  // singularity W comes from JJᵀ's small eigenpairs.
  if (J.cols() <= 6) {
    const double floor = singular_threshold_ * singular_threshold_;
    if (J.cols() == 6 ? EigenvaluesAbove(JJt, floor) : ColumnSingularValuesAbove(J, floor)) {
      route_ = ProjectorRoute::kCholesky;
      empty_nullspace_ = true;
      return;
    }
    ComputeExactWeight(JJt, nullptr);
    return;
  }
  // Where every singular value is ≥ s_ε, W = (JJᵀ)⁻¹: J⁺_ε = Jᵀ(JJᵀ)⁻¹, applied through
  // an undamped Cholesky factor JJᵀ = LLᵀ (ProjectOntoNullspace() solves with it) at a
  // fraction of an eigen-decomposition's cost. That case is proved, not guessed: every
  // singular value is ≥ s_ε exactly when JJᵀ − s_ε²I is positive definite, one more
  // factorisation. Otherwise W is thresholded, from the small eigenpairs or the
  // eigen-decomposition; the first eigenpair's inverse iteration starts from (JJᵀ)⁻¹ =
  // L⁻ᵀL⁻¹.
  if (CholeskyFactor(JJt, weight_factor_)) {
    if (EigenvaluesAbove(JJt, singular_threshold_ * singular_threshold_)) {
      route_ = ProjectorRoute::kCholesky;
      return;
    }
    const Matrix6d JJt_inverse = GramOfLower(InvertLowerFactor(weight_factor_));
    ComputeExactWeight(JJt, &JJt_inverse);
    return;
  }
  ComputeExactWeight(JJt, nullptr);
}

void DampedPseudoInverse::ProjectOntoNullspace(const Eigen::VectorXd& v,
                                               Eigen::VectorXd& out) const {
  RequireSize("ProjectOntoNullspace", "v", v.size(), pinv_.rows());
  RequireSize("ProjectOntoNullspace", "out", out.size(), pinv_.rows());
  if (empty_nullspace_) {
    out.setZero();  // N = 0 exactly: the task takes every direction of a 6-joint arm
    return;
  }
  Eigen::Matrix<double, 6, 1> task;
  task.noalias() = jacobian_ * v;
  out = v;
  if (method_ == PseudoInverseMethod::kLu && projector_ == NullspaceProjector::kExact) {
    // N v = v − Jᵀ W (J v); W (J v) = L⁻ᵀL⁻¹ (J v), two solves, where W⁻¹ = LLᵀ was
    // factorised (W⁻¹ = JJᵀ, or the lifted JJᵀ of the small eigenpairs)
    Eigen::Matrix<double, 6, 1> weighted;
    if (route_ != ProjectorRoute::kEigenDecomposition) {
      weighted = task;
      SolveWithFactor(weight_factor_, weighted);
    } else {
      weighted.noalias() = nullspace_weight_ * task;
    }
    out.noalias() -= jacobian_.transpose() * weighted;
    return;
  }
  out.noalias() -= pinv_ * task;  // N v = v − J⁺ (J v)
}

PriorityPseudoInverse::PriorityPseudoInverse(int dof, double damping, double singular_threshold)
    : damping_(damping),
      singular_threshold_(singular_threshold),
      jacobian_(Jacobian::Zero(6, dof)),
      linear_(Eigen::MatrixXd::Zero(dof, 3)),
      angular_(Eigen::MatrixXd::Zero(dof, 3)),
      orientation_(Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, dof)) {}

void PriorityPseudoInverse::Compute(const Jacobian& J,
                                    const Eigen::Array<bool, Eigen::Dynamic, 1>& excluded) {
  jacobian_ = J;
  for (Eigen::Index i = 0; i < J.cols(); ++i) {
    if (excluded[i]) jacobian_.col(i).setZero();
  }
  const auto linear_rows = jacobian_.topRows<3>();      // J_p
  const auto angular_rows = jacobian_.bottomRows<3>();  // J_w
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const double lambda2 = damping_ * damping_;
  // J_p⁺, damped as the task's J⁺ is
  const Eigen::Matrix3d gram = linear_rows * linear_rows.transpose();
  linear_.noalias() = linear_rows.transpose() * (gram + lambda2 * identity).llt().solve(identity);
  // A = J_w N_p = J_w − (J_w J_pᵀ W) J_p, W thresholded at s_ε as the exact projector's:
  // (J_p J_pᵀ)⁻¹ where every σᵢ² > s_ε² (a Cholesky factorisation of J_pJ_pᵀ − s_ε²I proves
  // it), else through the eigen-decomposition
  const double floor = singular_threshold_ * singular_threshold_;
  Eigen::Matrix3d weight;
  if ((gram - floor * identity).llt().info() == Eigen::Success) {
    weight = gram.llt().solve(identity);
  } else {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(gram);
    weight = eigen.eigenvectors() *
             eigen.eigenvalues().cwiseMax(floor).cwiseInverse().asDiagonal() *
             eigen.eigenvectors().transpose();
  }
  const Eigen::Matrix3d coupling = angular_rows * linear_rows.transpose() * weight;
  orientation_.noalias() = angular_rows;
  orientation_.noalias() -= coupling * linear_rows;
  // A⁺, damped
  const Eigen::Matrix3d orientation_gram = orientation_ * orientation_.transpose();
  angular_.noalias() =
      orientation_.transpose() * (orientation_gram + lambda2 * identity).llt().solve(identity);
  // the position's own turn of the tool J_w J_p⁺, taken back by A⁺ as far as A reaches
  const Eigen::Matrix3d turn = angular_rows * linear_;
  linear_.noalias() -= angular_ * turn;
}

}  // namespace lc3sim::control
