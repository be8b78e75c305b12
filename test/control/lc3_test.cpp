#include "lc3sim/control/lc3.h"

#include "lc3sim/control/dls.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include "lc3sim/scenario/robot_library.h"
#include "support/blocked_start.h"
#include "support/invalid_argument_text.h"
#include "support/kinematic_servo.h"
#include "support/random_states.h"
#include "support/reference_controllers.h"

namespace lc3sim::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
// v + J⁺(Ẋ_r − J v) + k_max N (q̇_rn − v), with v the velocity source's (q̇_a in paper
// mode) and N = I − J⁺J (paper) or the exact projector (robust).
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
        Eigen::VectorXd dq_rn(n), previous_command(n);
        for (int trial = 0; trial < 300; ++trial) {
          states.Fill(test::StateKind::kOrdinary, input);
          if (trial % 2) input.dq = previous_command + 0.1 * (input.dq - previous_command);
          const Eigen::VectorXd v = test::ExpectedStepVelocity(
              parameters, input.dq, trial > 0 ? &previous_command : nullptr);
          ASSERT_EQ(lc3.Step(input, output), StepStatus::kOk);
          previous_command = output.dq_command;
          pinv.Compute(input.J);
          JointCentringVelocity(limits, input.q, dq_rn);
          const Eigen::MatrixXd N =
              parameters.nullspace == NullspaceProjector::kExact
                  ? test::ExactNullspaceProjector(input.J, parameters.task.singular_threshold)
                  : Eigen::MatrixXd(Eigen::MatrixXd::Identity(n, n) - pinv.pinv() * input.J);
          const Eigen::VectorXd expected =
              v + pinv.pinv() * (output.V_reference - input.J * v) + 0.7 * N * (dq_rn - v);
          const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
          EXPECT_LE((output.dq_command - expected).cwiseAbs().maxCoeff(), 1e-9 * scale)
              << "mode " << lc3.mode() << " backend " << ToString(backend);
          EXPECT_DOUBLE_EQ(output.nullspace_gain, 0.7);
        }
      }
    }
  }
}

// Erratum 1 (docs/controllers.md): with Ẍ_r = (Ẋ_r − J q̇_a)/Δt the end effector moves towards the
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
  input.X_BE = data.X_BT;
  input.J = data.J_BT_B;
  input.X_BR = input.X_BE;
  input.X_BR.translation() += Eigen::Vector3d(0.1, 0.05, -0.1);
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
  input.X_BE = input.X_BR = data.X_BT;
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
  input.X_BE = input.X_BR = data.X_BT;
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
  input.X_BE = input.X_BR = data.X_BT;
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

// The aligned objective's task frame (docs/controllers.md, "Aligned objective"): orthonormal,
// first axis along the reference velocity, the lateral demand in equal shares on the two
// lateral axes, the angular axes the world's; the identity without a linear reference.
TEST(Lc3Test, AlignedTaskFrameIsOrthonormalAlongTheReferenceWithTheLateralDemandShared) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d reference, demand;
    for (int j = 0; j < 6; ++j) reference[j] = normal(rng), demand[j] = 1e3 * normal(rng);
    if (trial % 4 == 0) demand.head<3>() = 2.0 * reference.head<3>();  // no lateral demand
    const Matrix6d R = AlignedTaskFrame(reference, demand);
    EXPECT_LE((R.transpose() * R - Matrix6d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LE((R.col(0).head<3>() - reference.head<3>().normalized()).norm(), 1e-15);
    EXPECT_EQ(R.bottomRows<3>(), (Eigen::Matrix<double, 3, 6>() << Eigen::Matrix3d::Zero(),
                                  Eigen::Matrix3d::Identity())
                                     .finished());
    const Eigen::Vector3d lateral =
        demand.head<3>() - demand.head<3>().dot(R.col(0).head<3>()) * R.col(0).head<3>();
    const double share1 = demand.dot(R.col(1)), share2 = demand.dot(R.col(2));
    EXPECT_NEAR(share1, share2, 1e-12 * demand.norm());
    EXPECT_NEAR(std::hypot(share1, share2), lateral.norm(), 1e-12 * demand.norm());
  }
  const Vector6d angular_only = (Vector6d() << 0, 0, 0, 0.3, -0.2, 0.1).finished();
  EXPECT_EQ(AlignedTaskFrame(angular_only, Vector6d::Ones()), Matrix6d::Identity());
}

// The aligned LP is Eq. (13)'s box on J⁺R: columns J⁺R M Δt, rewards and caps |Rᵀ Ẍ_r|.
TEST(Lc3Test, AlignedObjectiveIsThePaperBoxInTheTaskFrame) {
  const auto loaded = Ur10();
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.objective = Lc3Objective::kAligned;
  Lc3Controller lc3(parameters, loaded.limits);
  test::RandomStateGenerator states(loaded, {}, 11);
  ControllerInput input(6);
  ControllerOutput output(6);
  DampedPseudoInverse pinv(6, PseudoInverseMethod::kLu, 0.05, 0.05);
  for (int trial = 0; trial < 50; ++trial) {
    lc3.Reset();  // the first step builds on the measurement: v = q̇_a
    states.Fill(test::StateKind::kOrdinary, input);
    lc3.Step(input, output);
    pinv.Compute(input.J);
    const Vector6d demand = (output.V_reference - input.J * input.dq) / 1e-3;  // Ẍ_r
    const Matrix6d R = AlignedTaskFrame(output.V_reference, demand);
    const Vector6d in_frame = R.transpose() * demand;
    const Eigen::MatrixXd columns =
        1e-3 * pinv.pinv() * R *
        in_frame.unaryExpr([](double a) { return a >= 0 ? 1.0 : -1.0; }).asDiagonal();
    EXPECT_LE((lc3.last_lp_matrix().leftCols(6) - columns).cwiseAbs().maxCoeff(),
              1e-12 * columns.cwiseAbs().maxCoeff());
    EXPECT_LE((lc3.last_lp_objective().head(6) - in_frame.cwiseAbs()).cwiseAbs().maxCoeff(),
              1e-9 * in_frame.cwiseAbs().maxCoeff());
    EXPECT_EQ(lc3.last_lp_x_upper().head(6), lc3.last_lp_objective().head(6));
  }
}

// Largest distance [m] of the tool from the straight line start → target over a kinematic
// rollout q ← q + q̇_u Δt of 2 s, from `q0`, `dq0` to a target `offset` away.
double UR10LineDeviation(Lc3Objective objective, const Eigen::VectorXd& q0,
                         const Eigen::VectorXd& dq0, const Eigen::Vector3d& offset) {
  const auto loaded = Ur10();
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.objective = objective;
  Lc3Controller lc3(parameters, loaded.limits);
  kinematics::ChainData data(loaded.chain);
  ControllerInput input = test::ServoStart(loaded.chain, data, q0, dq0, offset);
  ControllerOutput output(6);
  const Eigen::Vector3d start = data.X_BT.translation(), direction = offset.normalized();
  double deviation = 0.0;
  for (int k = 0; k < 2000; ++k) {
    test::KinematicServoStep(loaded.chain, data, lc3, input, output, 1e-3);
    const Eigen::Vector3d r = data.X_BT.translation() - start;  // the pose the step saw
    const double along = std::clamp(r.dot(direction), 0.0, offset.norm());
    deviation = std::max(deviation, (r - along * direction).norm());
  }
  return deviation;
}

// Median of `values` (odd count).
double Median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// UR10LineDeviation() of `objective`, of the direction objective and of the box: medians
// over 9 seeded offsets from rest, and one fast start (printed).
struct LineDeviations {
  double rest, rest_direction, rest_box;  // [m] medians from rest
  double fast, fast_direction, fast_box;  // [m] from the fast start
};
LineDeviations UR10LineDeviationsAgainstDirectionAndBox(Lc3Objective objective) {
  Eigen::VectorXd q0(6), rest = Eigen::VectorXd::Zero(6), fast(6);
  q0 << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  fast << 0.68, 0.66, -0.65, -0.2, -1.32, 0.12;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset_component(-0.3, 0.3);
  std::vector<double> chosen, direction, box;
  for (int trial = 0; trial < 9; ++trial) {
    Eigen::Vector3d offset;
    for (int j = 0; j < 3; ++j) offset[j] = offset_component(rng);
    chosen.push_back(UR10LineDeviation(objective, q0, rest, offset));
    direction.push_back(UR10LineDeviation(Lc3Objective::kDirection, q0, rest, offset));
    box.push_back(UR10LineDeviation(Lc3Objective::kBox, q0, rest, offset));
  }
  const Eigen::Vector3d offset(0.25, -0.2, 0.15);
  const LineDeviations d{Median(chosen),
                         Median(direction),
                         Median(box),
                         UR10LineDeviation(objective, q0, fast, offset),
                         UR10LineDeviation(Lc3Objective::kDirection, q0, fast, offset),
                         UR10LineDeviation(Lc3Objective::kBox, q0, fast, offset)};
  std::printf(
      "%s: from rest (median) %.3g, direction %.3g, box %.3g m; fast start %.3g, "
      "direction %.3g, box %.3g m\n",
      ToString(objective), d.rest, d.rest_direction, d.rest_box, d.fast, d.fast_direction,
      d.fast_box);
  return d;
}

// From rest the aligned objective keeps the tool nearer the line than the direction
// objective (whose one scale also shrinks the lateral correction) and far nearer than the
// world-axis box (medians over seeded offsets); from a fast start it brakes the excursion
// like the box, not like the direction objective, which brakes only as fast as its
// slowest joint allows.
TEST(Lc3Test, AlignedObjectiveKeepsTheLineFromRestAndBrakesLikeTheBoxFromSpeed) {
  const LineDeviations d = UR10LineDeviationsAgainstDirectionAndBox(Lc3Objective::kAligned);
  EXPECT_LT(d.rest, d.rest_direction);
  EXPECT_LT(d.rest, 0.25 * d.rest_box);
  EXPECT_LT(d.fast, 0.7 * d.fast_direction);
  EXPECT_LT(d.fast, d.fast_box);
}

// The linear-first objective's three parts sum to Ẍ_r; the along part is parallel to the
// reference velocity's linear part, the lateral part normal to it, the angular part is
// Ẍ_r's own; with no linear reference velocity the whole linear part counts as along.
TEST(Lc3Test, LinearFirstSplitsTheDemandAlongAndAcrossTheWayToTheTarget) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vector6d velocity, demand;
    for (int i = 0; i < 6; ++i) {
      velocity[i] = value(rng);
      demand[i] = value(rng);
    }
    const LinearFirstDemand parts = SplitForLinearFirst(velocity, demand);
    const Vector6d sum = parts.along + parts.lateral + parts.angular;
    EXPECT_LT((sum - demand).norm(), 1e-14 * demand.norm());
    const Eigen::Vector3d way = velocity.head<3>().normalized();
    EXPECT_LT(parts.along.head<3>().cross(way).norm(), 1e-14 * demand.norm());
    EXPECT_LT(std::abs(parts.lateral.head<3>().dot(way)), 1e-14 * demand.norm());
    EXPECT_EQ(parts.along.tail<3>().norm() + parts.lateral.tail<3>().norm(), 0.0);
    EXPECT_EQ(parts.angular.head<3>().norm(), 0.0);
    EXPECT_EQ(parts.angular.tail<3>(), demand.tail<3>());
  }
  Vector6d turning = Vector6d::Zero(), demand;
  turning[5] = 1.0;  // a rotation only: no way to keep
  demand << 1.0, -2.0, 3.0, 0.5, 0.5, 0.5;
  const LinearFirstDemand parts = SplitForLinearFirst(turning, demand);
  EXPECT_EQ(parts.along.head<3>(), demand.head<3>());
  EXPECT_EQ(parts.lateral.norm(), 0.0);
}

// From rest the linear-first objective keeps the tool far nearer the line than the
// world-axis box (medians over seeded offsets; on this kinematic loop the direction
// objective keeps it nearer still: its lateral correction has no 10 ms horizon); from a
// fast start it brakes the excursion like the box, not like the direction objective.
TEST(Lc3Test, LinearFirstObjectiveKeepsTheLineFromRestAndBrakesLikeTheBoxFromSpeed) {
  const LineDeviations d = UR10LineDeviationsAgainstDirectionAndBox(Lc3Objective::kLinearFirst);
  EXPECT_LT(d.rest, 0.25 * d.rest_box);
  EXPECT_LT(d.fast, 0.7 * d.fast_direction);
  EXPECT_LT(d.fast, d.fast_box);
}

// The end of a rollout from the blocking start: the tool's distance from its target
// (printed with the blocked steps and the final speed), with every joint within its limits.
double BlockedRolloutEnd(const char* label, const test::BlockedStart& start,
                         kinematics::ChainData& data, const Lc3Controller& lc3) {
  const ControllerInput& input = start.input;
  kinematics::ForwardKinematics(start.loaded.chain, input.q, data);
  const double error = PositionErrorNorm(data.X_BT, input.X_BR);
  std::printf("%sblocked steps %lld, final error %.3g m, final speed %.3g rad/s\n", label,
              static_cast<long long>(lc3.counters().direction_blocked), error, input.dq.norm());
  EXPECT_TRUE(((input.q - start.loaded.limits.q_min).array() >= -1e-9).all());
  EXPECT_TRUE(((start.loaded.limits.q_max - input.q).array() >= -1e-9).all());
  return error;
}

// A fast UR10 start in the confining workcell of scenarios/report/ur10_random.yaml whose
// elbow reaches its lower limit while the way to the target needs it further down (run
// r002 of that batch): the direction objective's one scale is then held at zero, Δq̇ = 0,
// and the arm would coast on at its velocity (without the fallback this rollout ends
// 0.22 m from the target, still moving at 0.08 rad/s). The blocked steps fall back on the
// linear-first LP, here on the five joints left, the position first: counted, and the arm
// ends 2.5 mm from the target at 0.018 rad/s, within its limits (26 mm at 0.03 rad/s with
// the linear-first LP on J⁺, whose every column needs the elbow).
TEST(Lc3Test, BlockedDirectionFallsBackOnTheLinearFirstLpInsteadOfCoasting) {
  test::BlockedStart start = test::Ur10BlockedStart();
  const scenario::LoadedChain& loaded = start.loaded;
  Lc3Controller lc3(Lc3Parameters::Robust(), loaded.limits);
  kinematics::ChainData data(loaded.chain);
  ControllerInput& input = start.input;
  ControllerOutput output(6);
  for (int k = 0; k < 5000; ++k)
    test::KinematicServoStep(loaded.chain, data, lc3, input, output, 1e-3);
  const double error = BlockedRolloutEnd("", start, data, lc3);
  EXPECT_GT(lc3.counters().direction_blocked, 0);
  EXPECT_GT(lc3.counters().task_priority, 0);
  EXPECT_LT(error, 0.01);
  EXPECT_LT(input.dq.norm(), 0.03);
}

// The same start with a jerk limit of 20 rad/s³ (the report's robust_jerk): the jerk
// window holds every scale small, so a block is measured against what the window allows,
// and the linear-first LP solves on the same rows, keeping the window on every step that
// is not a recovery step. Without the fallback this rollout coasts into the limits and ends
// 0.46 m from the target at 0.09 rad/s; with it 0.27 m at 0.06 rad/s (0.32 m with the
// linear-first LP on J⁺; braking a fast start within 20 rad/s³ still strays far).
TEST(Lc3Test, BlockedDirectionFallsBackWithinTheJerkLimit) {
  test::BlockedStart start = test::Ur10BlockedStart();
  scenario::LoadedChain& loaded = start.loaded;
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, 20.0);
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.jerk_limit = true;
  Lc3Controller lc3(parameters, loaded.limits);
  kinematics::ChainData data(loaded.chain);
  ControllerInput& input = start.input;
  ControllerOutput output(6);
  const double window = 20.0 * 1e-6 * (1.0 + 1e-9);  // j Δt², with rounding
  Eigen::VectorXd previous_change = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd previous_command = input.dq;
  int beyond_window = 0;
  for (int k = 0; k < 8000; ++k) {
    const StepStatus status =
        test::KinematicServoStep(loaded.chain, data, lc3, input, output, 1e-3);
    const Eigen::VectorXd change = output.dq_command - previous_command;
    if (k >= 2 && status == StepStatus::kOk &&
        (change - previous_change).lpNorm<Eigen::Infinity>() > window) {
      ++beyond_window;
    }
    previous_change = change;
    previous_command = output.dq_command;
  }
  const double error = BlockedRolloutEnd("jerk limit: ", start, data, lc3);
  EXPECT_GT(lc3.counters().direction_blocked, 0);
  EXPECT_LT(error, 0.3);
  EXPECT_EQ(beyond_window, 0);
}

// The start of the narrowed-joint tests below, and a UR10 whose `joint` may turn only
// ±`half_range` [rad] about its value there.
Eigen::VectorXd NarrowedJointStart() {
  Eigen::VectorXd q0(6);
  q0 << 0.3, -1.2, 1.5, -1.5, -1.2, 0.4;
  return q0;
}
scenario::LoadedChain Ur10WithANarrowedJoint(int joint, double half_range) {
  auto loaded = Ur10();
  loaded.limits.q_min[joint] = NarrowedJointStart()[joint] - half_range;
  loaded.limits.q_max[joint] = NarrowedJointStart()[joint] + half_range;
  return loaded;
}

// A UR10 on a position task whose shoulder lift may turn only ±0.1 rad about its start,
// sent 0.3 m sideways and 0.3 m down, farther than the limit lets it reach: five joints are
// left for three rows, but every column of J⁺ needs the shoulder further, so the LP on J⁺
// left Δq̇ at 0 and the arm coasted at constant joint velocities (on Bullet 0.26 m from the
// target after 10 s, still moving at 0.1 rad/s). Where that LP holds every part, the LP on
// the task-priority maps of the joints left takes over: the arm settles 0.2248 m from the
// target (the joint centring still moving it at 0.02 rad/s), where a bounded least squares
// over the joint box from its final q finds 0.2244 m.
TEST(Lc3Test, APositionTaskWithAJointAtItsLimitSettlesInsteadOfCoasting) {
  const auto loaded = Ur10WithANarrowedJoint(1, 0.1);
  const Eigen::VectorXd q0 = NarrowedJointStart();
  kinematics::ChainData data(loaded.chain);
  ControllerInput input = test::ServoStart(loaded.chain, data, q0, Eigen::VectorXd::Zero(6),
                                           Eigen::Vector3d(0.0, 0.3, -0.3));
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.task.gains.setConstant(2.0);
  parameters.task.axes = TaskAxes::kPosition;
  Lc3Controller lc3(parameters, loaded.limits);
  ControllerOutput output(6);
  for (int k = 0; k < 10000; ++k) {
    test::KinematicServoStep(loaded.chain, data, lc3, input, output, 1e-3);
  }
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  const double error = PositionErrorNorm(data.X_BT, input.X_BR);
  std::printf(
      "blocked steps %lld, task-priority steps %lld, final error %.4g m, final speed %.3g rad/s\n",
      static_cast<long long>(lc3.counters().direction_blocked),
      static_cast<long long>(lc3.counters().task_priority), error, input.dq.norm());
  EXPECT_GT(lc3.counters().task_priority, 0);
  EXPECT_LT(error, 0.2254);          // within 1 mm of the bounded least squares' 0.2244 m
  EXPECT_LT(input.dq.norm(), 0.05);  // the centring's slow settling, not a coast
  EXPECT_TRUE(((input.q - loaded.limits.q_min).array() >= -1e-9).all());
  EXPECT_TRUE(((loaded.limits.q_max - input.q).array() >= -1e-9).all());
}

// A UR10 whose wrist 1 may turn only ±0.5 rad about its start, sent to its start pose
// turned by π about world x: the wrist reaches its limit short of the target orientation,
// and from then on every column of J⁺ needs it further. With the linear-first LP on J⁺ the
// other wrist joints kept their velocities (the LP left their Δq̇ at 0): the tool coasted
// away from both the position and the orientation it had reached (on Bullet: 0.41 m and
// 0.66 rad at 8 s). On the five joints left the LP keeps the position first and turns the
// tool with what is left: the position is held to 1e-7 m, the arm comes to rest, and the
// orientation error ends where the rollout took it, not growing back.
TEST(Lc3Test, AWristAtItsLimitKeepsThePositionAndStopsInsteadOfCoasting) {
  const auto loaded = Ur10WithANarrowedJoint(3, 0.5);
  const Eigen::VectorXd q0 = NarrowedJointStart();
  kinematics::ChainData data(loaded.chain);
  ControllerInput input =
      test::ServoStart(loaded.chain, data, q0, Eigen::VectorXd::Zero(6), Eigen::Vector3d::Zero());
  input.X_BR.linear() = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()) * input.X_BR.linear();
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.task.gains.setConstant(2.0);
  Lc3Controller lc3(parameters, loaded.limits);
  ControllerOutput output(6);
  double smallest_orientation_error = kPi;
  for (int k = 0; k < 8000; ++k) {
    test::KinematicServoStep(loaded.chain, data, lc3, input, output, 1e-3);
    smallest_orientation_error =
        std::min(smallest_orientation_error, OrientationErrorAngle(data.X_BT, input.X_BR));
  }
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  const double position_error = PositionErrorNorm(data.X_BT, input.X_BR);
  const double orientation_error = OrientationErrorAngle(data.X_BT, input.X_BR);
  std::printf(
      "task-priority steps %lld, final error %.3g m, %.3g rad (smallest %.3g rad), "
      "final speed %.3g rad/s\n",
      static_cast<long long>(lc3.counters().task_priority), position_error, orientation_error,
      smallest_orientation_error, input.dq.norm());
  EXPECT_GT(lc3.counters().task_priority, 0);
  EXPECT_LT(position_error, 1e-5);
  EXPECT_LT(orientation_error, 1.0);
  EXPECT_LT(input.dq.norm(), 1e-3);
  EXPECT_TRUE(((input.q - loaded.limits.q_min).array() >= -1e-9).all());
  EXPECT_TRUE(((loaded.limits.q_max - input.q).array() >= -1e-9).all());
}

// The servo state of a Baxter arm after `steps` of kinematic integration q ← q + q̇_u Δt
// towards a target 0.15/−0.2/0.15 m from the untucked pose (the paper's Fig. 6 task).
struct ServoResult {
  double position_error = 0.0;     // [m]
  double orientation_error = 0.0;  // [rad]
};
ServoResult ServoBaxterArm(Controller& controller, int steps) {
  const auto loaded = BaxterRight();
  kinematics::ChainData data(loaded.chain);
  Eigen::VectorXd q0(7);
  q0 << 0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5;
  ControllerInput input = test::ServoStart(loaded.chain, data, q0, Eigen::VectorXd::Zero(7),
                                           Eigen::Vector3d(0.15, -0.2, 0.15));
  ControllerOutput output(7);
  for (int k = 0; k < steps; ++k) {
    test::KinematicServoStep(loaded.chain, data, controller, input, output, 1e-3);
  }
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  return {PositionErrorNorm(data.X_BT, input.X_BR), OrientationErrorAngle(data.X_BT, input.X_BR)};
}

// The damped N = I − J⁺J moves the task (J N ≠ 0), so joint centring holds the tool off
// its target; the exact projector lets it settle on it, for LC³ and DLS alike.
TEST(Lc3Test, ExactNullspaceSettlesOnTheTargetWhereTheDampedOneStaysOff) {
  const auto loaded = BaxterRight();
  for (NullspaceProjector projector : {NullspaceProjector::kDamped, NullspaceProjector::kExact}) {
    Lc3Parameters lc3_parameters = Lc3Parameters::Robust();
    lc3_parameters.task.gains.setConstant(2.0);
    lc3_parameters.nullspace = projector;
    Lc3Controller lc3(lc3_parameters, loaded.limits);
    DlsParameters dls_parameters;
    dls_parameters.task = lc3_parameters.task;
    dls_parameters.nullspace = projector;
    DlsController dls(dls_parameters, loaded.limits);
    for (Controller* controller : std::initializer_list<Controller*>{&lc3, &dls}) {
      const ServoResult result = ServoBaxterArm(*controller, 12000);
      if (projector == NullspaceProjector::kExact) {
        EXPECT_LE(result.position_error, 1e-6) << controller->name();
        EXPECT_LE(result.orientation_error, 1e-6) << controller->name();
      } else {
        EXPECT_GE(result.position_error, 1e-4) << controller->name();
      }
    }
  }
}

// On a 6-joint arm the target fixes the joints (one inverse-kinematics solution near the
// start), so joint centring cannot change where an exact controller ends: robust LC³ ends
// where it ends without the centring term, and its joint_centring is that configuration's.
// The damped projector ends better centred only by staying off the target — the better
// centring is the task bias (docs/controllers.md, "Joint centring at the target").
TEST(Lc3Test, OnASixJointArmTheCentringCannotMoveTheExactEndConfiguration) {
  const auto loaded = Ur10();
  auto servo = [&](NullspaceProjector projector, double k_max, double* tip_error) {
    Lc3Parameters parameters = Lc3Parameters::Robust();
    parameters.task.gains.setConstant(2.0);  // ur10_point's task
    parameters.nullspace = projector;
    parameters.k_max = k_max;
    Lc3Controller lc3(parameters, loaded.limits);
    kinematics::ChainData data(loaded.chain);
    ControllerInput input =
        test::ServoStart(loaded.chain, data, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6),
                         Eigen::Vector3d(-0.3, -0.25, 0.35));
    ControllerOutput output(6);
    for (int k = 0; k < 8000; ++k) {
      test::KinematicServoStep(loaded.chain, data, lc3, input, output, 1e-3);
    }
    kinematics::ForwardKinematics(loaded.chain, input.q, data);
    *tip_error = PositionErrorNorm(data.X_BT, input.X_BR);
    return input.q;
  };
  double exact_error = 0.0, uncentred_error = 0.0, damped_error = 0.0;
  const Eigen::VectorXd exact = servo(NullspaceProjector::kExact, 1.0, &exact_error);
  const Eigen::VectorXd uncentred = servo(NullspaceProjector::kExact, 0.0, &uncentred_error);
  const Eigen::VectorXd damped = servo(NullspaceProjector::kDamped, 1.0, &damped_error);
  std::printf(
      "tool off the target: exact %.3g m, without centring %.3g m, damped %.3g m; "
      "joints exact vs without centring %.3g rad, damped vs exact %.3g rad\n",
      exact_error, uncentred_error, damped_error, (exact - uncentred).lpNorm<Eigen::Infinity>(),
      (damped - exact).lpNorm<Eigen::Infinity>());
  EXPECT_LE(exact_error, 1e-6);
  EXPECT_LE(uncentred_error, 1e-6);
  EXPECT_LE((exact - uncentred).lpNorm<Eigen::Infinity>(), 1e-6);
  // the damped projector's joints differ from the target's by what holds the tool off it
  EXPECT_GE(damped_error, 1e-4);
  EXPECT_GE((damped - exact).lpNorm<Eigen::Infinity>(), 1e-3);
}

ControllerInput RestingUr10(const scenario::LoadedChain& loaded) {
  kinematics::ChainData data(loaded.chain);
  ControllerInput input(6);
  input.q << 0.2, -1.2, 1.4, -1.5, -1.4, 0.3;
  kinematics::ForwardKinematics(loaded.chain, input.q, data);
  kinematics::ComputeJacobian(loaded.chain, data);
  input.X_BE = data.X_BT;
  input.J = data.J_BT_B;
  input.X_BR = input.X_BE;
  input.X_BR.translation() += Eigen::Vector3d(0.1, 0.05, -0.1);
  return input;
}

// The first step builds on the measurement; later ones on the previous command, kept
// within the tolerance of the measurement, and each step where the tolerance acts counts.
TEST(Lc3Test, CommandedVelocitySourceBuildsOnThePreviousCommandWithinTheTolerance) {
  const auto loaded = Ur10();
  Lc3Parameters parameters = Lc3Parameters::Robust();
  ASSERT_EQ(parameters.velocity_source, VelocitySource::kCommanded);
  Lc3Controller lc3(parameters, loaded.limits);
  ControllerInput input = RestingUr10(loaded);
  ControllerOutput output(6);
  input.dq.setConstant(0.01);
  lc3.Step(input, output);
  EXPECT_EQ(lc3.last_velocity(), input.dq);  // nothing commanded yet
  const Eigen::VectorXd first_command = output.dq_command;
  // measurement noise within the tolerance is ignored
  input.dq = first_command + Eigen::VectorXd::Constant(6, 0.05);
  lc3.Step(input, output);
  EXPECT_LE((lc3.last_velocity() - first_command).norm(), 1e-15);
  EXPECT_EQ(lc3.counters().velocity_fallbacks, 0);
  // a joint that does not follow is seen within the tolerance of where it is
  const Eigen::VectorXd second_command = output.dq_command;
  input.dq = second_command;
  input.dq[2] -= 1.0;
  lc3.Step(input, output);
  EXPECT_DOUBLE_EQ(lc3.last_velocity()[2], input.dq[2] + parameters.velocity_tolerance);
  EXPECT_NEAR(lc3.last_velocity()[1], second_command[1], 1e-15);
  EXPECT_EQ(lc3.counters().velocity_fallbacks, 1);
  // the commanded acceleration is within the limits relative to that velocity
  for (int i = 0; i < 6; ++i) {
    EXPECT_LE(std::abs(output.dq_command[i] - lc3.last_velocity()[i]),
              loaded.limits.ddq_max[i] * 1e-3 * (1 + 1e-12));
  }
  lc3.Reset();
  lc3.Step(input, output);
  EXPECT_EQ(lc3.last_velocity(), input.dq);
}

TEST(Lc3Test, FilteredVelocitySourceBlendsCommandAndMeasurement) {
  const auto loaded = Ur10();
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.velocity_source = VelocitySource::kFiltered;
  parameters.velocity_filter_gain = 0.25;
  Lc3Controller lc3(parameters, loaded.limits);
  EXPECT_EQ(lc3.mode(), "custom");
  ControllerInput input = RestingUr10(loaded);
  ControllerOutput output(6);
  lc3.Step(input, output);
  const Eigen::VectorXd command = output.dq_command;
  input.dq = command + Eigen::VectorXd::Constant(6, 0.4);
  lc3.Step(input, output);
  EXPECT_LE((lc3.last_velocity() - (command + Eigen::VectorXd::Constant(6, 0.1))).norm(), 1e-15);
}

TEST(Lc3Test, PaperModeBuildsOnTheMeasurement) {
  const auto loaded = Ur10();
  Lc3Controller lc3(Lc3Parameters::Paper(), loaded.limits);
  ControllerInput input = RestingUr10(loaded);
  ControllerOutput output(6);
  lc3.Step(input, output);
  input.dq = output.dq_command + Eigen::VectorXd::Constant(6, 0.05);
  lc3.Step(input, output);
  EXPECT_EQ(lc3.last_velocity(), input.dq);
}

// The commands of a closed kinematic loop on the UR10 from a random start (`seed`) towards
// a random target 0.3 m away, with velocity noise of 0.02 rad/s on the joints.
std::vector<Eigen::VectorXd> NoisyUr10Run(Lc3Controller& controller, int seed, int steps) {
  const auto loaded = Ur10();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  kinematics::ChainData data(loaded.chain);
  Eigen::VectorXd q0(6), dq0(6);
  q0 << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  for (int i = 0; i < 6; ++i) q0[i] += 0.5 * u(rng), dq0[i] = 1.5 * u(rng);
  const Eigen::Vector3d offset(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng));
  ControllerInput input = test::ServoStart(loaded.chain, data, q0, dq0, offset);
  ControllerOutput output(6);
  std::vector<Eigen::VectorXd> commands;
  for (int k = 0; k < steps; ++k) {
    test::KinematicServoStep(loaded.chain, data, controller, input, output, controller.task().dt);
    commands.push_back(output.dq_command);
    for (int i = 0; i < 6; ++i) input.dq[i] += 0.02 * u(rng);
  }
  return commands;
}

// Reset() gives a fresh controller: the simplex's warm start survived it, and 3997 of
// 4000 paper-mode commands after a Reset() differed from a fresh controller's (by 1e-14).
TEST(Lc3Test, ResetGivesTheCommandsOfAFreshControllerBitForBit) {
  auto loaded = Ur10();
  loaded.limits.jerk_max = Eigen::VectorXd::Constant(6, 200.0);
  std::vector<std::pair<const char*, Lc3Parameters>> variants = {
      {"paper", Lc3Parameters::Paper()}, {"robust", Lc3Parameters::Robust()}};
  const std::pair<const char*, Lc3Objective> objectives[] = {
      {"box", Lc3Objective::kBox},
      {"aligned", Lc3Objective::kAligned},
      {"linear_first", Lc3Objective::kLinearFirst}};
  for (const auto& [name, objective] : objectives) {
    variants.push_back({name, Lc3Parameters::Robust()});
    variants.back().second.objective = objective;
  }
  variants.push_back({"jerk limit", Lc3Parameters::Robust()});
  variants.back().second.jerk_limit = true;
  variants.push_back({"filtered", Lc3Parameters::Robust()});
  variants.back().second.velocity_source = VelocitySource::kFiltered;
  variants.push_back({"paper lp_solve", Lc3Parameters::Paper()});
  variants.back().second.lp_backend = LpBackend::kLpSolve;
  for (const auto& [name, parameters] : variants) {
    Lc3Controller fresh(parameters, loaded.limits);
    const std::vector<Eigen::VectorXd> expected = NoisyUr10Run(fresh, 1, 1500);
    const Lc3Controller fresh_before(parameters, loaded.limits);
    Lc3Controller reused(parameters, loaded.limits);
    NoisyUr10Run(reused, 2, 1500);
    reused.Reset();
    EXPECT_EQ(reused.counters().steps, 0) << name;
    // what the accessors report is a fresh controller's, not the step before the reset
    EXPECT_EQ(reused.last_upper_bound(), fresh_before.last_upper_bound()) << name;
    EXPECT_EQ(reused.last_lp_solution(), fresh_before.last_lp_solution()) << name;
    EXPECT_EQ(reused.last_lp_matrix(), fresh_before.last_lp_matrix()) << name;
    EXPECT_EQ(reused.last_velocity(), fresh_before.last_velocity()) << name;
    EXPECT_EQ(reused.last_lp_optimum(), fresh_before.last_lp_optimum()) << name;
    const std::vector<Eigen::VectorXd> after_reset = NoisyUr10Run(reused, 1, 1500);
    int differing = 0;
    for (size_t k = 0; k < expected.size(); ++k) differing += expected[k] != after_reset[k];
    EXPECT_EQ(differing, 0) << name;
    EXPECT_EQ(reused.counters().lp_solves, fresh.counters().lp_solves) << name;
    EXPECT_EQ(reused.counters().recovered, fresh.counters().recovered) << name;
  }
}

// Lc3Controller was neither copyable nor movable, so std::vector<Lc3Controller> (one per
// arm) did not compile. A move carries every piece of state, the warm start among them.
static_assert(std::is_nothrow_move_constructible_v<Lc3Controller>);
static_assert(std::is_nothrow_move_assignable_v<Lc3Controller>);
static_assert(!std::is_copy_constructible_v<Lc3Controller>);
static_assert(std::is_copy_constructible_v<DlsController>);

TEST(Lc3Test, AMovedControllerStepsOnAsTheOriginalWouldHave) {
  const auto loaded = Ur10();
  for (const Lc3Parameters& parameters : {Lc3Parameters::Paper(), Lc3Parameters::Robust()}) {
    Lc3Controller original(parameters, loaded.limits);
    NoisyUr10Run(original, 2, 500);
    const std::vector<Eigen::VectorXd> expected = NoisyUr10Run(original, 1, 1000);

    Lc3Controller moved_from(parameters, loaded.limits);
    NoisyUr10Run(moved_from, 2, 500);
    std::vector<Lc3Controller> arms;
    arms.push_back(std::move(moved_from));
    arms.emplace_back(parameters, loaded.limits);  // may reallocate: moves arms[0] again
    EXPECT_EQ(NoisyUr10Run(arms[0], 1, 1000), expected);
    EXPECT_EQ(arms[0].counters().steps, 1500);
    Lc3Controller assigned(parameters, loaded.limits);
    assigned = std::move(arms[1]);
    EXPECT_EQ(NoisyUr10Run(assigned, 2, 10).size(), 10u);
  }
}

TEST(Lc3Test, RejectsBadVelocitySourceTuning) {
  const auto loaded = Ur10();
  Lc3Parameters parameters = Lc3Parameters::Robust();
  parameters.velocity_tolerance = 0.0;
  EXPECT_THROW(Lc3Controller(parameters, loaded.limits), std::invalid_argument);
  parameters = Lc3Parameters::Robust();
  parameters.velocity_filter_gain = 1.5;
  EXPECT_THROW(Lc3Controller(parameters, loaded.limits), std::invalid_argument);
}

TEST(Lc3Test, RejectsMissingAccelerationLimits) {
  auto loaded = Ur10();
  loaded.limits.ddq_max[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Lc3Controller(Lc3Parameters::Paper(), loaded.limits), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::control

namespace lc3sim::control {
namespace {

// Inputs of the wrong size are reported, not read out of bounds; nothing is written.
TEST(ControllerTest, StepReportsInputsOfTheWrongSizeAsInvalid) {
  const auto loaded = Ur10();
  Lc3Controller lc3(Lc3Parameters::Robust(), loaded.limits);
  DlsController dls(DlsParameters{}, loaded.limits);
  for (Controller* controller : std::initializer_list<Controller*>{&lc3, &dls}) {
    ControllerInput short_input(5);
    ControllerOutput output(6);
    output.dq_command.setConstant(7.0);
    EXPECT_EQ(controller->Step(short_input, output), StepStatus::kInvalidInput)
        << controller->name();
    EXPECT_EQ(output.dq_command, Eigen::VectorXd::Constant(6, 7.0));
    ControllerInput input = RestingUr10(loaded);
    ControllerOutput short_output(7);
    EXPECT_EQ(controller->Step(input, short_output), StepStatus::kInvalidInput)
        << controller->name();
    EXPECT_EQ(controller->counters().invalid_input, 2);
    EXPECT_EQ(controller->Step(input, output), StepStatus::kOk);
    EXPECT_GE(output.step_duration_us, 0.0);
  }
}

// One limits check, in every controller's constructor, naming the joint and the field.
TEST(ControllerTest, ConstructorsNameTheJointWithBadLimits) {
  auto loaded = Ur10();
  loaded.limits.q_min[2] = 2.0;
  loaded.limits.q_max[2] = 1.0;
  for (int which = 0; which < 2; ++which) {
    try {
      if (which == 0)
        Lc3Controller(Lc3Parameters::Robust(), loaded.limits);
      else
        DlsController(DlsParameters{}, loaded.limits);
      ADD_FAILURE() << "bad limits accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("joint 2: q_min 2 > q_max 1"), std::string::npos)
          << error.what();
    }
  }
  loaded = Ur10();
  loaded.limits.ddq_max.conservativeResize(5);
  EXPECT_THROW(Lc3Controller(Lc3Parameters::Robust(), loaded.limits), std::invalid_argument);
}

// An enum cast from an out-of-range integer was accepted: an objective of 9 commanded zero
// with status ok, a pose error of 7 was the dual-quaternion log.
TEST(ControllerTest, ConstructorsRefuseEnumValuesOutOfRange) {
  const auto loaded = Ur10();
  const auto lc3 = [&](auto edit) {
    Lc3Parameters parameters = Lc3Parameters::Robust();
    edit(parameters);
    return test::InvalidArgumentMessage([&] { Lc3Controller(parameters, loaded.limits); });
  };
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.objective = static_cast<Lc3Objective>(9); }),
            "lc3: unknown objective 9");
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.velocity_source = static_cast<VelocitySource>(-1); }),
            "lc3: unknown velocity_source -1");
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.nullspace = static_cast<NullspaceProjector>(2); }),
            "pseudo-inverse: unknown nullspace projector 2");
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.task.pose_error = static_cast<PoseErrorKind>(7); }),
            "controller: unknown pose_error 7");
  EXPECT_EQ(
      lc3([](Lc3Parameters& p) { p.task.pseudo_inverse = static_cast<PseudoInverseMethod>(4); }),
      "controller: unknown pseudo_inverse 4");
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.task.axes = static_cast<TaskAxes>(3); }),
            "controller: unknown axes 3");
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.lp_backend = static_cast<LpBackend>(5); }),
            "lp_backend: unknown backend 5");
  DlsParameters dls;
  dls.nullspace = static_cast<NullspaceProjector>(6);
  EXPECT_EQ(test::InvalidArgumentMessage([&] { DlsController(dls, loaded.limits); }),
            "pseudo-inverse: unknown nullspace projector 6");
  EXPECT_EQ(lc3([](Lc3Parameters& p) { p.objective = Lc3Objective::kLinearFirst; }), "");
}

// C_u < 0 penalised the centring gain, and ±1e300 drove the task scale to 0, status ok; a
// negative DLS gain drives the joints away from the centres of their ranges.
TEST(ControllerTest, ConstructorsRefuseANegativeNullspaceWeightOrGain) {
  const auto loaded = Ur10();
  Lc3Parameters lc3 = Lc3Parameters::Robust();
  lc3.nullspace_weight = -1.0;
  EXPECT_NE(test::InvalidArgumentMessage([&] {
              Lc3Controller(lc3, loaded.limits);
            }).find("lc3: nullspace_weight C_u must be finite and ≥ 0, got -1"),
            std::string::npos);
  DlsParameters dls;
  dls.nullspace_gain = -0.5;
  EXPECT_NE(test::InvalidArgumentMessage([&] {
              DlsController(dls, loaded.limits);
            }).find("dls: nullspace_gain must be finite and ≥ 0, got -0.5"),
            std::string::npos);
  lc3.nullspace_weight = 0.0;
  dls.nullspace_gain = 0.0;
  EXPECT_EQ(test::InvalidArgumentMessage([&] { Lc3Controller(lc3, loaded.limits); }), "");
  EXPECT_EQ(test::InvalidArgumentMessage([&] { DlsController(dls, loaded.limits); }), "");
}

// dt = 1e6 s was accepted; the bound and the words are the scenario loader's for sim.dt.
TEST(ControllerTest, ConstructorsRefuseAPeriodAboveTheScenarioBound) {
  const auto loaded = Ur10();
  DlsParameters dls;
  dls.task.dt = 1e6;
  EXPECT_EQ(test::InvalidArgumentMessage([&] { DlsController(dls, loaded.limits); }),
            "controller: dt must be ≤ 0.1 s, got 1e+06");
  Lc3Parameters lc3 = Lc3Parameters::Paper();
  lc3.task.dt = 0.1000001;
  EXPECT_NE(test::InvalidArgumentMessage([&] {
              Lc3Controller(lc3, loaded.limits);
            }).find("must be ≤ 0.1 s"),
            std::string::npos);
  lc3.task.dt = kMaxDt;
  EXPECT_EQ(test::InvalidArgumentMessage([&] { Lc3Controller(lc3, loaded.limits); }), "");
  EXPECT_EQ(kMaxDt, 0.1);
}

// A negative dof threw std::bad_alloc, which names nothing.
TEST(ControllerTest, InputsAndOutputsRefuseANegativeDof) {
  EXPECT_EQ(test::InvalidArgumentMessage([] { ControllerInput input(-1); }),
            "ControllerInput: dof must be ≥ 0, got -1");
  EXPECT_EQ(test::InvalidArgumentMessage([] { ControllerOutput output(-1); }),
            "ControllerOutput: dof must be ≥ 0, got -1");
  EXPECT_EQ(ControllerInput(0).q.size(), 0);
}

}  // namespace
}  // namespace lc3sim::control
