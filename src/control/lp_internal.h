#pragma once
/// \file
/// Pieces shared by the LP backends (lp_simplex.cpp here, src/lpsolve/lpsolve.cpp in
/// lc3sim::lpsolve) and the factory (lp.cpp). Not installed; no lp_solve types here either.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>

#include "lc3sim/control/lp.h"

namespace lc3sim::control::internal {

/// The power of two nearest to `value` (> 0, finite) on a log scale, so that scaling by
/// it is exact. Reads the exponent bits directly: this runs ~15 times per LP solve.
inline double NearestPowerOfTwo(double value) {
  constexpr std::uint64_t kExponentMask = 0x7ff;
  constexpr std::uint64_t kFractionMask = (std::uint64_t{1} << 52) - 1;
  constexpr std::uint64_t kSquareRootOfTwoFraction = 0x6A09E667F3BCDull;  // √2 = 1.6A09E…₁₆
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  const std::uint64_t exponent = (bits >> 52) & kExponentMask;
  if (exponent == 0 || exponent >= kExponentMask - 1) {
    // subnormal or within a factor 2 of overflow: rare, take the slow exact path
    int power = 0;
    const double mantissa = std::frexp(value, &power);  // value = mantissa · 2^power
    return std::ldexp(1.0, mantissa < 0.70710678118654752440 ? power - 1 : power);
  }
  // value = 1.f · 2^(exponent − 1023): round up when 1.f ≥ √2
  const std::uint64_t rounded =
      exponent + ((bits & kFractionMask) >= kSquareRootOfTwoFraction ? 1 : 0);
  const std::uint64_t result_bits = rounded << 52;
  double result = 0.0;
  std::memcpy(&result, &result_bits, sizeof result);
  return result;
}

/// Verdict on the inputs of one Solve() call, taken before any backend runs.
enum class LpInputCheck {
  kValid,             ///< sizes match, numbers are usable: solve it.
  kInfeasibleBounds,  ///< a bound pair is contradictory (row_lower > row_upper,
                      ///< x_upper < 0, row_lower = +∞ or row_upper = −∞).
  kInvalid,           ///< a size does not match, or A, c or a bound is NaN, or A or c
                      ///< is infinite.
};

/// Checks the inputs of Solve() for a solver built for (rows × cols). Never allocates.
/// Inline, with the sizes as parameters, so that a fixed-size caller (the simplex's LC³
/// shapes) unrolls it; the verdicts are accumulated with non-short-circuit `|`, so a
/// valid LP, the one that matters for speed, takes no data-dependent branch (as loops
/// with early exits, this check was 13 of the ~140 mispredicted branches of a paper-LP
/// step on the bench's UR10 states).
template <typename RowCount, typename ColCount>
LpInputCheck CheckLpInput(RowCount rows, ColCount cols, const Eigen::Ref<const Eigen::MatrixXd>& A,
                          const Eigen::Ref<const Eigen::VectorXd>& c,
                          const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                          const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (A.rows() != rows || A.cols() != cols || c.size() != cols || row_lower.size() != rows ||
      row_upper.size() != rows || x_upper.size() != cols || x.size() != cols) {
    return LpInputCheck::kInvalid;
  }
  bool invalid = false;     // a NaN anywhere, or A or c infinite
  bool infeasible = false;  // a contradictory bound pair
  for (int j = 0; j < cols; ++j) {
    invalid |= !std::isfinite(c(j)) | std::isnan(x_upper(j));
    for (int i = 0; i < rows; ++i) invalid |= !std::isfinite(A(i, j));
    infeasible |= x_upper(j) < 0.0;
  }
  for (int i = 0; i < rows; ++i) {
    invalid |= std::isnan(row_lower(i)) | std::isnan(row_upper(i));
    infeasible |=
        (row_lower(i) > row_upper(i)) | (row_lower(i) == HUGE_VAL) | (row_upper(i) == -HUGE_VAL);
  }
  // A NaN anywhere is reported as invalid input, never as infeasibility.
  if (invalid) return LpInputCheck::kInvalid;
  return infeasible ? LpInputCheck::kInfeasibleBounds : LpInputCheck::kValid;
}

/// Final acceptance check of the project's LP solvers, in original units relative to each
/// row's magnitude: a returned x must violate no row by more than this, otherwise the
/// solve has failed.
constexpr double kAcceptTolerance = 1e-7;

/// How far column j of the LP can reach a row: x_upper_j, or |x_j| where x_j is unbounded.
inline double ColumnReach(const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x, int j) {
  return std::isfinite(x_upper(j)) ? x_upper(j) : std::fabs(x(j));
}

/// Whether a row whose activity is `activity` meets [lower, upper] within kAcceptTolerance
/// of its magnitude (largest |A_ij| · reach_j, ColumnReach(), plus |bound|).
inline bool RowWithin(double activity, double magnitude, double lower, double upper) {
  const double lower_slack = kAcceptTolerance * (magnitude + std::fabs(lower));
  const double upper_slack = kAcceptTolerance * (magnitude + std::fabs(upper));
  return !(activity < lower - lower_slack || activity > upper + upper_slack);
}

/// Whether x (original units) meets every row of (rows × cols) A (RowWithin()).
///
/// With both sizes known at compile time (kRows, kCols > 0: the LC³ shapes; rows and cols
/// must then equal them) it runs column by column, as A is stored: each column's reach is
/// chosen once, not once per entry, and the rows' updates are independent, so they
/// vectorise (the paper's 7 × 7 LP on a Baxter arm: 520 fewer instructions per step in
/// cachegrind's count, docs/performance.md). Each row's activity is summed over j in
/// ascending order either way: the same bits.
template <int kRows = Eigen::Dynamic, int kCols = Eigen::Dynamic>
bool RowsSatisfied(const Eigen::Ref<const Eigen::MatrixXd>& A,
                   const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                   const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                   const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                   const Eigen::Ref<const Eigen::VectorXd>& x, [[maybe_unused]] int rows,
                   [[maybe_unused]] int cols) {
  if constexpr (kRows > 0 && kCols > 0) {
    double activity[kRows];
    double magnitude[kRows];
    for (int i = 0; i < kRows; ++i) {
      activity[i] = 0.0;
      magnitude[i] = std::numeric_limits<double>::min();
    }
    for (int j = 0; j < kCols; ++j) {
      const double value = x(j);
      const double reach = ColumnReach(x_upper, x, j);
      const double* column = A.col(j).data();
      for (int i = 0; i < kRows; ++i) {
        activity[i] += column[i] * value;
        magnitude[i] = std::max(magnitude[i], std::fabs(column[i]) * reach);
      }
    }
    for (int i = 0; i < kRows; ++i) {
      if (!RowWithin(activity[i], magnitude[i], row_lower(i), row_upper(i))) return false;
    }
  } else {
    for (int i = 0; i < rows; ++i) {
      double activity = 0.0;
      double magnitude = std::numeric_limits<double>::min();
      for (int j = 0; j < cols; ++j) {
        activity += A(i, j) * x(j);
        magnitude = std::max(magnitude, std::fabs(A(i, j)) * ColumnReach(x_upper, x, j));
      }
      if (!RowWithin(activity, magnitude, row_lower(i), row_upper(i))) return false;
    }
  }
  return true;
}

/// Whether a walk from x = 0 takes the LP (lp_planar.cpp, lp_vertex_walk.cpp): sizes as the
/// walk was built for (rows × cols), c and x_upper finite with c ≥ 0 and x_upper ≥ 0, and
/// x = 0 meeting every row (lower ≤ 0 ≤ upper; false for a NaN bound). A's entries each walk
/// checks as it reads them.
inline bool WalkStartsAtZero(const Eigen::Ref<const Eigen::MatrixXd>& A,
                             const Eigen::Ref<const Eigen::VectorXd>& c,
                             const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                             const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                             const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                             const Eigen::Ref<const Eigen::VectorXd>& x, int rows, int cols) {
  if (A.rows() != rows || A.cols() != cols || c.size() != cols || row_lower.size() != rows ||
      row_upper.size() != rows || x_upper.size() != cols || x.size() != cols) {
    return false;
  }
  for (int j = 0; j < cols; ++j) {
    if (!(c(j) >= 0.0 && std::isfinite(c(j)) && x_upper(j) >= 0.0 && std::isfinite(x_upper(j)))) {
      return false;
    }
  }
  for (int i = 0; i < rows; ++i) {
    if (!(row_lower(i) <= 0.0 && row_upper(i) >= 0.0)) return false;
  }
  return true;
}

/// A walk's end point y (in units of x_upper) as x, clamped into its box. True, with c·x in
/// *objective (unless null), when x meets every row (RowsSatisfied()); false otherwise, and
/// the general simplex then solves. kRows, kCols: the sizes when known at compile time
/// (RowsSatisfied()).
template <int kRows = Eigen::Dynamic, int kCols = Eigen::Dynamic, typename Point>
bool AcceptWalkPoint(const Point& y, const Eigen::Ref<const Eigen::MatrixXd>& A,
                     const Eigen::Ref<const Eigen::VectorXd>& c,
                     const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                     const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                     const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                     Eigen::Ref<Eigen::VectorXd> x, double* objective, int rows, int cols) {
  double value = 0.0;
  for (int j = 0; j < cols; ++j) {
    x(j) = std::clamp(y[j] * x_upper(j), 0.0, x_upper(j));
    value += c(j) * x(j);
  }
  if (!RowsSatisfied<kRows, kCols>(A, row_lower, row_upper, x_upper, x, rows, cols)) {
    return false;
  }
  if (objective != nullptr) *objective = value;
  return true;
}

/// Makes the dense bounded-variable simplex backend (lp_simplex.cpp). Sizes must be positive.
std::unique_ptr<LpSolver> MakeSimplexBackend(int rows, int cols);

/// Makes the two-column solver of lp_planar.cpp: the simplex method walked in the plane
/// from x = 0 where that is feasible, `general` (a simplex of rows × 2) for every other LP.
std::unique_ptr<LpSolver> MakePlanarBackend(int rows, std::unique_ptr<LpSolver> general);

/// Makes the vertex walk of lp_vertex_walk.cpp for (rows × cols) LPs with x = 0 feasible
/// (sizes 6 or 7 × 4; `general` itself for any other size), `general` for every other LP.
std::unique_ptr<LpSolver> MakeVertexWalkBackend(int rows, int cols,
                                                std::unique_ptr<LpSolver> general);

}  // namespace lc3sim::control::internal
