#include "lc3sim/urdf/urdf.h"

#include <gtest/gtest.h>

#include "lc3sim/common/input_error.h"
#include "lc3sim/kinematics/chain.h"

namespace lc3sim::kinematics {
namespace {

using urdf::LoadUrdf;
using urdf::ParseUrdf;

constexpr const char* kTwoLinkUrdf = R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="upper">
    <inertial><mass value="2.0"/><origin xyz="0 0 0.25"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><cylinder radius="0.05" length="0.5"/></geometry>
      <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material></visual>
  </link>
  <link name="lower"/>
  <link name="tip"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="1.5" effort="10"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="lower"/><child link="tip"/><origin xyz="0 0 0.4"/>
  </joint>
</robot>
)";

TEST(UrdfTest, ParsesLinksJointsInertiaAndVisuals) {
  const RobotModel robot = ParseUrdf(kTwoLinkUrdf, "two_link.urdf");
  EXPECT_EQ(robot.name(), "two_link");
  ASSERT_EQ(robot.links().size(), 4u);
  EXPECT_EQ(robot.links()[robot.root_link()].name, "base");
  const Link& upper = robot.links()[robot.FindLink("upper")];
  ASSERT_TRUE(upper.inertial.has_value());
  EXPECT_DOUBLE_EQ(upper.inertial->mass, 2.0);
  EXPECT_DOUBLE_EQ(upper.inertial->X_LC.translation().z(), 0.25);
  ASSERT_EQ(upper.visuals.size(), 1u);
  EXPECT_EQ(upper.visuals[0].geometry.type, Geometry::Type::kCylinder);
  ASSERT_TRUE(upper.visuals[0].rgba.has_value());
  const Joint& shoulder = robot.joints()[robot.FindJoint("shoulder")];
  EXPECT_EQ(shoulder.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(shoulder.lower, -2.0);
  EXPECT_DOUBLE_EQ(shoulder.velocity, 1.5);
  EXPECT_EQ(shoulder.line, 12);
  const Joint& elbow = robot.joints()[robot.FindJoint("elbow")];
  EXPECT_EQ(elbow.type, JointType::kContinuous);
  EXPECT_TRUE(std::isinf(elbow.upper));
}

TEST(UrdfTest, ChainFoldsFixedJointsIntoTipOffset) {
  const RobotModel robot = ParseUrdf(kTwoLinkUrdf, "two_link.urdf");
  const ChainModel chain = MakeChain(robot, "base", "tip");
  ASSERT_EQ(chain.dof(), 2);
  EXPECT_EQ(chain.joints()[0].name, "shoulder");
  EXPECT_DOUBLE_EQ(chain.X_LT().translation().z(), 0.4);
  ChainData data(chain);
  ForwardKinematics(chain, Eigen::Vector2d(0.0, 0.0), data);
  EXPECT_NEAR(data.X_BT.translation().z(), 1.0, 1e-15);
  // Rotating the shoulder by π/2 about y swings the arm to +x.
  ForwardKinematics(chain, Eigen::Vector2d(M_PI / 2, 0.0), data);
  EXPECT_NEAR(data.X_BT.translation().x(), 0.9, 1e-15);
  EXPECT_NEAR(data.X_BT.translation().z(), 0.1, 1e-15);
}

void ExpectInputError(const std::function<void()>& load, const std::string& file, int line,
                      const std::string& text) {
  try {
    load();
    FAIL() << "expected an InputError containing '" << text << "'";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file) << error.what();
    if (line >= 0) {
      EXPECT_EQ(error.line(), line) << error.what();
    }
    EXPECT_NE(std::string(error.what()).find(text), std::string::npos) << error.what();
  }
}

TEST(UrdfTest, MissingFileNamesThePath) {
  ExpectInputError([] { LoadUrdf("/no/such/robot.urdf"); }, "/no/such/robot.urdf", 0,
                   "cannot open URDF file");
}

TEST(UrdfTest, MalformedXmlNamesTheLine) {
  const std::string broken = "<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n";
  ExpectInputError([&] { ParseUrdf(broken, "broken.urdf"); }, "broken.urdf", -1, "malformed XML");
}

TEST(UrdfTest, EmptyFileIsAnError) {
  ExpectInputError([] { ParseUrdf("  \n", "empty.urdf"); }, "empty.urdf", 0, "empty");
}

TEST(UrdfTest, ModelUrdfdomRejectsSaysWhy) {
  const std::string dangling =
      "<robot name=\"r\"><link name=\"a\"/>"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"missing\"/>"
      "<limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint></robot>";
  ExpectInputError([&] { ParseUrdf(dangling, "dangling.urdf"); }, "dangling.urdf", 0,
                   "urdfdom rejected the model");
}

TEST(UrdfTest, UnknownLinkListsTheLinks) {
  const RobotModel robot = ParseUrdf(kTwoLinkUrdf, "two_link.urdf");
  ExpectInputError([&] { MakeChain(robot, "base", "hand"); }, "two_link.urdf", 0,
                   "tip_link: unknown link 'hand' in robot 'two_link' (links: base, upper");
}

TEST(UrdfTest, TipThatDoesNotDescendFromBaseIsAnError) {
  const RobotModel robot = ParseUrdf(kTwoLinkUrdf, "two_link.urdf");
  ExpectInputError([&] { MakeChain(robot, "tip", "base"); }, "two_link.urdf", 0,
                   "does not descend from base link 'tip'");
}

TEST(UrdfTest, PrismaticJointInChainIsUnsupportedWithItsLine) {
  std::string urdf = kTwoLinkUrdf;
  urdf.replace(urdf.find("type=\"continuous\""), 17, "type=\"prismatic\"");
  urdf.replace(urdf.find("<axis xyz=\"0 1 0\"/>\n  </joint>\n  <joint name=\"tool\""), 19,
               "<axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/>");
  const RobotModel robot = ParseUrdf(urdf, "prismatic.urdf");
  ExpectInputError([&] { MakeChain(robot, "base", "tip"); }, "prismatic.urdf", 17,
                   "joint[elbow].type: unsupported joint type in chain base → tip, got prismatic");
}

}  // namespace
}  // namespace lc3sim::kinematics
