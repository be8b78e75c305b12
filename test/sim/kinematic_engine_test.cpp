// The kinematic engine (docs/scenarios.md, `sim.engine`) and what both engines share: options,
// names, errors.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "lc3sim/sim/physics_engine.h"
#include "lc3sim/urdf/urdf.h"
#include "sim/sim_test_models.h"
#include "support/allocation_counter.h"
#include "support/test_paths.h"

namespace lc3sim::sim {
namespace {

using kinematics::RobotModel;

std::unique_ptr<PhysicsEngine> MakeKinematic(double dt = 1e-3) {
  EngineOptions options;
  options.kind = EngineKind::kKinematic;
  options.dt = dt;
  return MakePhysicsEngine(options);
}

TEST(KinematicEngineTest, IntegratesTheCommandExactly) {
  const RobotModel baxter = test::LoadBuiltin("baxter");
  const size_t n = baxter.joints().size();
  auto engine = MakeKinematic(2e-3);
  EXPECT_EQ(engine->kind(), EngineKind::kKinematic);
  const int robot = engine->AddRobot(baxter, Eigen::Isometry3d::Identity());
  std::vector<double> q_expected(n), command(n), q(n), dq(n);
  for (size_t j = 0; j < n; ++j) {
    if (baxter.joints()[j].type != kinematics::JointType::kFixed) q_expected[j] = 0.1 * j;
  }
  engine->SetState(robot, q_expected, std::vector<double>(n, 0.0));
  const test::CommandSequence commands(baxter, 3);
  for (int step = 0; step < 1000; ++step) {
    commands.Fill(step, 2e-3, command);
    engine->SetVelocityCommand(robot, command);
    engine->Step();
    for (size_t j = 0; j < n; ++j) q_expected[j] += command[j] * 2e-3;  // q ← q + q̇_u Δt
    engine->GetState(robot, q, dq);
    ASSERT_EQ(q, q_expected) << "step " << step;
    ASSERT_EQ(dq, command) << "step " << step;  // q̇ ← q̇_u
  }
}

TEST(KinematicEngineTest, IgnoresGravityAndMassAndHoldsUncommandedJoints) {
  // a pendulum with no motor effort does not swing, and a massless link is fine
  auto engine = MakeKinematic();
  const int robot = engine->AddRobot(test::Pendulum().Model(), Eigen::Isometry3d::Identity());
  engine->SetState(robot, {1.0}, {0.5});
  std::vector<double> q(1), dq(1);
  for (int step = 0; step < 100; ++step) engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_EQ(q[0], 1.0);
  EXPECT_EQ(dq[0], 0.0);
}

TEST(KinematicEngineTest, FixedJointEntriesAreIgnoredAndReadAsZero) {
  const RobotModel ur10 = test::LoadBuiltin("ur10");
  const size_t n = ur10.joints().size();
  auto engine = MakeKinematic();
  const int robot = engine->AddRobot(ur10, Eigen::Isometry3d::Identity());
  engine->SetState(robot, std::vector<double>(n, 0.3), std::vector<double>(n, 0.0));
  engine->SetVelocityCommand(robot, std::vector<double>(n, 1.0));
  engine->Step();
  std::vector<double> q(n), dq(n);
  engine->GetState(robot, q, dq);
  for (size_t j = 0; j < n; ++j) {
    const bool fixed = ur10.joints()[j].type == kinematics::JointType::kFixed;
    EXPECT_EQ(q[j], fixed ? 0.0 : 0.3 + 1e-3) << ur10.joints()[j].name;
    EXPECT_EQ(dq[j], fixed ? 0.0 : 1.0) << ur10.joints()[j].name;
  }
}

TEST(KinematicEngineTest, LinkWorldPoseIsForwardKinematicsAtThePlacement) {
  const RobotModel ur10 = test::LoadBuiltin("ur10");
  auto engine = MakeKinematic();
  Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();
  X_W_root.translation() = Eigen::Vector3d(1, 2, 3);
  X_W_root.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const int robot = engine->AddRobot(ur10, X_W_root);
  std::vector<double> q(ur10.joints().size(), 0.4);
  engine->SetState(robot, q, std::vector<double>(q.size(), 0.0));
  const int tool = ur10.FindLink("tool0");
  const Eigen::Isometry3d expected = X_W_root * kinematics::ComputeLinkPoses(ur10, q)[tool];
  EXPECT_TRUE(engine->LinkWorldPose(robot, tool).isApprox(expected, 1e-15));
}

TEST(KinematicEngineTest, PrismaticJointSlidesAlongItsAxisAtTheCommand) {
  // the project's arm on a linear axis: the rail [m] integrates like any joint, and the
  // carriage moves along the rail's axis (x of base_link) by exactly that much
  const RobotModel rail_arm =
      urdf::LoadUrdf(lc3sim::test::SourceDir() + "/robots/rail_arm/rail_arm.urdf");
  auto engine = MakeKinematic(1e-3);
  const int robot = engine->AddRobot(rail_arm, Eigen::Isometry3d::Identity());
  const size_t n = rail_arm.joints().size();
  const int rail = rail_arm.FindJoint("rail_joint");
  const int carriage = rail_arm.FindLink("carriage");
  const Eigen::Vector3d start = engine->LinkWorldPose(robot, carriage).translation();
  std::vector<double> command(n, 0.0), q(n), dq(n);
  command[rail] = 0.25;  // [m/s]
  engine->SetVelocityCommand(robot, command);
  for (int step = 0; step < 400; ++step) engine->Step();
  engine->GetState(robot, q, dq);
  EXPECT_NEAR(q[rail], 0.1, 1e-14);
  EXPECT_EQ(dq[rail], 0.25);
  const Eigen::Vector3d moved = engine->LinkWorldPose(robot, carriage).translation() - start;
  EXPECT_LT((moved - Eigen::Vector3d(q[rail], 0, 0)).norm(), 1e-15);
}

TEST(KinematicEngineTest, StepDoesNotAllocate) {
  if (!lc3sim::test::kAllocationCounterAvailable) GTEST_SKIP() << "allocation counter unavailable";
  const RobotModel ur10 = test::LoadBuiltin("ur10");
  auto engine = MakeKinematic();
  const int robot = engine->AddRobot(ur10, Eigen::Isometry3d::Identity());
  std::vector<double> command(ur10.joints().size(), 0.1), q(command.size()), dq(command.size());
  lc3sim::test::ArmAllocationCounter();
  for (int step = 0; step < 100; ++step) {
    engine->SetVelocityCommand(robot, command);
    engine->Step();
    engine->GetState(robot, q, dq);
  }
  EXPECT_EQ(lc3sim::test::DisarmAllocationCounter(), 0);
}

TEST(KinematicEngineTest, RejectsFloatingJointsLikeTheBulletEngine) {
  const RobotModel pendulum = test::Pendulum().Model();
  std::vector<kinematics::Joint> joints = pendulum.joints();
  joints[0].type = kinematics::JointType::kFloating;
  const RobotModel floating(pendulum.name(), pendulum.source(), pendulum.links(), joints,
                            pendulum.root_link());
  for (EngineKind kind : {EngineKind::kKinematic, EngineKind::kBullet}) {
    EngineOptions options;
    options.kind = kind;
    auto engine = MakePhysicsEngine(options);
    try {
      engine->AddRobot(floating, Eigen::Isometry3d::Identity());
      ADD_FAILURE() << ToString(kind) << ": no exception";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find("pendulum.urdf:4: joint[hinge].type:"),
                std::string::npos)
          << error.what();
    }
  }
}

TEST(PhysicsEngineTest, NamesEngineKinds) {
  EXPECT_STREQ(ToString(EngineKind::kBullet), "bullet");
  EXPECT_STREQ(ToString(EngineKind::kKinematic), "kinematic");
  EXPECT_EQ(MakePhysicsEngine(EngineOptions{})->kind(), EngineKind::kBullet);
}

TEST(PhysicsEngineTest, RejectsInvalidOptions) {
  EngineOptions options;
  options.dt = 0.0;
  EXPECT_THROW(MakePhysicsEngine(options), std::invalid_argument);
  options.dt = std::nan("");
  EXPECT_THROW(MakePhysicsEngine(options), std::invalid_argument);
  options = EngineOptions{};
  options.solver_iterations = 0;
  EXPECT_THROW(MakePhysicsEngine(options), std::invalid_argument);
  options = EngineOptions{};
  options.gravity.z() = INFINITY;
  EXPECT_THROW(MakePhysicsEngine(options), std::invalid_argument);
}

}  // namespace
}  // namespace lc3sim::sim
