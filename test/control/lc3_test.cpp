#include "lc3sim/control/lc3.h"

#include <gtest/gtest.h>

#include "lc3sim/scenario/robot_library.h"
#include "support/random_states.h"

namespace lc3sim::control {
namespace {

scenario::LoadedChain Ur10() { return scenario::LoadChain("ur10", "base_link", "tool0"); }
scenario::LoadedChain BaxterRight() { return scenario::LoadChain("baxter", "base", "right_hand"); }

// Limits so wide that no bound of Eqs. (6)–(11) can be active.
kinematics::JointLimits WideLimits(kinematics::JointLimits limits) {
  limits.q_min = limits.q_min.array() - 1e3;
  limits.q_max = limits.q_max.array() + 1e3;
  limits.dq_min.setConstant(-1e6);
  limits.dq_max.setConstant(1e6);
  limits.ddq_min.setConstant(-1e12);
  limits.ddq_max.setConstant(1e12);
  return limits;
}

// With no limit active the LP's optimum is X̃_u = X̃_r, k = k_max, so the command is
// q̇_a + J⁺(Ẋ_r − J q̇_a) + k_max N Δq̇_rn.
TEST(Lc3Test, WithNoLimitActiveReachesTheDesiredAcceleration) {
  for (const auto& loaded : {Ur10(), BaxterRight()}) {
    const int n = loaded.chain.dof();
    const kinematics::JointLimits limits = WideLimits(loaded.limits);
    test::RandomStateGenerator states(loaded, {}, 31);
    for (LpBackend backend : {LpBackend::kLpSolve, LpBackend::kSimplex}) {
      for (Lc3Parameters parameters : {Lc3Parameters::Paper(), Lc3Parameters::Robust()}) {
        parameters.lp_backend = backend;
        parameters.k_max = 0.7;
        Lc3Controller lc3(parameters, limits);
        DampedPseudoInverse pinv(n, parameters.task.pseudo_inverse, parameters.task.damping,
                                 parameters.task.singular_threshold);
        ControllerInput input(n);
        ControllerOutput output(n);
        Eigen::VectorXd dq_rn(n);
        for (int trial = 0; trial < 300; ++trial) {
          states.Fill(test::StateKind::kOrdinary, input);
          ASSERT_EQ(lc3.Step(input, output), StepStatus::kOk);
          pinv.Compute(input.J);
          JointCentringVelocity(limits, input.q, dq_rn);
          const Eigen::VectorXd expected =
              input.dq + pinv.pinv() * (output.V_reference - input.J * input.dq) +
              0.7 * (Eigen::MatrixXd::Identity(n, n) - pinv.pinv() * input.J) * (dq_rn - input.dq);
          const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
          EXPECT_LE((output.dq_command - expected).cwiseAbs().maxCoeff(), 1e-9 * scale)
              << "mode " << lc3.mode() << " backend " << ToString(backend);
          EXPECT_DOUBLE_EQ(output.nullspace_gain, 0.7);
        }
      }
    }
  }
}

// Erratum 1 (SPEC §2.4): with Ẍ_r = (Ẋ_r − J q̇_a)/Δt the end effector moves towards the
// target; the paper's printed sign would move it away.
TEST(Lc3Test, AcceleratesTowardsTheTarget) {
  const auto loaded = Ur10();
  Lc3Controller lc3(Lc3Parameters::Paper(), loaded.limits);
  kinematics::ChainData data(loaded.chain);
  ControllerInput input(6);
  ControllerOutput output(6);
  input.q << 0.2, -1.2, 1.4, -1.5, -1.4, 0.3;
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  kinematics::ComputeJacobian(loaded.chain, data);
  input.X_WE = data.X_BT;
  input.J = data.J_BT_B;
  input.X_WR = input.X_WE;
  input.X_WR.translation() += Eigen::Vector3d(0.1, 0.05, -0.1);
  ASSERT_EQ(lc3.Step(input, output), StepStatus::kOk);
  const Eigen::Vector3d v = (input.J * output.dq_command).head<3>();
  EXPECT_GT(v.dot(Eigen::Vector3d(0.1, 0.05, -0.1)), 0.0);
  // ... and only as fast as the acceleration limits allow from rest.
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(std::abs(output.dq_command[i]), loaded.limits.ddq_max[i] * 1e-3 * (1 + 1e-12));
  }
}

// §II-C: M = diag(sign Ẍ_r) with sign(0) = +1, so at Ẍ_r = 0 the LP matrix is J⁺Δt itself.
TEST(Lc3Test, SignOfZeroDesiredAccelerationIsPositive) {
  const auto loaded = Ur10();
  Lc3Controller lc3(Lc3Parameters::Paper(), loaded.limits);
  kinematics::ChainData data(loaded.chain);
  ControllerInput input(6);
  ControllerOutput output(6);
  input.q << 0.2, -1.2, 1.4, -1.5, -1.4, 0.3;
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  kinematics::ComputeJacobian(loaded.chain, data);
  input.X_WE = input.X_WR = data.X_BT;
  input.J = data.J_BT_B;
  ASSERT_EQ(lc3.Step(input, output), StepStatus::kOk);
  DampedPseudoInverse pinv(6, PseudoInverseMethod::kLu, 0.05, 0.05);
  pinv.Compute(input.J);
  EXPECT_LE((lc3.last_lp_matrix().leftCols(6) - 1e-3 * pinv.pinv()).cwiseAbs().maxCoeff(), 1e-15);
}

// Erratum 2: Δq̇_rn = q̇_rn − q̇_a, with q̇_rn of Eq. (17) computed from q_a.
TEST(Lc3Test, NullspaceTermCentresTheJointsOfARedundantArm) {
  const auto loaded = BaxterRight();
  Lc3Controller lc3(Lc3Parameters::Paper(), loaded.limits);
  kinematics::ChainData data(loaded.chain);
  ControllerInput input(7);
  ControllerOutput output(7);
  input.q << 0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5;
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  kinematics::ComputeJacobian(loaded.chain, data);
  input.X_WE = input.X_WR = data.X_BT;
  input.J = data.J_BT_B;
  ASSERT_EQ(lc3.Step(input, output), StepStatus::kOk);
  Eigen::VectorXd dq_rn(7);
  JointCentringVelocity(loaded.limits, input.q, dq_rn);
  EXPECT_GT(output.dq_command.dot(dq_rn), 0.0);  // moves towards the joint centres
  EXPECT_GT(output.nullspace_gain, 0.0);
}

ControllerInput FastBeyondVelocityLimit(const scenario::LoadedChain& loaded) {
  kinematics::ChainData data(loaded.chain);
  ControllerInput input(loaded.chain.dof());
  input.q << 0.2, -1.2, 1.4, -1.5, -1.4, 0.3;
  input.dq.setZero();
  input.dq[1] = 1.5 * loaded.limits.dq_max[1];  // tracking error: well above the limit
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  kinematics::ComputeJacobian(loaded.chain, data);
  input.X_WE = input.X_WR = data.X_BT;
  input.J = data.J_BT_B;
  return input;
}

TEST(Lc3Test, PaperModeReportsAnInfeasibleLpAndCommandsZero) {
  const auto loaded = Ur10();
  Lc3Controller lc3(Lc3Parameters::Paper(), loaded.limits);
  ControllerOutput output(6);
  EXPECT_EQ(lc3.Step(FastBeyondVelocityLimit(loaded), output), StepStatus::kInfeasible);
  EXPECT_EQ(output.dq_command, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(lc3.counters().infeasible, 1);
  EXPECT_EQ(lc3.counters().lp_solves, 1);
}

TEST(Lc3Test, RobustModeBrakesAViolatedJointAsHardAsAllowed) {
  const auto loaded = Ur10();
  Lc3Controller lc3(Lc3Parameters::Robust(), loaded.limits);
  ControllerOutput output(6);
  const ControllerInput input = FastBeyondVelocityLimit(loaded);
  EXPECT_EQ(lc3.Step(input, output), StepStatus::kRecovered);
  EXPECT_DOUBLE_EQ(output.dq_command[1], input.dq[1] + loaded.limits.ddq_min[1] * 1e-3);
  EXPECT_EQ(lc3.counters().recovered, 1);
  EXPECT_EQ(lc3.counters().infeasible, 0);
}

TEST(Lc3Test, ModeNamesFollowTheSwitches) {
  const auto loaded = Ur10();
  EXPECT_EQ(Lc3Controller(Lc3Parameters::Paper(), loaded.limits).mode(), "paper");
  EXPECT_EQ(Lc3Controller(Lc3Parameters::Robust(), loaded.limits).mode(), "robust");
  Lc3Parameters custom = Lc3Parameters::Robust();
  custom.viability = false;
  EXPECT_EQ(Lc3Controller(custom, loaded.limits).mode(), "custom");
}

TEST(Lc3Test, RejectsMissingAccelerationLimits) {
  auto loaded = Ur10();
  loaded.limits.ddq_max[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Lc3Controller(Lc3Parameters::Paper(), loaded.limits), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::control
