// The geometric Jacobian against central finite differences of forward kinematics.
#include <gtest/gtest.h>

#include <random>

#include "lc3sim/kinematics/chain.h"
#include "lc3sim/scenario/robot_library.h"

namespace lc3sim::kinematics {
namespace {

// Central differences of FK: linear rows from positions, angular rows from the rotation
// vector of R(q + h eᵢ) R(q − h eᵢ)ᵀ.
Jacobian FiniteDifferenceJacobian(const ChainModel& chain, const Eigen::VectorXd& q, double h) {
  ChainData plus(chain), minus(chain);
  Jacobian J(6, chain.dof());
  for (int i = 0; i < chain.dof(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    ForwardKinematics(chain, qp, plus);
    ForwardKinematics(chain, qm, minus);
    J.col(i).head<3>() = (plus.X_BT.translation() - minus.X_BT.translation()) / (2 * h);
    const Eigen::AngleAxisd delta(plus.X_BT.linear() * minus.X_BT.linear().transpose());
    J.col(i).tail<3>() = delta.angle() * delta.axis() / (2 * h);
  }
  return J;
}

double MaxJacobianError(const ChainModel& chain, const Eigen::VectorXd& q) {
  ChainData data(chain);
  ForwardKinematics(chain, q, data);
  ComputeJacobian(chain, data);
  return (data.J_BT_B - FiniteDifferenceJacobian(chain, q, 1e-6)).cwiseAbs().maxCoeff();
}

struct ChainCase {
  const char* robot;
  const char* base;
  const char* tip;
  std::vector<std::vector<double>> singular;  // configurations at a singularity
};

const ChainCase kCases[] = {
    {"ur10",
     "base_link",
     "tool0",
     {{0, 0, 0, 0, 0, 0},                  // stretched: elbow and wrist singular
      {0.3, -1.2, 1.5, -0.4, 0, 0.7},      // wrist: q5 = 0 aligns joints 4 and 6
      {0.1, -0.5, 0.0, -1.0, 1.2, 0.3}}},  // elbow: q3 = 0
    {"baxter",
     "base",
     "right_hand",
     {{0, 0, 0, 0, 0, 0, 0},
      {0.08, -1.0, 1.19, 0.0, -0.67, 1.03, 0.5},
      {0.08, -1.0, 1.19, 1.94, -0.67, 0.0, 0.5}}},
    {"baxter", "base", "left_hand", {{0, 0, 0, 0, 0, 0, 0}}},
    {"panda",
     "panda_link0",
     "panda_link8",
     {{0, 0, 0, 0, 0, 0, 0},                    // upright: J1, J3 and J5 on one vertical line
      {0.3, 0.0, -0.5, 0.0, 0.7, 1.2, -0.4}}},  // q2 = q4 = 0 keeps J1, J3, J5 coaxial
};

TEST(ChainTest, JacobianEqualsFiniteDifferencesAtRandomConfigurations) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (const ChainCase& c : kCases) {
    const scenario::LoadedChain loaded = scenario::LoadChain(c.robot, c.base, c.tip);
    double worst = 0.0;
    for (int trial = 0; trial < 500; ++trial) {
      Eigen::VectorXd q(loaded.chain.dof());
      for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
      worst = std::max(worst, MaxJacobianError(loaded.chain, q));
    }
    EXPECT_LE(worst, 1e-6) << c.robot << " " << c.tip;
  }
}

TEST(ChainTest, JacobianEqualsFiniteDifferencesAtSingularConfigurations) {
  for (const ChainCase& c : kCases) {
    const scenario::LoadedChain loaded = scenario::LoadChain(c.robot, c.base, c.tip);
    for (const auto& values : c.singular) {
      const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
      EXPECT_LE(MaxJacobianError(loaded.chain, q), 1e-6) << c.robot << " q = " << q.transpose();
      // It really is singular: the smallest singular value vanishes.
      ChainData data(loaded.chain);
      ForwardKinematics(loaded.chain, q, data);
      ComputeJacobian(loaded.chain, data);
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(data.J_BT_B);
      if (std::string(c.robot) !=
          "baxter") {  // Baxter's joint offsets keep these merely near-singular
        EXPECT_LT(svd.singularValues().minCoeff(), 1e-9) << c.robot << " q = " << q.transpose();
      }
    }
  }
}

}  // namespace
}  // namespace lc3sim::kinematics
