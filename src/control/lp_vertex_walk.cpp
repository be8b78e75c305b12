/// \file
/// The simplex method as a walk over the vertices of the feasible polytope, for the
/// four-column LPs of the linear-first objective (docs/controllers.md, "Linear-first
/// objective": columns [s_a; s_l; s_w; k]).
///
/// The LP max c·x, lower ≤ A x ≤ upper, 0 ≤ x ≤ x_upper is solved in y = x / x_upper, where
/// the bounds are the unit box. When x = 0 is feasible and c ≥ 0 (every LP robust LC³ builds:
/// with recovery its rows c_min − d₀ ≤ A x ≤ c_max − d₀ contain 0), the walk starts at a
/// vertex without a phase 1: the corner y_j = 1 where c_j > 0 (optimal at once when it meets
/// every row), else y = 0, whose active sides are the lower bounds y_j ≥ 0. A vertex is kept
/// as its d active sides G y = h (outward normals g_k, one side of a row or of a bound each)
/// and B = G⁻¹; the columns b_k are the edges: y − t b_k (t ≥ 0) leaves side k and keeps the
/// others. The multipliers λ = Bᵀc price them (c = Gᵀλ): the vertex is optimal when λ ≥ 0
/// (KKT), and an edge with λ_k < 0 raises c·y at the rate −λ_k. A step runs along the
/// steepest such edge (largest λ_k² / ‖b_k‖²) to the first inactive side it meets (ratio
/// test over the rows and bounds), which replaces side k; B is updated by the rank-one
/// formula for a replaced row of G, O(d²). A step of length 0 (a degenerate vertex, common
/// where a recovering joint's row bound is 0) still exchanges a side; after a few in a row
/// the choice follows Bland's smallest-index rule, which cannot cycle.
///
/// Against the tableau simplex of lp_simplex.cpp on the same LPs this needs no scaling,
/// no phase 1, no refactorisation and no polish (about 4 steps per LP of `lc3sim bench`);
/// robust LC³-LU with the linear-first objective went from 3.3× to 2.7× DLS-LU per step on
/// the UR10 and from 3.6× to 3.2× on a Baxter arm (docs/performance.md). For the
/// seven-column box LP it was slower than the tableau (6 steps of d² = 49 per LP), so that
/// LP stays there.
///
/// Every other LP (x = 0 infeasible, negative or infinite bounds or costs), a pivot too
/// small to trust, a walk that does not end, or an end point that misses a row, is handed
/// to the general simplex, so the verdicts are the general simplex's. The walk keeps no
/// state between calls: its output depends on the current input only.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

#include "lp_internal.h"

namespace lc3sim::control::internal {
namespace {

/// A side blocks a step along d only when |g·d| > this · |g|₁ |d|₁ (rounding of g·d
/// for a d that runs along the side).
constexpr double kBlockingRate = 1e-14;
/// A pivot |g·d| below this · |g|₁ |d|₁ would make B ill-conditioned: the general simplex
/// (Harris ratio test, refactorisation) takes the LP instead.
constexpr double kSmallestPivot = 1e-9;
/// An edge must raise c·y by more than this · Σ_j |c_j b_jk| to be taken.
constexpr double kImproving = 1e-12;
/// Degenerate steps in a row after which Bland's rule chooses.
constexpr int kDegenerateStepsBeforeBland = 4;

/// One side of a constraint: g·y ≤ h with g = +n (kUpper) or −n (kLower).
enum Side : int { kUpper = 0, kLower = 1 };

template <int kRows, int kCols>
class VertexWalkLpSolver final : public LpSolver {
  using RowNormals = Eigen::Matrix<double, kRows, kCols>;  // n_i = A_i ∘ x_upper
  using RowValues = Eigen::Matrix<double, kRows, 1>;
  using ColValues = Eigen::Matrix<double, kCols, 1>;
  using Inverse = Eigen::Matrix<double, kCols, kCols>;
  using RowArray = Eigen::Array<double, kRows, 1>;
  using ColArray = Eigen::Array<double, kCols, 1>;
  static constexpr int kConstraints = kRows + kCols;  // rows, then the bounds of y

 public:
  explicit VertexWalkLpSolver(std::unique_ptr<LpSolver> general) : general_(std::move(general)) {}

  LpStatus Solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                 const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                 const Eigen::Ref<const Eigen::VectorXd>& x_upper, Eigen::Ref<Eigen::VectorXd> x,
                 double* objective) override {
    if (!WalkStartsAtZero(A, c, row_lower, row_upper, x_upper, x, kRows, kCols) ||
        !BuildConstraints(A, c, row_lower, row_upper, x_upper) || !Walk() ||
        !AcceptWalkPoint<kRows, kCols>(y_, A, c, row_lower, row_upper, x_upper, x, objective, kRows,
                                       kCols)) {
      return general_->Solve(A, c, row_lower, row_upper, x_upper, x, objective);
    }
    return LpStatus::kOptimal;
  }

  int rows() const override { return kRows; }
  int cols() const override { return kCols; }
  LpBackend backend() const override { return LpBackend::kSimplex; }
  // The walk keeps nothing between solves; the general simplex keeps its basis.
  void Reset() override { general_->Reset(); }

 private:
  /// The rows in y and the objective c ∘ x_upper (WalkStartsAtZero() holds). False where
  /// an entry of A ∘ x_upper is not finite: the general simplex judges that input.
  bool BuildConstraints(const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& c,
                        const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                        const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                        const Eigen::Ref<const Eigen::VectorXd>& x_upper) {
    for (int j = 0; j < kCols; ++j) cost_[j] = c(j) * x_upper(j);
    for (int i = 0; i < kRows; ++i) {
      lower_[i] = row_lower(i);
      upper_[i] = row_upper(i);
      double size = 0.0;
      for (int j = 0; j < kCols; ++j) {
        const double entry = A(i, j) * x_upper(j);
        if (!std::isfinite(entry)) return false;
        normal_(i, j) = entry;
        size += std::fabs(entry);
      }
      size_[i] = size;
    }
    return true;
  }

  /// Outward normal g of side `side_id` (2 · constraint + side).
  ColValues SideNormal(int side_id) const {
    const int constraint = side_id / 2;
    const double sign = side_id % 2 == kUpper ? 1.0 : -1.0;
    if (constraint < kRows) return sign * normal_.row(constraint).transpose();
    return sign * ColValues::Unit(constraint - kRows);
  }
  /// |g|₁ of side `side_id`.
  double SideSize(int side_id) const {
    const int constraint = side_id / 2;
    return constraint < kRows ? size_[constraint] : 1.0;
  }

  /// True (and y there) when the corner y_j = 1 where c_j > 0, 0 elsewhere, meets every
  /// row: it is then optimal (its multipliers are c_j ≥ 0 and 0), the common case of a
  /// step where no limit binds.
  bool ProfitableCornerFeasible() {
    y_ = (cost_.array() > 0.0).select(ColValues::Ones(), ColValues::Zero());
    activity_.noalias() = normal_ * y_;
    for (int i = 0; i < kRows; ++i) {
      if (!(activity_[i] >= lower_[i] && activity_[i] <= upper_[i])) return false;
    }
    return true;
  }

  /// The profitable corner when it is feasible, else from y = 0 along improving edges until
  /// none improves c·y. False when the walk cannot be trusted (a tiny pivot) or does not
  /// end; the general simplex then solves.
  bool Walk() {
    for (int side = 0; side < 2; ++side) {
      row_active_[side].setZero();
      bound_active_[side].setZero();
    }
    if (ProfitableCornerFeasible()) return true;
    y_.setZero();
    activity_.setZero();
    inverse_ = -Inverse::Identity();  // G = −I: the sides y_j ≥ 0
    for (int j = 0; j < kCols; ++j) {
      active_[j] = 2 * (kRows + j) + kLower;
      SetActive(active_[j], 1.0);
    }
    int degenerate_steps = 0;
    const int max_steps = 8 * kConstraints;
    for (int step = 0; step < max_steps; ++step) {
      const bool bland = degenerate_steps >= kDegenerateStepsBeforeBland;
      const int leaving = ChooseEdge(bland);
      if (leaving < 0) return true;  // λ ≥ 0: optimal
      const ColValues direction = -inverse_.col(leaving);
      double length = 0.0;
      double pivot = 0.0;
      along_.noalias() = normal_ * direction;
      const int entering = RatioTest(direction, bland, &length, &pivot);
      if (entering < 0) return false;  // cannot happen: 0 ≤ y ≤ 1 bounds every edge
      if (pivot < kSmallestPivot * SideSize(entering) * direction.template lpNorm<1>()) {
        return false;
      }
      Exchange(leaving, entering, direction, length, pivot);
      degenerate_steps = length > 0.0 ? 0 : degenerate_steps + 1;
    }
    return false;
  }

  /// The active position k whose edge −b_k raises c·y most per unit length (with Bland's
  /// rule: the improving one whose side has the smallest index), or −1 when none does.
  int ChooseEdge(bool bland) const {
    // −λ = −Bᵀc; each must exceed the rounding of its own sum, Σ_j |c_j b_jk| (c's entries
    // span decades, the linear-first weights, so a bound relative to ‖c‖ would hide the
    // small ones); the score is the squared gain per unit length, λ_k² / ‖b_k‖².
    const ColArray gain = -(inverse_.transpose() * cost_).array();
    const ColArray rounding = (inverse_.cwiseAbs().transpose() * cost_).array();
    const auto improving = gain > kImproving * rounding;
    if (!improving.any()) return -1;
    if (bland) {
      int best = -1;
      for (int k = 0; k < kCols; ++k) {
        if (improving[k] && (best < 0 || active_[k] < active_[best])) best = k;
      }
      return best;
    }
    const ColArray norm = inverse_.colwise().squaredNorm().transpose().array();
    const ColArray score = improving.select(gain * gain / norm, 0.0);
    int best = 0;
    score.maxCoeff(&best);
    return best;
  }

  /// The first inactive side that y + t d meets, the step t (`length`) and the pivot g·d
  /// (> 0) there. Lengths are compared as ratios; a tie (a degenerate vertex: several sides
  /// at t = 0) goes to the largest pivot relative to |g|₁, or with Bland's rule to the
  /// smallest side index (the first met).
  int RatioTest(const ColValues& direction, bool bland, double* length, double* pivot) const {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const double blocking = kBlockingRate * direction.template lpNorm<1>();
    double best_ratio = kInfinity;
    double best_relative_rate = 0.0;
    double best_rate = 0.0;
    int blocker = -1;
    auto consider = [&](int side, int side_id, double slack, double rate, double size,
                        double active) {
      if (!(rate > blocking * size) || active != 0.0) return;
      const double ratio = std::max(0.0, slack) / rate;
      const double relative_rate = rate / size;
      if (ratio < best_ratio ||
          (ratio == best_ratio && !bland && relative_rate > best_relative_rate)) {
        best_ratio = ratio;
        best_relative_rate = relative_rate;
        best_rate = rate;
        blocker = 2 * side_id + side;
      }
    };
    for (int i = 0; i < kRows; ++i) {
      const double along = along_[i];
      if (along > 0.0) {
        consider(kUpper, i, upper_[i] - activity_[i], along, size_[i], row_active_[kUpper][i]);
      } else {
        consider(kLower, i, activity_[i] - lower_[i], -along, size_[i], row_active_[kLower][i]);
      }
    }
    for (int j = 0; j < kCols; ++j) {
      const double along = direction[j];
      if (along > 0.0) {
        consider(kUpper, kRows + j, 1.0 - y_[j], along, 1.0, bound_active_[kUpper][j]);
      } else {
        consider(kLower, kRows + j, y_[j], -along, 1.0, bound_active_[kLower][j]);
      }
    }
    if (!(best_ratio < kInfinity)) return -1;  // only sides at an infinite bound ahead
    *length = best_ratio;
    *pivot = best_rate;
    return blocker;
  }

  /// Marks side `side_id` active (1) or not (0).
  void SetActive(int side_id, double value) {
    const int constraint = side_id / 2;
    const int side = side_id % 2;
    if (constraint < kRows) {
      row_active_[side][constraint] = value;
    } else {
      bound_active_[side][constraint - kRows] = value;
    }
  }

  /// The step: y and the row activities move `length` along d, and side `entering` (outward
  /// normal g) replaces the side at active position k. With w = g·d > 0 (the pivot),
  /// b_k ← d / w and b_j ← b_j − (g·b_j) b_k for j ≠ k: G's row k replaced, G B = I again.
  void Exchange(int k, int entering, const ColValues& direction, double length, double pivot) {
    y_ += length * direction;
    activity_ += length * along_;
    const ColValues column = direction / pivot;
    ColValues projection = inverse_.transpose() * SideNormal(entering);
    projection[k] = 0.0;
    inverse_.noalias() -= column * projection.transpose();
    inverse_.col(k) = column;
    SetActive(active_[k], 0.0);
    SetActive(entering, 1.0);
    active_[k] = entering;
  }

  std::unique_ptr<LpSolver> general_;  ///< the general simplex, for what the walk does not take
  RowNormals normal_;                  ///< rows in y: n_i = A_i ∘ x_upper
  RowValues lower_;                    ///< row lower bounds
  RowValues upper_;                    ///< row upper bounds
  RowValues size_;                     ///< |n_i|₁
  ColValues cost_;                     ///< c ∘ x_upper
  Inverse inverse_;                    ///< B = G⁻¹ of the active sides
  int active_[kCols] = {};             ///< active sides (2 · constraint + side), by position
  RowArray row_active_[2];             ///< [kUpper or kLower][row]: 1 where that side is active
  ColArray bound_active_[2];           ///< [kUpper or kLower][j]: the same for y_j's bounds
  RowValues along_;                    ///< n_i · d of the last ratio test
  RowValues activity_;                 ///< n_i · y
  ColValues y_;                        ///< current vertex
};

}  // namespace

std::unique_ptr<LpSolver> MakeVertexWalkBackend(int rows, int cols,
                                                std::unique_ptr<LpSolver> general) {
  if (rows == 6 && cols == 4) return std::make_unique<VertexWalkLpSolver<6, 4>>(std::move(general));
  if (rows == 7 && cols == 4) return std::make_unique<VertexWalkLpSolver<7, 4>>(std::move(general));
  return general;
}

}  // namespace lc3sim::control::internal
