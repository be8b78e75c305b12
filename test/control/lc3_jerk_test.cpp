// LC³'s optional jerk limit (docs/controllers.md, "Jerk limit"): on every step it reports
// `ok` the command's second difference stays within j_max Δt², the acceleration and
// position limits hold on every step, and without a finite jerk_max nothing changes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "lc3sim/control/lc3.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/kinematic_servo.h"

namespace lc3sim::control {
namespace {

constexpr double kDt = 1e-3;

// Commands and statuses of a kinematic servo q ← q + q̇_u Δt from (q0, dq0) towards the
// start pose shifted by `offset` [m].
struct Servo {
  std::vector<Eigen::VectorXd> commands;  // q̇_u[−1] = dq0, then one per step
  std::vector<StepStatus> status;
  std::vector<Eigen::VectorXd> q;  // before each step
  double final_error = 0.0;        // [m]
};

Servo RunServo(const scenario::LoadedChain& loaded, Lc3Controller& lc3, const Eigen::VectorXd& q0,
               const Eigen::VectorXd& dq0, const Eigen::Vector3d& offset, int steps) {
  const int n = loaded.chain.dof();
  kinematics::ChainData data(loaded.chain);
  ControllerInput input = test::ServoStart(loaded.chain, data, q0, dq0, offset);
  ControllerOutput output(n);
  lc3.SetCurrentCommand(dq0);
  Servo servo;
  servo.commands.push_back(dq0);
  for (int k = 0; k < steps; ++k) {
    servo.q.push_back(input.q);
    servo.status.push_back(test::KinematicServoStep(loaded.chain, data, lc3, input, output, kDt));
    servo.commands.push_back(output.dq_command);
  }
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  servo.final_error = PositionErrorNorm(data.X_BT, input.X_BR);
  return servo;
}

// Largest |second difference of q̇_u| / (j_max Δt²) over the `ok` steps k ≥ 1 (step 0's
// previous change is the held start velocity's, zero).
double PeakJerkRatio(const Servo& servo, double jerk_max) {
  double peak = 0.0;
  for (size_t k = 1; k < servo.status.size(); ++k) {
    if (servo.status[k] != StepStatus::kOk) continue;
    const Eigen::VectorXd second =
        servo.commands[k + 1] - 2.0 * servo.commands[k] + servo.commands[k - 1];
    peak = std::max(peak, second.cwiseAbs().maxCoeff() / (jerk_max * kDt * kDt));
  }
  return peak;
}

// Largest |q̇_u[k] − q̇_u[k−1]| / (q̈_max Δt) over every step.
double PeakAccelerationRatio(const Servo& servo, const kinematics::JointLimits& limits) {
  double peak = 0.0;
  for (size_t k = 1; k < servo.commands.size(); ++k) {
    const Eigen::VectorXd change = servo.commands[k] - servo.commands[k - 1];
    peak = std::max(peak, (change.cwiseAbs().array() / (limits.ddq_max.array() * kDt)).maxCoeff());
  }
  return peak;
}

Lc3Parameters JerkLimited() {
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.jerk_limit = true;
  parameters.task.gains.setConstant(3.0);
  return parameters;
}

TEST(Lc3JerkTest, OkStepsStayWithinTheJerkLimitAndEveryStepWithinTheAccelerationLimit) {
  auto loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  const double jerk_max = 100.0;
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, jerk_max);
  Eigen::VectorXd q0(6), dq0(6);
  q0 << 0.1, -1.5, 1.6, -1.4, -1.6, 0.2;
  dq0 << 0.8, -0.5, 0.6, 0.4, -0.7, 0.3;
  for (Lc3Objective objective : {Lc3Objective::kAligned, Lc3Objective::kDirection,
                                 Lc3Objective::kBox, Lc3Objective::kLinearFirst}) {
    Lc3Parameters parameters = JerkLimited();
    parameters.objective = objective;
    Lc3Controller limited(parameters, loaded.limits);
    const Servo servo = RunServo(loaded, limited, q0, dq0, Eigen::Vector3d(0.1, -0.1, 0.05), 6000);
    EXPECT_LE(PeakJerkRatio(servo, jerk_max), 1.0 + 1e-6) << ToString(objective);
    EXPECT_LE(PeakAccelerationRatio(servo, loaded.limits), 1.0 + 1e-9) << ToString(objective);
    EXPECT_LE(servo.final_error, 1e-4) << ToString(objective);
    EXPECT_LT(limited.counters().jerk_relaxed, 100) << ToString(objective);

    parameters.jerk_limit = false;
    Lc3Controller free(parameters, loaded.limits);
    const Servo unlimited = RunServo(loaded, free, q0, dq0, Eigen::Vector3d(0.1, -0.1, 0.05), 6000);
    EXPECT_GT(PeakJerkRatio(unlimited, jerk_max), 10.0) << ToString(objective);
  }
}

TEST(Lc3JerkTest, AJerkLimitedJointStillStopsBeforeItsPositionLimit) {
  auto loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, 50.0);
  Eigen::VectorXd q0(6), dq0(6);
  q0 << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  dq0 << 1.5, 0.0, 0.0, 0.0, 0.0, -1.5;
  loaded.limits.q_max[0] = 0.3;  // 1.5²/(2·5) = 0.225 rad of braking at full deceleration
  loaded.limits.q_min[5] = -0.3;
  Lc3Controller lc3(JerkLimited(), loaded.limits);
  // The target lies beyond both limits: the task pulls the joints into them.
  const Servo servo = RunServo(loaded, lc3, q0, dq0, Eigen::Vector3d(0.0, 0.4, 0.0), 3000);
  for (const Eigen::VectorXd& q : servo.q) {
    EXPECT_LE(q[0], loaded.limits.q_max[0] + 1e-12);
    EXPECT_GE(q[5], loaded.limits.q_min[5] - 1e-12);
  }
  EXPECT_LE(PeakAccelerationRatio(servo, loaded.limits), 1.0 + 1e-9);
}

// Largest |second difference of q̇_u| / (j_max Δt²) over every step k ≥ 1, whatever its status.
double PeakJerkRatioOfEveryStep(const Servo& servo, double jerk_max) {
  double peak = 0.0;
  for (size_t k = 1; k < servo.status.size(); ++k) {
    const Eigen::VectorXd second =
        servo.commands[k + 1] - 2.0 * servo.commands[k] + servo.commands[k - 1];
    peak = std::max(peak, second.cwiseAbs().maxCoeff() / (jerk_max * kDt * kDt));
  }
  return peak;
}

TEST(Lc3JerkTest, AJointThatCanBrakeWithinItsJerkLimitIsNeverMadeToRelaxIt) {
  // Pulled into its limits by the task, from start states that can still brake along the
  // jerk-limited curve (0.6 rad/s, 0.5 rad of room; at 20 rad/s³ and 5 rad/s² that takes
  // 0.6 · 0.25/2 + ... < 0.2 rad): viability follows the braking curve, so no step needs
  // more than the jerk limit and no position limit is crossed.
  auto loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  const double jerk_max = 20.0;
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, jerk_max);
  loaded.limits.q_max[0] = 0.5;
  loaded.limits.q_min[5] = -0.5;
  Eigen::VectorXd q0(6), dq0(6);
  q0 << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  for (double speed : {0.2, 0.4, 0.6}) {
    dq0 << speed, 0.0, 0.0, 0.0, 0.0, -speed;
    Lc3Controller lc3(JerkLimited(), loaded.limits);
    const Servo servo = RunServo(loaded, lc3, q0, dq0, Eigen::Vector3d(0.0, 0.6, 0.0), 4000);
    EXPECT_EQ(lc3.counters().jerk_relaxed, 0) << speed;
    EXPECT_LE(PeakJerkRatioOfEveryStep(servo, jerk_max), 1.0 + 1e-6) << speed;
    EXPECT_LE(PeakAccelerationRatio(servo, loaded.limits), 1.0 + 1e-9) << speed;
    for (const Eigen::VectorXd& q : servo.q) {
      EXPECT_LE(q[0], loaded.limits.q_max[0] + 1e-12) << speed;
      EXPECT_GE(q[5], loaded.limits.q_min[5] - 1e-12) << speed;
    }
  }
}

TEST(Lc3JerkTest, TheTaskGainIsCappedAtHalfOverTheHorizonForADampedLoop) {
  auto loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, 10.0);  // T = 5/10 = 0.5 s
  Lc3Parameters parameters = JerkLimited();
  parameters.task.gains << 3.0, 3.0, 0.5, 3.0, 3.0, 0.2;
  const Lc3Controller lc3(parameters, loaded.limits);
  Vector6d expected;
  expected << 1.0, 1.0, 0.5, 1.0, 1.0, 0.2;  // min(K, 1/(2T))
  EXPECT_EQ(lc3.task().gains, expected);
  loaded.limits.jerk_max.setConstant(std::numeric_limits<double>::infinity());
  EXPECT_EQ(Lc3Controller(parameters, loaded.limits).task().gains, parameters.task.gains);
}

TEST(Lc3JerkTest, TheCentringRewardShrinksWithTheTasksRewardOverTheHorizon) {
  auto loaded = scenario::LoadChain("baxter", "base", "right_hand");
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(7, 5.0);  // T = q̈_max/j
  const double horizon = loaded.limits.ddq_max.maxCoeff() / 5.0;
  Lc3Controller lc3(JerkLimited(), loaded.limits);
  Eigen::VectorXd q0(7), dq0 = Eigen::VectorXd::Constant(7, 0.1);
  q0 << 0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5;
  RunServo(loaded, lc3, q0, dq0, Eigen::Vector3d(0.1, 0.0, 0.0), 3);
  const double ratio = kDt / horizon;
  EXPECT_DOUBLE_EQ(lc3.last_lp_objective()[1], JerkLimited().nullspace_weight * ratio * ratio);
}

// Steps k (both `ok`) where some joint's jerk goes from one bound to the other, within 1 %
// of j_max: many of them are the command chattering at the Nyquist rate.
int JerkBoundFlips(const Servo& servo, const Eigen::VectorXd& jerk_max) {
  int flips = 0;
  for (size_t k = 1; k + 2 < servo.commands.size(); ++k) {
    if (servo.status[k] != StepStatus::kOk || servo.status[k + 1] != StepStatus::kOk) continue;
    const Eigen::VectorXd now =
        servo.commands[k + 1] - 2.0 * servo.commands[k] + servo.commands[k - 1];
    const Eigen::VectorXd next =
        servo.commands[k + 2] - 2.0 * servo.commands[k + 1] + servo.commands[k];
    const Eigen::ArrayXd bound = 0.99 * jerk_max.array() * kDt * kDt;
    flips += ((now.array() >= bound && next.array() <= -bound) ||
              (now.array() <= -bound && next.array() >= bound))
                 .any();
  }
  return flips;
}

// The centring term's error is removed over the jerk horizon as the task's is: removed in
// one step (k = 1), the LP swung k between its bounds and a 5-joint position task's wrist
// between ±j for 1.2 s (docs/controllers.md, "Jerk limit", 7).
TEST(Lc3JerkTest, TheCentringTermDoesNotMakeTheJerkChatterOnARedundantArm) {
  auto loaded = scenario::LoadChain("baxter", "base", "right_hand");
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(7, 5.0);
  Lc3Controller lc3(JerkLimited(), loaded.limits);
  Eigen::VectorXd q0(7), dq0 = Eigen::VectorXd::Constant(7, 0.1);
  q0 << 0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5;
  const Servo servo = RunServo(loaded, lc3, q0, dq0, Eigen::Vector3d(0.1, 0.0, 0.0), 3000);
  // a time-optimal jerk profile goes from one bound to the other at a few switching points
  // (4 here); with the centring error removed in one step: 500 of the 3000 steps
  EXPECT_LE(JerkBoundFlips(servo, loaded.limits.jerk_max), 10);
  EXPECT_LE(PeakJerkRatio(servo, 5.0), 1.0 + 1e-9);
}

TEST(Lc3JerkTest, WithoutAFiniteJerkMaxTheJerkLimitChangesNothing) {
  const auto loaded = scenario::LoadChain("baxter", "base", "right_hand");
  ASSERT_FALSE(std::isfinite(loaded.limits.jerk_max[0]));
  Lc3Parameters with = JerkLimited();
  Lc3Parameters without = with;
  without.jerk_limit = false;
  Lc3Controller a(with, loaded.limits), b(without, loaded.limits);
  EXPECT_FALSE(a.jerk_limited());
  EXPECT_EQ(a.mode(), "robust");
  Eigen::VectorXd q0(7), dq0 = Eigen::VectorXd::Constant(7, 0.3);
  q0 << 0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5;
  const Servo sa = RunServo(loaded, a, q0, dq0, Eigen::Vector3d(0.15, -0.2, 0.15), 500);
  const Servo sb = RunServo(loaded, b, q0, dq0, Eigen::Vector3d(0.15, -0.2, 0.15), 500);
  for (size_t k = 0; k < sa.commands.size(); ++k) EXPECT_EQ(sa.commands[k], sb.commands[k]) << k;
}

TEST(Lc3JerkTest, TheJerkLimitNeedsRecovery) {
  auto loaded = scenario::LoadChain("ur10", "base_link", "tool0");
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, 100.0);
  Lc3Parameters parameters = JerkLimited();
  parameters.recovery = false;
  EXPECT_THROW(Lc3Controller(parameters, loaded.limits), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::control
