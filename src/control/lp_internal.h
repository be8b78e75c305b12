#pragma once
/// \file
/// Pieces shared by the LP backends (lp_simplex.cpp here, src/lpsolve/lpsolve.cpp in
/// lc3sim::lpsolve) and the factory (lp.cpp). Not installed; no lp_solve types here either.

#include <cmath>
#include <cstdint>
#include <cstring>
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
LpInputCheck CheckLpInput(int rows, int cols, const Eigen::Ref<const Eigen::MatrixXd>& A,
                          const Eigen::Ref<const Eigen::VectorXd>& c,
                          const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                          const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x_upper,
                          const Eigen::Ref<const Eigen::VectorXd>& x);

/// Makes the dense bounded-variable simplex backend (lp_simplex.cpp). Sizes must be positive.
std::unique_ptr<LpSolver> MakeSimplexBackend(int rows, int cols);

/// Makes the two-column solver of lp_planar.cpp: the simplex method walked in the plane
/// from x = 0 where that is feasible, `general` (a simplex of rows × 2) for every other LP.
std::unique_ptr<LpSolver> MakePlanarBackend(int rows, std::unique_ptr<LpSolver> general);

}  // namespace lc3sim::control::internal
