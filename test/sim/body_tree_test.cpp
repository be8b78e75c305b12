#include "lc3sim/sim/body_tree.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <stdexcept>

#include "sim/sim_test_models.h"

namespace lc3sim::sim {
namespace {

using kinematics::RobotModel;
using urdf::ParseUrdf;

// arm (1 kg at z = −0.5, diag(0.01, 0.02, 0.03)) with a tool welded at z = −1, turned
// 90° about z (1 kg at its origin, diag(0.004, 0.005, 0.006) in the tool frame), and a
// second moving joint hanging off the tool.
constexpr const char* kArmWithToolUrdf = R"(<?xml version="1.0"?>
<robot name="arm_with_tool">
  <link name="world"/>
  <joint name="shoulder" type="revolute">
    <parent link="world"/><child link="arm"/>
    <origin xyz="0 0 2" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="1e-9" velocity="10"/>
  </joint>
  <link name="arm">
    <inertial><origin xyz="0 0 -0.5"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="weld" type="fixed">
    <parent link="arm"/><child link="tool"/>
    <origin xyz="0 0 -1" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="tool">
    <inertial><origin xyz="0 0 0"/><mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/></inertial>
  </link>
  <joint name="wrist" type="revolute">
    <parent link="tool"/><child link="hand"/>
    <origin xyz="0 0 -0.2" rpy="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1e-9" velocity="10"/>
  </joint>
  <link name="hand">
    <inertial><origin xyz="0.1 0 -0.2" rpy="0.2 0.4 0.6"/><mass value="0.5"/>
      <inertia ixx="0.003" ixy="0.0005" ixz="0" iyy="0.004" iyz="-0.0002" izz="0.002"/></inertial>
  </link>
</robot>
)";

Eigen::Matrix3d InertiaInAnchorFrame(const MergedBody& body) {
  const Eigen::Matrix3d& R = body.X_AB.linear();
  return R * body.principal_inertia.asDiagonal() * R.transpose();
}

TEST(BodyTreeTest, MergesFixedChildIntoParentByParallelAxisTheorem) {
  const RobotModel robot = ParseUrdf(kArmWithToolUrdf, "arm_with_tool.urdf");
  const BodyTree tree = BuildBodyTree(robot);
  ASSERT_EQ(tree.bodies.size(), 3u);  // world, arm + tool, hand
  const MergedBody& arm = tree.bodies[1];
  EXPECT_EQ(arm.anchor_link, robot.FindLink("arm"));
  EXPECT_EQ(arm.joint, robot.FindJoint("shoulder"));
  EXPECT_EQ(arm.parent_body, 0);
  EXPECT_EQ(tree.body_of_link[robot.FindLink("tool")], 1);
  EXPECT_EQ(tree.body_of_joint[robot.FindJoint("weld")], -1);
  EXPECT_EQ(tree.bodies[2].parent_body, 1);
  // m = 2, c midway, tool tensor turned into the arm frame, + m d² with d = 0.25
  EXPECT_DOUBLE_EQ(arm.mass, 2.0);
  EXPECT_TRUE(arm.X_AB.translation().isApprox(Eigen::Vector3d(0, 0, -0.75), 1e-15));
  const Eigen::Vector3d expected(0.01 + 0.005 + 2 * 0.0625, 0.02 + 0.004 + 2 * 0.0625,
                                 0.03 + 0.006);
  EXPECT_LT((InertiaInAnchorFrame(arm) - Eigen::Matrix3d(expected.asDiagonal())).norm(), 1e-14);
  EXPECT_NEAR(arm.principal_inertia.sum(), expected.sum(), 1e-14);
}

TEST(BodyTreeTest, DiagonalisesOffDiagonalInertiaIntoRightHandedPrincipalFrame) {
  const RobotModel robot = ParseUrdf(kArmWithToolUrdf, "arm_with_tool.urdf");
  const BodyTree tree = BuildBodyTree(robot);
  const MergedBody& hand = tree.bodies[2];
  const auto& inertial = *robot.links()[robot.FindLink("hand")].inertial;
  const Eigen::Matrix3d& R_AC = inertial.X_LC.linear();
  const Eigen::Matrix3d I_A = R_AC * inertial.I_C * R_AC.transpose();
  EXPECT_LT((InertiaInAnchorFrame(hand) - I_A).norm(), 1e-15);
  EXPECT_NEAR(hand.X_AB.linear().determinant(), 1.0, 1e-14);
  EXPECT_TRUE((hand.X_AB.linear().transpose() * hand.X_AB.linear()).isIdentity(1e-14));
  EXPECT_TRUE(hand.X_AB.translation().isApprox(Eigen::Vector3d(0.1, 0, -0.2), 1e-15));
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertial.I_C).eigenvalues();
  EXPECT_LT((hand.principal_inertia - moments).norm(), 1e-15);
}

TEST(BodyTreeTest, PlacesEveryLinkOnItsBody) {
  const RobotModel robot = ParseUrdf(kArmWithToolUrdf, "arm_with_tool.urdf");
  const BodyTree tree = BuildBodyTree(robot);
  // X_BL of the tool = X_AB⁻¹ · weld origin
  const Eigen::Isometry3d X_AL = robot.joints()[robot.FindJoint("weld")].X_PJ;
  const Eigen::Isometry3d expected = tree.bodies[1].X_AB.inverse() * X_AL;
  EXPECT_TRUE(tree.X_BL[robot.FindLink("tool")].isApprox(expected, 1e-15));
  EXPECT_TRUE(tree.X_BL[robot.FindLink("world")].isApprox(Eigen::Isometry3d::Identity()));
}

TEST(BodyTreeTest, BaxterHasOneBodyPerArmJointAndWeldsHeadAndMountsToTheBase) {
  const RobotModel robot = test::LoadBuiltin("baxter");
  const BodyTree tree = BuildBodyTree(robot);
  ASSERT_EQ(tree.bodies.size(), 15u);
  for (const char* name :
       {"torso", "pedestal", "head", "screen", "right_arm_mount", "left_arm_mount"}) {
    EXPECT_EQ(tree.body_of_link[robot.FindLink(name)], 0) << name;
  }
  EXPECT_EQ(tree.body_of_link[robot.FindLink("right_hand")],
            tree.body_of_link[robot.FindLink("right_wrist")]);
  for (size_t b = 1; b < tree.bodies.size(); ++b) {
    EXPECT_LT(tree.bodies[b].parent_body, static_cast<int>(b));
    EXPECT_GT(tree.bodies[b].mass, 0.1);
    EXPECT_GT(tree.bodies[b].principal_inertia.minCoeff(), 0.0);
  }
  EXPECT_NO_THROW(ValidateForDynamics(robot, tree));
}

std::string ValidationError(const std::string& urdf) {
  const RobotModel robot = ParseUrdf(urdf, "bad.urdf");
  try {
    ValidateForDynamics(robot, BuildBodyTree(robot));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

std::string OneJointRobot(const std::string& joint_type, const std::string& child_inertial) {
  return R"(<?xml version="1.0"?>
<robot name="bad">
  <link name="world"/>
  <joint name="j" type=")" +
         joint_type + R"(">
    <parent link="world"/><child link="body"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="body">)" +
         child_inertial + R"(</link>
</robot>
)";
}

constexpr const char* kGoodInertial =
    R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)";

// The URDF loader rejects floating and planar joints before we see them (they have no
// axis), so the test builds such a model directly.
std::string ErrorForJointType(kinematics::JointType type) {
  const RobotModel revolute = ParseUrdf(OneJointRobot("revolute", kGoodInertial), "bad.urdf");
  std::vector<kinematics::Joint> joints = revolute.joints();
  joints[0].type = type;
  const RobotModel robot(revolute.name(), revolute.source(), revolute.links(), joints,
                         revolute.root_link());
  try {
    ValidateForDynamics(robot, BuildBodyTree(robot));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(BodyTreeTest, RejectsFloatingAndPlanarJointsNamingTheJoint) {
  const std::string floating = ErrorForJointType(kinematics::JointType::kFloating);
  EXPECT_NE(floating.find("bad.urdf:4: joint[j].type: the simulator takes fixed-base robots"),
            std::string::npos)
      << floating;
  EXPECT_NE(floating.find("got floating"), std::string::npos) << floating;
  EXPECT_NE(ErrorForJointType(kinematics::JointType::kPlanar).find("got planar"),
            std::string::npos);
}

TEST(BodyTreeTest, RejectsMovingBodyWithoutMass) {
  const std::string message = ValidationError(OneJointRobot("revolute", ""));
  EXPECT_NE(message.find("bad.urdf:8: link[body].inertial.mass"), std::string::npos) << message;
  EXPECT_NE(message.find("joint 'j' needs a total mass > 0, got 0 kg"), std::string::npos)
      << message;
}

TEST(BodyTreeTest, RejectsInertiaThatIsNotPositiveDefinite) {
  const std::string indefinite = ValidationError(OneJointRobot(
      "revolute",
      R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="-1"/></inertial>)"));
  EXPECT_NE(indefinite.find(
                "bad.urdf:8: link[body].inertial.inertia: inertia must be positive semi-definite"),
            std::string::npos)
      << indefinite;
  // a point mass on the joint axis has no moment about it
  const std::string point_mass = ValidationError(OneJointRobot(
      "continuous",
      R"(<inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>)"));
  EXPECT_NE(
      point_mass.find("link[body].inertial.inertia: the body moved by joint 'j' needs a positive "
                      "definite inertia, got principal moments [0, 0, 0]"),
      std::string::npos)
      << point_mass;
}

// Positive definite yet no rigid body's: Ixx = Iyy = 0.01 and Izz = 0.5 > Ixx + Iyy. A
// thin rod (0, 1, 1) lies on the bound and is plausible.
TEST(BodyTreeTest, WarnsOfAnInertiaThatBreaksTheTriangleInequality) {
  auto warning = [](const char* moments) {
    const RobotModel robot = ParseUrdf(
        OneJointRobot("revolute", std::string(R"(<inertial><mass value="1"/><inertia )") + moments +
                                      R"( ixy="0" ixz="0" iyz="0"/></inertial>)"),
        "bad.urdf");
    return ImplausibleInertiaWarning(robot, 1);
  };
  EXPECT_EQ(warning(R"(ixx="0.01" iyy="0.01" izz="0.5")"),
            "bad.urdf:8: link[body].inertial.inertia: principal moments [0.01, 0.01, 0.5] kg m^2 "
            "break the triangle inequality (the largest exceeds the sum of the other two), which "
            "holds for every rigid body: Bullet simulates them as given; check the link's "
            "<inertia> (a typo, or a moment about another axis)");
  EXPECT_EQ(warning(R"(ixx="0" iyy="1" izz="1")"), "");
  EXPECT_EQ(warning(R"(ixx="1" iyy="1" izz="1")"), "");
  EXPECT_EQ(ImplausibleInertiaWarning(ParseUrdf(OneJointRobot("revolute", ""), "bad.urdf"), 1), "");
}

TEST(BodyTreeTest, RejectsNegativeMass) {
  const std::string message = ValidationError(OneJointRobot(
      "revolute",
      R"(<inertial><mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)"));
  // the line of the <link> element whose <inertial> is wrong
  EXPECT_NE(
      message.find("bad.urdf:8: link[body].inertial.mass: mass must be finite and >= 0, got -1"),
      std::string::npos)
      << message;
}

}  // namespace
}  // namespace lc3sim::sim
