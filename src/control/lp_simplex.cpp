/// \file
/// The project's own LP backend: a dense bounded-variable primal simplex on the
/// condensed (Tucker) tableau, sized once, never allocating in Solve().
///
/// Why this algorithm
/// - The LC³ LPs have few columns (2 or 7) and few rows (6 or 7, at most 2n). Writing
///   the rows as activities r = A x with bounds row_lower ≤ r ≤ row_upper gives
///   rows + cols variables, each with two bounds, and the equations A x − r = 0. Every
///   basis has `rows` basic and `cols` nonbasic variables, and the basic ones are a linear
///   function of the nonbasic ones: x_B = T x_N with T (rows × cols). A pivot exchanges
///   one basic and one nonbasic variable in O(rows · cols), 49 multiply-adds for 7 × 7,
///   instead of factorising anything; the start basis (all row activities basic) is
///   T = A, so no phase-1 artificial columns are needed.
/// - Primal rather than dual simplex: every variable is bounded, so a bounded primal
///   method needs no dual-feasible start, and its composite phase 1 (minimise the sum
///   of bound violations of the basic variables, re-priced every iteration) doubles as
///   the infeasibility detector that LC³ needs when x = 0 violates a row. Phase 2 starts
///   from the phase-1 basis without any big-M weight.
/// - Robustness: the problem is scaled by powers of two (exact) so that every column
///   lies in [0, ~1] and every row's largest entry is ~1, which makes the tolerances
///   below meaningful for entries from 1e-6 to 1e3. Pricing is Devex (approximate
///   steepest edge: 5.6 pivots per UR10 box LP of `lc3sim bench` against 5.4 with exact
///   steepest edge, without a pass over T per iteration); the ratio test is Harris'
///   two-pass test, which prefers large pivots. T is rebuilt from A every
///   kRefactorInterval pivots and before accepting a verdict, and the verdict is
///   re-checked on the rebuilt T, unless T is still well-conditioned after few pivots
///   (TableauTrusted(): then its rounding is far below the tolerances, and the reduced
///   costs are recomputed from T instead). Basic values are recomputed from T every
///   iteration, so they never drift on their own; phase-2 reduced costs are updated with
///   each pivot (d' = d + d_s · the new pivot row, O(cols)) and recomputed from T after
///   phase 1. A variable that leaves the basis while slightly beyond its bound (Harris
///   allows that) stays where it is, as if its bound were shifted, so no pivot makes the
///   other basic values jump. An optimum with shifted bounds, or with basic
///   values beyond a bound by more than kPolishTolerance, is polished: nonbasic values
///   go back onto their bounds and iterations continue from that basis with the tight
///   tolerance. Violations below the rounding error of their own computation
///   (kRoundingSlack) are not acted on. The final x gets one step of iterative
///   refinement against the active rows.
/// - The lean path: nearly every LC³ LP starts feasible (x = 0 meets every row, or the
///   kept basis fits), so phase 2 runs first in IterateFeasible(): the same pricing and
///   pivots, but basic values updated with each step, a textbook ratio test on the exact
///   bounds (ties to the largest pivot) and whole-vector arithmetic, with the verdict
///   confirmed as below. Anything unusual (a small pivot, a run of degenerate steps, an
///   unbounded edge, values that drifted) gets the full Iterate() from the same start.
///   On the bench's random states it finishes every LP, with the same optima (to the bit
///   on the shipped batch) as the full iterations.
/// - Termination: after kDegenerateStepsBeforeBland degenerate steps in a row, entering
///   and leaving variables are chosen by Bland's smallest-index rule (which cannot
///   cycle) until a step makes progress, and for good after kIterationsBeforeBland
///   iterations; an iteration cap turns anything else into kFailed.
/// - Warm start: the basis of the last optimum is kept and tried first (T rebuilt for
///   the new A); it is taken when primal feasible, which in a control loop, where
///   consecutive LPs differ little, it nearly always is, and is then usually optimal
///   after 0–1 pivots. From the slack basis an LC³ box LP needs about 6 pivots.
/// - Determinism: the basis kept is the only state carried between calls and every
///   loop runs in a fixed order, so the same sequence of inputs gives the same bits.
/// - Speed: the LC³ shapes (6 or 7 rows; 7 or 2 columns) are compiled with their sizes
///   fixed, so the loops over rows and columns unroll (a third faster); any other size
///   runs the same code with run-time sizes.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "lp_internal.h"

namespace lc3sim::control::internal {
namespace {

// Tolerances. All apply to the scaled problem (see ScaleProblem): structural variables
// in [0, ~1], each row's largest |entry| ~1, the objective's largest |entry| ~1. Primal
// tolerances are relative to max(1, |bound|).

/// A basic variable this far beyond a bound is infeasible; this decides kInfeasible.
/// Half of the 1e-9 promised in lp.h, because the row scaling here (a power of two near
/// the largest |A_ij| x_upper_j) can be up to twice that magnitude.
constexpr double kPrimalTolerance = 5e-10;
/// Bounds are relaxed by this much in the first pass of the Harris ratio test; below
/// kPrimalTolerance so that the relaxation never makes a basic variable infeasible.
constexpr double kHarrisRelaxation = 0.5 * kPrimalTolerance;
/// Feasibility the optimum is polished to: with near-singular rows the duals are large,
/// and a violation of 1e-10 could otherwise buy a visible gain in the objective.
constexpr double kPolishTolerance = 1e-12;
/// A reduced cost (per unit of the scaled variable, objective scaled to ~1) must exceed
/// this to be worth a step.
constexpr double kDualTolerance = 1e-11;
/// A basic value computed as Σ_j T_ij x_Nj carries rounding error of about
/// ε · Σ_j |T_ij x_Nj|; violations below this many times that bound are not told apart
/// from zero (matters for the polish of near-singular LPs, where T is large).
constexpr double kRoundingSlack = 1e3 * std::numeric_limits<double>::epsilon();
/// Tableau entries below this are zero for the ratio test: they cannot move a basic
/// variable by more than 1e-14 per unit step. Larger ones all block, even when small,
/// so a long step (a bound flip over a wide range) never pushes a basic variable
/// beyond its bound unnoticed, which could otherwise cycle between the phases; among the
/// blocking ones, Harris' pass 2 takes the largest pivot.
constexpr double kZeroSlope = 1e-14;
/// A basis whose k × k block has a pivot below this (relative to the block's largest
/// entry) while T is rebuilt is treated as singular.
constexpr double kSingularTolerance = 1e-13;
/// A step shorter than this counts as degenerate (no progress).
constexpr double kDegenerateStep = 1e-12;
/// Consecutive degenerate steps before switching to Bland's rule.
constexpr int kDegenerateStepsBeforeBland = 10;
/// Iterations of one Iterate() call after which Bland's rule is used throughout (a
/// 7 × 7 LP usually needs about 6).
constexpr int kIterationsBeforeBland = 100;
/// After n warm starts in a row whose basis did not fit, the next 2^n − 1 solves start
/// cold; n stops growing here (at most 63 skipped).
constexpr int kWarmStartBackoffLimit = 6;
/// The lean phase-2 path (IterateFeasible()) takes no pivot smaller than this (entries of
/// the scaled T are ~1 at the start); Harris' ratio test in Iterate() takes those LPs.
constexpr double kLeanPivot = 1e-7;
/// Pivots between two rebuilds of T from A.
constexpr int kRefactorInterval = 24;
/// An optimum found on an updated T is accepted without rebuilding T (see
/// TableauTrusted()) after at most this many pivots …
constexpr int kTrustedPivots = 12;
/// … when every entry of T is below this magnitude: then T's accumulated rounding,
/// ~kTrustedPivots · 1e2 · ε ≈ 3e-13, stays below kDualTolerance.
constexpr double kTrustedMagnitude = 1e2;

/// Upper bound on iterations of one Iterate() call; far above what a non-cycling run
/// needs (a 7 × 7 LP takes about 6).
int MaxIterations(int rows, int cols) { return 1000 + 50 * (rows + cols); }

/// max(a, b) with std::max's result for every input (b only when b > a, so a NaN b gives
/// a), written as the comparison x86's maxsd computes: GCC compiled std::max in this
/// file's loops to branches, some of the LP's most mispredicted.
inline double Larger(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(b), _mm_set_sd(a)));  // b > a ? b : a
#else
  return b > a ? b : a;
#endif
}

/// A size known at compile time (N > 0) or at run time (N = Eigen::Dynamic), used as an
/// int: with N fixed, every loop over it has a constant bound the compiler unrolls.
template <int N>
struct Size {
  constexpr explicit Size(int /*n*/) {}
  constexpr operator int() const { return N; }
};
template <>
struct Size<Eigen::Dynamic> {
  explicit Size(int n) : n_(n) {}
  operator int() const { return n_; }
  int n_;
};

/// Dense bounded-variable primal simplex; see the file comment. kRows and kCols are the
/// LP's size when fixed at compile time, Eigen::Dynamic otherwise.
template <int kRows, int kCols>
class SimplexLpSolver final : public LpSolver {
  static constexpr int kVariables = kRows > 0 && kCols > 0 ? kRows + kCols : Eigen::Dynamic;
  // Storage sized at compile time for the fixed shapes: strides become constants and
  // nothing is reached through a heap pointer.
  using Table = Eigen::Matrix<double, kRows, kCols>;
  using Square = Eigen::Matrix<double, kCols, kCols>;
  using RowValues = Eigen::Matrix<double, kRows, 1>;
  using ColValues = Eigen::Matrix<double, kCols, 1>;
  using VariableValues = Eigen::Matrix<double, kVariables, 1>;
  using RowIndices = Eigen::Matrix<int, kRows, 1>;
  using ColIndices = Eigen::Matrix<int, kCols, 1>;
  using RowFlags = Eigen::Matrix<char, kRows, 1>;

 public:
  SimplexLpSolver(int rows, int cols)
      : rows_(rows),
        cols_(cols),
        variables_(rows + cols),
        scaled_A_(rows, cols),
        row_scale_(rows),
        row_scale_inverse_(rows),
        column_scale_(cols),
        lower_(rows + cols),
        upper_(rows + cols),
        cost_(rows + cols),
        lower_limit_(rows + cols),
        upper_limit_(rows + cols),
        relaxed_lower_(rows + cols),
        relaxed_upper_(rows + cols),
        tableau_(rows, cols),
        basic_variable_(rows),
        nonbasic_variable_(cols),
        nonbasic_at_upper_(cols),
        basic_value_(rows),
        nonbasic_value_(cols),
        basic_weight_(rows),
        reduced_cost_(cols),
        edge_norm_(cols),
        entering_movable_(cols),
        entering_score_(cols),
        movable_(rows + cols),
        basic_slack_(rows),
        slack_known_(rows),
        exact_ratio_(rows),
        entering_column_(rows),
        relaxed_ratio_(rows),
        blocks_(rows),
        blocks_at_upper_(rows),
        basis_block_(cols, cols),
        basis_block_inverse_(cols, cols),
        block_basic_position_(cols),
        block_nonbasic_position_(cols),
        structural_value_(cols),
        saved_structural_value_(cols),
        residual_(cols),
        last_basic_variable_(rows),
        last_nonbasic_variable_(cols),
        last_nonbasic_at_upper_(cols) {
    exact_ratio_.setZero();  // read (masked) by HarrisStep() for rows that do not block
    bound_side_[0] = {upper_.data(), relaxed_upper_.data(), upper_limit_.data()};
    bound_side_[1] = {lower_.data(), relaxed_lower_.data(), lower_limit_.data()};
  }
  SimplexLpSolver(const SimplexLpSolver&) = delete;  // bound_side_ points into this object
  SimplexLpSolver& operator=(const SimplexLpSolver&) = delete;

  // Every other member is set from the inputs by each Solve() before it is read.
  void Reset() override {
    has_last_basis_ = false;
    warm_start_misses_ = 0;
    warm_start_skips_ = 0;
  }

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

    ScaleProblem(A, c, row_lower, row_upper, x_upper);
    const LpStatus status = RunSimplex();
    if (status != LpStatus::kOptimal) {
      x.setZero();
      return status;
    }

    // Unscale (exact: powers of two) and clamp the tiny bound violations the
    // tolerances allow, so callers always get 0 ≤ x ≤ x_upper.
    double value = 0.0;
    for (int j = 0; j < cols_; ++j) {
      const double x_j = std::clamp(structural_value_(j) * column_scale_(j), 0.0, x_upper(j));
      x(j) = x_j;
      value += c(j) * x_j;
    }
    if (!std::isfinite(value) ||
        !RowsSatisfied<kRows, kCols>(A, row_lower, row_upper, x_upper, x, rows_, cols_)) {
      x.setZero();
      return LpStatus::kFailed;
    }
    if (objective != nullptr) *objective = value;
    return LpStatus::kOptimal;
  }

  int rows() const override { return rows_; }
  int cols() const override { return cols_; }
  LpBackend backend() const override { return LpBackend::kSimplex; }

 private:
  // Variable numbering: 0 … cols−1 are the structural variables x_j, cols … cols+rows−1
  // the row activities r_i = (A x)_i. Bland's rule uses this order.
  bool IsStructural(int variable) const { return variable < cols_; }

  static std::size_t Index(int i) { return static_cast<std::size_t>(i); }

  /// A column of T (or any `rows` values) as an Eigen vector, of fixed size for the LC³
  /// shapes, so that Eigen's packets vectorise the element-wise updates below (each
  /// element gets the same multiply and add as a scalar loop: the same bits).
  Eigen::Map<RowValues> RowMap(double* values) const { return {values, rows_}; }
  Eigen::Map<const RowValues> ConstRowMap(const double* values) const { return {values, rows_}; }
  /// y += a · x over the rows.
  void AddScaled(double* y, const double* x, double a) const { RowMap(y) += a * ConstRowMap(x); }

  /// Fills the scaled problem: y_j = x_j / column_scale_j, rows divided by row_scale_i,
  /// objective divided by one common factor. All factors are powers of two.
  void ScaleProblem(const Eigen::Ref<const Eigen::MatrixXd>& A,
                    const Eigen::Ref<const Eigen::VectorXd>& c,
                    const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                    const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                    const Eigen::Ref<const Eigen::VectorXd>& x_upper) {
    // columns: x_upper → ~1; fixed (x_upper = 0) and unbounded columns keep scale 1
    for (int j = 0; j < cols_; ++j) {
      const double bound = x_upper(j);
      column_scale_(j) = (bound > 0.0 && std::isfinite(bound)) ? NearestPowerOfTwo(bound) : 1.0;
      lower_(j) = 0.0;
      upper_(j) = bound / column_scale_(j);
    }
    // rows: largest |A_ij| · column_scale_j over the columns that can move → ~1, column by
    // column as vectors (a column that cannot move weighs 0: it leaves every maximum ≥ 0)
    row_scale_.setZero();  // the largest entries, until replaced by their scales
    for (int j = 0; j < cols_; ++j) {
      const double weight = upper_(j) > 0.0 ? column_scale_(j) : 0.0;
      row_scale_ = row_scale_.cwiseMax(weight * ConstRowMap(A.col(j).data()).cwiseAbs());
    }
    for (int i = 0; i < rows_; ++i) {
      const double largest = row_scale_(i);
      row_scale_(i) = largest > 0.0 ? NearestPowerOfTwo(largest) : 1.0;
      lower_(cols_ + i) = row_lower(i) / row_scale_(i);
      upper_(cols_ + i) = row_upper(i) / row_scale_(i);
      cost_(cols_ + i) = 0.0;
    }
    for (int i = 0; i < rows_; ++i) row_scale_inverse_(i) = 1.0 / row_scale_(i);  // exact
    for (int j = 0; j < cols_; ++j) {
      // (A_ij · column_scale_j) · row_scale_inverse_i, as a scalar loop would take it
      RowMap(&scaled_A_(0, j)) =
          (ConstRowMap(A.col(j).data()) * column_scale_(j)).cwiseProduct(row_scale_inverse_);
    }
    double largest_cost = 0.0;
    for (int j = 0; j < cols_; ++j) {
      if (upper_(j) > 0.0) {
        largest_cost = std::max(largest_cost, std::fabs(c(j)) * column_scale_(j));
      }
    }
    const double objective_scale = largest_cost > 0.0 ? NearestPowerOfTwo(largest_cost) : 1.0;
    for (int j = 0; j < cols_; ++j) cost_(j) = c(j) * column_scale_(j) / objective_scale;
    // fixed variables never move (ChooseEntering())
    movable_ = (upper_.array() > lower_.array()).template cast<double>().matrix();
  }

  /// Sets the primal tolerance and Harris relaxation, and the per-variable limits
  /// derived from them.
  void SetTolerances(double tolerance, double relaxation) {
    // max(1, |bound|) per variable, as vectors; capped at the largest double so that an
    // infinite bound gets a finite magnitude and stays infinite (∞ − finite), never 0 · ∞
    constexpr double kLargest = std::numeric_limits<double>::max();
    const auto lower = lower_.array();
    const auto upper = upper_.array();
    const auto lower_magnitude = lower.abs().cwiseMax(1.0).cwiseMin(kLargest);
    const auto upper_magnitude = upper.abs().cwiseMax(1.0).cwiseMin(kLargest);
    lower_limit_.array() = lower - tolerance * lower_magnitude;
    upper_limit_.array() = upper + tolerance * upper_magnitude;
    relaxed_lower_.array() = lower - relaxation * lower_magnitude;
    relaxed_upper_.array() = upper + relaxation * upper_magnitude;
  }

  /// Sum of bound violations of the row activities A x at the structural values `start`
  /// (by column), or at x = 0 when `start` is null. The products run over every entry, a
  /// value of 0 too (it adds ±0, which moves no sum's value), so they take no branch.
  double StartInfeasibility(const ColValues* start) const {
    double total = 0.0;
    for (int i = 0; i < rows_; ++i) {
      const double activity = start != nullptr ? StartActivity(i, *start) : 0.0;
      total +=
          Larger(0.0, lower_(cols_ + i) - activity) + Larger(0.0, activity - upper_(cols_ + i));
    }
    return total;
  }

  /// Whether the start with the profitable x_j at their upper bounds (nonbasic_value_) is
  /// at most as infeasible as x = 0. Where x = 0 is feasible (nearly every LC³ LP) that is
  /// whether the corner meets every row, decided row by row until one fails instead of
  /// summing every row's violation: the same answer (a sum of violations ≥ 0 is 0 exactly
  /// when each is).
  bool StartAtUpperBounds() const {
    const double at_zero = StartInfeasibility(nullptr);
    if (at_zero > 0.0) return StartInfeasibility(&nonbasic_value_) <= at_zero;
    for (int i = 0; i < rows_; ++i) {
      const double activity = StartActivity(i, nonbasic_value_);
      if (activity < lower_(cols_ + i) || activity > upper_(cols_ + i)) return false;
    }
    return true;
  }

  /// Row i's scaled activity Σ_j A_ij x_j at the structural values `start`.
  double StartActivity(int i, const ColValues& start) const {
    double activity = 0.0;
    for (int j = 0; j < cols_; ++j) activity += scaled_A_(i, j) * start(j);
    return activity;
  }

  /// Slack basis: every row activity basic, every x_j nonbasic at a bound, T = A.
  /// With all profitable x_j (c_j > 0, finite upper bound) at their upper bound the start
  /// is often already optimal (LC³ steps where no limit is active); it is used unless it is
  /// less feasible than x = 0.
  void SetStartBasis() {
    for (int j = 0; j < cols_; ++j) {
      const bool profitable = cost_(j) > 0.0 && std::isfinite(upper_(j));
      nonbasic_variable_[Index(j)] = j;
      nonbasic_at_upper_[Index(j)] = profitable ? 1 : 0;
      nonbasic_value_(j) = profitable ? upper_(j) : lower_(j);
    }
    if (!StartAtUpperBounds()) {
      for (int j = 0; j < cols_; ++j) {
        nonbasic_at_upper_[Index(j)] = 0;
        nonbasic_value_(j) = lower_(j);
      }
    }
    for (int i = 0; i < rows_; ++i) basic_variable_[Index(i)] = cols_ + i;
    tableau_ = scaled_A_;  // same size: a copy, no allocation
    block_size_ = 0;       // no basic structural variable: T needs no rebuild
    MarkTableauFresh();
  }

  /// Rounding slack of basic value i as last computed: kRoundingSlack · Σ_j |T_ij x_Nj|.
  /// Only a value beyond one of its limits needs it, so it is summed on first use after
  /// ComputeBasicValuesAndWeights() (every use comes before the next pivot or bound flip,
  /// so T and x_N are those the values were computed from), in the order a sum over all
  /// rows at once takes: the same bits, for a fraction of the rows.
  double BasicSlack(int i) {
    if (!slack_known_[Index(i)]) {
      double slack = 0.0;
      for (int j = 0; j < cols_; ++j) {
        const double value = nonbasic_value_(j);
        if (value != 0.0) slack += std::fabs(tableau_(i, j) * value);
      }
      basic_slack_(i) = slack * kRoundingSlack;
      slack_known_[Index(i)] = 1;
    }
    return basic_slack_(i);
  }
  /// Basic value i < limit − its slack; the slack is ≥ 0, so only a value below the limit
  /// itself needs it.
  bool BelowLimit(int i, double limit) {
    const double value = basic_value_(i);
    return value < limit && value < limit - BasicSlack(i);
  }
  /// Basic value i > limit + its slack.
  bool AboveLimit(int i, double limit) {
    const double value = basic_value_(i);
    return value > limit && value > limit + BasicSlack(i);
  }
  /// Basic value i ≤ limit + its slack (not merely !AboveLimit(): a NaN value is neither).
  bool AtMostLimit(int i, double limit) {
    const double value = basic_value_(i);
    return value <= limit || value <= limit + BasicSlack(i);
  }
  /// Basic value i ≥ limit − its slack.
  bool AtLeastLimit(int i, double limit) {
    const double value = basic_value_(i);
    return value >= limit || value >= limit - BasicSlack(i);
  }

  /// Basic values from T and the nonbasic values; returns whether any basic variable is
  /// infeasible and sets basic_weight_ to the phase-1 weight (+1 below its lower bound,
  /// −1 above its upper bound, 0 feasible: the gradient of minus the total violation)
  /// or, when all are feasible, to the phase-2 objective weight.
  bool ComputeBasicValuesAndWeights() {
    basic_value_.setZero();
    // Every column, also those whose nonbasic value is 0: with T finite (A is, and every
    // pivot is bounded away from 0) their terms are ±0 and leave each sum's bits as they
    // are, and skipping them was a branch that the varying pattern of bounds at 0 made one
    // of the LP's most mispredicted.
    for (int j = 0; j < cols_; ++j) {
      const double value = nonbasic_value_(j);
      const double* column = tableau_.data() + static_cast<std::ptrdiff_t>(j) * rows_;
      AddScaled(basic_value_.data(), column, value);
    }
    slack_known_.setZero();  // BasicSlack() computes each on demand
    bool infeasible = false;
    for (int i = 0; i < rows_; ++i) {
      const int variable = basic_variable_[Index(i)];
      double weight = 0.0;
      if (BelowLimit(i, lower_limit_(variable))) {
        weight = 1.0;
      } else if (AboveLimit(i, upper_limit_(variable))) {
        weight = -1.0;
      }
      infeasible = infeasible || weight != 0.0;
      basic_weight_(i) = weight;
    }
    if (!infeasible) {
      for (int i = 0; i < rows_; ++i) basic_weight_(i) = cost_(basic_variable_[Index(i)]);
    }
    return infeasible;
  }

  /// Reduced costs of the nonbasic variables for the weights basic_weight_: the phase-1
  /// gradient, or (phase 2) c_N + Tᵀ c_B.
  void ComputeReducedCosts(bool phase_one) {
    if (!phase_one && (basic_weight_.array() == 0.0).all()) {
      // every basic variable costs 0 (the slack basis of a cold start): d = c_N, which is
      // what the sums give (each term is ±0), without the rows × cols products
      for (int j = 0; j < cols_; ++j) reduced_cost_(j) = cost_(nonbasic_variable_[Index(j)]);
      return;
    }
    for (int j = 0; j < cols_; ++j) {
      const double* column = tableau_.data() + static_cast<std::ptrdiff_t>(j) * rows_;
      double reduced_cost = phase_one ? 0.0 : cost_(nonbasic_variable_[Index(j)]);
      for (int i = 0; i < rows_; ++i) reduced_cost += basic_weight_(i) * column[i];
      reduced_cost_(j) = reduced_cost;
    }
  }

  /// Pricing weights: Devex reference weights, reset to 1 (the reference framework is
  /// the nonbasic set of a freshly built T); Pivot() updates them.
  void ComputeEdgeNorms() { edge_norm_.setOnes(); }

  /// Chooses the entering nonbasic position, or −1 if none improves. Sets *direction to
  /// +1 (increase from lower bound) or −1 (decrease from upper bound).
  int ChooseEntering(bool bland, int* direction) {
    if (bland) return ChooseEnteringByBland(direction);
    // Devex: improvement per unit reference length, d_j² / w_j, for the columns that can
    // move (not fixed) in an improving direction (d_j > tol at a lower bound, d_j < −tol at
    // an upper one); an ineligible column scores 0, which never wins. As whole-vector
    // arithmetic, which Eigen vectorises, and the first largest score wins, as a loop
    // comparing each to the best so far would choose.
    for (int j = 0; j < cols_; ++j) entering_movable_(j) = movable_(nonbasic_variable_[Index(j)]);
    const auto reduced_cost = reduced_cost_.array();
    const auto at_upper = nonbasic_at_upper_.array();
    const auto improvement = (1.0 - 2.0 * at_upper) * reduced_cost;  // ±d_j, exact
    entering_score_.array() = entering_movable_.array() *
                              (improvement > kDualTolerance).template cast<double>() *
                              (reduced_cost * reduced_cost / edge_norm_.array());
    Eigen::Index best = 0;
    if (!(entering_score_.maxCoeff(&best) > 0.0)) return -1;
    *direction = at_upper(best) != 0.0 ? -1 : 1;
    return static_cast<int>(best);
  }

  /// Bland's rule: the improving nonbasic variable with the smallest index.
  int ChooseEnteringByBland(int* direction) const {
    int best_position = -1;
    int best_variable = variables_;
    for (int j = 0; j < cols_; ++j) {
      const int variable = nonbasic_variable_[Index(j)];
      if (!(upper_(variable) > lower_(variable))) continue;  // fixed variables never move
      const double reduced_cost = reduced_cost_(j);
      const bool at_upper = nonbasic_at_upper_[Index(j)] != 0;
      int move = 0;
      if (!at_upper && reduced_cost > kDualTolerance) move = 1;
      if (at_upper && reduced_cost < -kDualTolerance) move = -1;
      if (move != 0 && variable < best_variable) {
        best_variable = variable;
        best_position = j;
        *direction = move;
      }
    }
    return best_position;
  }

  /// Outcome of a ratio test: which basic position leaves (kBoundFlip: the entering
  /// variable reaches its other bound first; kUnbounded: nothing stops it), at which
  /// bound, after which step.
  struct Step {
    static constexpr int kBoundFlip = -1;
    static constexpr int kUnbounded = -2;
    int leaving_position = kUnbounded;
    bool leaves_at_upper = false;
    double length = 0.0;
  };

  /// Ratio test for entering position `entering` moving in `direction`.
  Step RatioTest(int entering, int direction, bool phase_one, bool bland) {
    const int entering_variable = nonbasic_variable_[Index(entering)];
    const double range = upper_(entering_variable) - lower_(entering_variable);
    const double* column = tableau_.data() + static_cast<std::ptrdiff_t>(entering) * rows_;
    const double longest = Breakpoints(column, direction, phase_one, bland, range);
    if (!std::isfinite(longest)) return Step{};  // unbounded
    if (bland) return BlandStep(entering_variable, range, longest);
    if (range <= longest) {
      Step step;
      step.leaving_position = Step::kBoundFlip;
      step.length = range;
      return step;
    }
    return HarrisStep(column, longest);
  }

  /// Breakpoints of the ratio test: where each basic variable reaches the bound it moves
  /// towards along `column` (into exact_ratio_, relaxed_ratio_, blocks_, blocks_at_upper_).
  /// A feasible one stops there; in phase 1 an infeasible one moving towards its violated
  /// bound stops on reaching it, one moving away never stops (the phase-1 objective
  /// already counts it). Returns Harris pass 1: the longest step within the relaxed
  /// bounds (the exact minimum ratio for Bland's rule), at most `range`.
  double Breakpoints(const double* column, int direction, bool phase_one, bool bland,
                     double range) {
    double longest = range;
    for (int i = 0; i < rows_; ++i) {
      const double slope = direction * column[i];
      const int variable = basic_variable_[Index(i)];
      const double value = basic_value_(i);
      bool blocks = false;
      if (std::fabs(slope) > kZeroSlope) {
        // The bounds it moves towards and (phase 1) the one behind it, picked by the sign
        // of the slope as data, not as a branch: that sign changes from row to row and
        // from pivot to pivot. sign · value turns the lower-bound tests into upper-bound
        // ones exactly (a negation), so both sides share one set of comparisons.
        const bool up = slope > 0.0;
        const double sign = up ? 1.0 : -1.0;
        const BoundSide& toward = bound_side_[up ? 0 : 1];
        const BoundSide& behind = bound_side_[up ? 1 : 0];
        const double inverse_slope = 1.0 / slope;
        if (phase_one && Violates(i, sign, behind.limit[variable])) {
          exact_ratio_(i) = relaxed_ratio_(i) = (behind.bound[variable] - value) * inverse_slope;
          blocks_at_upper_[Index(i)] = up ? 0 : 1;
          blocks = true;
        } else if (std::isfinite(toward.bound[variable]) &&
                   Within(i, sign, toward.limit[variable])) {
          exact_ratio_(i) = (toward.bound[variable] - value) * inverse_slope;
          relaxed_ratio_(i) = (toward.relaxed[variable] - value) * inverse_slope;
          blocks_at_upper_[Index(i)] = up ? 1 : 0;
          blocks = true;
        }
      }
      blocks_[Index(i)] = blocks ? 1 : 0;
      if (blocks) {
        longest = std::min(longest, bland ? std::max(exact_ratio_(i), 0.0) : relaxed_ratio_(i));
      }
    }
    return longest;
  }

  /// sign · basic value i beyond sign · limit by more than its slack: BelowLimit() for
  /// sign = +1, AboveLimit() for sign = −1.
  bool Violates(int i, double sign, double limit) {
    const double value = sign * basic_value_(i);
    const double bound = sign * limit;
    return value < bound && value < bound - BasicSlack(i);
  }
  /// sign · basic value i at most sign · limit + its slack: AtMostLimit() for sign = +1,
  /// AtLeastLimit() for sign = −1.
  bool Within(int i, double sign, double limit) {
    const double value = sign * basic_value_(i);
    const double bound = sign * limit;
    return value <= bound || value <= bound + BasicSlack(i);
  }

  /// Bland's rule: the textbook minimum ratio; ties go to the smallest variable index (the
  /// entering variable itself when its bound flip ties).
  Step BlandStep(int entering_variable, double range, double longest) const {
    Step step;
    int best_variable = variables_;
    if (range <= longest + kDegenerateStep) {
      best_variable = entering_variable;
      step.leaving_position = Step::kBoundFlip;
      step.length = range;
    }
    for (int i = 0; i < rows_; ++i) {
      if (!blocks_[Index(i)]) continue;
      const double ratio = std::max(exact_ratio_(i), 0.0);
      const int variable = basic_variable_[Index(i)];
      if (ratio <= longest + kDegenerateStep && variable < best_variable) {
        best_variable = variable;
        step.leaving_position = i;
        step.leaves_at_upper = blocks_at_upper_[Index(i)] != 0;
        step.length = ratio;
      }
    }
    return step;
  }

  /// The row of the largest |column[i]| among those whose exact_ratio_ is at most `limit`
  /// (with kBlockingOnly, only rows whose blocks_ is set: the others' ratio is stale), −1
  /// where none is; that |pivot| in *largest_pivot. Selects, not branches, pick the row
  /// (which rows qualify differs from pivot to pivot); the first of equal pivots wins.
  template <bool kBlockingOnly>
  int LargestPivotWithin(const double* column, double limit, double* largest_pivot) const {
    double largest = 0.0;
    int row = -1;
    for (int i = 0; i < rows_; ++i) {
      // `&`, not `&&`: no branch on which rows qualify
      const bool within = exact_ratio_(i) <= limit;
      const bool candidate = kBlockingOnly ? (blocks_[Index(i)] != 0) & within : within;
      // a product, not a select: GCC compiled `candidate ? |T_is| : 0` to a branch
      const double pivot = static_cast<double>(candidate) * std::fabs(column[i]);
      const bool larger = pivot > largest;
      row = larger ? i : row;
      largest = larger ? pivot : largest;
    }
    *largest_pivot = largest;
    return row;
  }

  /// Harris pass 2: among the breakpoints within the pass-1 step, the largest pivot.
  /// Selects, not branches, pick the row (which rows qualify differs from pivot to pivot).
  Step HarrisStep(const double* column, double longest) const {
    double largest_pivot = 0.0;
    const int leaving = LargestPivotWithin<true>(column, longest, &largest_pivot);
    Step step;
    if (leaving >= 0) {
      step.leaving_position = leaving;
      step.leaves_at_upper = blocks_at_upper_[Index(leaving)] != 0;
      step.length = std::max(exact_ratio_(leaving), 0.0);
    }
    return step;
  }

  /// Exchanges basic position r and nonbasic position s (Jordan exchange on T); the
  /// leaving variable becomes nonbasic at `leaving_value` (its bound, or where it is
  /// when it already lies slightly beyond it, see Iterate()).
  void Pivot(int r, int s, bool leaves_at_upper, double leaving_value) {
    // The entering column is copied first (see ExchangeColumns()): on the stack for the
    // fixed LC³ shapes, where the compiler then knows no column write can touch it.
    if constexpr (kRows != Eigen::Dynamic) {
      const RowValues entering_column = tableau_.col(s);
      ExchangeColumns(r, s, entering_column.data());
    } else {
      entering_column_ = tableau_.col(s);  // same size: a copy, no allocation
      ExchangeColumns(r, s, entering_column_.data());
    }
    fresh_tableau_ = false;
    ++pivots_since_build_;

    const int leaving = basic_variable_[Index(r)];
    basic_variable_[Index(r)] = nonbasic_variable_[Index(s)];
    nonbasic_variable_[Index(s)] = leaving;
    nonbasic_at_upper_[Index(s)] = leaves_at_upper ? 1 : 0;
    nonbasic_value_(s) = leaving_value;
  }

  /// The arithmetic of Pivot(): T, the Devex weights and (phase 2) the reduced costs.
  /// The loop runs over every column, s too, rather than skipping s: which column enters
  /// changes from pivot to pivot, and that skip was one of the LP's most mispredicted
  /// branches. Column s's own pass is meaningless and is replaced from `entering_column`
  /// (a copy of it) and the saved d_s and w_s afterwards; every other column gets the
  /// same arithmetic as with the skip.
  void ExchangeColumns(int r, int s, const double* entering_column) {
    const int rows = rows_;
    double* data = tableau_.data();
    const double entering_cost = reduced_cost_(s);
    const double inverse_pivot = 1.0 / entering_column[r];
    const double entering_weight = edge_norm_(s);
    for (int j = 0; j < cols_; ++j) {
      double* column = data + static_cast<std::ptrdiff_t>(j) * rows;
      const double row_entry = -column[r] * inverse_pivot;
      if (row_entry != 0.0) {
        AddScaled(column, entering_column, row_entry);
      }
      column[r] = row_entry;  // overwrites the pivot row's own (meaningless) update
      // Devex: the reference weight of j grows with its share of the entering edge
      edge_norm_(j) = Larger(edge_norm_(j), row_entry * row_entry * entering_weight);
      // phase 2: d'_j = d_j + d_s T'_rj, exactly what recomputing c_N + Tᵀ c_B gives
      if (reduced_costs_current_) reduced_cost_(j) += entering_cost * row_entry;
    }
    double* pivot_column = data + static_cast<std::ptrdiff_t>(s) * rows;
    RowMap(pivot_column) = inverse_pivot * ConstRowMap(entering_column);
    pivot_column[r] = inverse_pivot;
    edge_norm_(s) = std::max(1.0, entering_weight * inverse_pivot * inverse_pivot);
    if (reduced_costs_current_) reduced_cost_(s) = entering_cost * inverse_pivot;
  }

  /// Rebuilds T from the scaled A for the current basis. With S_B the k basic structural
  /// variables and R_N the k nonbasic rows, the block M = A[R_N, S_B] (k × k) gives
  /// x_{S_B} = M⁻¹ (r_{R_N} − A[R_N, S_N] x_{S_N}) and r_{R_B} = A[R_B, :] x.
  /// Returns false if M is singular. Keeps M⁻¹ for the final refinement.
  bool Refactor() {
    if (!FindBlock()) return false;
    const int k = block_size_;
    double largest_entry = 0.0;
    for (int t = 0; t < k; ++t) {
      const int row = NonbasicRow(t);
      for (int q = 0; q < k; ++q) {
        basis_block_(t, q) = scaled_A_(row, BasicStructural(q));
        largest_entry = std::max(largest_entry, std::fabs(basis_block_(t, q)));
      }
    }
    if (k > 0 && !(largest_entry > 0.0)) return false;
    // M⁻¹ by Gauss–Jordan elimination with partial pivoting: reduce [M | I] to [I | M⁻¹]
    // (swapping rows of both halves keeps the identity valid)
    basis_block_inverse_.setIdentity();
    for (int q = 0; q < k; ++q) {
      int pivot_row = q;
      for (int t = q + 1; t < k; ++t) {
        if (std::fabs(basis_block_(t, q)) > std::fabs(basis_block_(pivot_row, q))) pivot_row = t;
      }
      if (std::fabs(basis_block_(pivot_row, q)) <= kSingularTolerance * largest_entry) return false;
      if (pivot_row != q) {
        for (int u = 0; u < k; ++u) {
          std::swap(basis_block_(q, u), basis_block_(pivot_row, u));
          std::swap(basis_block_inverse_(q, u), basis_block_inverse_(pivot_row, u));
        }
      }
      const double inverse_pivot = 1.0 / basis_block_(q, q);
      for (int u = 0; u < k; ++u) {
        basis_block_(q, u) *= inverse_pivot;
        basis_block_inverse_(q, u) *= inverse_pivot;
      }
      for (int t = 0; t < k; ++t) {
        if (t == q) continue;
        const double factor = basis_block_(t, q);
        if (factor == 0.0) continue;
        for (int u = 0; u < k; ++u) {
          basis_block_(t, u) -= factor * basis_block_(q, u);
          basis_block_inverse_(t, u) -= factor * basis_block_inverse_(q, u);
        }
      }
    }

    // rows of T for basic structural variables: x_{S_B}[q] = Σ_t M⁻¹(q, t) r_{R_N}[t] − …
    for (int q = 0; q < k; ++q) {
      const int position = block_basic_position_[Index(q)];
      for (int j = 0; j < cols_; ++j) {
        const int variable = nonbasic_variable_[Index(j)];
        double entry = 0.0;
        if (IsStructural(variable)) {
          for (int t = 0; t < k; ++t)
            entry -= basis_block_inverse_(q, t) * scaled_A_(NonbasicRow(t), variable);
        }
        tableau_(position, j) = entry;
      }
      for (int t = 0; t < k; ++t)
        tableau_(position, block_nonbasic_position_[Index(t)]) = basis_block_inverse_(q, t);
    }
    // rows of T for basic row activities: r = A[row, S_B] x_{S_B} + A[row, S_N] x_{S_N}
    for (int i = 0; i < rows_; ++i) {
      const int variable = basic_variable_[Index(i)];
      if (IsStructural(variable)) continue;
      const int row = variable - cols_;
      for (int j = 0; j < cols_; ++j) {
        const int nonbasic = nonbasic_variable_[Index(j)];
        double entry = IsStructural(nonbasic) ? scaled_A_(row, nonbasic) : 0.0;
        for (int q = 0; q < k; ++q) {
          entry +=
              scaled_A_(row, BasicStructural(q)) * tableau_(block_basic_position_[Index(q)], j);
        }
        tableau_(i, j) = entry;
      }
    }
    MarkTableauFresh();
    return true;
  }

  /// The block M of the current basis: basic positions of the structural variables (q)
  /// and nonbasic positions of the row activities (t). False if their numbers differ
  /// (cannot happen for a valid basis).
  bool FindBlock() {
    int k = 0;
    int nonbasic_rows = 0;
    for (int i = 0; i < rows_; ++i) {
      if (IsStructural(basic_variable_[Index(i)])) block_basic_position_[Index(k++)] = i;
    }
    for (int j = 0; j < cols_; ++j) {
      if (!IsStructural(nonbasic_variable_[Index(j)])) {
        block_nonbasic_position_[Index(nonbasic_rows++)] = j;
      }
    }
    block_size_ = k;
    return nonbasic_rows == k;
  }

  /// Row index of the t-th nonbasic row activity of the last FindBlock().
  int NonbasicRow(int t) const {
    return nonbasic_variable_[Index(block_nonbasic_position_[Index(t)])] - cols_;
  }
  /// Variable index of the q-th basic structural variable of the last FindBlock().
  int BasicStructural(int q) const {
    return basic_variable_[Index(block_basic_position_[Index(q)])];
  }

  /// Structural values of the current basis, refined once against the equations of the
  /// nonbasic rows, A[R_N, :] y = r_{R_N}, using M⁻¹ as T holds it (T[q-th basic
  /// structural, t-th nonbasic row] = M⁻¹(q, t)).
  void ExtractStructuralValues() {
    FindBlock();
    for (int j = 0; j < cols_; ++j) {
      const int variable = nonbasic_variable_[Index(j)];
      if (IsStructural(variable)) structural_value_(variable) = nonbasic_value_(j);
    }
    for (int i = 0; i < rows_; ++i) {
      const int variable = basic_variable_[Index(i)];
      if (IsStructural(variable)) structural_value_(variable) = basic_value_(i);
    }
    const int k = block_size_;
    for (int t = 0; t < k; ++t) {
      const int row = NonbasicRow(t);
      double activity = 0.0;
      for (int j = 0; j < cols_; ++j) activity += scaled_A_(row, j) * structural_value_(j);
      residual_(t) = nonbasic_value_(block_nonbasic_position_[Index(t)]) - activity;
    }
    for (int q = 0; q < k; ++q) {
      double correction = 0.0;
      const int position = block_basic_position_[Index(q)];
      for (int t = 0; t < k; ++t) {
        correction += tableau_(position, block_nonbasic_position_[Index(t)]) * residual_(t);
      }
      structural_value_(BasicStructural(q)) += correction;
    }
  }

  /// The whole solve from the slack basis; on kOptimal structural_value_ holds the
  /// scaled optimum.
  LpStatus RunSimplex() {
    SetTolerances(kPrimalTolerance, kHarrisRelaxation);
    const bool warm = RestoreLastBasis();
    if (!warm) SetStartBasis();
    bounds_shifted_ = false;
    LpStatus status = LpStatus::kOptimal;
    // a kept basis that fit has its values and weights computed already (TryLastBasis())
    const LeanOutcome lean = IterateFeasible(warm);
    if (lean != LeanOutcome::kOptimal) {
      // Anything the lean path does not finish gets the full iterations from the same start
      // (the kept basis fits again: the same inputs), so its verdict is theirs exactly.
      if (lean == LeanOutcome::kAbandoned && !(warm && TryLastBasis())) SetStartBasis();
      status = Iterate();
    }
    has_last_basis_ = status == LpStatus::kOptimal;
    if (status != LpStatus::kOptimal) return status;
    SaveBasis();
    if (!bounds_shifted_ && BasicValuesWithin(kPolishTolerance)) return status;

    // polish: same basis, nonbasic variables back on their exact bounds, tight tolerance;
    // keep the first answer if this does not finish
    saved_structural_value_ = structural_value_;  // same size: a copy, no allocation
    for (int j = 0; j < cols_; ++j) {
      const int variable = nonbasic_variable_[Index(j)];
      nonbasic_value_(j) = nonbasic_at_upper_[Index(j)] ? upper_(variable) : lower_(variable);
    }
    SetTolerances(kPolishTolerance, 0.0);
    if (Iterate() == LpStatus::kOptimal) {
      SaveBasis();
    } else {
      structural_value_ = saved_structural_value_;
    }
    return LpStatus::kOptimal;
  }

  /// Keeps the current (optimal) basis for the next Solve().
  void SaveBasis() {
    last_basic_variable_ = basic_variable_;  // same sizes: copies, no allocation
    last_nonbasic_variable_ = nonbasic_variable_;
    last_nonbasic_at_upper_ = nonbasic_at_upper_;
    has_last_basis_ = true;
  }

  /// Warm start: the last optimal basis, nonbasic variables on the same side where that
  /// bound is still finite, T rebuilt for the new A. Taken only if it is primal feasible
  /// for the new bounds (then phase 1 is not needed); otherwise the slack basis is used.
  /// Rebuilding T costs about as much as two pivots, so after a basis that did not fit,
  /// the next 1, 3, 7, … 63 solves start cold without trying (consecutive LPs of a servo
  /// loop fit nearly always; unrelated ones nearly never).
  bool RestoreLastBasis() {
    if (!has_last_basis_) return false;
    if (warm_start_skips_ > 0) {
      --warm_start_skips_;
      return false;
    }
    if (TryLastBasis()) {
      warm_start_misses_ = 0;
      return true;
    }
    warm_start_misses_ = std::min(warm_start_misses_ + 1, kWarmStartBackoffLimit);
    warm_start_skips_ = (1 << warm_start_misses_) - 1;
    return false;
  }

  /// The last optimal basis for the current bounds and T; whether it is primal feasible.
  bool TryLastBasis() {
    basic_variable_ = last_basic_variable_;
    nonbasic_variable_ = last_nonbasic_variable_;
    for (int j = 0; j < cols_; ++j) {
      const int variable = nonbasic_variable_[Index(j)];
      const double lower = lower_(variable);
      const double upper = upper_(variable);
      bool at_upper = last_nonbasic_at_upper_[Index(j)] != 0;
      if (at_upper && !std::isfinite(upper)) at_upper = false;
      if (!at_upper && !std::isfinite(lower)) at_upper = true;
      if (at_upper && !std::isfinite(upper)) return false;  // free: no bound to sit on
      nonbasic_at_upper_[Index(j)] = at_upper ? 1 : 0;
      nonbasic_value_(j) = at_upper ? upper : lower;
    }
    if (!Refactor()) return false;
    return !ComputeBasicValuesAndWeights();
  }

  /// T was just built from A: no pivots, no growth.
  void MarkTableauFresh() {
    fresh_tableau_ = true;
    pivots_since_build_ = 0;
  }

  /// Whether a phase-2 verdict on the updated T can be accepted without rebuilding T:
  /// after few pivots, with entries that stayed moderate, T's rounding error (about
  /// ε · pivots · largest entry) is far below the dual tolerance.
  bool TableauTrusted() const {
    if (pivots_since_build_ > kTrustedPivots) return false;
    return (tableau_.array().abs() <= kTrustedMagnitude).all();  // vectorised, no branch per entry
  }

  /// Whether every basic value last computed lies within `tolerance` · max(1, |bound|)
  /// of its bounds, beyond the rounding slack of its computation.
  bool BasicValuesWithin(double tolerance) {
    for (int i = 0; i < rows_; ++i) {
      const int variable = basic_variable_[Index(i)];
      const double lower = lower_(variable);
      const double upper = upper_(variable);
      if (BelowLimit(i, lower - tolerance * std::max(1.0, std::fabs(lower)))) return false;
      if (AboveLimit(i, upper + tolerance * std::max(1.0, std::fabs(upper)))) return false;
    }
    return true;
  }

  /// Simplex iterations from the current basis with the current tolerances, until a
  /// verdict (confirmed on a freshly built T unless TableauTrusted()) or the iteration cap.
  LpStatus Iterate() {
    bool restarted = false;   // a singular basis already forced one restart
    bool bland_only = false;  // after a restart, Bland's rule throughout
    int degenerate_steps = 0;
    const int max_iterations = MaxIterations(rows_, cols_);
    ComputeEdgeNorms();
    reduced_costs_current_ = false;

    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      const bool phase_one = ComputeBasicValuesAndWeights();
      if (phase_one || !reduced_costs_current_) {
        ComputeReducedCosts(phase_one);
        reduced_costs_current_ = !phase_one;
      }
      // Bland's rule after a run of degenerate steps, and for good once the iterations
      // run long (a cycle through phase 1 and phase 2 need not look degenerate)
      const bool bland = bland_only || degenerate_steps >= kDegenerateStepsBeforeBland ||
                         iteration >= kIterationsBeforeBland;
      int direction = 0;
      int entering = ChooseEntering(bland, &direction);
      if (entering < 0 && !fresh_tableau_ && !phase_one && TableauTrusted()) {
        // an optimum by updated reduced costs on a well-conditioned T: recompute them
        ComputeReducedCosts(false);
        entering = ChooseEntering(bland, &direction);
        if (entering < 0) {
          ExtractStructuralValues();
          return LpStatus::kOptimal;
        }
      }

      bool rebuild = pivots_since_build_ >= kRefactorInterval;
      if (entering < 0) {
        if (fresh_tableau_) {
          if (phase_one) return LpStatus::kInfeasible;
          ExtractStructuralValues();
          return LpStatus::kOptimal;
        }
        rebuild = true;  // confirm the verdict on a freshly built T
      } else {
        const Step step = RatioTest(entering, direction, phase_one, bland);
        if (step.leaving_position == Step::kUnbounded) return LpStatus::kFailed;
        TakeStep(step, entering, direction);
        degenerate_steps = step.length <= kDegenerateStep ? degenerate_steps + 1 : 0;
      }

      if (rebuild) {
        if (!Refactor()) {
          if (restarted) return LpStatus::kFailed;
          // numerically singular basis: start over from the slack basis, cautiously
          restarted = true;
          bland_only = true;
          SetStartBasis();
        }
        ComputeEdgeNorms();
        reduced_costs_current_ = false;
      }
    }
    return LpStatus::kFailed;  // iteration limit
  }

  /// Moves the entering variable along its edge: to its other bound (a bound flip, the
  /// basis stays) or until the leaving variable of the ratio test reaches its bound.
  void TakeStep(const Step& step, int entering, int direction) {
    if (step.leaving_position == Step::kBoundFlip) {
      const int variable = nonbasic_variable_[Index(entering)];
      const bool to_upper = direction > 0;
      nonbasic_at_upper_[Index(entering)] = to_upper ? 1 : 0;
      nonbasic_value_(entering) = to_upper ? upper_(variable) : lower_(variable);
      return;
    }
    // A leaving variable already beyond its bound (within tolerance: Harris lets that
    // happen) leaves where it is, as if its bound were shifted there. Snapping it onto
    // the bound would move every basic variable by violation / pivot, which with a small
    // pivot can undo phase 1 and cycle between the phases.
    const int r = step.leaving_position;
    const int leaving = basic_variable_[Index(r)];
    const double bound = step.leaves_at_upper ? upper_(leaving) : lower_(leaving);
    const bool beyond = exact_ratio_(r) < 0.0;
    bounds_shifted_ = bounds_shifted_ || beyond;
    Pivot(r, entering, step.leaves_at_upper, beyond ? basic_value_(r) : bound);
  }

  /// How IterateFeasible() ended: the optimum found, or nothing done (the start is not
  /// feasible), or stopped after steps (the start must be set again for Iterate()).
  enum class LeanOutcome { kOptimal, kNotStarted, kAbandoned };

  /// Phase 2 from a feasible basis, lean: the path of nearly every LC³ LP (x = 0, the slack
  /// basis, meets every row, or the kept basis of the last solve fits). The same pricing as
  /// Iterate(), but basic values updated with each step instead of recomputed, and a
  /// textbook ratio test (exact bounds, ties to the largest pivot) instead of Harris' two
  /// passes, so no bound is ever shifted. kOptimal, with the optimum in structural_value_,
  /// when the verdict is reached as Iterate() would confirm it (values recomputed from T
  /// and feasible, reduced costs recomputed on a fresh, trusted or rebuilt T); kNotStarted
  /// when phase 1 is needed; kAbandoned after a small pivot, a run of degenerate steps, an
  /// unbounded edge, or values that drifted beyond a bound (snapping a leaving variable
  /// onto its bound moves the others by its rounding / pivot), and RunSimplex() then starts
  /// Iterate() from the start basis again. `values_current`: the basic values and weights
  /// are those of this basis already, and feasible.
  LeanOutcome IterateFeasible(bool values_current) {
    if (!values_current && ComputeBasicValuesAndWeights()) {
      return LeanOutcome::kNotStarted;  // phase 1 needed
    }
    ComputeEdgeNorms();
    ComputeReducedCosts(false);
    reduced_costs_current_ = true;
    int degenerate_steps = 0;
    for (int steps = 0; pivots_since_build_ < kRefactorInterval; ++steps) {
      int direction = 0;
      const int entering = ChooseEntering(false, &direction);
      if (entering < 0) {
        return ConfirmFeasibleOptimum(steps > 0) ? LeanOutcome::kOptimal : LeanOutcome::kAbandoned;
      }
      const Step step = FeasibleRatioTest(entering, direction);
      if (step.leaving_position == Step::kUnbounded) return LeanOutcome::kAbandoned;
      TakeFeasibleStep(step, entering, direction);
      degenerate_steps = step.length <= kDegenerateStep ? degenerate_steps + 1 : 0;
      if (degenerate_steps >= kDegenerateStepsBeforeBland) return LeanOutcome::kAbandoned;
    }
    return LeanOutcome::kAbandoned;
  }

  /// The ratio test of IterateFeasible(): the first basic variable to reach the bound it
  /// moves towards (ties within kDegenerateStep to the largest |pivot|), or the entering
  /// variable's own bound flip. kUnbounded also when the pivot is below kLeanPivot: Harris'
  /// test in Iterate() handles that LP.
  Step FeasibleRatioTest(int entering, int direction) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    const int entering_variable = nonbasic_variable_[Index(entering)];
    const double range = upper_(entering_variable) - lower_(entering_variable);
    const double* column = tableau_.data() + static_cast<std::ptrdiff_t>(entering) * rows_;
    double shortest = kInfinity;
    for (int i = 0; i < rows_; ++i) {
      const double slope = direction * column[i];
      const int variable = basic_variable_[Index(i)];
      // the bound it moves towards, by the slope's sign bit as data (bound_side_: [0] upper,
      // [1] lower), not as a branch; a slope of ±0 does not block either way
      const double bound = bound_side_[std::signbit(slope) ? 1 : 0].bound[variable];
      // < 0 for a value a rounding error beyond its bound: a step of 0 (clamped below)
      const double ratio =
          std::fabs(slope) > kZeroSlope ? (bound - basic_value_(i)) / slope : kInfinity;
      exact_ratio_(i) = ratio;  // +∞ where the row does not block (an infinite bound too)
      shortest = ratio < shortest ? ratio : shortest;
    }
    shortest = Larger(shortest, 0.0);
    Step step;
    if (range <= shortest) {
      if (std::isfinite(range)) {
        step.leaving_position = Step::kBoundFlip;
        step.length = range;
      }
      return step;  // a bound flip, or kUnbounded
    }
    // every row's ratio is set above (+∞ where it does not block)
    double largest_pivot = 0.0;
    const int leaving =
        LargestPivotWithin<false>(column, shortest + kDegenerateStep, &largest_pivot);
    if (!(largest_pivot >= kLeanPivot)) return step;  // kUnbounded: Iterate() decides
    step.leaving_position = leaving;
    step.leaves_at_upper = direction * column[leaving] > 0.0;
    step.length = shortest;
    return step;
  }

  /// Moves the entering variable `step.length` along its edge and updates the basic values
  /// (x_B = T x_N, so Δx_B = T_s Δx_s); then the bound flip or the pivot, the leaving
  /// variable onto its exact bound.
  void TakeFeasibleStep(const Step& step, int entering, int direction) {
    const double change = direction * step.length;
    const double* column = tableau_.data() + static_cast<std::ptrdiff_t>(entering) * rows_;
    AddScaled(basic_value_.data(), column, change);
    if (step.leaving_position == Step::kBoundFlip) {
      TakeStep(step, entering, direction);
      return;
    }
    const int r = step.leaving_position;
    const int leaving = basic_variable_[Index(r)];
    const double entering_value = nonbasic_value_(entering) + change;
    Pivot(r, entering, step.leaves_at_upper,
          step.leaves_at_upper ? upper_(leaving) : lower_(leaving));
    basic_value_(r) = entering_value;
  }

  /// No entering variable in IterateFeasible(): the optimum when the basic values recomputed
  /// from T are feasible and the reduced costs hold on a fresh T, or recomputed on a trusted
  /// or rebuilt one (as Iterate() confirms a verdict); false otherwise, for Iterate().
  /// Without a step since the values were computed (`stepped` false) they stand as they are.
  bool ConfirmFeasibleOptimum(bool stepped) {
    if (stepped && ComputeBasicValuesAndWeights()) return false;  // drifted beyond a bound
    if (!fresh_tableau_) {
      if (!TableauTrusted()) {
        // confirmed on T rebuilt from A, as Iterate() would (a singular basis: Iterate())
        if (!Refactor()) return false;
        ComputeEdgeNorms();
        if (ComputeBasicValuesAndWeights()) return false;
      }
      ComputeReducedCosts(false);
      int direction = 0;
      if (ChooseEntering(false, &direction) >= 0) return false;
    }
    ExtractStructuralValues();
    return true;
  }

  Size<kRows> rows_;
  Size<kCols> cols_;
  Size<kVariables> variables_;    ///< rows + cols
  Table scaled_A_;                ///< (rows × cols) A_ij · column_scale_j / row_scale_i
  RowValues row_scale_;           ///< (rows) power-of-two row factors
  RowValues row_scale_inverse_;   ///< (rows) their reciprocals (also powers of two)
  ColValues column_scale_;        ///< (cols) power-of-two column factors
  VariableValues lower_;          ///< (rows + cols) scaled lower bounds, by variable
  VariableValues upper_;          ///< (rows + cols) scaled upper bounds, by variable
  VariableValues cost_;           ///< (rows + cols) scaled objective, by variable
  VariableValues lower_limit_;    ///< (rows + cols) below this a variable is infeasible
  VariableValues upper_limit_;    ///< (rows + cols) above this a variable is infeasible
  VariableValues relaxed_lower_;  ///< (rows + cols) Harris-relaxed lower bounds
  VariableValues relaxed_upper_;  ///< (rows + cols) Harris-relaxed upper bounds
  /// One side's bounds, relaxed bounds and limits, by variable.
  struct BoundSide {
    const double* bound;
    const double* relaxed;
    const double* limit;
  };
  /// [0] upper, [1] lower: into the vectors above, for Breakpoints() to index by the slope's
  /// sign. Kept rather than built per row: a function returning either side compiled to a
  /// branch, 21 more mispredicted branches per LP on the bench's UR10 states (cachegrind).
  BoundSide bound_side_[2];
  Table tableau_;                       ///< (rows × cols) T: x_B = T x_N
  RowIndices basic_variable_;           ///< (rows) variable at each basic position
  ColIndices nonbasic_variable_;        ///< (cols) variable at each nonbasic position
  ColValues nonbasic_at_upper_;         ///< (cols) 1 where the nonbasic variable sits at its
                                        ///< upper bound, else 0 (a number: ChooseEntering())
  RowValues basic_value_;               ///< (rows) scaled values of the basic variables
  ColValues nonbasic_value_;            ///< (cols) scaled values of the nonbasic variables
  RowValues basic_weight_;              ///< (rows) pricing weight of each basic variable
  ColValues reduced_cost_;              ///< (cols) reduced cost of each nonbasic variable
  ColValues edge_norm_;                 ///< (cols) 1 + Σ_i T_ij², steepest-edge pricing
  ColValues entering_movable_;          ///< (cols) ChooseEntering(): movable_ by position
  ColValues entering_score_;            ///< (cols) ChooseEntering(): each column's score
  VariableValues movable_;              ///< (rows + cols) 1 where upper > lower, else 0
  bool reduced_costs_current_ = false;  ///< reduced_cost_ holds phase-2 costs of this T
  bool fresh_tableau_ = false;          ///< T was built from A since the last pivot
  int pivots_since_build_ = 0;          ///< pivots since T was built from A
  RowValues basic_slack_;               ///< (rows) rounding slack of each basic value …
  RowFlags slack_known_;                ///< (rows) … where already summed (BasicSlack())
  RowValues exact_ratio_;               ///< (rows) ratio test: step to each breakpoint
  RowValues entering_column_;           ///< (rows) Pivot(), run-time sizes: the entering column
  RowValues relaxed_ratio_;             ///< (rows) ratio test: step to the relaxed bound
  RowFlags blocks_;                     ///< (rows) ratio test: basic position has a breakpoint
  RowFlags blocks_at_upper_;            ///< (rows) ratio test: the breakpoint is an upper bound
  Square basis_block_;                  ///< (cols × cols) scratch for M in Refactor()
  Square basis_block_inverse_;          ///< (cols × cols) M⁻¹ of the last Refactor()
  ColIndices block_basic_position_;     ///< (cols) basic positions of structurals, by q
  ColIndices block_nonbasic_position_;  ///< (cols) nonbasic positions of rows, by t
  int block_size_ = 0;                  ///< k, the size of M
  ColValues structural_value_;          ///< (cols) scaled optimum y
  ColValues saved_structural_value_;    ///< (cols) optimum before polishing
  bool bounds_shifted_ = false;         ///< a variable left the basis slightly beyond its bound
  ColValues residual_;                  ///< (cols) refinement residual
  bool has_last_basis_ = false;         ///< the last Solve() was optimal; its basis is kept
  int warm_start_misses_ = 0;           ///< warm starts in a row whose basis did not fit
  int warm_start_skips_ = 0;            ///< solves left to start cold without trying
  RowIndices last_basic_variable_;      ///< (rows) basis of the last optimum
  ColIndices last_nonbasic_variable_;   ///< (cols)
  ColValues last_nonbasic_at_upper_;    ///< (cols)
};

}  // namespace

std::unique_ptr<LpSolver> MakeSimplexBackend(int rows, int cols) {
  // the LC³ shapes: 6 or 7 joints, the box (7), linear-first (4) or direction (2) objective
  if (rows == 6 && cols == 7) return std::make_unique<SimplexLpSolver<6, 7>>(rows, cols);
  if (rows == 7 && cols == 7) return std::make_unique<SimplexLpSolver<7, 7>>(rows, cols);
  // Four columns: the walk over the vertices (lp_vertex_walk.cpp), with this simplex for
  // the LPs it does not take.
  if (rows == 6 && cols == 4) {
    return MakeVertexWalkBackend(rows, cols, std::make_unique<SimplexLpSolver<6, 4>>(rows, cols));
  }
  if (rows == 7 && cols == 4) {
    return MakeVertexWalkBackend(rows, cols, std::make_unique<SimplexLpSolver<7, 4>>(rows, cols));
  }
  // Two columns: the walk in the plane (lp_planar.cpp), with this simplex for the LPs it
  // does not take.
  if (rows == 6 && cols == 2) {
    return MakePlanarBackend(rows, std::make_unique<SimplexLpSolver<6, 2>>(rows, cols));
  }
  if (rows == 7 && cols == 2) {
    return MakePlanarBackend(rows, std::make_unique<SimplexLpSolver<7, 2>>(rows, cols));
  }
  auto general = std::make_unique<SimplexLpSolver<Eigen::Dynamic, Eigen::Dynamic>>(rows, cols);
  if (cols == 2) return MakePlanarBackend(rows, std::move(general));
  return general;
}

}  // namespace lc3sim::control::internal
