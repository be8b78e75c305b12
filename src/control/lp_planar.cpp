/// \file
/// The simplex method in the plane, for the two-column LPs of the direction objective
/// (docs/controllers.md, "Direction objective": columns [s; k]).
///
/// With two columns the feasible set is a convex polygon, and the simplex method is a
/// walk along its edges. When x = 0 is feasible and c ≥ 0 (every LP robust LC³ solves
/// with recovery: its rows c_min − d₀ ≤ A x ≤ c_max − d₀ contain 0) the walk starts at
/// x = 0 and needs no phase 1, no basis, no tableau and no refactorisation: at the current
/// point the active constraints span a cone of feasible directions, the best of them for c
/// is c itself or one of the cone's edges (each along an active constraint's line), and a
/// ratio test over the other constraints gives the step; the active set is carried from
/// step to step (the side a step ends on joins, those it leaves drop out), so a step costs
/// one pass over the rows. Each step raises the objective, so the walk reaches the
/// optimal vertex after a few steps (2–3 on the robust LC³ LPs; the polygon has at most
/// rows + 2 pairs of sides). Robust LC³-LU got 19 % (UR10) and 13 % (Baxter arm) faster
/// per step with it than with the general simplex (docs/performance.md).
///
/// Every other LP with two columns (x = 0 infeasible, a negative or infinite bound or
/// cost), and any walk that does not end at a point meeting every row, is handed to the
/// general simplex (lp_simplex.cpp), so the verdicts are the general simplex's. The walk
/// keeps no state between calls: its output depends on the current input only.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "lp_internal.h"

namespace lc3sim::control::internal {
namespace {

// The walk works in y = x / x_upper ∈ [0, 1]². Constraints keep their own scale (no
// normalisation: a square root and a division per row would cost more than the walk);
// every test below is relative to the magnitudes it compares, so none depends on it.
//
// Which sides are active (shape the cone of feasible directions) is kept by the walk, not
// judged from slacks: at y = 0 those whose bound is 0, after each step the side it ended on
// and those it ran along. A tolerance on the slack would stop the walk short of a vertex
// by that much — a large error where the polygon is small (bounds of 1e-5) — or let it
// approach a bound in ever smaller steps.

/// A direction d keeps an active constraint n·y ≤ h when n·d ≤ this · |n|₁ |d|₁: the
/// rounding of n·d for a d built from a parallel constraint's normal.
constexpr double kKeepsActive = 1e-14;
/// A direction d must raise the objective by more than this · ‖c‖ ‖d‖ to be taken.
constexpr double kImproving = 1e-12;

/// One side of a row: n·y ≤ upper (kUpper) or −n·y ≤ −lower (kLower).
enum Side : int { kUpper = 0, kLower = 1 };

/// A two-sided row lower ≤ n·y ≤ upper, with size = |n_x| + |n_y| > 0. The bounds
/// 0 ≤ y ≤ 1 are rows too (n a unit axis).
struct Row {
  double nx;
  double ny;
  double bound[2];  ///< [kUpper] = upper, [kLower] = lower
  double size;
};

class PlanarLpSolver final : public LpSolver {
 public:
  PlanarLpSolver(int rows, std::unique_ptr<LpSolver> general)
      : rows_(rows), general_(std::move(general)) {
    const std::size_t capacity = static_cast<std::size_t>(rows) + 2;
    rows_in_use_.resize(capacity);
    active_.resize(2 * capacity);
    active_list_.resize(2 * capacity);
  }

  LpStatus Solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                 const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                 const Eigen::Ref<const Eigen::VectorXd>& x_upper, Eigen::Ref<Eigen::VectorXd> x,
                 double* objective) override {
    if (!WalkStartsAtZero(A, c, row_lower, row_upper, x_upper, x, rows_, 2) ||
        !BuildConstraints(A, row_lower, row_upper, x_upper) ||
        !Walk(c(0) * x_upper(0), c(1) * x_upper(1)) ||
        !AcceptWalkPoint(y_, A, c, row_lower, row_upper, x_upper, x, objective, rows_, 2)) {
      return general_->Solve(A, c, row_lower, row_upper, x_upper, x, objective);
    }
    return LpStatus::kOptimal;
  }

  int rows() const override { return rows_; }
  int cols() const override { return 2; }
  LpBackend backend() const override { return LpBackend::kSimplex; }
  // The walk keeps nothing between solves; the general simplex keeps its basis.
  void Reset() override { general_->Reset(); }

 private:
  /// Adds lower ≤ n·y ≤ upper, unless n = 0 (then lower ≤ 0 ≤ upper holds).
  void Add(double nx, double ny, double lower, double upper) {
    const double size = std::fabs(nx) + std::fabs(ny);
    if (!(size > 0.0)) return;
    rows_in_use_[static_cast<std::size_t>(count_++)] = {nx, ny, {upper, lower}, size};
  }

  /// The rows and the bounds 0 ≤ y ≤ 1 as rows in y (WalkStartsAtZero() holds). False
  /// where an entry of A is not finite: the general simplex judges that input.
  bool BuildConstraints(const Eigen::Ref<const Eigen::MatrixXd>& A,
                        const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                        const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                        const Eigen::Ref<const Eigen::VectorXd>& x_upper) {
    count_ = 0;
    for (int i = 0; i < rows_; ++i) {
      const double a0 = A(i, 0);
      const double a1 = A(i, 1);
      const double lower = row_lower(i);
      const double upper = row_upper(i);
      if (!(std::isfinite(a0) && std::isfinite(a1))) return false;
      Add(a0 * x_upper(0), a1 * x_upper(1), lower, upper);
    }
    Add(1.0, 0.0, 0.0, 1.0);
    Add(0.0, 1.0, 0.0, 1.0);
    return true;
  }

  /// n·d for the outward normal n of side `side_id` (2 · row + side): how fast a step
  /// along d runs into that side (> 0) or away from it (< 0).
  double SideRate(int side_id, double dx, double dy) const {
    const Row& row = rows_in_use_[static_cast<std::size_t>(side_id / 2)];
    const double along = row.nx * dx + row.ny * dy;
    return side_id % 2 == kUpper ? along : -along;
  }

  /// Below this |n·d| a step along d runs along side `side_id` rather than into or away from
  /// it (kKeepsActive relative to |n|₁ |d|₁).
  double AlongTolerance(int side_id, double dx, double dy) const {
    const Row& row = rows_in_use_[static_cast<std::size_t>(side_id / 2)];
    return kKeepsActive * row.size * (std::fabs(dx) + std::fabs(dy));
  }

  /// From y = 0 along the best feasible direction until no direction improves c·y.
  /// False when the walk does not end (never seen; the general simplex then solves).
  bool Walk(double cx, double cy) {
    y_[0] = y_[1] = 0.0;
    if (!(cx > 0.0 || cy > 0.0)) return true;  // c = 0: every point is optimal, y = 0
    const double c_norm = std::sqrt(cx * cx + cy * cy);
    const int max_steps = 4 * count_;
    ActivateZeroBounds();
    for (int step = 0; step < max_steps; ++step) {
      double dx = 0.0;
      double dy = 0.0;
      if (!BestDirection(cx, cy, c_norm, dx, dy)) return true;  // optimal
      double length = 0.0;
      const int blocker = RatioTest(dx, dy, length);
      if (blocker < 0) return false;  // cannot happen: 0 ≤ y ≤ 1 bounds it
      y_[0] += length * dx;
      y_[1] += length * dy;
      UpdateActive(dx, dy, length, blocker);
    }
    return false;
  }

  /// The first inactive side that the walk from y along d meets, and the step `length` to
  /// it: the smallest slack / rate, compared as products so that only the winner is
  /// divided. A row's rate along d says which of its sides it moves towards; slacks are
  /// computed here, at y (a side a little beyond its bound by rounding gives length 0).
  /// The slack comes from an indexed bound and a sign rather than a branch on the side.
  int RatioTest(double dx, double dy, double& length) const {
    constexpr double kSideSign[2] = {1.0, -1.0};  // slack = sign · (bound − n·y)
    double best_slack = 1.0;
    double best_rate = 0.0;
    int blocker = -1;
    for (int j = 0; j < count_; ++j) {
      const Row& row = rows_in_use_[static_cast<std::size_t>(j)];
      const double along = row.nx * dx + row.ny * dy;
      if (along == 0.0) continue;
      const int side = along > 0.0 ? kUpper : kLower;
      if (active_[static_cast<std::size_t>(2 * j + side)]) continue;
      const double activity = row.nx * y_[0] + row.ny * y_[1];
      const double slack = kSideSign[side] * (row.bound[side] - activity);
      const double rate = std::fabs(along);
      if (slack * best_rate < best_slack * rate) {  // never true for a free side (slack ∞)
        best_slack = slack;
        best_rate = rate;
        blocker = 2 * j + side;
      }
    }
    length = blocker < 0 ? 0.0 : std::max(0.0, best_slack / best_rate);
    return blocker;
  }

  /// The active sides after a step along d: those the step ran along (all of them after a
  /// step of length 0), and the blocker. A side whose line the step met at the same point
  /// as the blocker's is not added here; if the next direction leaves it, the next ratio
  /// test meets it at once (length 0) and it joins then.
  void UpdateActive(double dx, double dy, double length, int blocker) {
    int kept = 0;
    for (int a = 0; a < active_count_; ++a) {
      const int id = active_list_[static_cast<std::size_t>(a)];
      if (length == 0.0 || std::fabs(SideRate(id, dx, dy)) <= AlongTolerance(id, dx, dy)) {
        active_list_[static_cast<std::size_t>(kept++)] = id;
      } else {
        active_[static_cast<std::size_t>(id)] = 0;
      }
    }
    active_list_[static_cast<std::size_t>(kept++)] = blocker;
    active_[static_cast<std::size_t>(blocker)] = 1;
    active_count_ = kept;
  }

  /// The sides active at y = 0, where the walk starts (listed in active_list_ as
  /// 2 · row + side): those whose bound is 0.
  void ActivateZeroBounds() {
    active_count_ = 0;
    for (int j = 0; j < count_; ++j) {
      const Row& row = rows_in_use_[static_cast<std::size_t>(j)];
      const std::size_t up = static_cast<std::size_t>(2 * j + kUpper);
      const std::size_t down = static_cast<std::size_t>(2 * j + kLower);
      const bool up_active = row.bound[kUpper] == 0.0;  // the slack at y = 0 is the bound
      const bool down_active = row.bound[kLower] == 0.0;
      active_[up] = up_active ? 1 : 0;
      active_[down] = down_active ? 1 : 0;
      if (up_active) active_list_[static_cast<std::size_t>(active_count_++)] = 2 * j + kUpper;
      if (down_active) active_list_[static_cast<std::size_t>(active_count_++)] = 2 * j + kLower;
    }
  }

  /// True when direction (dx, dy) keeps every active constraint.
  bool KeepsActive(double dx, double dy) const {
    for (int a = 0; a < active_count_; ++a) {
      const int id = active_list_[static_cast<std::size_t>(a)];
      if (SideRate(id, dx, dy) > AlongTolerance(id, dx, dy)) return false;
    }
    return true;
  }

  /// The feasible direction that raises c·y most per unit length: c itself when it keeps
  /// every active constraint, else the best edge of the cone they span (each edge runs
  /// along an active constraint's line). False when none raises it: y is optimal.
  bool BestDirection(double cx, double cy, double c_norm, double& dx, double& dy) const {
    if (KeepsActive(cx, cy)) {
      dx = cx;
      dy = cy;
      return true;
    }
    double best = kImproving * c_norm;  // gain per unit length
    bool found = false;
    for (int a = 0; a < active_count_; ++a) {
      const int id = active_list_[static_cast<std::size_t>(a)];
      const Row& row = rows_in_use_[static_cast<std::size_t>(id / 2)];
      // along the row's line, the way that raises c·y
      double ex = -row.ny;
      double ey = row.nx;
      double gain = cx * ex + cy * ey;
      if (gain < 0.0) {
        ex = -ex;
        ey = -ey;
        gain = -gain;
      }
      const double length = std::sqrt(ex * ex + ey * ey);
      if (gain > best * length && KeepsActive(ex, ey)) {
        best = gain / length;
        dx = ex;
        dy = ey;
        found = true;
      }
    }
    return found;
  }

  int rows_;
  std::unique_ptr<LpSolver> general_;  ///< the general simplex, for what the walk does not take
  std::vector<Row> rows_in_use_;       ///< (rows + 2) the nonzero rows in y, count_ in use
  std::vector<char> active_;           ///< (2 (rows + 2)) that side is active
  std::vector<int> active_list_;       ///< (2 (rows + 2)) the active sides (2j + s) …
  int active_count_ = 0;               ///< … in use
  int count_ = 0;                      ///< half-planes in use
  double y_[2] = {0.0, 0.0};           ///< current point, x / x_upper
};

}  // namespace

std::unique_ptr<LpSolver> MakePlanarBackend(int rows, std::unique_ptr<LpSolver> general) {
  return std::make_unique<PlanarLpSolver>(rows, std::move(general));
}

}  // namespace lc3sim::control::internal
