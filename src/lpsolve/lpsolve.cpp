/// \file
/// lp_solve backend of LpSolver (the paper's solver): the lprec is built once in the
/// constructor; Solve() only overwrites coefficients, bounds and right-hand sides, then
/// calls solve(). RegisterLpSolveBackend() hands it to control::MakeLpSolver().
#include "lc3sim/lpsolve/lpsolve.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/lp_internal.h"

// lp_lib.h defines short macros (LE, GE, EQ, TRUE, ...), so it comes after every other
// header and stays inside this file.
#include <lpsolve/lp_lib.h>

namespace lc3sim::lpsolve {
namespace {

using control::LpBackend;
using control::LpSolver;
using control::LpStatus;
using control::internal::CheckLpInput;
using control::internal::LpInputCheck;
using control::internal::NearestPowerOfTwo;

/// Passes of geometric-mean scaling before the final equilibration (lp_solve's own
/// default scaling loop also runs a handful).
constexpr int kScalingPasses = 4;

/// Entries of A below this fraction of its largest |entry| do not steer the scaling (below).
constexpr double kNegligible = 1e-12;

/// lp_solve polls its abort function about once per simplex iteration; a solve that has
/// polled this often is cycling and is stopped (see the class comment, "Cycling").
constexpr long kMaxAbortPolls = 20000;

/// lp_solve 5.5 solving LPs of one size; see lp.h for the problem.
///
/// Scaling. The LC³ rows mix entries from 1e-6 to 1e3 and lp_solve's tolerances are
/// absolute, so the LP must be scaled. lp_solve's own scaling cannot be used on a model
/// that is updated in place: it computes its factors on the first solve() only (later
/// LPs are scaled with stale factors, which in the cross-validation test made lp_solve
/// call LPs with a feasible x = 0 infeasible), and its SCALE_DYNUPDATE mode corrupts
/// values written between solves in 5.5.2.5 (wrong optima on a 1-row LP). So lp_solve's
/// scaling is off and Solve() scales each LP itself the way lp_solve's default does:
/// geometric-mean passes, then equilibration to a largest entry of 1 per row and column,
/// every factor a power of two (exact). The objective is scaled to a largest entry of 1.
///
/// Negligible entries. J⁺ and N carry rounding noise where an entry is zero by geometry
/// (1e-19 beside 1e-3 in the same column, as at a UR10 wrist singularity). Geometric
/// scaling would take such an entry at face value and stretch the scaled LP over 18
/// orders of magnitude, and lp_solve then called LPs with a feasible x = 0 infeasible
/// (2137 steps of ur10_singularity). Entries below kNegligible × the largest |A| are
/// therefore left out when the scale factors are computed; they are still written, scaled
/// like their neighbours (zeroing them instead made lp_solve's optimum worse on some
/// ill-conditioned LPs of the cross-validation).
///
/// Presolve is off: it deletes rows and columns from the model, which would break
/// updating the same (rows × cols) layout in place; the LPs are tiny anyway.
///
/// Cycling. On some degenerate LPs lp_solve 5.5.2 never ends (the controller fuzz found a
/// 6 × 7 robust LP, three rows fixed at 0 and entries of 1e-8, on which its dual simplex
/// ran for over ten minutes: test/control/lp_test.cpp). An abort function stops a solve
/// after kMaxAbortPolls polls (milliseconds; every LP of lp_test, the controller fuzz and
/// `lc3sim bench` polled at most 86 times), and Solve() reports kFailed, as for any other solver
/// failure: robust LC³ then commands its recovery offset, paper LC³ zero. A control step never
/// hangs in it.
class LpSolveLpSolver final : public LpSolver {
 public:
  /// Builds the (rows × cols) model. Throws std::runtime_error if lp_solve cannot.
  LpSolveLpSolver(int rows, int cols)
      : rows_(rows),
        cols_(cols),
        column_(static_cast<std::size_t>(rows) + 1, 0.0),
        row_factor_(static_cast<std::size_t>(rows), 1.0),
        column_factor_(static_cast<std::size_t>(cols), 1.0) {
    BuildModel();
  }

  ~LpSolveLpSolver() override { delete_lp(lp_); }

  // Even from the slack basis, a solve's last bits depend on the model's history (the
  // order its sparse storage took the entries in, rows negated by LE/GE changes): after
  // 1500 LC³ steps, every one of the next 1500 differed from a fresh model's. A fresh
  // model is the one way back.
  void Reset() override {
    delete_lp(lp_);
    lp_ = nullptr;
    BuildModel();
  }

  LpSolveLpSolver(const LpSolveLpSolver&) = delete;
  LpSolveLpSolver& operator=(const LpSolveLpSolver&) = delete;

  LpStatus Solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                 const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                 const Eigen::Ref<const Eigen::VectorXd>& x_upper, Eigen::Ref<Eigen::VectorXd> x,
                 double* objective) override {
    if (objective != nullptr) *objective = 0.0;
    const LpInputCheck check = CheckLpInput(rows_, cols_, A, c, row_lower, row_upper, x_upper, x);
    if (check != LpInputCheck::kValid) {
      if (x.size() == cols_) x.setZero();
      return check == LpInputCheck::kInfeasibleBounds ? LpStatus::kInfeasible : LpStatus::kFailed;
    }
    negligible_ = kNegligible * A.cwiseAbs().maxCoeff();
    ComputeScaling(A, c);

    // In the scaled LP, row i is multiplied by row_factor_i and x_j = column_factor_j · y_j.
    // Row types first: changing a row between LE and GE makes lp_solve negate the stored
    // row and its right-hand side, so the values below must be written afterwards.
    for (int i = 0; i < rows_; ++i) {
      const double factor = row_factor_[static_cast<std::size_t>(i)];
      SetRowBounds(i + 1, row_lower(i) * factor, row_upper(i) * factor);
    }
    // set_column writes the objective coefficient (index 0) and the whole column at once.
    for (int j = 0; j < cols_; ++j) {
      const double factor = column_factor_[static_cast<std::size_t>(j)];
      column_[0] = c(j) * factor * objective_factor_;
      for (int i = 0; i < rows_; ++i) {
        column_[static_cast<std::size_t>(i) + 1] =
            A(i, j) * row_factor_[static_cast<std::size_t>(i)] * factor;
      }
      set_column(lp_, j + 1, column_.data());
      set_upbo(lp_, j + 1, std::isinf(x_upper(j)) ? infinity_ : x_upper(j) / factor);
    }

    // Start every solve from the slack basis so the result depends on this input, not on
    // the previous step's basis (reproducible single-step replays); its last bits still
    // depend on the model's history (Reset()).
    default_basis(lp_);
    abort_polls_ = 0;
    const int result = solve(lp_);

    LpStatus status = LpStatus::kFailed;
    if (result == OPTIMAL) {
      status = LpStatus::kOptimal;
    } else if (result == PRESOLVED) {
      // Only reachable with presolve on; then the model may have lost columns, so the
      // answer is used only if the model still has all of them.
      status = get_Ncolumns(lp_) == cols_ ? LpStatus::kOptimal : LpStatus::kFailed;
    } else if (result == INFEASIBLE) {
      status = LpStatus::kInfeasible;
    }

    REAL* values = nullptr;
    if (status == LpStatus::kOptimal &&
        (get_ptr_variables(lp_, &values) == 0 || values == nullptr)) {
      status = LpStatus::kFailed;
    }
    if (status != LpStatus::kOptimal) {
      x.setZero();
      return status;
    }
    double value = 0.0;
    for (int j = 0; j < cols_; ++j) {
      x(j) = values[j] * column_factor_[static_cast<std::size_t>(j)];
      value += c(j) * x(j);
    }
    if (!std::isfinite(value)) {
      x.setZero();
      return LpStatus::kFailed;
    }
    if (objective != nullptr) *objective = value;
    return LpStatus::kOptimal;
  }

  int rows() const override { return rows_; }
  int cols() const override { return cols_; }
  LpBackend backend() const override { return LpBackend::kLpSolve; }

 private:
  /// Makes the (rows × cols) model. Throws std::runtime_error if lp_solve cannot.
  void BuildModel() {
    lp_ = make_lp(rows_, cols_);
    if (lp_ == nullptr) {
      throw std::runtime_error("lp_solve make_lp(" + std::to_string(rows_) + ", " +
                               std::to_string(cols_) + ") failed");
    }
    set_verbose(lp_, NEUTRAL);  // lp_solve must not print from inside the control loop
    put_abortfunc(lp_, &LpSolveLpSolver::AbortWhenCycling, this);
    set_maxim(lp_);
    set_presolve(lp_, PRESOLVE_NONE, get_presolveloops(lp_));
    set_scaling(lp_, SCALE_NONE);
    infinity_ = get_infinite(lp_);
    for (int i = 1; i <= rows_; ++i) set_constr_type(lp_, i, LE);
    for (int j = 1; j <= cols_; ++j) set_bounds(lp_, j, 0.0, infinity_);
  }

  /// lp_solve's abort function: true (stop) once a solve has polled kMaxAbortPolls times.
  static int __WINAPI AbortWhenCycling(lprec* /*lp*/, void* handle) {
    return ++static_cast<LpSolveLpSolver*>(handle)->abort_polls_ > kMaxAbortPolls;
  }

  /// A(i, j) for computing scale factors, 0 when it is negligible (see the class comment).
  double Entry(const Eigen::Ref<const Eigen::MatrixXd>& A, int i, int j) const {
    return std::fabs(A(i, j)) < negligible_ ? 0.0 : A(i, j);
  }

  /// Row, column and objective factors for this LP (see the class comment).
  void ComputeScaling(const Eigen::Ref<const Eigen::MatrixXd>& A,
                      const Eigen::Ref<const Eigen::VectorXd>& c) {
    for (double& factor : row_factor_) factor = 1.0;
    for (double& factor : column_factor_) factor = 1.0;
    auto scaled = [&](int i, int j) {
      return std::fabs(Entry(A, i, j)) * row_factor_[static_cast<std::size_t>(i)] *
             column_factor_[static_cast<std::size_t>(j)];
    };
    for (int pass = 0; pass < kScalingPasses; ++pass) {
      for (int i = 0; i < rows_; ++i) {
        double smallest = HUGE_VAL;
        double largest = 0.0;
        for (int j = 0; j < cols_; ++j) {
          const double entry = scaled(i, j);
          if (entry == 0.0) continue;
          smallest = std::fmin(smallest, entry);
          largest = std::fmax(largest, entry);
        }
        if (largest > 0.0) {
          row_factor_[static_cast<std::size_t>(i)] /= std::sqrt(smallest * largest);
        }
      }
      for (int j = 0; j < cols_; ++j) {
        double smallest = HUGE_VAL;
        double largest = 0.0;
        for (int i = 0; i < rows_; ++i) {
          const double entry = scaled(i, j);
          if (entry == 0.0) continue;
          smallest = std::fmin(smallest, entry);
          largest = std::fmax(largest, entry);
        }
        if (largest > 0.0) {
          column_factor_[static_cast<std::size_t>(j)] /= std::sqrt(smallest * largest);
        }
      }
    }
    // equilibrate: largest entry 1 in every row, then in every column
    for (int i = 0; i < rows_; ++i) {
      double largest = 0.0;
      for (int j = 0; j < cols_; ++j) largest = std::fmax(largest, scaled(i, j));
      if (largest > 0.0) row_factor_[static_cast<std::size_t>(i)] /= largest;
    }
    for (int j = 0; j < cols_; ++j) {
      double largest = 0.0;
      for (int i = 0; i < rows_; ++i) largest = std::fmax(largest, scaled(i, j));
      if (largest > 0.0) column_factor_[static_cast<std::size_t>(j)] /= largest;
    }
    for (double& factor : row_factor_) factor = NearestPowerOfTwo(factor);
    for (double& factor : column_factor_) factor = NearestPowerOfTwo(factor);
    double largest_cost = 0.0;
    for (int j = 0; j < cols_; ++j) {
      largest_cost =
          std::fmax(largest_cost, std::fabs(c(j)) * column_factor_[static_cast<std::size_t>(j)]);
    }
    objective_factor_ = largest_cost > 0.0 ? NearestPowerOfTwo(1.0 / largest_cost) : 1.0;
  }

  /// Writes lower ≤ row ≤ upper into lp_solve's (type, rh, range) encoding of row `row`
  /// (1-based): LE rows are rh − range ≤ row ≤ rh, GE rows rh ≤ row ≤ rh + range,
  /// EQ rows row = rh.
  void SetRowBounds(int row, double lower, double upper) {
    const bool lower_finite = std::isfinite(lower);
    const bool upper_finite = std::isfinite(upper);
    int type = LE;
    double rh = infinity_;  // free row: LE with rh = +∞ and an infinite range
    double range = infinity_;
    if (lower_finite && upper_finite && lower == upper) {
      type = EQ;
      rh = upper;
    } else if (upper_finite) {
      rh = upper;
      if (lower_finite) range = upper - lower;
    } else if (lower_finite) {
      type = GE;
      rh = lower;
    }
    // set_rh_range turns a row whose range is below lp_solve's primal tolerance into EQ,
    // so the current type is read back from lp_solve instead of being remembered here.
    if (!is_constr_type(lp_, row, type)) set_constr_type(lp_, row, type);
    set_rh(lp_, row, rh);
    if (type != EQ) set_rh_range(lp_, row, range);
  }

  int rows_;
  int cols_;
  lprec* lp_ = nullptr;
  double infinity_ = 1e30;             ///< lp_solve's "infinite" [same units as the bounds]
  std::vector<REAL> column_;           ///< (rows + 1) scratch column: objective, then A's column
  std::vector<double> row_factor_;     ///< (rows) power-of-two row scaling of this LP
  std::vector<double> column_factor_;  ///< (cols) power-of-two column scaling of this LP
  double objective_factor_ = 1.0;      ///< power-of-two scaling of the objective
  double negligible_ = 0.0;            ///< |entries| of A below this do not steer the scaling
  long abort_polls_ = 0;               ///< abort-function polls of the current solve
};

std::unique_ptr<LpSolver> MakeLpSolveSolver(int rows, int cols) {
  return std::make_unique<LpSolveLpSolver>(rows, cols);
}

}  // namespace

void RegisterLpSolveBackend() {
  control::RegisterLpBackend(LpBackend::kLpSolve, &MakeLpSolveSolver);
}

}  // namespace lc3sim::lpsolve
