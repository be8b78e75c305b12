// Tests of the LP module: hand-solved LPs, a brute-force vertex enumeration as an
// independent oracle, cross-validation of the two backends on LC³-shaped LPs, and a
// proof that the simplex backend never allocates inside Solve().
//
// The cross-validation count can be raised for a long run without recompiling:
//   LC3SIM_LP_CROSS_COUNT=1000000 ./lp_test --gtest_filter='*Agree*:*Wild*'

#include "lc3sim/control/lc3.h"  // SplitForLinearFirst(): the linear-first LPs
#include "lc3sim/control/lp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "support/allocation_counter.h"
// the walks' factories, to hand them a general solver that counts what they pass on
#include "../../src/control/lp_internal.h"

namespace lc3sim::control {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Random LPs per cross-validation test. A long run sets the environment variable
/// LC3SIM_LP_CROSS_COUNT to a larger count (1000000 takes about four minutes).
constexpr int kDefaultCrossValidationCount = 2000;
/// Random small LPs checked against brute-force vertex enumeration.
constexpr int kBruteForceCount = 3000;
/// Objective agreement: |a − b| ≤ kObjectiveTolerance · max(1, |a|, |b|).
constexpr double kObjectiveTolerance = 1e-9;
/// Feasibility of a returned x, relative to each row's magnitude Σ_j |A_ij| x_upper_j.
constexpr double kFeasibilityTolerance = 1e-9;
/// At most this many failures are printed per randomised test.
constexpr int kMaxReportedFailures = 10;

int CrossValidationCount() {
  const char* text = std::getenv("LC3SIM_LP_CROSS_COUNT");
  if (text == nullptr || *text == '\0') return kDefaultCrossValidationCount;
  char* end = nullptr;
  const long count = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || count <= 0 || count > 1000000000L) {
    ADD_FAILURE() << "LC3SIM_LP_CROSS_COUNT must be a positive integer, got \"" << text << "\"";
    return kDefaultCrossValidationCount;
  }
  return static_cast<int>(count);
}

/// One LP of the form in lp.h.
struct Lp {
  Eigen::MatrixXd A;
  Eigen::VectorXd c;
  Eigen::VectorXd row_lower;
  Eigen::VectorXd row_upper;
  Eigen::VectorXd x_upper;
};

/// A solver's answer.
struct Answer {
  LpStatus status = LpStatus::kFailed;
  Eigen::VectorXd x;
  double objective = 0.0;
};

Answer SolveWith(LpSolver& solver, const Lp& lp) {
  Answer answer;
  answer.x = Eigen::VectorXd::Constant(lp.A.cols(), 123.0);  // must be overwritten
  answer.status =
      solver.Solve(lp.A, lp.c, lp.row_lower, lp.row_upper, lp.x_upper, answer.x, &answer.objective);
  return answer;
}

std::string Describe(const Lp& lp) {
  std::ostringstream out;
  out.precision(17);
  out << "A =\n"
      << lp.A << "\nc = " << lp.c.transpose() << "\nrow_lower = " << lp.row_lower.transpose()
      << "\nrow_upper = " << lp.row_upper.transpose() << "\nx_upper = " << lp.x_upper.transpose()
      << "\n";
  return out.str();
}

/// Largest violation of the constraints by x, each relative to the magnitude of its row
/// (Σ_j |A_ij| x_upper_j, at least the size of a finite bound) or of its variable bound.
double ScaledViolation(const Lp& lp, const Eigen::VectorXd& x) {
  double worst = 0.0;
  for (int j = 0; j < lp.A.cols(); ++j) {
    const double scale = lp.x_upper(j) > 0.0 ? lp.x_upper(j) : 1.0;
    worst = std::max(worst, -x(j) / scale);
    worst = std::max(worst, (x(j) - lp.x_upper(j)) / scale);
  }
  for (int i = 0; i < lp.A.rows(); ++i) {
    double magnitude = 0.0;
    for (int j = 0; j < lp.A.cols(); ++j) magnitude += std::abs(lp.A(i, j)) * lp.x_upper(j);
    if (std::isfinite(lp.row_lower(i))) magnitude = std::max(magnitude, std::abs(lp.row_lower(i)));
    if (std::isfinite(lp.row_upper(i))) magnitude = std::max(magnitude, std::abs(lp.row_upper(i)));
    magnitude = std::max(magnitude, 1e-300);
    const double activity = lp.A.row(i).dot(x);
    worst = std::max(worst, (lp.row_lower(i) - activity) / magnitude);
    worst = std::max(worst, (activity - lp.row_upper(i)) / magnitude);
  }
  return worst;
}

/// Largest violation of the constraints by a vertex x, each row's relative to the terms
/// its activity is summed from (Σ_j |A_ij x_j|, or the bound if larger) and each
/// variable bound's relative to x_upper_j. Much stricter than ScaledViolation near
/// x = 0, where a row's terms are far smaller than Σ_j |A_ij| x_upper_j.
double VertexViolation(const Lp& lp, const Eigen::VectorXd& x) {
  double worst = 0.0;
  for (int j = 0; j < lp.A.cols(); ++j) {
    const double scale = lp.x_upper(j) > 0.0 ? lp.x_upper(j) : 1.0;
    worst = std::max({worst, -x(j) / scale, (x(j) - lp.x_upper(j)) / scale});
  }
  for (int i = 0; i < lp.A.rows(); ++i) {
    double magnitude = lp.A.row(i).cwiseAbs().dot(x.cwiseAbs());
    if (std::isfinite(lp.row_lower(i))) magnitude = std::max(magnitude, std::abs(lp.row_lower(i)));
    if (std::isfinite(lp.row_upper(i))) magnitude = std::max(magnitude, std::abs(lp.row_upper(i)));
    magnitude = std::max(magnitude, 1e-300);
    const double activity = lp.A.row(i).dot(x);
    worst = std::max({worst, (lp.row_lower(i) - activity) / magnitude,
                      (activity - lp.row_upper(i)) / magnitude});
  }
  return worst;
}

double RelativeDifference(double a, double b) {
  return std::abs(a - b) / std::max({1.0, std::abs(a), std::abs(b)});
}

/// Brute-force oracle: every vertex of {row bounds, 0 ≤ x ≤ x_upper} is the solution of
/// `cols` active constraints; enumerate all choices, keep the best one whose `violation`
/// is at most `tolerance`. The set is bounded (finite x_upper), so if it is non-empty
/// its optimum is at such a vertex. Cost: C(planes, cols) solves, ~1e6 for 7 columns.
Answer BruteForce(const Lp& lp, double (*violation)(const Lp&, const Eigen::VectorXd&),
                  double tolerance) {
  const int cols = static_cast<int>(lp.A.cols());
  std::vector<Eigen::VectorXd> normals;
  std::vector<double> offsets;
  for (int i = 0; i < lp.A.rows(); ++i) {
    if (std::isfinite(lp.row_lower(i))) {
      normals.push_back(lp.A.row(i).transpose());
      offsets.push_back(lp.row_lower(i));
    }
    if (std::isfinite(lp.row_upper(i)) && lp.row_upper(i) != lp.row_lower(i)) {
      normals.push_back(lp.A.row(i).transpose());
      offsets.push_back(lp.row_upper(i));
    }
  }
  for (int j = 0; j < cols; ++j) {
    normals.push_back(Eigen::VectorXd::Unit(cols, j));
    offsets.push_back(0.0);
    if (lp.x_upper(j) > 0.0) {
      normals.push_back(Eigen::VectorXd::Unit(cols, j));
      offsets.push_back(lp.x_upper(j));
    }
  }
  const int planes = static_cast<int>(normals.size());
  Answer best;
  best.status = LpStatus::kInfeasible;
  best.x = Eigen::VectorXd::Zero(cols);
  std::vector<int> choice(static_cast<std::size_t>(cols));
  for (int j = 0; j < cols; ++j) choice[static_cast<std::size_t>(j)] = j;
  Eigen::MatrixXd system(cols, cols);
  Eigen::VectorXd right(cols);
  while (true) {
    for (int r = 0; r < cols; ++r) {
      system.row(r) =
          normals[static_cast<std::size_t>(choice[static_cast<std::size_t>(r)])].transpose();
      right(r) = offsets[static_cast<std::size_t>(choice[static_cast<std::size_t>(r)])];
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(system);
    lu.setThreshold(1e-12);
    if (lu.rank() == cols) {
      Eigen::VectorXd x = lu.solve(right);
      // one refinement step keeps the oracle's own rounding far below the tolerance
      x += lu.solve(right - system * x);
      if (violation(lp, x) <= tolerance) {
        const double value = lp.c.dot(x);
        if (best.status != LpStatus::kOptimal || value > best.objective) {
          best.status = LpStatus::kOptimal;
          best.objective = value;
          best.x = x;
        }
      }
    }
    // next combination in lexicographic order
    int position = cols - 1;
    while (position >= 0 &&
           choice[static_cast<std::size_t>(position)] == planes - cols + position) {
      --position;
    }
    if (position < 0) break;
    ++choice[static_cast<std::size_t>(position)];
    for (int r = position + 1; r < cols; ++r) {
      choice[static_cast<std::size_t>(r)] = choice[static_cast<std::size_t>(r - 1)] + 1;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------
// Random LP generators (seeded, so every run checks the same LPs).

double Uniform(std::mt19937_64& rng, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(rng);
}
int UniformInt(std::mt19937_64& rng, int low, int high) {
  return std::uniform_int_distribution<int>(low, high)(rng);
}
bool Chance(std::mt19937_64& rng, double probability) {
  return Uniform(rng, 0.0, 1.0) < probability;
}
double SignedLogUniform(std::mt19937_64& rng, double low_exponent, double high_exponent) {
  const double magnitude = std::pow(10.0, Uniform(rng, low_exponent, high_exponent));
  return Chance(rng, 0.5) ? magnitude : -magnitude;
}

/// Row bounds around the activity `center` of a reference point, in a random style:
/// equality, one-sided, free, or two-sided; `width` sets the scale of the gaps.
void RandomRowBounds(std::mt19937_64& rng, double center, double width, bool integral,
                     double* lower, double* upper) {
  auto gap = [&]() { return integral ? UniformInt(rng, 0, 2) * width : Uniform(rng, 0.0, width); };
  const double kind = Uniform(rng, 0.0, 1.0);
  if (kind < 0.15) {
    *lower = *upper = center;
  } else if (kind < 0.35) {
    *lower = -kInfinity;
    *upper = center + gap();
  } else if (kind < 0.55) {
    *lower = center - gap();
    *upper = kInfinity;
  } else if (kind < 0.62) {
    *lower = -kInfinity;
    *upper = kInfinity;
  } else {
    *lower = center - gap();
    *upper = center + gap();
  }
}

/// Small LP (cols ≤ 3, rows ≤ 4) for the brute-force oracle: a mix of continuous,
/// small-integer (degenerate, ties) and wide-magnitude data.
Lp RandomSmallLp(std::mt19937_64& rng) {
  const int cols = UniformInt(rng, 1, 3);
  const int rows = UniformInt(rng, 1, 4);
  const double style = Uniform(rng, 0.0, 1.0);
  const bool integral = style < 0.3;
  const bool wide = style > 0.8;
  Lp lp;
  lp.A.resize(rows, cols);
  lp.c.resize(cols);
  lp.x_upper.resize(cols);
  lp.row_lower.resize(rows);
  lp.row_upper.resize(rows);
  for (int j = 0; j < cols; ++j) {
    lp.x_upper(j) =
        Chance(rng, 0.1) ? 0.0 : (integral ? UniformInt(rng, 1, 3) : Uniform(rng, 0.1, 3.0));
    lp.c(j) = integral ? UniformInt(rng, -3, 3) : Uniform(rng, -1.0, 1.0);
    for (int i = 0; i < rows; ++i) {
      if (integral) {
        lp.A(i, j) = UniformInt(rng, -2, 2);
      } else if (wide) {
        lp.A(i, j) = SignedLogUniform(rng, -3.0, 2.0);
      } else {
        lp.A(i, j) = Chance(rng, 0.1) ? 0.0 : Uniform(rng, -1.0, 1.0);
      }
    }
  }
  // Bounds around a random point of the box (often feasible) or anywhere (often not).
  const bool around_point = Chance(rng, 0.7);
  Eigen::VectorXd point(cols);
  for (int j = 0; j < cols; ++j) {
    point(j) = integral ? std::floor(Uniform(rng, 0.0, lp.x_upper(j) + 1.0))
                        : Uniform(rng, 0.0, lp.x_upper(j));
    point(j) = std::min(point(j), lp.x_upper(j));
  }
  for (int i = 0; i < rows; ++i) {
    const double magnitude = std::max(1e-3, lp.A.row(i).cwiseAbs().dot(lp.x_upper));
    double center = around_point ? lp.A.row(i).dot(point) : Uniform(rng, -magnitude, magnitude);
    if (integral) center = std::round(center);
    RandomRowBounds(rng, center, integral ? 1.0 : 0.5 * magnitude, integral, &lp.row_lower(i),
                    &lp.row_upper(i));
  }
  return lp;
}

/// A random 6 × joints Jacobian, in 2 of 5 cases near a singularity: its smallest
/// singular value shrunk by 10^U(−6, −1), and with probability `second_shrink` the next one
/// by 10^U(−4, −1) too.
Eigen::MatrixXd RandomArmJacobian(std::mt19937_64& rng, int joints, double second_shrink) {
  Eigen::MatrixXd J(6, joints);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < joints; ++j) J(i, j) = Uniform(rng, -1.0, 1.0);
  }
  if (Chance(rng, 0.4)) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
    Eigen::VectorXd sigma = svd.singularValues();
    sigma(5) *= std::pow(10.0, Uniform(rng, -6.0, -1.0));
    if (second_shrink > 0.0 && Chance(rng, second_shrink)) {
      sigma(4) *= std::pow(10.0, Uniform(rng, -4.0, -1.0));
    }
    J = svd.matrixU() * sigma.asDiagonal() * svd.matrixV().transpose();
  }
  return J;
}

/// J⁺ = Jᵀ(JJᵀ + λ²I)⁻¹ with a random damping λ = 10^U(−3, −1).
Eigen::MatrixXd RandomlyDampedPseudoInverse(std::mt19937_64& rng, const Eigen::MatrixXd& J) {
  const double damping = std::pow(10.0, Uniform(rng, -3.0, -1.0));  // λ
  return J.transpose() *
         (J * J.transpose() + damping * damping * Eigen::MatrixXd::Identity(6, 6)).inverse();
}

/// How the constraint matrix of a random LC³-shaped LP is made.
enum class MatrixStyle {
  kDampedPseudoInverse,  ///< [J⁺Δt M, NΔq̇_rn] from a random, sometimes near-singular J
  kScaledRandom,         ///< D_r B D_c: B random, D_r and D_c spanning 1e-3 … 1e1.5, so
                         ///< entries span 1e-6 … 1e3 but the LP is well posed once scaled
  kWildRandom,           ///< every entry independently ±10^U(−6, 3): ill-posed, see below
};

/// LC³-shaped LP (docs/controllers.md, Eq. 16): x = [X̃_u (6); k], rows c_min ≤ J̃⁺Δt X̃_u + (NΔq̇_rn)
/// k ≤ c_max for n = 6 or 7 joints, objective X̃_r·X̃_u + C_u k, 0 ≤ X̃_u ≤ X̃_r, 0 ≤ k ≤ k_max.
Lp RandomLc3Lp(std::mt19937_64& rng, MatrixStyle style) {
  constexpr double kTimeStep = 1e-3;  // Δt [s]
  const int joints = Chance(rng, 0.5) ? 6 : 7;
  Lp lp;
  lp.A.resize(joints, 7);
  lp.c.resize(7);
  lp.x_upper.resize(7);
  lp.row_lower.resize(joints);
  lp.row_upper.resize(joints);

  // objective and variable bounds: X̃_r [m/s², rad/s²] per axis, C_u and k_max for k
  for (int a = 0; a < 6; ++a) {
    const double reference = Chance(rng, 0.08) ? 0.0 : std::pow(10.0, Uniform(rng, -2.0, 2.0));
    lp.c(a) = reference;
    lp.x_upper(a) = reference;
  }
  lp.c(6) = std::pow(10.0, Uniform(rng, -3.0, 0.0));
  lp.x_upper(6) = Chance(rng, 0.05) ? 0.0 : std::pow(10.0, Uniform(rng, -1.0, 1.0));

  if (style == MatrixStyle::kWildRandom) {
    for (int i = 0; i < joints; ++i) {
      for (int j = 0; j < 7; ++j) lp.A(i, j) = SignedLogUniform(rng, -6.0, 3.0);
    }
  } else if (style == MatrixStyle::kScaledRandom) {
    Eigen::VectorXd row_factor(joints);
    Eigen::VectorXd column_factor(7);
    for (int i = 0; i < joints; ++i) row_factor(i) = std::pow(10.0, Uniform(rng, -3.0, 1.5));
    for (int j = 0; j < 7; ++j) column_factor(j) = std::pow(10.0, Uniform(rng, -3.0, 1.5));
    for (int i = 0; i < joints; ++i) {
      for (int j = 0; j < 7; ++j)
        lp.A(i, j) = row_factor(i) * Uniform(rng, -1.0, 1.0) * column_factor(j);
    }
    // the same LP in the scaled variable y = D_c x keeps y's box and objective O(1)
    for (int j = 0; j < 7; ++j) {
      lp.x_upper(j) /= column_factor(j);
      lp.c(j) *= column_factor(j);
    }
  } else {
    const Eigen::MatrixXd J = RandomArmJacobian(rng, joints, 0.3);
    const Eigen::MatrixXd J_pinv = RandomlyDampedPseudoInverse(rng, J);
    const Eigen::MatrixXd nullspace = Eigen::MatrixXd::Identity(joints, joints) - J_pinv * J;
    Eigen::VectorXd nullspace_velocity(joints);  // Δq̇_rn [rad/s]
    for (int i = 0; i < joints; ++i) nullspace_velocity(i) = Uniform(rng, -1.0, 1.0);
    Eigen::VectorXd sign(6);  // M
    for (int a = 0; a < 6; ++a) sign(a) = Chance(rng, 0.5) ? 1.0 : -1.0;
    lp.A.leftCols(6) = kTimeStep * J_pinv * sign.asDiagonal();
    lp.A.col(6) = nullspace * nullspace_velocity;
  }

  // joint bounds on Δq̇ [rad/s]: x = 0 feasible, or not (state beyond an envelope)
  const bool zero_feasible = Chance(rng, 0.65);
  for (int i = 0; i < joints; ++i) {
    const double reach = std::max(1e-9, lp.A.row(i).cwiseAbs().dot(lp.x_upper));
    const double limit =
        style == MatrixStyle::kScaledRandom
            ? reach * std::pow(10.0, Uniform(rng, -3.0, 0.0))
            : std::pow(10.0, Uniform(rng, -3.0, -1.0)) * std::min(1.0, reach / 1e-2);
    double lower = -limit * Uniform(rng, 0.0, 1.0);
    double upper = limit * Uniform(rng, 0.0, 1.0);
    if (Chance(rng, 0.05)) lower = 0.0;
    if (Chance(rng, 0.05)) upper = 0.0;
    if (Chance(rng, 0.03)) lower = upper;
    if (!zero_feasible && Chance(rng, 0.5)) {
      const double shift = Uniform(rng, 0.0, 1.5) * reach;
      if (Chance(rng, 0.5)) {
        lower += shift;
        upper += shift;
      } else {
        lower -= shift;
        upper -= shift;
      }
    }
    if (Chance(rng, 0.03)) lower = -kInfinity;
    if (Chance(rng, 0.03)) upper = kInfinity;
    lp.row_lower(i) = lower;
    lp.row_upper(i) = upper;
  }
  return lp;
}

/// Row bounds of robust LC³ with recovery, c_min − d₀ ≤ 0 ≤ c_max − d₀, for lp->A's rows:
/// some at 0 on one side, some held at 0 on both (a joint held by recovery), some free above.
void RandomRecoveryRowBounds(std::mt19937_64& rng, Lp* lp) {
  const Eigen::Index joints = lp->A.rows();
  lp->row_lower.resize(joints);
  lp->row_upper.resize(joints);
  for (Eigen::Index i = 0; i < joints; ++i) {
    const double limit = std::pow(10.0, Uniform(rng, -4.0, -1.0));
    lp->row_lower(i) = Chance(rng, 0.03) ? 0.0 : -limit * Uniform(rng, 0.0, 1.0);
    lp->row_upper(i) = Chance(rng, 0.03) ? 0.0 : limit * Uniform(rng, 0.0, 1.0);
    if (Chance(rng, 0.03)) lp->row_lower(i) = lp->row_upper(i) = 0.0;
    if (Chance(rng, 0.03)) lp->row_upper(i) = kInfinity;
  }
}

/// The joint-centring column N Δq̇_rn of a robust LC³ LP, N = I − J⁺J for a random Δq̇_rn
/// [rad/s]; zero one time in five (as for a 6-joint arm).
Eigen::VectorXd RandomCentringColumn(std::mt19937_64& rng, const Eigen::MatrixXd& J,
                                     const Eigen::MatrixXd& J_pinv) {
  const Eigen::Index joints = J.cols();
  Eigen::VectorXd centring(joints);  // Δq̇_rn
  for (Eigen::Index i = 0; i < joints; ++i) centring(i) = Uniform(rng, -1.0, 1.0);
  if (Chance(rng, 0.2)) return Eigen::VectorXd::Zero(joints);
  return (Eigen::MatrixXd::Identity(joints, joints) - J_pinv * J) * centring;
}

/// The direction objective's LP (docs/controllers.md, "Direction objective"): x = [s; k],
/// rows c_min − d₀ ≤ J⁺Δt Ẍ_r s + N Δq̇_rn k ≤ c_max − d₀ with x = 0 feasible (recovery),
/// objective ‖Ẍ_r‖² s + C_u k, 0 ≤ s ≤ 1, 0 ≤ k ≤ k_max. Degenerate on purpose: rows fixed
/// at 0 (recovery), bounds at 0, a zero nullspace column (a 6-joint arm), repeated rows.
Lp RandomDirectionLp(std::mt19937_64& rng) {
  constexpr double kTimeStep = 1e-3;  // Δt [s]
  const int joints = Chance(rng, 0.5) ? 6 : 7;
  const Eigen::MatrixXd J = RandomArmJacobian(rng, joints, 0.0);
  const Eigen::MatrixXd J_pinv = RandomlyDampedPseudoInverse(rng, J);
  Eigen::VectorXd reference(6);  // Ẍ_r
  for (int a = 0; a < 6; ++a) reference(a) = SignedLogUniform(rng, -2.0, 3.0);
  Lp lp;
  lp.A.resize(joints, 2);
  lp.A.col(0) = kTimeStep * J_pinv * reference;
  lp.A.col(1) = RandomCentringColumn(rng, J, J_pinv);
  if (Chance(rng, 0.1)) lp.A.row(1) = lp.A.row(0);
  lp.c.resize(2);
  lp.c << reference.squaredNorm(),
      Chance(rng, 0.05) ? 0.0 : std::pow(10.0, Uniform(rng, -3.0, 1.0));
  lp.x_upper.resize(2);
  lp.x_upper << 1.0, Chance(rng, 0.05) ? 0.0 : std::pow(10.0, Uniform(rng, -1.0, 1.0));
  RandomRecoveryRowBounds(rng, &lp);
  return lp;
}

/// The linear-first objective's LP (docs/controllers.md, "Linear-first objective"):
/// x = [s_a; s_l; s_w; k], columns J⁺Δt times the along, lateral and angular parts of Ẍ_r and
/// N Δq̇_rn, objective [w‖along‖², w‖lateral‖², ‖angular‖², C_u] (w = 1e4), scales ≤ σ ≤ 1,
/// k ≤ k_max, rows with x = 0 feasible. Degenerate on purpose like RandomDirectionLp: rows
/// fixed at 0, bounds at 0, a zero nullspace column, a zero part, repeated rows.
Lp RandomLinearFirstLp(std::mt19937_64& rng) {
  constexpr double kTimeStep = 1e-3;  // Δt [s]
  const int joints = Chance(rng, 0.5) ? 6 : 7;
  const Eigen::MatrixXd J = RandomArmJacobian(rng, joints, 0.0);
  const Eigen::MatrixXd J_pinv = RandomlyDampedPseudoInverse(rng, J);
  Vector6d reference_velocity;  // Ẋ_r: only its linear part's direction matters
  Vector6d reference;           // Ẍ_r
  for (int a = 0; a < 6; ++a) reference_velocity(a) = Uniform(rng, -1.0, 1.0);
  for (int a = 0; a < 6; ++a) reference(a) = SignedLogUniform(rng, -2.0, 3.0);
  LinearFirstDemand demand = SplitForLinearFirst(reference_velocity, reference);
  if (Chance(rng, 0.1)) demand.lateral.setZero();
  if (Chance(rng, 0.1)) demand.angular.setZero();
  const Vector6d& along = demand.along;
  const Vector6d& lateral = demand.lateral;
  const Vector6d& angular = demand.angular;
  Lp lp;
  lp.A.resize(joints, 4);
  lp.A.col(0) = kTimeStep * J_pinv * along;
  lp.A.col(1) = kTimeStep * J_pinv * lateral;
  lp.A.col(2) = kTimeStep * J_pinv * angular;
  lp.A.col(3) = RandomCentringColumn(rng, J, J_pinv);
  if (Chance(rng, 0.1)) lp.A.row(1) = lp.A.row(0);
  lp.c.resize(4);
  constexpr double kLinearWeight = 1e4;  // the linear-first objective's
  lp.c << kLinearWeight * along.squaredNorm(), kLinearWeight * lateral.squaredNorm(),
      angular.squaredNorm(), Chance(rng, 0.05) ? 0.0 : std::pow(10.0, Uniform(rng, -3.0, 1.0));
  const double scale_max = Chance(rng, 0.5) ? 1.0 : Uniform(rng, 0.05, 1.0);
  lp.x_upper.resize(4);
  lp.x_upper << scale_max, scale_max, scale_max,
      Chance(rng, 0.05) ? 0.0 : std::pow(10.0, Uniform(rng, -1.0, 1.0));
  RandomRecoveryRowBounds(rng, &lp);
  return lp;
}

/// The LC³-shaped LPs of the cross-validation: three in four from damped pseudo-inverses,
/// one in four scaled random.
Lp RandomLc3Lp(std::mt19937_64& rng) {
  return RandomLc3Lp(
      rng, Chance(rng, 0.75) ? MatrixStyle::kDampedPseudoInverse : MatrixStyle::kScaledRandom);
}

// ---------------------------------------------------------------------------------------
// Hand-solved LPs, run on both backends.

class LpBackendTest : public ::testing::TestWithParam<LpBackend> {
 protected:
  Answer Solve(const Lp& lp) {
    auto solver =
        MakeLpSolver(GetParam(), static_cast<int>(lp.A.rows()), static_cast<int>(lp.A.cols()));
    return SolveWith(*solver, lp);
  }
};

Lp MakeLp(Eigen::MatrixXd A, Eigen::VectorXd c, Eigen::VectorXd row_lower,
          Eigen::VectorXd row_upper, Eigen::VectorXd x_upper) {
  return Lp{std::move(A), std::move(c), std::move(row_lower), std::move(row_upper),
            std::move(x_upper)};
}

TEST_P(LpBackendTest, SolvesTwoVariableLpWithKnownOptimum) {
  // max x + y  s.t. 2x + y ≤ 4, x + 2y ≤ 4, 0 ≤ x, y ≤ 10  →  x = y = 4/3, value 8/3
  const Lp lp = MakeLp((Eigen::MatrixXd(2, 2) << 2, 1, 1, 2).finished(), Eigen::Vector2d(1, 1),
                       Eigen::Vector2d(-kInfinity, -kInfinity), Eigen::Vector2d(4, 4),
                       Eigen::Vector2d(10, 10));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.x(0), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(answer.x(1), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(answer.objective, 8.0 / 3.0, 1e-12);
}

TEST_P(LpBackendTest, SolvesTwoSidedRowsWhereZeroIsInfeasible) {
  // max −x − 2y  s.t. 1 ≤ x + y ≤ 3, −1 ≤ x − y ≤ 0.5, 0 ≤ x, y ≤ 2
  // → cheapest is x as large as allowed: x − y = 0.5, x + y = 1 → x = 0.75, y = 0.25
  const Lp lp = MakeLp((Eigen::MatrixXd(2, 2) << 1, 1, 1, -1).finished(), Eigen::Vector2d(-1, -2),
                       Eigen::Vector2d(1, -1), Eigen::Vector2d(3, 0.5), Eigen::Vector2d(2, 2));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.x(0), 0.75, 1e-12);
  EXPECT_NEAR(answer.x(1), 0.25, 1e-12);
  EXPECT_NEAR(answer.objective, -1.25, 1e-12);
}

TEST_P(LpBackendTest, SolvesDegenerateVertexWithThreeActiveConstraints) {
  // max 3x + 2y  s.t. x + y ≤ 4, x + 3y ≤ 6, 0 ≤ x ≤ 3, 0 ≤ y ≤ 10
  // → (3, 1), where x + y = 4, x + 3y = 6 and x = 3 all hold; value 11
  const Lp lp = MakeLp((Eigen::MatrixXd(2, 2) << 1, 1, 1, 3).finished(), Eigen::Vector2d(3, 2),
                       Eigen::Vector2d(-kInfinity, -kInfinity), Eigen::Vector2d(4, 6),
                       Eigen::Vector2d(3, 10));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.x(0), 3.0, 1e-12);
  EXPECT_NEAR(answer.x(1), 1.0, 1e-12);
  EXPECT_NEAR(answer.objective, 11.0, 1e-12);
}

TEST_P(LpBackendTest, ReportsInfeasibleWhenRowLowerBoundIsOutOfReach) {
  // x + y ≥ 3 with 0 ≤ x, y ≤ 1
  const Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::Vector2d(1, 1),
                       Eigen::VectorXd::Constant(1, 3.0), Eigen::VectorXd::Constant(1, kInfinity),
                       Eigen::Vector2d(1, 1));
  const Answer answer = Solve(lp);
  EXPECT_EQ(answer.status, LpStatus::kInfeasible);
  EXPECT_EQ(answer.x, Eigen::VectorXd::Zero(2));
  EXPECT_EQ(answer.objective, 0.0);
}

TEST_P(LpBackendTest, ReportsInfeasibleWhenRowsContradictEachOther) {
  // 1 ≤ x + y ≤ 2 and 3 ≤ x + y ≤ 4: each row alone is feasible, together not
  const Lp lp = MakeLp((Eigen::MatrixXd(2, 2) << 1, 1, 1, 1).finished(), Eigen::Vector2d(1, 1),
                       Eigen::Vector2d(1, 3), Eigen::Vector2d(2, 4), Eigen::Vector2d(5, 5));
  EXPECT_EQ(Solve(lp).status, LpStatus::kInfeasible);
}

TEST_P(LpBackendTest, ReportsInfeasibleWhenRowUpperBoundIsNegative) {
  // x + 2y ≤ −1 with x, y ≥ 0
  const Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 2).finished(), Eigen::Vector2d(1, 1),
                       Eigen::VectorXd::Constant(1, -kInfinity), Eigen::VectorXd::Constant(1, -1.0),
                       Eigen::Vector2d(1, 1));
  EXPECT_EQ(Solve(lp).status, LpStatus::kInfeasible);
}

TEST_P(LpBackendTest, ReportsContradictoryBoundsAsInfeasible) {
  Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::Vector2d(1, 1),
                 Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 0.5),
                 Eigen::Vector2d(1, 1));
  EXPECT_EQ(Solve(lp).status, LpStatus::kInfeasible);  // row_lower > row_upper
  lp.row_lower(0) = 0.0;
  lp.x_upper(1) = -1.0;
  EXPECT_EQ(Solve(lp).status, LpStatus::kInfeasible);  // x_upper < 0
}

TEST_P(LpBackendTest, SatisfiesEqualityRows) {
  // max 3x + 2y + z  s.t. x + y + z = 1, x − y = 0, 0 ≤ x, y, z ≤ 1
  // → x = y = t, z = 1 − 2t, value 1 + 3t, t ≤ 1/2 → (0.5, 0.5, 0), value 2.5
  const Lp lp =
      MakeLp((Eigen::MatrixXd(2, 3) << 1, 1, 1, 1, -1, 0).finished(), Eigen::Vector3d(3, 2, 1),
             Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0), Eigen::Vector3d(1, 1, 1));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.x(0), 0.5, 1e-12);
  EXPECT_NEAR(answer.x(1), 0.5, 1e-12);
  EXPECT_NEAR(answer.x(2), 0.0, 1e-12);
  EXPECT_NEAR(answer.objective, 2.5, 1e-12);
}

TEST_P(LpBackendTest, SatisfiesEqualityRowsAfterSolvingOtherRowTypes) {
  // The same solver object switches a row between equality, ranged and one-sided forms
  // (lp_solve encodes each differently); every answer must match its own LP.
  auto solver = MakeLpSolver(GetParam(), 1, 2);
  Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::Vector2d(2, 1),
                 Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 0.5),
                 Eigen::Vector2d(1, 1));
  struct Case {
    double lower, upper, expected;
  };
  // max 2x + y, x + y in [lower, upper], 0 ≤ x, y ≤ 1
  const Case cases[] = {{0.5, 0.5, 1.0}, {0.25, 1.5, 2.5},       {-kInfinity, 0.75, 1.5},
                        {0.5, 0.5, 1.0}, {1.75, kInfinity, 3.0}, {-kInfinity, kInfinity, 3.0},
                        {1.2, 1.2, 2.2}, {-kInfinity, 1.2, 2.2}, {1.2, 1.2 + 1e-13, 2.2},
                        {0.0, 1.0, 2.0}, {1.0, 1.0, 2.0},        {0.3, kInfinity, 3.0}};
  for (const Case& test_case : cases) {
    lp.row_lower(0) = test_case.lower;
    lp.row_upper(0) = test_case.upper;
    const Answer answer = SolveWith(*solver, lp);
    ASSERT_EQ(answer.status, LpStatus::kOptimal) << test_case.lower << " " << test_case.upper;
    EXPECT_NEAR(answer.objective, test_case.expected, 1e-9)
        << test_case.lower << " " << test_case.upper;
    EXPECT_LE(ScaledViolation(lp, answer.x), kFeasibilityTolerance)
        << test_case.lower << " " << test_case.upper;
  }
}

TEST_P(LpBackendTest, KeepsFixedVariablesAtZero) {
  // max 5x + y  s.t. x + y ≤ 1, x_upper = (0, 10)  →  x = 0, y = 1
  const Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::Vector2d(5, 1),
                       Eigen::VectorXd::Constant(1, -kInfinity), Eigen::VectorXd::Constant(1, 1.0),
                       Eigen::Vector2d(0, 10));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_EQ(answer.x(0), 0.0);
  EXPECT_NEAR(answer.x(1), 1.0, 1e-12);
  EXPECT_NEAR(answer.objective, 1.0, 1e-12);
}

TEST_P(LpBackendTest, IgnoresRowsWithInfiniteBounds) {
  // row 1 free (−∞, +∞), row 2 x + y ≤ 1.5, row 3 x − y ≥ −∞ … ≤ +∞; max x + y, x, y ≤ 1
  const Lp lp = MakeLp((Eigen::MatrixXd(3, 2) << 100, -3, 1, 1, 1, -1).finished(),
                       Eigen::Vector2d(1, 1), Eigen::Vector3d(-kInfinity, -kInfinity, -kInfinity),
                       Eigen::Vector3d(kInfinity, 1.5, kInfinity), Eigen::Vector2d(1, 1));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.objective, 1.5, 1e-12);
}

TEST_P(LpBackendTest, SolvesLowerBoundedRowWithUpperBoundInfinite) {
  // min x + y (max −x − y)  s.t. x + y ≥ 1.2, 0 ≤ x, y ≤ 1  →  value −1.2
  const Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::Vector2d(-1, -1),
                       Eigen::VectorXd::Constant(1, 1.2), Eigen::VectorXd::Constant(1, kInfinity),
                       Eigen::Vector2d(1, 1));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.objective, -1.2, 1e-12);
}

TEST_P(LpBackendTest, PutsEveryProfitableVariableAtItsUpperBoundWhenNoRowBinds) {
  // the common LC³ step: no limit active, so X̃_u = X̃_r and k = k_max
  const Lp lp = MakeLp((Eigen::MatrixXd(2, 3) << 1e-3, -2e-3, 1e-4, 5e-4, 1e-3, -1e-4).finished(),
                       Eigen::Vector3d(2, 3, 0.1), Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1),
                       Eigen::Vector3d(2, 3, 1));
  const Answer answer = Solve(lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  EXPECT_NEAR(answer.x(0), 2.0, 1e-12);
  EXPECT_NEAR(answer.x(1), 3.0, 1e-12);
  EXPECT_NEAR(answer.x(2), 1.0, 1e-12);
  EXPECT_NEAR(answer.objective, 13.1, 1e-12);
}

TEST_P(LpBackendTest, FailsWithoutThrowingOnNanOrWronglySizedInput) {
  auto solver = MakeLpSolver(GetParam(), 1, 2);
  Lp lp = MakeLp((Eigen::MatrixXd(1, 2) << 1, 1).finished(), Eigen::Vector2d(1, 1),
                 Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, 1.0),
                 Eigen::Vector2d(1, 1));
  lp.A(0, 1) = std::nan("");
  Answer answer = SolveWith(*solver, lp);
  EXPECT_EQ(answer.status, LpStatus::kFailed);
  EXPECT_EQ(answer.x, Eigen::VectorXd::Zero(2));
  lp.A(0, 1) = 1.0;
  lp.row_upper(0) = std::nan("");
  EXPECT_EQ(SolveWith(*solver, lp).status, LpStatus::kFailed);
  lp.row_upper(0) = 1.0;
  lp.c(0) = kInfinity;
  EXPECT_EQ(SolveWith(*solver, lp).status, LpStatus::kFailed);
  lp.c(0) = 1.0;
  const Eigen::MatrixXd wrong_A = Eigen::MatrixXd::Ones(2, 2);
  Eigen::VectorXd x(2);
  EXPECT_EQ(solver->Solve(wrong_A, lp.c, lp.row_lower, lp.row_upper, lp.x_upper, x, nullptr),
            LpStatus::kFailed);
  // and it still works afterwards
  EXPECT_EQ(SolveWith(*solver, lp).status, LpStatus::kOptimal);
}

// An LC³ LP from the UR10 wrist singularity (ur10_singularity, paper mode): x = 0 is
// feasible, but J⁺ and N carry rounding noise (1e-19 beside 1e-3 in one column). Scaled
// at face value, lp_solve called it infeasible; both backends must find its optimum.
TEST_P(LpBackendTest, RoundingNoiseInTheMatrixDoesNotMakeAFeasibleLpInfeasible) {
  Eigen::MatrixXd A(6, 7);
  A << -1.0323612483098544e-08, 0.0012853453794586457, -1.1102230246251566e-19,
      2.9155778914222192e-05, -2.3417282773996464e-10, 3.3806443595068014e-06,
      -4.7902593079251349e-16, 0.0016084616552906131, 0.00028036995562344554,
      -0.00028855347590971646, 3.7420027233910748e-05, 4.897242900401675e-05,
      -0.00018851772673613478, 6.9388939039072284e-17, -0.0018933179132735211,
      -0.0013490567784963385, -0.0014355727723886656, 0.00018334323788331066,
      0.00015104882761907314, -0.00057358343559933678, 3.3306690738754696e-16,
      0.00028481614252125323, 0.0060632779474590033, 0.0017241262482983709, -0.0005580402518418939,
      -0.001200018547720474, 0.0046610345859809735, -1.0130785099704553e-15,
      -1.1890675120085347e-09, 0.00014804531207453665, -2.7755575615628915e-18,
      0.00099670285136430233, -8.0052989344936438e-09, 0.00011556878252156832,
      1.3877787807814457e-17, 4.1405474963562841e-08, -0.0051552047322936355,
      1.1102230246251566e-17, 0.00034811468430779316, -2.7959808837074718e-09,
      -0.0040243134092664574, 6.106226635438361e-16;
  Eigen::VectorXd c(7), x_upper(7);
  c << 0.0023514048890811239, 0.00037027333884136296, 5.8187942322327303e-05, 4.4216166365709899,
      0.0015603017493662219, 682.64648433789205, 1;
  x_upper << 0.0023514048890811239, 0.00037027333884136296, 5.8187942322327303e-05,
      4.4216166365709899, 0.0015603017493662219, 682.64648433789205, 1;
  const Lp lp = MakeLp(A, c, Eigen::VectorXd::Constant(6, -0.005),
                       Eigen::VectorXd::Constant(6, 0.005), x_upper);
  auto solver = MakeLpSolver(GetParam(), 6, 7);
  const Answer answer = SolveWith(*solver, lp);
  ASSERT_EQ(answer.status, LpStatus::kOptimal);
  const Eigen::VectorXd activity = A * answer.x;
  EXPECT_LE(activity.maxCoeff(), 0.005 + 1e-12);
  EXPECT_GE(activity.minCoeff(), -0.005 - 1e-12);
  auto reference = MakeLpSolver(LpBackend::kSimplex, 6, 7);
  EXPECT_NEAR(answer.objective, SolveWith(*reference, lp).objective,
              1e-9 * std::max(1.0, std::abs(answer.objective)));
}

// A robust LC³ LP from the controller fuzz (6 joints, aligned objective; three rows fixed
// at 0, entries of 1e-8, the nullspace column 1e8 times larger): lp_solve's dual simplex
// cycled on it for over ten minutes. Both backends must return, the simplex with the
// optimum; lp_solve is stopped after a bounded number of iterations and reports a failure
// (or, should it end, a feasible optimum).
TEST_P(LpBackendTest, ACyclingLpReturnsInsteadOfHangingTheControlStep) {
  Eigen::MatrixXd A(6, 7);
  A << 0x1.15d206e4c9d0ap-27, -0x1.94cf8bd7917b9p-29, -0x1.c40d11be4a95ep-31, 0x1.a45ca47f27a61p-30,
      0x1.1c625eec940fap-26, 0x1.f6c4183b15368p-29, -0x1.d886f85837934p+1, -0x1.4755190e0ad9ep-30,
      0x1.073ac60e3c36cp-28, -0x1.31d9559b3a776p-28, 0x1.626b5ebf7bfdcp-27, 0x1.249e57662cee4p-26,
      -0x1.eebe1b3054434p-29, -0x1.19297bdff35ebp-3, 0x1.82340bc32f6acp-28, -0x1.f92e3a67a51f4p-32,
      0x1.0097f5c5dad20p-28, -0x1.0bc0b197ad94bp-28, -0x1.9fc08e9ffee99p-27, 0x1.760de2556aacfp-34,
      -0x1.b10e1fd9b0e7fp-8, 0x1.ef2440b2b526fp-28, 0x1.3e3bb9fac2d02p-30, 0x1.03fd4915621d9p-27,
      -0x1.327222d5c7373p-28, -0x1.a8c3c23a43a99p-30, 0x1.7942867757137p-28, 0x1.6a8b913ef23d8p-4,
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0x1.21e5db35c70e2p+0, 0x1.08e1ce9de5f0ap-27,
      -0x1.0d2fe126b8b20p-27, -0x1.a305187bc6a9ap-31, 0x1.8060e5d3f9667p-29, -0x1.5946dc1100012p-27,
      0x1.13eb6185086dcp-28, 0x1.9ed6d6e2b138fp-1;
  Eigen::VectorXd c(7);
  c << 0x1.194290a3423f1p+15, 0x1.054c600000000p-20, 0x1.054ca00000000p-20, 0x1.001d3577987f6p+8,
      0x1.1e0f59c63ffb0p+10, 0x1.61acccae0063dp+7, 0x1.0000000000000p+0;
  Eigen::VectorXd lower(6);
  lower << 0.0, 0.0, -0x1.b64be8547a60bp-10, -0x1.13a1d41300e5fp-9, -0x1.13f8a9a486ae1p-4, 0.0;
  Eigen::VectorXd upper(6);
  upper << 0.0, 0.0, 0x1.b64be8547a60bp-10, 0x1.13a1d41300e5fp-9, 0x1.13f8a9a486ae1p-4, 0.0;
  Eigen::VectorXd x_upper(7);
  x_upper << 0x1.194290a3423f1p+15, 0x1.054c600000000p-20, 0x1.054ca00000000p-20,
      0x1.001d3577987f6p+8, 0x1.1e0f59c63ffb0p+10, 0x1.61acccae0063dp+7, 0x1.0000000000000p+0;
  const Lp lp = MakeLp(A, c, lower, upper, x_upper);
  auto solver = MakeLpSolver(GetParam(), 6, 7);
  const Answer answer = SolveWith(*solver, lp);
  if (GetParam() == LpBackend::kSimplex) {
    ASSERT_EQ(answer.status, LpStatus::kOptimal);
  }
  ASSERT_TRUE(answer.status == LpStatus::kOptimal || answer.status == LpStatus::kFailed)
      << ToString(answer.status);
  if (answer.status == LpStatus::kOptimal) {
    const Eigen::VectorXd activity = A * answer.x;
    for (int i = 0; i < 6; ++i) {
      EXPECT_LE(activity[i], upper[i] + 1e-9) << "row " << i;
      EXPECT_GE(activity[i], lower[i] - 1e-9) << "row " << i;
    }
  }
}

TEST_P(LpBackendTest, ReportsItsSizeAndBackend) {
  auto solver = MakeLpSolver(GetParam(), 7, 2);
  EXPECT_EQ(solver->rows(), 7);
  EXPECT_EQ(solver->cols(), 2);
  EXPECT_EQ(solver->backend(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Backends, LpBackendTest,
                         ::testing::Values(LpBackend::kLpSolve, LpBackend::kSimplex),
                         [](const ::testing::TestParamInfo<LpBackend>& param_info) {
                           return param_info.param == LpBackend::kLpSolve ? std::string("LpSolve")
                                                                          : std::string("Simplex");
                         });

TEST(LpTest, NamesStatusesAndBackends) {
  EXPECT_EQ(ToString(LpStatus::kOptimal), "optimal");
  EXPECT_EQ(ToString(LpStatus::kInfeasible), "infeasible");
  EXPECT_EQ(ToString(LpStatus::kFailed), "failed");
  EXPECT_EQ(ToString(LpBackend::kLpSolve), "lp_solve");
  EXPECT_EQ(ToString(LpBackend::kSimplex), "simplex");
}

TEST(LpTest, RejectsNonPositiveSizes) {
  EXPECT_THROW(MakeLpSolver(LpBackend::kSimplex, 0, 7), std::invalid_argument);
  EXPECT_THROW(MakeLpSolver(LpBackend::kLpSolve, 7, -1), std::invalid_argument);
}

TEST(LpTest, SolversAreNotCopyable) {
  EXPECT_FALSE(std::is_copy_constructible_v<LpSolver>);
  EXPECT_FALSE(std::is_copy_assignable_v<LpSolver>);
}

// ---------------------------------------------------------------------------------------
// Randomised properties.

/// Compares one backend's answer with a reference; returns a failure message or "".
std::string Disagreement(const Lp& lp, const Answer& answer, const Answer& reference,
                         double* objective_difference) {
  std::ostringstream out;
  out.precision(17);
  if ((answer.status == LpStatus::kOptimal) != (reference.status == LpStatus::kOptimal)) {
    out << "verdict " << ToString(answer.status) << " vs reference " << ToString(reference.status);
    return out.str();
  }
  if (answer.status == LpStatus::kFailed || reference.status == LpStatus::kFailed) {
    return "failed";
  }
  if (answer.status != LpStatus::kOptimal) return "";
  const double difference = RelativeDifference(answer.objective, reference.objective);
  *objective_difference = std::max(*objective_difference, difference);
  if (difference > kObjectiveTolerance) {
    out << "objective " << answer.objective << " vs reference " << reference.objective
        << " (relative difference " << difference << ")";
    return out.str();
  }
  const double violation = ScaledViolation(lp, answer.x);
  if (violation > kFeasibilityTolerance) {
    out << "x violates a constraint by " << violation << " (scaled); x = " << answer.x.transpose();
    return out.str();
  }
  if (std::abs(answer.objective - lp.c.dot(answer.x)) >
      1e-12 * std::max(1.0, std::abs(answer.objective))) {
    out << "objective " << answer.objective << " is not cᵀx = " << lp.c.dot(answer.x);
    return out.str();
  }
  return "";
}

TEST(LpTest, BothBackendsMatchBruteForceVertexEnumerationOnSmallLps) {
  std::mt19937_64 rng(20240611);
  int failures = 0;
  int infeasible = 0;
  double worst_simplex = 0.0;
  double worst_lp_solve = 0.0;
  // one solver per backend and shape, reused, so in-place updates between LPs with
  // different row types (equality, ranged, one-sided, free) are exercised too
  std::map<std::pair<long, long>, std::pair<std::unique_ptr<LpSolver>, std::unique_ptr<LpSolver>>>
      solvers;
  for (int n = 0; n < kBruteForceCount; ++n) {
    const Lp lp = RandomSmallLp(rng);
    const Answer oracle = BruteForce(lp, ScaledViolation, 1e-11);
    if (oracle.status == LpStatus::kInfeasible) ++infeasible;
    auto& [simplex_solver, lp_solve_solver] = solvers[{lp.A.rows(), lp.A.cols()}];
    if (!simplex_solver) {
      const int rows = static_cast<int>(lp.A.rows());
      const int cols = static_cast<int>(lp.A.cols());
      simplex_solver = MakeLpSolver(LpBackend::kSimplex, rows, cols);
      lp_solve_solver = MakeLpSolver(LpBackend::kLpSolve, rows, cols);
    }
    const std::string simplex_problem =
        Disagreement(lp, SolveWith(*simplex_solver, lp), oracle, &worst_simplex);
    const std::string lp_solve_problem =
        Disagreement(lp, SolveWith(*lp_solve_solver, lp), oracle, &worst_lp_solve);
    for (const auto& [name, problem] :
         {std::pair{"simplex", simplex_problem}, std::pair{"lp_solve", lp_solve_problem}}) {
      if (problem.empty()) continue;
      if (++failures <= kMaxReportedFailures) {
        ADD_FAILURE() << name << " on small LP " << n << ": " << problem << "\n"
                      << Describe(lp) << "brute force: " << ToString(oracle.status) << " "
                      << oracle.objective;
      }
    }
  }
  EXPECT_EQ(failures, 0);
  // the generator must exercise both verdicts
  EXPECT_GT(infeasible, kBruteForceCount / 20);
  EXPECT_LT(infeasible, kBruteForceCount / 2);
  std::printf(
      "brute force: %d LPs, %d infeasible, worst relative objective difference "
      "simplex %.3g, lp_solve %.3g\n",
      kBruteForceCount, infeasible, worst_simplex, worst_lp_solve);
}

/// What cross-validating the simplex against lp_solve found over a set of LPs.
struct CrossValidation {
  int failures = 0;              ///< LPs where the simplex is off (reported as test failures)
  int infeasible = 0;            ///< LPs lp_solve reports infeasible
  int lp_solve_errors = 0;       ///< LPs where lp_solve is off and the simplex matches the oracle
  double worst = 0.0;            ///< largest relative objective difference where they agree
  double worst_violation = 0.0;  ///< largest scaled row violation of either optimum
};

/// Solves `count` LC³-shaped LPs of `generate` (6 or 7 × 7; one solver per shape, reused
/// as in the controller) on the simplex and on lp_solve. Where they disagree, or lp_solve's
/// x violates a row, vertex enumeration with a strict feasibility test is a third opinion:
/// the simplex must match it (lp_solve's tolerances show near x = 0, objective off by
/// ~1e-9); lp_solve's miss is counted, not failed.
CrossValidation CrossValidateSimplexWithLpSolve(int count, std::uint64_t seed,
                                                Lp (*generate)(std::mt19937_64&),
                                                const char* kind) {
  std::mt19937_64 rng(seed);
  auto simplex6 = MakeLpSolver(LpBackend::kSimplex, 6, 7);
  auto simplex7 = MakeLpSolver(LpBackend::kSimplex, 7, 7);
  auto lp_solve6 = MakeLpSolver(LpBackend::kLpSolve, 6, 7);
  auto lp_solve7 = MakeLpSolver(LpBackend::kLpSolve, 7, 7);
  CrossValidation result;
  for (int n = 0; n < count; ++n) {
    const Lp lp = generate(rng);
    const bool six = lp.A.rows() == 6;
    const Answer reference = SolveWith(six ? *lp_solve6 : *lp_solve7, lp);
    const Answer answer = SolveWith(six ? *simplex6 : *simplex7, lp);
    if (reference.status == LpStatus::kInfeasible) ++result.infeasible;
    double difference = 0.0;
    std::string problem = Disagreement(lp, answer, reference, &difference);
    if (problem.empty()) result.worst = std::max(result.worst, difference);
    if (problem.empty() && reference.status == LpStatus::kOptimal) {
      const double violation = ScaledViolation(lp, reference.x);
      result.worst_violation =
          std::max({result.worst_violation, violation, ScaledViolation(lp, answer.x)});
      if (violation > kFeasibilityTolerance) {
        problem = "lp_solve's x violates a constraint by " + std::to_string(violation);
      }
    }
    if (!problem.empty()) {
      const Answer oracle = BruteForce(lp, VertexViolation, 1e-12);
      double unused = 0.0;
      if (Disagreement(lp, answer, oracle, &unused).empty()) {
        if (++result.lp_solve_errors <= kMaxReportedFailures) {
          std::printf("%s LP %d: lp_solve is off (%s); the simplex matches vertex enumeration\n",
                      kind, n, problem.c_str());
        }
        problem.clear();
      }
    }
    if (!problem.empty() && ++result.failures <= kMaxReportedFailures) {
      ADD_FAILURE() << kind << " LP " << n << ": simplex vs lp_solve: " << problem << "\n"
                    << Describe(lp);
    }
  }
  std::printf(
      "cross-validation: %d %s LPs, %d infeasible, %d failures, %d where lp_solve is off "
      "and the simplex matches vertex enumeration, worst relative objective difference %.3g, "
      "worst scaled violation %.3g\n",
      count, kind, result.infeasible, result.failures, result.lp_solve_errors, result.worst,
      result.worst_violation);
  return result;
}

TEST(LpTest, BackendsAgreeOnRandomLc3ShapedLps) {
  const int count = CrossValidationCount();
  const CrossValidation result = CrossValidateSimplexWithLpSolve(count, 0x1c3, RandomLc3Lp, "LC3");
  EXPECT_EQ(result.failures, 0);
  EXPECT_GT(result.infeasible, count / 20);
  EXPECT_LT(result.infeasible, count / 2);
}

/// Solves `count` LPs of `generate` (x = 0 feasible, `cols` columns, 6 or 7 rows) on the
/// simplex backend, whose walk takes them, and compares each with vertex enumeration
/// under a strict feasibility test.
void ExpectWalkMatchesVertexEnumeration(int cols, int count, std::uint64_t seed,
                                        Lp (*generate)(std::mt19937_64&), const char* walk,
                                        const char* kind) {
  std::mt19937_64 rng(seed);
  auto walk6 = MakeLpSolver(LpBackend::kSimplex, 6, cols);
  auto walk7 = MakeLpSolver(LpBackend::kSimplex, 7, cols);
  int failures = 0;
  int at_zero = 0;
  double worst = 0.0;
  for (int n = 0; n < count; ++n) {
    const Lp lp = generate(rng);
    const bool six = lp.A.rows() == 6;
    const Answer answer = SolveWith(six ? *walk6 : *walk7, lp);
    const Answer oracle = BruteForce(lp, VertexViolation, 1e-12);
    ASSERT_EQ(oracle.status, LpStatus::kOptimal) << "x = 0 is feasible\n" << Describe(lp);
    if (answer.x.isZero(0.0)) ++at_zero;
    double difference = 0.0;
    const std::string problem = Disagreement(lp, answer, oracle, &difference);
    worst = std::max(worst, difference);
    if (!problem.empty() && ++failures <= kMaxReportedFailures) {
      ADD_FAILURE() << kind << " LP " << n << ": " << problem << "\n" << Describe(lp);
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_LT(at_zero, count / 4);  // the generator must not make trivial LPs only
  std::printf(
      "%s: %d %s LPs, %d optimal at x = 0, worst relative objective difference to vertex "
      "enumeration %.3g\n",
      walk, count, kind, at_zero, worst);
}

// The simplex backend walks two-column LPs with x = 0 feasible in the plane
// (lp_planar.cpp); vertex enumeration with a strict feasibility test is the oracle. (Not
// lp_solve: on the thinnest of these polygons, rows parallel to 1e-3, its tolerance of
// ~1e-9 buys a better objective than the exact optimum — seen twice in 200,000 LPs.)
TEST(LpTest, PlanarWalkFindsTheOptimumOfDirectionObjectiveLps) {
  ExpectWalkMatchesVertexEnumeration(2, 4 * CrossValidationCount(), 0xd1ec, RandomDirectionLp,
                                     "planar walk", "direction");
}

// The simplex backend walks four-column LPs with x = 0 feasible over their vertices
// (lp_vertex_walk.cpp); the same oracle.
TEST(LpTest, VertexWalkFindsTheOptimumOfLinearFirstObjectiveLps) {
  ExpectWalkMatchesVertexEnumeration(4, CrossValidationCount(), 0x11f4, RandomLinearFirstLp,
                                     "vertex walk", "linear-first");
}

/// A seven-column LC³ box LP with x = 0 feasible and degenerate there: row bounds as with
/// recovery (some at 0 on one side or both), one row in six a copy of another scaled by a
/// power of ten (a vertex where more sides meet than the dimension needs).
Lp RandomBoxLpFeasibleAtZero(std::mt19937_64& rng) {
  Lp lp = RandomLc3Lp(rng);
  RandomRecoveryRowBounds(rng, &lp);
  for (Eigen::Index i = 1; i < lp.A.rows(); ++i) {
    if (Chance(rng, 1.0 / 6.0)) {
      const Eigen::Index copied = UniformInt(rng, 0, static_cast<int>(i) - 1);
      lp.A.row(i) = std::pow(10.0, UniformInt(rng, -2, 2)) * lp.A.row(copied);
    }
  }
  return lp;
}

// The box LP from a feasible start goes through the simplex's lean phase 2, and the LPs it
// abandons (degenerate runs, small pivots, drift) through the full iterations from the same
// start; both must end at lp_solve's optimum, or vertex enumeration's where lp_solve is off
// (too slow for seven columns to be the oracle for all of them).
TEST(LpTest, SimplexFindsTheOptimumOfDegenerateBoxLpsThatStartFeasible) {
  const CrossValidation result = CrossValidateSimplexWithLpSolve(
      CrossValidationCount(), 0xb0c5, RandomBoxLpFeasibleAtZero, "degenerate box");
  EXPECT_EQ(result.failures, 0);
  EXPECT_EQ(result.infeasible, 0);  // x = 0 is feasible
}

/// Passes every LP on to `inner` and counts them: the general solver of a walk under test.
class CountingLpSolver final : public LpSolver {
 public:
  CountingLpSolver(std::unique_ptr<LpSolver> inner, int* calls)
      : inner_(std::move(inner)), calls_(calls) {}
  LpStatus Solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                 const Eigen::Ref<const Eigen::VectorXd>& c,
                 const Eigen::Ref<const Eigen::VectorXd>& row_lower,
                 const Eigen::Ref<const Eigen::VectorXd>& row_upper,
                 const Eigen::Ref<const Eigen::VectorXd>& x_upper, Eigen::Ref<Eigen::VectorXd> x,
                 double* objective) override {
    ++*calls_;
    return inner_->Solve(A, c, row_lower, row_upper, x_upper, x, objective);
  }
  int rows() const override { return inner_->rows(); }
  int cols() const override { return inner_->cols(); }
  LpBackend backend() const override { return inner_->backend(); }

 private:
  std::unique_ptr<LpSolver> inner_;
  int* calls_;
};

// The walks take the LPs of their objective themselves: a walk that handed them to the
// general simplex would pass the two tests above without walking at all. (Each LP of
// these seeded generators has x = 0 feasible and c >= 0; none needs a tiny pivot.)
TEST(LpTest, WalksSolveTheirObjectivesLpsWithoutTheGeneralSimplex) {
  int passed_on = 0;
  auto general = [&](int rows, int cols) {
    return std::make_unique<CountingLpSolver>(MakeLpSolver(LpBackend::kSimplex, rows, cols),
                                              &passed_on);
  };
  const int count = CrossValidationCount();
  std::mt19937_64 rng(0x3a1c);
  std::unique_ptr<LpSolver> planar[2] = {internal::MakePlanarBackend(6, general(6, 2)),
                                         internal::MakePlanarBackend(7, general(7, 2))};
  std::unique_ptr<LpSolver> vertex[2] = {internal::MakeVertexWalkBackend(6, 4, general(6, 4)),
                                         internal::MakeVertexWalkBackend(7, 4, general(7, 4))};
  for (int n = 0; n < count; ++n) {
    const Lp direction = RandomDirectionLp(rng);
    const Lp linear_first = RandomLinearFirstLp(rng);
    EXPECT_EQ(SolveWith(*planar[direction.A.rows() - 6], direction).status, LpStatus::kOptimal);
    EXPECT_EQ(SolveWith(*vertex[linear_first.A.rows() - 6], linear_first).status,
              LpStatus::kOptimal);
  }
  EXPECT_EQ(passed_on, 0);
  std::printf("walks: %d direction and %d linear-first LPs, %d passed on to the general simplex\n",
              count, count, passed_on);
}

// LPs whose entries are independently ±10^U(−6, 3) are ill-posed: a row like
// 1.5e-5 x_0 + … ≤ 0 with a large objective weight on x_0 has a dual value of 1e6 or
// more, so which vertex is optimal depends on violations of 1e-13, the rounding level of
// the vertex itself. There, lp_solve's and the simplex's objectives differ by up to 1e-3
// and even vertex enumeration cannot say which is right, so objectives are not compared.
// What must hold: the simplex never fails, its x is feasible, and it never calls an LP
// infeasible for which lp_solve found a point feasible to rounding level.
TEST(LpTest, SimplexStaysFeasibleOnIllPosedLpsWithWildMagnitudes) {
  const int count = CrossValidationCount();
  std::mt19937_64 rng(0x3117d);
  auto simplex6 = MakeLpSolver(LpBackend::kSimplex, 6, 7);
  auto simplex7 = MakeLpSolver(LpBackend::kSimplex, 7, 7);
  auto lp_solve6 = MakeLpSolver(LpBackend::kLpSolve, 6, 7);
  auto lp_solve7 = MakeLpSolver(LpBackend::kLpSolve, 7, 7);
  int failures = 0;
  int optimal = 0;
  int objectives_differ = 0;  // beyond 1e-9 relative, for the record
  double worst_violation = 0.0;
  for (int n = 0; n < count; ++n) {
    const Lp lp = RandomLc3Lp(rng, MatrixStyle::kWildRandom);
    const bool six = lp.A.rows() == 6;
    const Answer reference = SolveWith(six ? *lp_solve6 : *lp_solve7, lp);
    const Answer answer = SolveWith(six ? *simplex6 : *simplex7, lp);
    std::ostringstream problem;
    if (answer.status == LpStatus::kFailed) problem << "simplex failed";
    if (answer.status == LpStatus::kOptimal) {
      ++optimal;
      const double violation = ScaledViolation(lp, answer.x);
      worst_violation = std::max(worst_violation, violation);
      if (violation > kFeasibilityTolerance) {
        problem << "simplex x violates a constraint by " << violation;
      }
    }
    if (reference.status == LpStatus::kOptimal && answer.status != LpStatus::kOptimal &&
        VertexViolation(lp, reference.x) <= 1e-12) {
      problem << "simplex says " << ToString(answer.status) << " but lp_solve found a feasible x";
    }
    if (reference.status == LpStatus::kOptimal && answer.status == LpStatus::kOptimal &&
        RelativeDifference(reference.objective, answer.objective) > kObjectiveTolerance) {
      ++objectives_differ;
    }
    if (!problem.str().empty() && ++failures <= kMaxReportedFailures) {
      ADD_FAILURE() << "wild LP " << n << ": " << problem.str() << "\n" << Describe(lp);
    }
  }
  EXPECT_EQ(failures, 0);
  std::printf(
      "wild magnitudes: %d LPs, %d optimal, %d failures, worst simplex scaled violation %.3g; "
      "objectives differ from lp_solve's beyond 1e-9 in %d (not checked, see comment)\n",
      count, optimal, failures, worst_violation, objectives_differ);
}

// The simplex starts from the basis of its last optimum when that basis fits the new LP
// (lp.h), so its bits depend on the sequence of LPs it was given, and only on that.
TEST(LpTest, SimplexGivesTheSameBitsForTheSameSequenceOfInputs) {
  std::mt19937_64 rng(7);
  auto first_solver = MakeLpSolver(LpBackend::kSimplex, 7, 7);
  auto second_solver = MakeLpSolver(LpBackend::kSimplex, 7, 7);
  for (int n = 0; n < 200; ++n) {
    const Lp lp = RandomLc3Lp(rng);
    if (lp.A.rows() != 7) continue;
    const Answer first = SolveWith(*first_solver, lp);
    const Answer second = SolveWith(*second_solver, lp);
    ASSERT_EQ(first.status, second.status);
    for (int j = 0; j < 7; ++j) {
      ASSERT_EQ(std::memcmp(&first.x(j), &second.x(j), sizeof(double)), 0) << "LP " << n;
    }
    ASSERT_EQ(std::memcmp(&first.objective, &second.objective, sizeof(double)), 0);
  }
}

/// `lp` with every entry of A, c and the finite bounds moved by a relative `step`
/// (servo-like: the next control step's LP), and now and then a row bound made infinite
/// or finite again, so a warm basis can lose the bound it sat on.
Lp Perturbed(std::mt19937_64& rng, const Lp& lp, double step) {
  Lp next = lp;
  auto nudge = [&](double value) { return value * (1.0 + step * Uniform(rng, -1.0, 1.0)); };
  for (int i = 0; i < next.A.rows(); ++i) {
    for (int j = 0; j < next.A.cols(); ++j) next.A(i, j) = nudge(next.A(i, j));
    if (std::isfinite(next.row_lower(i))) next.row_lower(i) = nudge(next.row_lower(i));
    if (std::isfinite(next.row_upper(i))) next.row_upper(i) = nudge(next.row_upper(i));
    if (Chance(rng, 0.01)) {
      next.row_upper(i) = kInfinity;  // the bound disappears
    } else if (Chance(rng, 0.02) && !std::isfinite(next.row_upper(i))) {
      next.row_upper(i) =
          std::max(next.row_lower(i), 0.0) + next.A.row(i).cwiseAbs().dot(next.x_upper);
    }
    if (next.row_lower(i) > next.row_upper(i)) std::swap(next.row_lower(i), next.row_upper(i));
  }
  for (int j = 0; j < next.A.cols(); ++j) {
    next.c(j) = nudge(next.c(j));
    next.x_upper(j) = std::abs(nudge(next.x_upper(j)));
  }
  return next;
}

TEST(LpTest, WarmStartedSimplexFindsTheOptimumOfAColdStartedOne) {
  // sequences of slowly changing LC³ LPs, as in a servo loop (the warm start's case), and
  // unrelated LPs in a row: the solver that carries its basis from LP to LP must reach
  // the same verdict and objective as a fresh one
  std::mt19937_64 rng(0x3a4);
  auto warm6 = MakeLpSolver(LpBackend::kSimplex, 6, 7);
  auto warm7 = MakeLpSolver(LpBackend::kSimplex, 7, 7);
  int compared = 0, optimal = 0, infeasible = 0;
  double worst = 0.0;
  for (int sequence = 0; sequence < 60; ++sequence) {
    Lp lp = RandomLc3Lp(rng);
    const double step = sequence % 3 == 0 ? 1.0 : std::pow(10.0, Uniform(rng, -5.0, -2.0));
    for (int k = 0; k < 100; ++k) {
      if (k > 0) lp = step < 1.0 ? Perturbed(rng, lp, step) : RandomLc3Lp(rng);
      LpSolver& warm = lp.A.rows() == 6 ? *warm6 : *warm7;
      auto cold = MakeLpSolver(LpBackend::kSimplex, static_cast<int>(lp.A.rows()), 7);
      const Answer answer = SolveWith(warm, lp);
      const Answer reference = SolveWith(*cold, lp);
      ASSERT_EQ(answer.status, reference.status) << "sequence " << sequence << ", LP " << k << "\n"
                                                 << Describe(lp);
      ++compared;
      if (answer.status == LpStatus::kInfeasible) ++infeasible;
      if (answer.status != LpStatus::kOptimal) continue;
      ++optimal;
      const double difference = RelativeDifference(answer.objective, reference.objective);
      worst = std::max(worst, difference);
      ASSERT_LE(difference, kObjectiveTolerance) << "sequence " << sequence << ", LP " << k << "\n"
                                                 << Describe(lp);
      ASSERT_LE(ScaledViolation(lp, answer.x), kFeasibilityTolerance)
          << "sequence " << sequence << ", LP " << k;
    }
  }
  EXPECT_GT(optimal, compared / 2);
  EXPECT_GT(infeasible, 0);
  std::printf(
      "warm start: %d LPs in sequences, %d optimal, %d infeasible, worst relative objective "
      "difference to a cold start %.3g\n",
      compared, optimal, infeasible, worst);
}

// ---------------------------------------------------------------------------------------
// Allocation checks.

/// Counts heap allocations (every malloc, hence every operator new) of `solves` solves.
struct AllocationCount {
  long long allocations = 0;
  int optimal = 0;
  int infeasible = 0;
};

AllocationCount CountAllocationsOfSolves(LpBackend backend, int solves) {
  std::mt19937_64 rng(99);
  std::vector<Lp> lps;
  while (static_cast<int>(lps.size()) < 64) {
    Lp lp = RandomLc3Lp(rng);
    if (lp.A.rows() == 7) lps.push_back(std::move(lp));
  }
  auto solver = MakeLpSolver(backend, 7, 7);
  Eigen::VectorXd x(7);
  std::vector<LpStatus> statuses(static_cast<std::size_t>(solves));
  double objective = 0.0;
  test::ArmAllocationCounter();
  for (int n = 0; n < solves; ++n) {
    const Lp& lp = lps[static_cast<std::size_t>(n) % lps.size()];
    statuses[static_cast<std::size_t>(n)] =
        solver->Solve(lp.A, lp.c, lp.row_lower, lp.row_upper, lp.x_upper, x, &objective);
  }
  AllocationCount result;
  result.allocations = test::DisarmAllocationCounter();
  for (LpStatus status : statuses) {
    result.optimal += status == LpStatus::kOptimal;
    result.infeasible += status == LpStatus::kInfeasible;
  }
  return result;
}

/// Where test allocations escape to, so the compiler cannot optimise them away.
void* volatile g_escape = nullptr;

TEST(LpTest, AllocationCounterSeesHeapAllocations) {
  if (!test::kAllocationCounterAvailable) GTEST_SKIP() << "malloc is owned by AddressSanitizer";
  test::ArmAllocationCounter();
  auto* numbers = new std::vector<int>(64);  // two operator new calls, each a malloc
  g_escape = numbers;
  auto* vector = new Eigen::VectorXd(64);  // one operator new, and Eigen's own malloc
  g_escape = vector->data();
  const long long allocations = test::DisarmAllocationCounter();
  delete numbers;
  delete vector;
  EXPECT_GE(allocations, 4);
}

TEST(LpTest, SimplexSolveDoesNotAllocate) {
  if (!test::kAllocationCounterAvailable) GTEST_SKIP() << "malloc is owned by AddressSanitizer";
  const AllocationCount count = CountAllocationsOfSolves(LpBackend::kSimplex, 500);
  EXPECT_EQ(count.allocations, 0);
  // both code paths (optimal and infeasible) ran while counting
  EXPECT_GT(count.optimal, 0);
  EXPECT_GT(count.infeasible, 0);
}

TEST(LpTest, LpSolveAllocatesInsideSolveWhichIsWhyTheSimplexBackendExists) {
  if (!test::kAllocationCounterAvailable) GTEST_SKIP() << "malloc is owned by AddressSanitizer";
  const AllocationCount count = CountAllocationsOfSolves(LpBackend::kLpSolve, 50);
  EXPECT_GT(count.allocations, 0);
}

}  // namespace
}  // namespace lc3sim::control
