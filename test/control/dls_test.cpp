#include "lc3sim/control/dls.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "lc3sim/control/lc3.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/random_states.h"

namespace lc3sim::control {
namespace {

TEST(DlsTest, CommandIsPseudoInverseTimesReferencePlusNullspaceCentring) {
  const scenario::LoadedChain baxter = scenario::LoadChain("baxter", "base", "right_hand");
  test::RandomStateGenerator states(baxter, {3, 5}, 21);
  DlsParameters parameters;
  DlsController dls(parameters, baxter.limits);
  ControllerInput input(7);
  ControllerOutput output(7);
  for (int trial = 0; trial < 100; ++trial) {
    states.Fill(test::StateKind::kOrdinary, input);
    ASSERT_EQ(dls.Step(input, output), StepStatus::kOk);
    DampedPseudoInverse pinv(7, PseudoInverseMethod::kLu, parameters.task.damping, 1.0);
    pinv.Compute(input.J);
    Eigen::VectorXd dq_rn(7);
    JointCentringVelocity(baxter.limits, input.q, dq_rn);
    const Vector6d V_r = PoseError(input.X_BE, input.X_BR, PoseErrorKind::kDualQuaternionLog);
    const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(7, 7) - pinv.pinv() * input.J;
    const Eigen::VectorXd expected = pinv.pinv() * V_r + N * dq_rn;
    EXPECT_LE((output.dq_command - expected).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(DlsTest, ParametersAScenarioFileRefusesAreRefusedByTheConstructor) {
  const scenario::LoadedChain ur10 = scenario::LoadChain("ur10", "base_link", "tool0");
  DlsParameters nan_gain;
  nan_gain.nullspace_gain = std::numeric_limits<double>::quiet_NaN();  // every command was NaN
  EXPECT_THROW(DlsController(nan_gain, ur10.limits), std::invalid_argument);
  DlsParameters threshold;  // s_ε of no use with the damped projector: still a mistake
  threshold.task.singular_threshold = -1.0;
  EXPECT_THROW(DlsController(threshold, ur10.limits), std::invalid_argument);
  DlsParameters damping;
  damping.task.pseudo_inverse = PseudoInverseMethod::kSvd;
  damping.task.damping = std::numeric_limits<double>::infinity();
  EXPECT_THROW(DlsController(damping, ur10.limits), std::invalid_argument);
  EXPECT_NO_THROW(DlsController(DlsParameters{}, ur10.limits));
}

TEST(DlsTest, IgnoresMeasuredVelocity) {
  const scenario::LoadedChain ur10 = scenario::LoadChain("ur10", "base_link", "tool0");
  test::RandomStateGenerator states(ur10, {2, 4}, 22);
  DlsController dls(DlsParameters{}, ur10.limits);
  ControllerInput input(6);
  ControllerOutput a(6), b(6);
  states.Fill(test::StateKind::kOrdinary, input);
  dls.Step(input, a);
  input.dq.setConstant(1.0);
  dls.Step(input, b);
  EXPECT_EQ(a.dq_command, b.dq_command);
}

TEST(DlsTest, NonFiniteStateBrakesWithinAccelerationLimits) {
  scenario::LoadedChain ur10 = scenario::LoadChain("ur10", "base_link", "tool0");
  DlsController dls(DlsParameters{}, ur10.limits);
  ControllerInput input(6);
  ControllerOutput output(6);
  input.q[2] = std::nan("");
  input.dq << 1, -1, 0.5, 0, 0, std::numeric_limits<double>::infinity();
  EXPECT_EQ(dls.Step(input, output), StepStatus::kInvalidInput);
  EXPECT_TRUE(output.dq_command.allFinite());
  EXPECT_EQ(output.dq_command[5], 0.0);
  for (int i = 0; i < 5; ++i) {
    EXPECT_LE(std::abs(output.dq_command[i] - input.dq[i]), ur10.limits.ddq_max[i] * 1e-3 + 1e-15);
  }
  EXPECT_EQ(dls.counters().invalid_input, 1);
}

TEST(DlsTest, NonFiniteCommandFromFiniteInputBrakesAndReportsSolverFailed) {
  // J entries of 1e160 are finite, but JJᵀ overflows: the command was NaN, status ok.
  const scenario::LoadedChain ur10 = scenario::LoadChain("ur10", "base_link", "tool0");
  test::RandomStateGenerator states(ur10, {2, 4}, 23);
  DlsController dls(DlsParameters{}, ur10.limits);
  ControllerInput input(6);
  ControllerOutput output(6);
  states.Fill(test::StateKind::kOrdinary, input);
  input.dq << 0.5, -0.5, 0.2, 0.0, 1e-4, -1.0;
  input.J *= 1e160;
  ASSERT_TRUE(IsFinite(input));
  EXPECT_EQ(dls.Step(input, output), StepStatus::kSolverFailed);
  Eigen::VectorXd braking(6);
  BrakingCommand(ur10.limits, dls.task().dt, input.dq, braking);
  EXPECT_EQ(output.dq_command, braking);
  EXPECT_EQ(output.nullspace_gain, 0.0);
  EXPECT_EQ(dls.counters().solver_failed, 1);
  // LC³ reports the same on this input
  Lc3Controller lc3(Lc3Parameters::Paper(), ur10.limits);
  ControllerOutput lc3_output(6);
  EXPECT_EQ(lc3.Step(input, lc3_output), StepStatus::kSolverFailed);
}

}  // namespace
}  // namespace lc3sim::control
