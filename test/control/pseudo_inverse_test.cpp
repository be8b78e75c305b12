#include "lc3sim/control/pseudo_inverse.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>
#include <stdexcept>
#include <string>

#include "support/reference_controllers.h"
#include "support/invalid_argument_text.h"

namespace lc3sim::control {
namespace {

// A rows × cols matrix of standard normal entries.
Eigen::MatrixXd NormalMatrix(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd A(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) A(r, c) = normal(rng);
  return A;
}

// A random 6 × n J (n ≥ 6); with smallest_singular_value ≥ 0 its smallest singular value
// set to it, and with second_smallest ≥ 0 the next one too.
Jacobian RandomJacobian(int n, std::mt19937_64& rng, double smallest_singular_value = -1,
                        double second_smallest = -1) {
  Jacobian J = NormalMatrix(6, n, rng);
  if (smallest_singular_value >= 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::VectorXd s = svd.singularValues();
    s[5] = smallest_singular_value;
    if (second_smallest >= 0) s[4] = second_smallest;
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, n);
    S.diagonal().head(6) = s;
    J = svd.matrixU() * S * svd.matrixV().transpose();
  }
  return J;
}

// A with its smallest singular value set to `value` (the others kept).
Eigen::MatrixXd WithSmallestSingularValue(const Eigen::MatrixXd& A, double value) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd s = svd.singularValues();
  s[s.size() - 1] = value;
  return svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
}

// N_ε v by the kLu pseudo-inverse's exact projector (λ = 0.05), and the route it took.
Eigen::VectorXd ExactLuProjection(const Jacobian& J, const Eigen::VectorXd& v, double threshold,
                                  DampedPseudoInverse::ProjectorRoute* route) {
  const int n = static_cast<int>(J.cols());
  DampedPseudoInverse pinv(n, PseudoInverseMethod::kLu, 0.05, threshold,
                           NullspaceProjector::kExact);
  pinv.Compute(J);
  Eigen::VectorXd projected(n);
  pinv.ProjectOntoNullspace(v, projected);
  *route = pinv.last_projector_route();
  return projected;
}

TEST(PseudoInverseTest, LuMatchesTheDampedFormula) {
  std::mt19937_64 rng(3);
  for (int n : {6, 7}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Jacobian J = RandomJacobian(n, rng, trial % 2 ? 1e-8 : -1);
      DampedPseudoInverse pinv(n, PseudoInverseMethod::kLu, 0.05, 0.05);
      pinv.Compute(J);
      const Eigen::MatrixXd expected =
          J.transpose() *
          (J * J.transpose() + 0.05 * 0.05 * Eigen::MatrixXd::Identity(6, 6)).inverse();
      EXPECT_LE((pinv.pinv() - expected).cwiseAbs().maxCoeff(), 1e-10);
      // N v without forming N equals (I − J⁺J) v.
      const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - expected * J;
      const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
      Eigen::VectorXd projected(n);
      pinv.ProjectOntoNullspace(v, projected);
      EXPECT_LE((projected - N * v).cwiseAbs().maxCoeff(), 1e-10);
    }
  }
}

TEST(PseudoInverseTest, SvdMatchesTheThresholdedSingularValueFormula) {
  std::mt19937_64 rng(4);
  const double threshold = 0.1;
  for (int n : {6, 7}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Jacobian J =
          RandomJacobian(n, rng, trial % 3 == 0 ? 1e-9 : (trial % 3 == 1 ? 0.05 : -1));
      DampedPseudoInverse pinv(n, PseudoInverseMethod::kSvd, 0.05, threshold);
      pinv.Compute(J);
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
      Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(n, 6);
      for (int i = 0; i < 6; ++i) {
        const double s = svd.singularValues()[i];
        expected += s / std::max(s * s, threshold * threshold) * svd.matrixV().col(i) *
                    svd.matrixU().col(i).transpose();
      }
      EXPECT_LE((pinv.pinv() - expected).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

TEST(PseudoInverseTest, SvdIsTheExactInverseAwayFromSingularities) {
  std::mt19937_64 rng(5);
  const Jacobian J = RandomJacobian(6, rng);
  DampedPseudoInverse pinv(6, PseudoInverseMethod::kSvd, 0.05, 1e-3);
  pinv.Compute(J);
  EXPECT_LE((J * pinv.pinv() - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-9);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(6);
  Eigen::VectorXd projected(6);
  pinv.ProjectOntoNullspace(v, projected);
  EXPECT_LE(projected.cwiseAbs().maxCoeff(), 1e-9);  // square, full rank: N = 0
}

double SmallestSingularValue(const Jacobian& J) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues()[5];
}

// The damped projector lets nullspace motion move the task by λ²(JJᵀ + λ²I)⁻¹ J v; the
// exact one does not move it at all while every singular value is ≥ s_ε.
TEST(PseudoInverseTest, ExactProjectorIsInvisibleToTheTaskAwayFromSingularities) {
  std::mt19937_64 rng(6);
  const double lambda = 0.05, threshold = 0.05;
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 7 + trial % 3;
    const Jacobian J = RandomJacobian(n, rng, trial % 2 ? 0.2 : -1);
    if (SmallestSingularValue(J) < threshold) continue;
    const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
    Eigen::VectorXd damped(n), exact(n);
    DampedPseudoInverse lu_damped(n, PseudoInverseMethod::kLu, lambda, threshold);
    lu_damped.Compute(J);
    lu_damped.ProjectOntoNullspace(v, damped);
    const Eigen::VectorXd bias =
        lambda * lambda *
        (J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(6, 6)).inverse() * J * v;
    EXPECT_LE((J * damped - bias).norm(), 1e-10 * v.norm());
    for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
      DampedPseudoInverse pinv(n, method, lambda, threshold, NullspaceProjector::kExact);
      pinv.Compute(J);
      pinv.ProjectOntoNullspace(v, exact);
      EXPECT_LE((J * exact).norm(), 1e-12 * v.norm() * J.norm()) << ToString(method);
      EXPECT_LE((exact - test::ExactNullspaceProjector(J, threshold) * v).norm(), 1e-10 * v.norm());
    }
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

// Near and at a singularity the exact projector stays a contraction (eigenvalues of N in
// [0, 1]), moves the task by at most 0.385 s_ε, equals the thresholded-SVD formula on both
// of its routes (Cholesky where well conditioned, the smallest eigenpair or the
// eigen-decomposition otherwise), and is
// continuous where the smallest singular value crosses s_ε.
TEST(PseudoInverseTest, ExactProjectorIsBoundedAndContinuousThroughSingularities) {
  std::mt19937_64 rng(7);
  const double threshold = 0.05;
  int fast_route = 0, eigenpair_route = 0, eigen_route = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 6 + trial % 3;
    const double s_min[] = {0.0, 1e-9, 0.01, 0.03, 0.049, 0.05, 0.051, 0.08, 0.15, 0.4};
    const Jacobian J = RandomJacobian(n, rng, s_min[trial % 10]);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
    DampedPseudoInverse::ProjectorRoute route;
    const Eigen::VectorXd projected = ExactLuProjection(J, v, threshold, &route);
    ++(route == DampedPseudoInverse::ProjectorRoute::kCholesky          ? fast_route
       : route == DampedPseudoInverse::ProjectorRoute::kSmallEigenpairs ? eigenpair_route
                                                                        : eigen_route);
    EXPECT_LE(projected.norm(), v.norm() * (1 + 1e-12));
    EXPECT_LE((J * projected).norm(), 2.0 / (3.0 * std::sqrt(3.0)) * threshold * v.norm() + 1e-12);
    EXPECT_LE((projected - test::ExactNullspaceProjector(J, threshold) * v).norm(),
              1e-9 * v.norm());
  }
  EXPECT_GT(fast_route, 50);
  EXPECT_GT(eigenpair_route, 50);
  // continuity across s_min = s_ε (where the routes switch, both equal the formula above)
  for (int trial = 0; trial < 20; ++trial) {
    std::mt19937_64 same(100 + trial), again(100 + trial);
    const Jacobian below = RandomJacobian(7, same, threshold * (1 - 1e-7));
    const Jacobian above = RandomJacobian(7, again, threshold * (1 + 1e-7));
    const Eigen::VectorXd v = Eigen::VectorXd::Random(7);
    Eigen::VectorXd a(7), b(7);
    DampedPseudoInverse pinv(7, PseudoInverseMethod::kLu, 0.05, threshold,
                             NullspaceProjector::kExact);
    pinv.Compute(below);
    pinv.ProjectOntoNullspace(v, a);
    pinv.Compute(above);
    pinv.ProjectOntoNullspace(v, b);
    EXPECT_LE((a - b).norm(), 1e-6 * v.norm());
  }
}

// Below s_ε the projector comes from the small eigenpairs (one at a time, deflated) and
// gives the thresholded-SVD formula: one singular value below s_ε (also when the next lies
// just above it or at it), two below it, equal or not, and exact singularity.
TEST(PseudoInverseTest, ExactProjectorMatchesTheFormulaOnEveryRouteBelowTheThreshold) {
  std::mt19937_64 rng(17);
  const double threshold = 0.05;
  const double pairs[][2] = {{0.3, 0.01},        {0.3, 0.0},   {0.0500001, 0.0499999}, {0.05, 0.02},
                             {0.051, 1e-12},     {0.02, 0.01}, {0.01, 0.01},           {0.049, 0.0},
                             {0.3, 0.049999999}, {1.0, 1e-6}};
  int eigenpairs = 0, two_below = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 6 + trial % 2;
    const double* pair = pairs[trial % 10];
    const Jacobian J = RandomJacobian(n, rng, pair[1], pair[0]);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
    DampedPseudoInverse::ProjectorRoute route;
    const Eigen::VectorXd projected = ExactLuProjection(J, v, threshold, &route);
    EXPECT_LE((projected - test::ExactNullspaceProjector(J, threshold) * v).norm(),
              1e-10 * v.norm())
        << "trial " << trial << ", singular values " << pair[0] << ", " << pair[1];
    EXPECT_NE(route, DampedPseudoInverse::ProjectorRoute::kCholesky) << "trial " << trial;
    const bool small_pairs = route == DampedPseudoInverse::ProjectorRoute::kSmallEigenpairs;
    eigenpairs += small_pairs;
    two_below += small_pairs && pair[0] < threshold;
  }
  // the eigen-decomposition only where an iteration stalls: mostly where two singular
  // values lie within 1e-7 of s_ε, or one at it (374 of 400 here)
  EXPECT_GE(eigenpairs, 360);
  EXPECT_GE(two_below, 110);  // of the 120 with two singular values below s_ε (118 here)
}

// A position task (TaskAxes::kPosition) zeroes J's angular rows. Their eigenpairs (0, e_i)
// of JJᵀ are lifted without iterating, so the projector is the formula's on the three
// position rows: for 5, 6 and 7 joints, with the position rows well conditioned and with
// one of their singular values below s_ε, by the small-eigenpair route.
TEST(PseudoInverseTest, ZeroTaskRowsGiveTheFormulasProjectorWithoutIterating) {
  std::mt19937_64 rng(23);
  const double threshold = 0.05;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 5 + trial % 3;
    Eigen::MatrixXd position = NormalMatrix(3, n, rng);
    // in every other trial the smallest position singular value below s_ε
    if (trial % 2 == 1) position = WithSmallestSingularValue(position, 0.01);
    Jacobian J = Jacobian::Zero(6, n);
    J.topRows<3>() = position;
    const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
    DampedPseudoInverse::ProjectorRoute route;
    const Eigen::VectorXd projected = ExactLuProjection(J, v, threshold, &route);
    EXPECT_LE((projected - test::ExactNullspaceProjector(J, threshold) * v).norm(),
              1e-10 * v.norm())
        << "trial " << trial << ", " << n << " joints";
    EXPECT_EQ(route, DampedPseudoInverse::ProjectorRoute::kSmallEigenpairs) << "trial " << trial;
    if (trial % 2 == 0) {  // well conditioned: the task cannot see the projection
      EXPECT_LE((position * projected).norm(), 1e-12 * v.norm()) << "trial " << trial;
    }
  }
}

// A 6-joint J whose singular values are all ≥ s_ε has no thresholded nullspace: the
// projection is exactly zero (not rounding), on both methods; one singular value below s_ε,
// or a seventh joint, gives it a nullspace again.
TEST(PseudoInverseTest, SixJointProjectionIsExactlyZeroWithoutANullspace) {
  std::mt19937_64 rng(11);
  const double threshold = 0.05;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 6 + trial % 2;
    const double s_min = trial % 3 == 0 ? 0.01 : 0.2;
    const Jacobian J = RandomJacobian(n, rng, s_min);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
    for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
      DampedPseudoInverse pinv(n, method, 0.05, threshold, NullspaceProjector::kExact);
      pinv.Compute(J);
      Eigen::VectorXd projected(n);
      pinv.ProjectOntoNullspace(v, projected);
      const bool empty = n == 6 && s_min >= threshold;
      EXPECT_EQ(pinv.has_empty_nullspace(), empty) << ToString(method) << " trial " << trial;
      if (empty) {
        EXPECT_EQ(projected, Eigen::VectorXd::Zero(n)) << ToString(method);
      } else {
        EXPECT_GT(projected.norm(), 1e-6 * v.norm()) << ToString(method) << " trial " << trial;
      }
    }
  }
}

// An arm of fewer than 6 joints (J 6 × n, n < 6) has the same rule on its own n singular
// values: JJᵀ's 6 − n zero eigenvalues are no nullspace of J. Well conditioned, the
// projection is exactly zero, found by one n × n factorisation (it went through three to
// five eigenpairs of JJᵀ on every step); below s_ε it is the formula's.
TEST(PseudoInverseTest, FewerThanSixJointsHaveNoNullspaceWhereWellConditioned) {
  std::mt19937_64 rng(23);
  const double threshold = 0.05;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 3 + trial % 3;
    const double s_min = trial % 4 == 0 ? 0.01 : 0.2;
    const Jacobian J = WithSmallestSingularValue(NormalMatrix(6, n, rng), s_min);
    const Eigen::VectorXd v = Eigen::VectorXd::Random(n);
    const Eigen::VectorXd expected = test::ExactNullspaceProjector(J, threshold) * v;
    for (PseudoInverseMethod method : {PseudoInverseMethod::kLu, PseudoInverseMethod::kSvd}) {
      DampedPseudoInverse pinv(n, method, 0.05, threshold, NullspaceProjector::kExact);
      pinv.Compute(J);
      Eigen::VectorXd projected(n);
      pinv.ProjectOntoNullspace(v, projected);
      const bool empty = s_min >= threshold;
      EXPECT_EQ(pinv.has_empty_nullspace(), empty) << ToString(method) << " trial " << trial;
      EXPECT_LE((projected - expected).norm(), 1e-10 * v.norm())
          << ToString(method) << " trial " << trial;
      if (empty) {
        EXPECT_EQ(projected, Eigen::VectorXd::Zero(n)) << ToString(method);
        if (method == PseudoInverseMethod::kLu) {
          EXPECT_EQ(pinv.last_projector_route(), DampedPseudoInverse::ProjectorRoute::kCholesky);
        }
      } else {
        EXPECT_GT(projected.norm(), 1e-6 * v.norm()) << ToString(method) << " trial " << trial;
      }
    }
  }
}

// The damped pseudo-inverse V diag(σ/(σ² + λ²)) Uᵀ of any matrix, from a full SVD.
Eigen::MatrixXd SvdDampedInverse(const Eigen::MatrixXd& A, double lambda) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  const Eigen::VectorXd d = s.cwiseQuotient((s.array().square() + lambda * lambda).matrix());
  return svd.matrixV() * d.asDiagonal() * svd.matrixU().transpose();
}

// The priority maps against an independent computation through SVDs (J_p's thresholded
// projector, A's damped inverse), on random 6- and 7-joint J with one or two joints
// excluded, some of them with a rank-deficient J_p (no blow-up: ‖A⁺‖ ≤ 1/(2λ)); the
// excluded joints' rows are exactly 0, and where J_p is well conditioned the angular map
// does not move the position.
TEST(PseudoInverseTest, PriorityMapsMatchTheSvdFormulasAndKeepThePositionFirst) {
  std::mt19937_64 rng(11);
  const double lambda = 0.05, threshold = 0.05;
  int well_conditioned = 0, rank_deficient = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 6 + trial % 2;
    Jacobian J = NormalMatrix(6, n, rng);
    Eigen::Array<bool, Eigen::Dynamic, 1> excluded =
        Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(n, false);
    excluded[trial % n] = true;
    if (trial % 3 == 0) excluded[(trial / 3) % n] = true;
    // every fifth: the linear rows of the joints left of rank 2 (J_p singular)
    Jacobian J_B = J;
    for (int i = 0; i < n; ++i)
      if (excluded[i]) J_B.col(i).setZero();
    if (trial % 5 == 0) {
      J_B.row(2) = 0.5 * J_B.row(0) - 2.0 * J_B.row(1);
      J.row(2) = J_B.row(2);
      for (int i = 0; i < n; ++i)
        if (excluded[i]) J(2, i) = 7.0;  // what an excluded column holds must not matter
    }
    PriorityPseudoInverse maps(n, lambda, threshold);
    maps.Compute(J, excluded);

    const Eigen::MatrixXd Jp = J_B.topRows<3>(), Jw = J_B.bottomRows<3>();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jp, Eigen::ComputeFullV);
    const Eigen::VectorXd s = svd.singularValues();
    Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(n, n);
    for (int k = 0; k < 3; ++k) {
      const double share = s[k] * s[k] / std::max(s[k] * s[k], threshold * threshold);
      projector -= share * svd.matrixV().col(k) * svd.matrixV().col(k).transpose();
    }
    const Eigen::MatrixXd A = Jw * projector;
    const Eigen::MatrixXd angular = SvdDampedInverse(A, lambda);
    const Eigen::MatrixXd linear =
        (Eigen::MatrixXd::Identity(n, n) - angular * Jw) * SvdDampedInverse(Jp, lambda);
    EXPECT_LE((maps.angular() - angular).norm(), 1e-9 * (1.0 + angular.norm())) << trial;
    EXPECT_LE((maps.linear() - linear).norm(), 1e-9 * (1.0 + linear.norm())) << trial;
    Eigen::JacobiSVD<Eigen::MatrixXd> angular_svd(maps.angular());
    EXPECT_LE(angular_svd.singularValues()[0], (1.0 + 1e-12) / (2.0 * lambda)) << trial;
    for (int i = 0; i < n; ++i) {
      if (!excluded[i]) continue;
      EXPECT_EQ(maps.linear().row(i).norm(), 0.0) << trial;
      EXPECT_EQ(maps.angular().row(i).norm(), 0.0) << trial;
    }
    if (s[2] >= threshold) {
      // rounding of the order ε‖J_p‖‖A⁺‖κ(J_p); the damped projector's N would leave λ²‖A⁺‖
      EXPECT_LE((Jp * maps.angular()).norm(), 1e-9 * Jp.norm() * maps.angular().norm()) << trial;
      ++well_conditioned;
    } else {
      ++rank_deficient;
    }
  }
  EXPECT_GT(well_conditioned, 150);
  EXPECT_GE(rank_deficient, 60);
}

TEST(PseudoInverseTest, ExactProjectorNeedsAPositiveThreshold) {
  EXPECT_THROW(
      DampedPseudoInverse(6, PseudoInverseMethod::kLu, 0.05, 0.0, NullspaceProjector::kExact),
      std::invalid_argument);
}

TEST(PseudoInverseTest, RejectsNonPositiveDamping) {
  EXPECT_THROW(DampedPseudoInverse(6, PseudoInverseMethod::kLu, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(DampedPseudoInverse(6, PseudoInverseMethod::kSvd, 0.1, -1.0), std::invalid_argument);
}

using test::InvalidArgumentMessage;

TEST(PseudoInverseTest, ComputeRefusesAJacobianOfTheWrongWidth) {
  // A 6 × 7 J for dof 3 silently resized pinv() to 7 × 6: an allocation, and another dof.
  DampedPseudoInverse pinv(3, PseudoInverseMethod::kLu, 0.05, 0.05);
  const Jacobian J = Jacobian::Ones(6, 7);
  const std::string message = InvalidArgumentMessage([&] { pinv.Compute(J); });
  EXPECT_NE(
      message.find("DampedPseudoInverse::Compute: J's column count has 7 entries, expected 3"),
      std::string::npos)
      << message;
  EXPECT_EQ(pinv.pinv().rows(), 3);
  EXPECT_EQ(pinv.pinv().cols(), 6);
}

TEST(PseudoInverseTest, ProjectOntoNullspaceRefusesVectorsOfTheWrongSize) {
  // A 3-vector v for dof 7 was read past its end.
  DampedPseudoInverse pinv(7, PseudoInverseMethod::kLu, 0.05, 0.05);
  pinv.Compute(Jacobian::Identity(6, 7));
  Eigen::VectorXd out(7);
  const std::string short_v =
      InvalidArgumentMessage([&] { pinv.ProjectOntoNullspace(Eigen::VectorXd::Ones(3), out); });
  EXPECT_NE(short_v.find("ProjectOntoNullspace: v has 3 entries, expected 7"), std::string::npos)
      << short_v;
  Eigen::VectorXd short_out(2);
  const std::string message = InvalidArgumentMessage(
      [&] { pinv.ProjectOntoNullspace(Eigen::VectorXd::Ones(7), short_out); });
  EXPECT_NE(message.find("ProjectOntoNullspace: out has 2 entries, expected 7"), std::string::npos)
      << message;
  pinv.ProjectOntoNullspace(Eigen::VectorXd::Ones(7), out);  // the right sizes still work
  EXPECT_NEAR(out[6], 1.0, 1e-12);  // joint 7 is outside the identity's row space
}

}  // namespace
}  // namespace lc3sim::control
