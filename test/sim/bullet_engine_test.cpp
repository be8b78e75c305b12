// The Bullet engine against analytic results, equivalent models, the
// kinematics module's FK, and itself (determinism).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <thread>

#include "lc3sim/sim/physics_engine.h"
#include "sim/sim_test_models.h"
#include "support/allocation_counter.h"

namespace lc3sim::sim {
namespace {

using kinematics::RobotModel;
using test::CommandSequence;
using test::LoadBuiltin;
using test::Pendulum;
using urdf::ParseUrdf;

constexpr double kGravity = 9.81;

std::unique_ptr<PhysicsEngine> MakeBullet(double dt = 1e-3) {
  EngineOptions options;
  options.kind = EngineKind::kBullet;
  options.dt = dt;
  return MakePhysicsEngine(options);
}

// State of one robot over a run.
struct Trajectory {
  std::vector<std::vector<double>> q, dq;
};

// Runs `steps` steps from (q0, dq0) with the seeded command sequence (or no command).
Trajectory RunCommands(PhysicsEngine& engine, int robot, const RobotModel& model, int steps,
                       const CommandSequence* commands) {
  const size_t n = model.joints().size();
  std::vector<double> q(n), dq(n), command(n, 0.0);
  Trajectory trajectory;
  for (int step = 0; step < steps; ++step) {
    if (commands != nullptr) {
      commands->Fill(step, engine.options().dt, command);
      engine.SetVelocityCommand(robot, command);
    }
    engine.Step();
    engine.GetState(robot, q, dq);
    trajectory.q.push_back(q);
    trajectory.dq.push_back(dq);
  }
  return trajectory;
}

double MaxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double max = 0.0;
  for (size_t i = 0; i < a.size(); ++i) max = std::max(max, std::abs(a[i] - b[i]));
  return max;
}

// Rotation angle of R_aᵀ R_b [rad] plus translation distance [m].
double PoseDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::AngleAxisd difference(a.linear().transpose() * b.linear());
  return std::abs(difference.angle()) + (a.translation() - b.translation()).norm();
}

// --- pendulum: period, motor, impulse limit -------------------------------------------

TEST(BulletEngineTest, PendulumSwingsWithTheAnalyticSmallAmplitudePeriod) {
  const Pendulum pendulum;
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(pendulum.Model(), Eigen::Isometry3d::Identity());
  engine->SetState(robot, {0.02}, {0.0});
  // upward zero crossings of q, linearly interpolated
  std::vector<double> q(1), dq(1), crossings;
  double previous = 0.02, amplitude = 0.0, late_amplitude = 0.0;
  const double dt = engine->options().dt;
  for (int step = 1; step <= 10000; ++step) {
    engine->Step();
    engine->GetState(robot, q, dq);
    if (previous < 0.0 && q[0] >= 0.0)
      crossings.push_back(dt * (step - 1 + previous / (previous - q[0])));
    amplitude = std::max(amplitude, std::abs(q[0]));
    if (step > 8000) late_amplitude = std::max(late_amplitude, std::abs(q[0]));
    previous = q[0];
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  const double analytic =
      2.0 * M_PI *
      std::sqrt(pendulum.PivotInertia() / (pendulum.mass * kGravity * pendulum.length));
  EXPECT_NEAR(period, analytic, 0.005 * analytic);
  std::cout << "pendulum period " << period << " s, analytic " << analytic << " s\n";
  // no damping: the swing keeps its amplitude
  EXPECT_NEAR(amplitude, 0.02, 1e-4);
  EXPECT_NEAR(late_amplitude, 0.02, 1e-4);
}

TEST(BulletEngineTest, VelocityMotorReachesCommandInOneStepWhenEffortSuffices) {
  Pendulum pendulum;
  pendulum.effort = 1000.0;  // > I_pivot · 1 rad/s / Δt + m g l = 590 N·m
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(pendulum.Model(), Eigen::Isometry3d::Identity());
  engine->SetState(robot, {M_PI / 2}, {0.0});  // horizontal: gravity torque m g l
  engine->SetVelocityCommand(robot, {1.0});
  std::vector<double> q(1), dq(1);
  engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_NEAR(dq[0], 1.0, 1e-12);
  EXPECT_NEAR(q[0], M_PI / 2 + 1e-3, 1e-12);  // semi-implicit: q advances with the new q̇
  for (int step = 0; step < 100; ++step) engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_NEAR(dq[0], 1.0, 1e-12);
}

TEST(BulletEngineTest, MotorImpulseIsCappedAtEffortTimesDt) {
  Pendulum pendulum;
  pendulum.effort = 0.5;
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(pendulum.Model(), Eigen::Isometry3d::Identity());
  engine->SetState(robot, {0.0}, {0.0});  // hanging: no gravity torque
  engine->SetVelocityCommand(robot, {1.0});
  std::vector<double> q(1), dq(1);
  engine->Step();
  engine->GetState(robot, q, dq);
  // Δq̇ = effort Δt / I_pivot
  EXPECT_NEAR(dq[0], pendulum.effort * 1e-3 / pendulum.PivotInertia(), 1e-12);
}

TEST(BulletEngineTest, SaturatedMotorLosesAgainstGravity) {
  Pendulum pendulum;
  pendulum.effort = 0.5;  // ≪ m g l = 9.81 N·m
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(pendulum.Model(), Eigen::Isometry3d::Identity());
  engine->SetState(robot, {M_PI / 2}, {0.0});
  engine->SetVelocityCommand(robot, {1.0});  // up, against gravity
  std::vector<double> q(1), dq(1);
  for (int step = 0; step < 100; ++step) engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_LT(dq[0], 0.0);
  EXPECT_LT(q[0], M_PI / 2);
  // it accelerates at (effort − m g l) / I_pivot (to first order in the angle)
  const double acceleration =
      (pendulum.effort - pendulum.mass * kGravity * pendulum.length) / pendulum.PivotInertia();
  EXPECT_NEAR(dq[0], acceleration * 0.1, 0.01 * std::abs(acceleration * 0.1));
}

TEST(BulletEngineTest, JointEffortIsTheMotorTorqueAndSitsAtItsCapWhenSaturated) {
  Pendulum pendulum;
  pendulum.effort = 0.5;  // ≪ m g l = 9.81 N·m: the motor saturates
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(pendulum.Model(), Eigen::Isometry3d::Identity());
  std::vector<double> effort(1, -1.0);
  engine->GetJointEffort(robot, effort);
  EXPECT_EQ(effort[0], 0.0);  // before the first step (the priming step leaves nothing)
  engine->SetState(robot, {M_PI / 2}, {0.0});
  engine->SetVelocityCommand(robot, {1.0});  // up, against gravity
  engine->Step();
  engine->GetJointEffort(robot, effort);
  EXPECT_NEAR(effort[0], pendulum.effort, 1e-12);  // Dantzig clamps exactly at the cap
  engine->SetVelocityCommand(robot, {-1.0});
  engine->Step();
  engine->GetJointEffort(robot, effort);
  EXPECT_NEAR(effort[0], -pendulum.effort, 1e-12);
}

TEST(BulletEngineTest, JointEffortBelowItsCapHoldsTheGravityTorque) {
  Pendulum pendulum;
  pendulum.effort = 1000.0;
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(pendulum.Model(), Eigen::Isometry3d::Identity());
  engine->SetState(robot, {M_PI / 2}, {0.0});  // horizontal, held at rest: τ = m g l
  engine->SetVelocityCommand(robot, {0.0});
  std::vector<double> effort(1), q(1), dq(1);
  engine->Step();
  engine->GetJointEffort(robot, effort);
  EXPECT_NEAR(effort[0], pendulum.mass * kGravity * pendulum.length, 1e-9);
  engine->GetState(robot, q, dq);
  EXPECT_NEAR(dq[0], 0.0, 1e-12);
}

// --- frames: Bullet's multibody against the kinematics module's FK ----------------------

// Max pose distance over all links between Bullet and ComputeLinkPoses, for random q.
double MaxFkError(const RobotModel& model, const Eigen::Isometry3d& X_W_root, unsigned seed) {
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(model, X_W_root);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const size_t n = model.joints().size();
  std::vector<double> q(n), dq(n, 0.0);
  double worst = 0.0;
  for (int sample = 0; sample < 100; ++sample) {
    for (double& value : q) value = angle(rng);
    engine->SetState(robot, q, dq);
    const auto X_RL = kinematics::ComputeLinkPoses(model, q);
    for (size_t link = 0; link < model.links().size(); ++link) {
      worst = std::max(worst, PoseDistance(engine->LinkWorldPose(robot, static_cast<int>(link)),
                                           X_W_root * X_RL[link]));
    }
  }
  return worst;
}

Eigen::Isometry3d SomePlacement() {
  Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();
  X_W_root.translate(Eigen::Vector3d(0.3, -1.2, 0.8));
  X_W_root.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return X_W_root;
}

TEST(BulletEngineTest, Ur10LinkPosesMatchForwardKinematics) {
  const RobotModel ur10 = LoadBuiltin("ur10");
  EXPECT_LT(MaxFkError(ur10, Eigen::Isometry3d::Identity(), 1), 1e-9);
  EXPECT_LT(MaxFkError(ur10, SomePlacement(), 2), 1e-9);
}

TEST(BulletEngineTest, BaxterLinkPosesMatchForwardKinematics) {
  const RobotModel baxter = LoadBuiltin("baxter");
  EXPECT_LT(MaxFkError(baxter, Eigen::Isometry3d::Identity(), 3), 1e-9);
  EXPECT_LT(MaxFkError(baxter, SomePlacement(), 4), 1e-9);
}

// --- equivalent models move alike ---------------------------------------------------------

// Two moving joints (z, then x), an off-diagonal, offset body on each.
std::string TwoJointUrdf(const std::string& upper_inertial, const std::string& lower_inertial) {
  return R"(<?xml version="1.0"?>
<robot name="two_joint">
  <link name="world"/>
  <joint name="yaw" type="continuous">
    <parent link="world"/><child link="upper"/>
    <origin xyz="0 0 1" rpy="0.1 0 0"/><axis xyz="0 0 1"/>
    <limit effort="1e-9" velocity="10"/>
  </joint>
  <link name="upper">)" +
         upper_inertial + R"(</link>
  <joint name="pitch" type="continuous">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0.2 0 0" rpy="0 0.2 0"/><axis xyz="1 0 0"/>
    <limit effort="1e-9" velocity="10"/>
  </joint>
  <link name="lower">)" +
         lower_inertial + R"(</link>
</robot>
)";
}

std::string Inertial(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy, double mass,
                     const Eigen::Matrix3d& I) {
  using test::Number;
  return "<inertial><origin xyz=\"" + Number(xyz.x()) + " " + Number(xyz.y()) + " " +
         Number(xyz.z()) + "\" rpy=\"" + Number(rpy.x()) + " " + Number(rpy.y()) + " " +
         Number(rpy.z()) + "\"/><mass value=\"" + Number(mass) + "\"/>" + test::InertiaElement(I) +
         "</inertial>";
}

Eigen::Matrix3d FromRollPitchYaw(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Free motion (motors off) under gravity from a spinning, tilted start.
Trajectory FreeMotion(const RobotModel& model, int steps) {
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(model, Eigen::Isometry3d::Identity());
  std::vector<double> q(model.joints().size(), 0.0), dq(model.joints().size(), 0.0);
  q[model.FindJoint("yaw")] = 0.3;
  q[model.FindJoint("pitch")] = 0.8;
  dq[model.FindJoint("yaw")] = 2.0;
  dq[model.FindJoint("pitch")] = -1.0;
  engine->SetState(robot, q, dq);
  return RunCommands(*engine, robot, model, steps, nullptr);
}

TEST(BulletEngineTest, RotatedInertialFrameMovesLikeTheEquivalentFullTensor) {
  // the same bodies written twice: principal moments in a rotated inertial frame, and
  // the full (off-diagonal) tensor in an unrotated one
  const Eigen::Vector3d upper_rpy(0.4, -0.3, 0.7), lower_rpy(-1.1, 0.5, 0.2);
  const Eigen::Vector3d upper_moments(0.01, 0.02, 0.025), lower_moments(0.004, 0.03, 0.031);
  const Eigen::Vector3d upper_com(0.1, 0.02, 0), lower_com(0.05, 0.1, -0.3);
  const Eigen::Matrix3d R_upper = FromRollPitchYaw(upper_rpy),
                        R_lower = FromRollPitchYaw(lower_rpy);
  const RobotModel rotated = ParseUrdf(
      TwoJointUrdf(Inertial(upper_com, upper_rpy, 1.5, upper_moments.asDiagonal().toDenseMatrix()),
                   Inertial(lower_com, lower_rpy, 0.8, lower_moments.asDiagonal().toDenseMatrix())),
      "rotated.urdf");
  const RobotModel full =
      ParseUrdf(TwoJointUrdf(Inertial(upper_com, Eigen::Vector3d::Zero(), 1.5,
                                      R_upper * upper_moments.asDiagonal() * R_upper.transpose()),
                             Inertial(lower_com, Eigen::Vector3d::Zero(), 0.8,
                                      R_lower * lower_moments.asDiagonal() * R_lower.transpose())),
                "full.urdf");
  const Trajectory a = FreeMotion(rotated, 2000), b = FreeMotion(full, 2000);
  EXPECT_GT(std::abs(a.q.back()[1] - 0.8), 0.1);  // it did move
  EXPECT_LT(MaxDifference(a.q.back(), b.q.back()), 1e-9);
  EXPECT_LT(MaxDifference(a.dq.back(), b.dq.back()), 1e-9);
}

TEST(BulletEngineTest, LinkWithFixedChildMovesLikeOneMergedBody) {
  // upper = arm (1 kg at x 0.1) + welded tool (1 kg at the weld x 0.3, turned 90° about
  // z, diag(0.004, 0.005, 0.006) in its own frame), versus one link with the combined
  // inertial worked out by hand: 2 kg at x 0.2, + m d² (d = 0.1) about y and z
  const std::string arm = Inertial(Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d::Zero(), 1.0,
                                   Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal().toDenseMatrix());
  const std::string lower =
      Inertial(Eigen::Vector3d(0.05, 0.1, -0.3), Eigen::Vector3d(0.3, 0.2, 0.1), 0.8,
               Eigen::Vector3d(0.004, 0.03, 0.031).asDiagonal().toDenseMatrix());
  std::string welded = TwoJointUrdf(arm, lower);
  const std::string pitch_parent = "<parent link=\"upper\"/><child link=\"lower\"/>";
  welded.replace(welded.find(pitch_parent), pitch_parent.size(),
                 "<parent link=\"tool\"/><child link=\"lower\"/>");
  const std::string pitch_origin = "<origin xyz=\"0.2 0 0\" rpy=\"0 0.2 0\"/>";
  // pitch origin in the tool frame so that it sits where it did in the upper frame
  const Eigen::Matrix3d R_upper_tool =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d R_tool_pitch =
      R_upper_tool.transpose() * FromRollPitchYaw(Eigen::Vector3d(0, 0.2, 0));
  const Eigen::Vector3d p_tool_pitch =
      R_upper_tool.transpose() * (Eigen::Vector3d(0.2, 0, 0) - Eigen::Vector3d(0.3, 0, 0));
  const Eigen::Vector3d rpy_tool_pitch = R_tool_pitch.eulerAngles(2, 1, 0).reverse();
  welded.replace(
      welded.find(pitch_origin), pitch_origin.size(),
      "<origin xyz=\"" + test::Number(p_tool_pitch.x()) + " " + test::Number(p_tool_pitch.y()) +
          " " + test::Number(p_tool_pitch.z()) + "\" rpy=\"" + test::Number(rpy_tool_pitch.x()) +
          " " + test::Number(rpy_tool_pitch.y()) + " " + test::Number(rpy_tool_pitch.z()) + "\"/>");
  const std::string weld =
      R"(<joint name="weld" type="fixed">
    <parent link="upper"/><child link="tool"/><origin xyz="0.3 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tool">)" +
      Inertial(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0,
               Eigen::Vector3d(0.004, 0.005, 0.006).asDiagonal().toDenseMatrix()) +
      "</link>\n</robot>";
  welded.replace(welded.find("</robot>"), 8, weld);
  const Eigen::Vector3d combined(0.01 + 0.005, 0.02 + 0.004 + 2 * 0.01, 0.03 + 0.006 + 2 * 0.01);
  const RobotModel merged_by_hand =
      ParseUrdf(TwoJointUrdf(Inertial(Eigen::Vector3d(0.2, 0, 0), Eigen::Vector3d::Zero(), 2.0,
                                      combined.asDiagonal().toDenseMatrix()),
                             lower),
                "merged.urdf");
  const RobotModel welded_model = ParseUrdf(welded, "welded.urdf");
  // same kinematics, then same motion
  EXPECT_LT(MaxFkError(welded_model, Eigen::Isometry3d::Identity(), 5), 1e-9);
  const Trajectory a = FreeMotion(welded_model, 2000), b = FreeMotion(merged_by_hand, 2000);
  const int pitch_a = welded_model.FindJoint("pitch"), pitch_b = merged_by_hand.FindJoint("pitch");
  const int yaw_a = welded_model.FindJoint("yaw"), yaw_b = merged_by_hand.FindJoint("yaw");
  EXPECT_GT(std::abs(a.q.back()[pitch_a] - 0.8), 0.1);
  EXPECT_NEAR(a.q.back()[pitch_a], b.q.back()[pitch_b], 1e-9);
  EXPECT_NEAR(a.q.back()[yaw_a], b.q.back()[yaw_b], 1e-9);
  EXPECT_NEAR(a.dq.back()[pitch_a], b.dq.back()[pitch_b], 1e-9);
  EXPECT_NEAR(a.dq.back()[yaw_a], b.dq.back()[yaw_b], 1e-9);
}

// --- UR10 under gravity --------------------------------------------------------------------

TEST(BulletEngineTest, GravityPullsHorizontalUr10DownWhenMotorsHaveNoEffort) {
  const RobotModel ur10 = test::WithEffort(LoadBuiltin("ur10"), 1e-9);
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(ur10, Eigen::Isometry3d::Identity());
  const int tool = ur10.FindLink("wrist_3_link");
  const double z0 = engine->LinkWorldPose(robot, tool).translation().z();  // q = 0: arm horizontal
  for (int step = 0; step < 300; ++step) engine->Step();
  EXPECT_LT(engine->LinkWorldPose(robot, tool).translation().z(), z0 - 0.05);
}

// Largest |dq| [rad/s] and |q − q0| [rad] over 2 s at rest from q0 with a zero command.
std::pair<double, double> MotionWithZeroCommand(const RobotModel& model,
                                                const std::vector<double>& q0) {
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(model, Eigen::Isometry3d::Identity());
  const std::vector<double> zero(model.joints().size(), 0.0);
  engine->SetState(robot, q0, zero);
  const Trajectory trajectory = RunCommands(*engine, robot, model, 2000, nullptr);
  double max_speed = 0.0, max_drift = 0.0;
  for (size_t step = 0; step < trajectory.q.size(); ++step) {
    max_speed = std::max(max_speed, MaxDifference(trajectory.dq[step], zero));
    max_drift = std::max(max_drift, MaxDifference(trajectory.q[step], q0));
  }
  return {max_speed, max_drift};
}

TEST(BulletEngineTest, FullEffortHoldsHorizontalUr10WithZeroCommand) {
  const RobotModel ur10 = LoadBuiltin("ur10");
  const auto [max_speed, max_drift] =
      MotionWithZeroCommand(ur10, std::vector<double>(ur10.joints().size(), 0.0));
  std::cout << "UR10 held: max |dq| " << max_speed << " rad/s, max |q| " << max_drift << " rad\n";
  EXPECT_LT(max_speed, 1e-12);
  EXPECT_LT(max_drift, 1e-12);
}

// --- Panda: a 7-DOF arm with primitive-geometry inertials ------------------------------------

// Franka's ready pose, per URDF joint (fixed joints 0).
std::vector<double> PandaReadyPose(const RobotModel& panda) {
  const double ready[7] = {0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4};
  std::vector<double> q(panda.joints().size(), 0.0);
  for (int i = 0; i < 7; ++i) q[panda.FindJoint("panda_joint" + std::to_string(i + 1))] = ready[i];
  return q;
}

TEST(BulletEngineTest, PandaLinkPosesMatchForwardKinematics) {
  const RobotModel panda = LoadBuiltin("panda");
  EXPECT_LT(MaxFkError(panda, Eigen::Isometry3d::Identity(), 5), 1e-9);
  EXPECT_LT(MaxFkError(panda, SomePlacement(), 6), 1e-9);
}

TEST(BulletEngineTest, GravityPullsPandaDownWhenMotorsHaveNoEffort) {
  const RobotModel panda = test::WithEffort(LoadBuiltin("panda"), 1e-9);
  const auto [max_speed, max_drift] = MotionWithZeroCommand(panda, PandaReadyPose(panda));
  EXPECT_GT(max_drift, 0.05);
  EXPECT_GT(max_speed, 0.1);
}

TEST(BulletEngineTest, FullEffortHoldsPandaAtTheReadyPoseWithZeroCommand) {
  const RobotModel panda = LoadBuiltin("panda");
  const auto [max_speed, max_drift] = MotionWithZeroCommand(panda, PandaReadyPose(panda));
  std::cout << "Panda held: max |dq| " << max_speed << " rad/s, max |q - q_ready| " << max_drift
            << " rad\n";
  EXPECT_LT(max_speed, 1e-12);
  EXPECT_LT(max_drift, 1e-12);
}

TEST(BulletEngineTest, PandaFollowsFeasibleCommandsWithinOneStep) {
  const RobotModel panda = LoadBuiltin("panda");
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(panda, Eigen::Isometry3d::Identity());
  const CommandSequence commands(panda, 37);
  std::vector<double> command(panda.joints().size()), q = PandaReadyPose(panda), dq(command.size());
  commands.Fill(0, 1e-3, command);
  engine->SetState(robot, q, command);
  double worst = 0.0;
  for (int step = 0; step < 2000; ++step) {
    commands.Fill(step, 1e-3, command);
    engine->SetVelocityCommand(robot, command);
    engine->Step();
    engine->GetState(robot, q, dq);
    worst = std::max(worst, MaxDifference(dq, command));
  }
  std::cout << "Panda tracking: max |dq - dq_command| " << worst << " rad/s\n";
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(engine->solver_fallbacks(), 0);
}

TEST(BulletEngineTest, Ur10FollowsFeasibleCommandsWithinOneStep) {
  const RobotModel ur10 = LoadBuiltin("ur10");
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(ur10, Eigen::Isometry3d::Identity());
  const CommandSequence commands(ur10, 7);
  const size_t n = ur10.joints().size();
  std::vector<double> command(n), q(n, 0.0), dq(n);
  commands.Fill(0, 1e-3, command);
  engine->SetState(robot, q, command);  // start at the command's speed, then follow it
  double worst = 0.0;
  for (int step = 0; step < 2000; ++step) {
    commands.Fill(step, 1e-3, command);
    engine->SetVelocityCommand(robot, command);
    engine->Step();
    engine->GetState(robot, q, dq);
    worst = std::max(worst, MaxDifference(dq, command));
  }
  std::cout << "UR10 tracking: max |dq - dq_command| " << worst << " rad/s\n";
  EXPECT_LT(worst, 1e-12);
}

// --- determinism and isolation -------------------------------------------------------------

void ExpectBitIdenticalRuns(const RobotModel& model) {
  const CommandSequence commands(model, 11);
  auto first = MakeBullet(), second = MakeBullet();
  const int a = first->AddRobot(model, Eigen::Isometry3d::Identity());
  const int b = second->AddRobot(model, Eigen::Isometry3d::Identity());
  const Trajectory x = RunCommands(*first, a, model, 2000, &commands);
  const Trajectory y = RunCommands(*second, b, model, 2000, &commands);
  EXPECT_GT(MaxDifference(x.q.back(), std::vector<double>(model.joints().size(), 0.0)), 0.01);
  EXPECT_EQ(first->solver_fallbacks(), 0);
  for (size_t step = 0; step < x.q.size(); ++step) {
    ASSERT_EQ(x.q[step], y.q[step]) << "step " << step;
    ASSERT_EQ(x.dq[step], y.dq[step]) << "step " << step;
  }
}

TEST(BulletEngineTest, IdenticalUr10RunsAreBitIdentical) {
  ExpectBitIdenticalRuns(LoadBuiltin("ur10"));
}

TEST(BulletEngineTest, IdenticalBaxterRunsAreBitIdentical) {
  ExpectBitIdenticalRuns(LoadBuiltin("baxter"));
}

TEST(BulletEngineTest, IdenticalPandaRunsAreBitIdentical) {
  ExpectBitIdenticalRuns(LoadBuiltin("panda"));
}

TEST(BulletEngineTest, SetStateFullyDeterminesTheFuture) {
  // no hidden state: a world that already ran, reset to a state, continues exactly like
  // a fresh world set to that state
  const RobotModel baxter = LoadBuiltin("baxter");
  const CommandSequence commands(baxter, 37);
  const size_t n = baxter.joints().size();
  std::vector<double> q0(n), dq0(n);
  for (size_t j = 0; j < n; ++j) {
    q0[j] = 0.1 * std::sin(1.0 + j);
    dq0[j] = 0.2 * std::cos(2.0 + j);
  }
  auto used = MakeBullet(), fresh = MakeBullet();
  const int a = used->AddRobot(baxter, Eigen::Isometry3d::Identity());
  const int b = fresh->AddRobot(baxter, Eigen::Isometry3d::Identity());
  RunCommands(*used, a, baxter, 500, &commands);
  used->SetState(a, q0, dq0);
  fresh->SetState(b, q0, dq0);
  const Trajectory x = RunCommands(*used, a, baxter, 500, &commands);
  const Trajectory y = RunCommands(*fresh, b, baxter, 500, &commands);
  EXPECT_EQ(x.q, y.q);
  EXPECT_EQ(x.dq, y.dq);
}

TEST(BulletEngineTest, RunsInParallelThreadsEqualSequentialRuns) {
  const RobotModel ur10 = LoadBuiltin("ur10");
  const CommandSequence commands(ur10, 13);
  auto reference_engine = MakeBullet();
  const Trajectory reference = RunCommands(
      *reference_engine, reference_engine->AddRobot(ur10, Eigen::Isometry3d::Identity()), ur10,
      1000, &commands);
  std::vector<Trajectory> results(2);
  std::vector<std::thread> threads;
  for (auto& result : results) {
    threads.emplace_back([&] {
      auto engine = MakeBullet();
      result = RunCommands(*engine, engine->AddRobot(ur10, Eigen::Isometry3d::Identity()), ur10,
                           1000, &commands);
    });
  }
  for (auto& thread : threads) thread.join();
  for (const auto& result : results) {
    EXPECT_EQ(result.q, reference.q);
    EXPECT_EQ(result.dq, reference.dq);
  }
}

TEST(BulletEngineTest, TwoRobotsInOneWorldDoNotInteract) {
  // two UR10s side by side (Fig. 5), each with its own commands, against each
  // alone in its own world
  const RobotModel ur10 = LoadBuiltin("ur10");
  const CommandSequence commands_left(ur10, 17), commands_right(ur10, 19);
  Eigen::Isometry3d X_W_left = Eigen::Isometry3d::Identity(),
                    X_W_right = Eigen::Isometry3d::Identity();
  X_W_left.translation() = Eigen::Vector3d(0, 0.8, 0);
  X_W_right.translation() = Eigen::Vector3d(0, -0.8, 0);

  auto shared = MakeBullet();
  const int left = shared->AddRobot(ur10, X_W_left);
  const int right = shared->AddRobot(ur10, X_W_right);
  const size_t n = ur10.joints().size();
  std::vector<double> command(n), q(n), dq(n);
  Trajectory shared_left, shared_right;
  for (int step = 0; step < 1000; ++step) {
    commands_left.Fill(step, 1e-3, command);
    shared->SetVelocityCommand(left, command);
    commands_right.Fill(step, 1e-3, command);
    shared->SetVelocityCommand(right, command);
    shared->Step();
    shared->GetState(left, q, dq);
    shared_left.q.push_back(q);
    shared_left.dq.push_back(dq);
    shared->GetState(right, q, dq);
    shared_right.q.push_back(q);
    shared_right.dq.push_back(dq);
  }
  auto alone_left = MakeBullet(), alone_right = MakeBullet();
  const Trajectory only_left =
      RunCommands(*alone_left, alone_left->AddRobot(ur10, X_W_left), ur10, 1000, &commands_left);
  const Trajectory only_right = RunCommands(*alone_right, alone_right->AddRobot(ur10, X_W_right),
                                            ur10, 1000, &commands_right);
  EXPECT_EQ(shared_left.q, only_left.q);
  EXPECT_EQ(shared_left.dq, only_left.dq);
  EXPECT_EQ(shared_right.q, only_right.q);
  EXPECT_EQ(shared_right.dq, only_right.dq);
  EXPECT_NE(shared_left.q.back(), shared_right.q.back());
}

TEST(BulletEngineTest, BaxterArmMovesIndependentlyOfTheOtherArm) {
  // the torso is fixed, so what the left arm does cannot move the right arm (beyond the
  // rounding of the one motor LCP a robot's motors share)
  const RobotModel baxter = LoadBuiltin("baxter");
  const CommandSequence commands_a(baxter, 41), commands_b(baxter, 43);
  const size_t n = baxter.joints().size();
  std::vector<int> right;
  for (size_t j = 0; j < n; ++j) {
    if (baxter.joints()[j].name.rfind("right_", 0) == 0 &&
        baxter.joints()[j].type != kinematics::JointType::kFixed) {
      right.push_back(static_cast<int>(j));
    }
  }
  ASSERT_EQ(right.size(), 7u);
  auto first = MakeBullet(), second = MakeBullet();
  const int a = first->AddRobot(baxter, Eigen::Isometry3d::Identity());
  const int b = second->AddRobot(baxter, Eigen::Isometry3d::Identity());
  std::vector<double> command_a(n), command_b(n), q_a(n), dq_a(n), q_b(n), dq_b(n);
  double left_difference = 0.0, right_difference = 0.0;
  for (int step = 0; step < 1000; ++step) {
    commands_a.Fill(step, 1e-3, command_a);
    commands_b.Fill(step, 1e-3, command_b);
    for (int j : right) command_b[j] = command_a[j];  // same right arm, another left arm
    first->SetVelocityCommand(a, command_a);
    second->SetVelocityCommand(b, command_b);
    first->Step();
    second->Step();
    first->GetState(a, q_a, dq_a);
    second->GetState(b, q_b, dq_b);
    for (int j : right) {
      right_difference =
          std::max({right_difference, std::abs(q_a[j] - q_b[j]), std::abs(dq_a[j] - dq_b[j])});
    }
    left_difference = std::max(left_difference, MaxDifference(q_a, q_b));
  }
  std::cout << "right arm: largest difference " << right_difference << "\n";
  EXPECT_LT(right_difference, 1e-14);
  EXPECT_GT(left_difference, 0.01);  // the left arms did move differently
}

TEST(BulletEngineTest, RobotWithoutMovingJointsStepsAndReportsItsLinks) {
  const RobotModel statue = ParseUrdf(R"(<?xml version="1.0"?>
<robot name="statue">
  <link name="base"><inertial><mass value="2"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <joint name="weld" type="fixed">
    <parent link="base"/><child link="head"/><origin xyz="0 0 0.5" rpy="0 0.3 0"/>
  </joint>
  <link name="head"/>
</robot>
)",
                                      "statue.urdf");
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(statue, SomePlacement());
  std::vector<double> q(1), dq(1);
  for (int step = 0; step < 10; ++step) engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_EQ(q[0], 0.0);
  EXPECT_EQ(dq[0], 0.0);
  EXPECT_LT(MaxFkError(statue, SomePlacement(), 8), 1e-12);
}

// --- prismatic joints ------------------------------------------------------------------------

TEST(BulletEngineTest, PrismaticJointSlidesAtTheCommandedSpeed) {
  const RobotModel slider = ParseUrdf(R"(<?xml version="1.0"?>
<robot name="slider">
  <link name="world"/>
  <joint name="rail" type="prismatic">
    <parent link="world"/><child link="carriage"/>
    <origin xyz="0 0 0.5" rpy="0.3 0.2 0.1"/><axis xyz="0 0.6 0.8"/>
    <limit lower="-1" upper="1" effort="1e4" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial><origin xyz="0.1 0 0" rpy="0.5 0 0"/><mass value="3"/>
      <inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="pivot" type="revolute">
    <parent link="carriage"/><child link="arm"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1e4" velocity="2"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 -0.2"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
)",
                                      "slider.urdf");
  EXPECT_LT(MaxFkError(slider, SomePlacement(), 6), 1e-9);
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(slider, Eigen::Isometry3d::Identity());
  engine->SetVelocityCommand(robot, {0.5, -1.0});
  std::vector<double> q(2), dq(2);
  for (int step = 0; step < 100; ++step) engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_NEAR(dq[0], 0.5, 1e-12);
  EXPECT_NEAR(dq[1], -1.0, 1e-12);
  EXPECT_NEAR(q[0], 0.05, 1e-12);
  EXPECT_NEAR(q[1], -0.1, 1e-12);
}

// --- errors --------------------------------------------------------------------------------

TEST(BulletEngineTest, RejectsModelItCannotSimulateWithClearMessage) {
  const RobotModel massless = ParseUrdf(R"(<?xml version="1.0"?>
<robot name="massless">
  <link name="world"/>
  <joint name="hinge" type="revolute">
    <parent link="world"/><child link="frame"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="frame"/>
</robot>
)",
                                        "massless.urdf");
  auto engine = MakeBullet();
  try {
    engine->AddRobot(massless, Eigen::Isometry3d::Identity());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(
        error.what(),
        "massless.urdf:8: link[frame].inertial.mass: the body moved by joint 'hinge' needs a "
        "total mass > 0, got 0 kg");
  }
  EXPECT_EQ(engine->robot_count(), 0);
}

TEST(BulletEngineTest, RejectsWrongSizesAndIndices) {
  auto engine = MakeBullet();
  const int robot = engine->AddRobot(Pendulum().Model(), Eigen::Isometry3d::Identity());
  std::vector<double> two(2);
  EXPECT_THROW(engine->SetVelocityCommand(robot, two), std::invalid_argument);
  EXPECT_THROW(engine->SetState(robot, two, two), std::invalid_argument);
  EXPECT_THROW(engine->GetState(robot, two, two), std::invalid_argument);
  EXPECT_THROW(engine->GetJointEffort(robot, two), std::invalid_argument);
  EXPECT_THROW(engine->SetVelocityCommand(1, {0.0}), std::out_of_range);
  EXPECT_THROW(engine->LinkWorldPose(robot, 2), std::out_of_range);
}

// --- built-in robots: load, step, no allocation, speed --------------------------------------

double StepsPerSecond(const RobotModel& model, int robots) {
  auto engine = MakeBullet();
  std::vector<CommandSequence> commands;
  for (int r = 0; r < robots; ++r) {
    Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();
    X_W_root.translation().y() = 1.5 * r;
    engine->AddRobot(model, X_W_root);
    commands.emplace_back(model, 23 + r);
  }
  const size_t n = model.joints().size();
  std::vector<double> command(n), q(n), dq(n);
  constexpr int kSteps = 5000;
  const auto start = std::chrono::steady_clock::now();
  for (int step = 0; step < kSteps; ++step) {
    for (int r = 0; r < robots; ++r) {
      commands[r].Fill(step, 1e-3, command);
      engine->SetVelocityCommand(r, command);
    }
    engine->Step();
    for (int r = 0; r < robots; ++r) engine->GetState(r, q, dq);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (double value : q) EXPECT_TRUE(std::isfinite(value));
  return kSteps / seconds;
}

TEST(BulletEngineTest, BuiltInRobotsLoadAndStepAndReportSpeed) {
  const RobotModel ur10 = LoadBuiltin("ur10"), baxter = LoadBuiltin("baxter"),
                   panda = LoadBuiltin("panda");
  const double ur10_rate = StepsPerSecond(ur10, 1);
  const double two_ur10_rate = StepsPerSecond(ur10, 2);
  const double baxter_rate = StepsPerSecond(baxter, 1);
  const double panda_rate = StepsPerSecond(panda, 1);
  std::cout << "steps per second (incl. command and read-back): UR10 " << ur10_rate
            << ", two UR10s " << two_ur10_rate << ", Baxter " << baxter_rate << ", Panda "
            << panda_rate << "\n";
  ::testing::Test::RecordProperty("ur10_steps_per_second", std::to_string(ur10_rate));
  ::testing::Test::RecordProperty("two_ur10_steps_per_second", std::to_string(two_ur10_rate));
  ::testing::Test::RecordProperty("baxter_steps_per_second", std::to_string(baxter_rate));
  ::testing::Test::RecordProperty("panda_steps_per_second", std::to_string(panda_rate));
}

TEST(BulletEngineTest, StepDoesNotAllocate) {
  if (!lc3sim::test::kAllocationCounterAvailable) GTEST_SKIP() << "allocation counter unavailable";
  const RobotModel baxter = LoadBuiltin("baxter"), ur10 = LoadBuiltin("ur10");
  auto engine = MakeBullet();
  const int a = engine->AddRobot(baxter, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();
  X_W_root.translation().x() = 2.0;
  const int b = engine->AddRobot(ur10, X_W_root);
  const CommandSequence commands_a(baxter, 29), commands_b(ur10, 31);
  std::vector<double> command_a(baxter.joints().size()), q_a(command_a.size()),
      dq_a(command_a.size());
  std::vector<double> command_b(ur10.joints().size()), q_b(command_b.size()),
      dq_b(command_b.size());
  lc3sim::test::ArmAllocationCounter();
  for (int step = 0; step < 300; ++step) {
    commands_a.Fill(step, 1e-3, command_a);
    commands_b.Fill(step, 1e-3, command_b);
    if (step >= 100 && step < 150) {  // saturate the motors, then let them recover
      for (double& value : command_a) value *= 20.0;
      for (double& value : command_b) value *= 20.0;
    }
    engine->SetVelocityCommand(a, command_a);
    engine->SetVelocityCommand(b, command_b);
    engine->Step();
    engine->GetState(a, q_a, dq_a);
    engine->GetState(b, q_b, dq_b);
    engine->GetJointEffort(a, q_a);  // the effort read-back too
    engine->GetJointEffort(b, q_b);
  }
  EXPECT_EQ(lc3sim::test::DisarmAllocationCounter(), 0);
  EXPECT_EQ(engine->solver_fallbacks(), 0);
}

}  // namespace
}  // namespace lc3sim::sim
