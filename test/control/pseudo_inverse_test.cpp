#include "lc3sim/control/pseudo_inverse.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

namespace lc3sim::control {
namespace {

Jacobian RandomJacobian(int n, std::mt19937_64& rng, double smallest_singular_value = -1) {
  std::normal_distribution<double> normal;
  Jacobian J(6, n);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < n; ++c) J(r, c) = normal(rng);
  if (smallest_singular_value >= 0) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::VectorXd s = svd.singularValues();
    s[5] = smallest_singular_value;
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(6, n);
    S.diagonal().head(6) = s;
    J = svd.matrixU() * S * svd.matrixV().transpose();
  }
  return J;
}

TEST(PseudoInverseTest, LuMatchesTheDampedFormula) {
  std::mt19937_64 rng(3);
  for (int n : {6, 7}) {
    for (int trial = 0; trial < 200; ++trial) {
      const Jacobian J = RandomJacobian(n, rng, trial % 2 ? 1e-8 : -1);
      DampedPseudoInverse pinv(n, PseudoInverseMethod::kLu, 0.05, 0.05);
      pinv.Compute(J);
      const Eigen::MatrixXd expected =
          J.transpose() * (J * J.transpose() + 0.05 * 0.05 * Eigen::MatrixXd::Identity(6, 6)).inverse();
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
      const Jacobian J = RandomJacobian(n, rng, trial % 3 == 0 ? 1e-9 : (trial % 3 == 1 ? 0.05 : -1));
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

TEST(PseudoInverseTest, RejectsNonPositiveDamping) {
  EXPECT_THROW(DampedPseudoInverse(6, PseudoInverseMethod::kLu, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(DampedPseudoInverse(6, PseudoInverseMethod::kSvd, 0.1, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::control
