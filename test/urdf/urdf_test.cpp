#include "lc3sim/urdf/urdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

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

TEST(UrdfTest, ModelUrdfdomRejectsSaysWhyAtTheElementItNames) {
  const std::string dangling =
      "<robot name=\"r\">\n<link name=\"a\"/>\n"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"missing\"/>"
      "<limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/></joint></robot>";
  ExpectInputError([&] { ParseUrdf(dangling, "dangling.urdf"); }, "dangling.urdf", 3,
                   "joint[j]: urdfdom rejected the model: Failed to build tree: child link "
                   "[missing] of joint [j] not found");
  const std::string no_limit =
      "<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n"
      "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "</robot>";
  ExpectInputError([&] { ParseUrdf(no_limit, "no_limit.urdf"); }, "no_limit.urdf", 4,
                   "joint[j]: urdfdom rejected the model: Joint [j] is of type REVOLUTE but it "
                   "does not specify limits");
}

// urdfdom logs an error and returns a model without the part it could not read (a
// collision dropped, an inertia left at zero): that is refused, at the link's line.
TEST(UrdfTest, APartUrdfdomWouldDropIsAnErrorAtItsLink) {
  const std::string cylinder =
      "<robot name=\"r\">\n<link name=\"a\">\n"
      "  <collision><geometry><cylinder radius=\"0.1\"/></geometry></collision>\n</link>\n"
      "</robot>";
  ExpectInputError([&] { ParseUrdf(cylinder, "cylinder.urdf"); }, "cylinder.urdf", 2,
                   "link[a]: urdfdom could not read part of the model (and would drop it): "
                   "Cylinder shape must have both length and radius attributes");
  const std::string inertia =
      "<robot name=\"r\">\n\n<link name=\"a\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"x\" iyz=\"0\" izz=\"1\"/></inertial>"
      "</link>\n</robot>";
  ExpectInputError([&] { ParseUrdf(inertia, "inertia.urdf"); }, "inertia.urdf", 3,
                   "link[a]: urdfdom could not read part of the model (and would drop it): "
                   "Inertial: inertia element iyy is not a valid double");
}

// kTwoLinkUrdf with the first `from` replaced by `to`.
std::string TwoLinkEdited(const std::string& from, const std::string& to) {
  std::string xml = kTwoLinkUrdf;
  xml.replace(xml.find(from), from.size(), to);
  return xml;
}

// urdfdom skips an element it does not know and reads the first of two: a joint's <orgin>
// lost its offset (the tool 0.2 m lower), a second <mass> or <parent> was dropped, silently.
TEST(UrdfTest, AMisspelledOrRepeatedElementIsAnErrorAtItsLine) {
  ExpectInputError(
      [&] {
        ParseUrdf(TwoLinkEdited("<origin xyz=\"0 0 0.1\"", "<orgin xyz=\"0 0 0.1\""), "typo.urdf");
      },
      "typo.urdf", 14,
      "joint[shoulder].orgin: unknown element <orgin>: did you mean <origin>? (urdfdom would "
      "skip it, and the joint would go without it)");
  ExpectInputError(
      [&] {
        ParseUrdf(
            TwoLinkEdited("<mass value=\"2.0\"/>", "<mass value=\"2.0\"/><mass value=\"200\"/>"),
            "mass.urdf");
      },
      "mass.urdf", 5,
      "link[upper].inertial.mass: written twice (also on line 5): urdfdom reads the first and "
      "drops this one; write it once");
  ExpectInputError(
      [&] {
        ParseUrdf(TwoLinkEdited("<parent link=\"base\"/>",
                                "<parent link=\"base\"/><parent link=\"tip\"/>"),
                  "parent.urdf");
      },
      "parent.urdf", 13, "joint[shoulder].parent: written twice");
  // an element of an extension (pybullet's <contact>, a namespaced one) is no typo
  EXPECT_NO_THROW(ParseUrdf(TwoLinkEdited("<link name=\"lower\"/>",
                                          "<link name=\"lower\"><contact><lateral_friction "
                                          "value=\"1\"/></contact><drake:x/></link>"),
                            "extension.urdf"));
}

// urdfdom takes any number as a size; a negative cylinder radius was drawn inside out.
TEST(UrdfTest, ANegativeShapeSizeIsAnErrorAtItsLink) {
  ExpectInputError(
      [&] { ParseUrdf(TwoLinkEdited("radius=\"0.05\"", "radius=\"-0.05\""), "radius.urdf"); },
      "radius.urdf", 4,
      "link[upper].visual[0].geometry.cylinder.radius: a size must be finite and >= 0 [m], got "
      "-0.05");
  ExpectInputError(
      [&] {
        ParseUrdf(TwoLinkEdited("<link name=\"tip\"/>",
                                "<link name=\"tip\"><collision><geometry><box size=\"0.1 -0.2 "
                                "0.1\"/></geometry></collision></link>"),
                  "box.urdf");
      },
      "box.urdf", 11,
      "link[tip].collision[0].geometry.box.size: a size must be finite and >= 0 [m], got -0.2");
  EXPECT_NO_THROW(ParseUrdf(TwoLinkEdited("radius=\"0.05\"", "radius=\"0\""),
                            "zero.urdf"));  // drawn as nothing
}

// urdfdom names these without a line ("Two root links found", "joint 'j3' is not unique").
TEST(UrdfTest, ASecondRootOrANameWrittenTwiceIsNamedWithItsLine) {
  ExpectInputError(
      [&] {
        ParseUrdf(
            TwoLinkEdited("<link name=\"tip\"/>", "<link name=\"tip\"/><link name=\"spare\"/>"),
            "root.urdf");
      },
      "root.urdf", 11,
      "link[spare]: a second root: no joint has it as its child, and link 'base' (line 3) is the "
      "root already");
  ExpectInputError(
      [&] {
        ParseUrdf(TwoLinkEdited("<link name=\"tip\"/>", "<link name=\"upper\"/>"), "twice.urdf");
      },
      "twice.urdf", 11,
      "link[upper]: a second link named 'upper' (the first is on line 4): names must be unique");
  ExpectInputError(
      [&] { ParseUrdf(TwoLinkEdited("name=\"elbow\"", "name=\"shoulder\""), "joint.urdf"); },
      "joint.urdf", 17, "joint[shoulder]: a second joint named 'shoulder'");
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

TEST(UrdfTest, PrismaticJointInChainIsSupported) {
  std::string urdf = kTwoLinkUrdf;
  urdf.replace(urdf.find("type=\"continuous\""), 17, "type=\"prismatic\"");
  urdf.replace(urdf.find("<axis xyz=\"0 1 0\"/>\n  </joint>\n  <joint name=\"tool\""), 19,
               "<axis xyz=\"0 0 1\"/><limit lower=\"0\" upper=\"1\" velocity=\"1\" effort=\"1\"/>");
  const RobotModel robot = ParseUrdf(urdf, "prismatic.urdf");
  const ChainModel chain = MakeChain(robot, "base", "tip");
  ASSERT_EQ(chain.dof(), 2);
  EXPECT_EQ(chain.joints()[1].type, JointType::kPrismatic);
  ChainData data(chain);
  ForwardKinematics(chain, Eigen::Vector2d(0.0, 0.3), data);  // the elbow slides 0.3 m up
  EXPECT_NEAR(data.X_BT.translation().z(), 1.3, 1e-15);
}

TEST(UrdfTest, UnsupportedJointTypeInChainNamesItsLine) {
  std::string urdf = kTwoLinkUrdf;
  urdf.replace(urdf.find("type=\"continuous\""), 17, "type=\"planar\"");
  const RobotModel robot = ParseUrdf(urdf, "planar.urdf");
  ExpectInputError([&] { MakeChain(robot, "base", "tip"); }, "planar.urdf", 17,
                   "joint[elbow].type: unsupported joint type in chain base → tip, got planar "
                   "(supported: revolute, continuous, prismatic, fixed)");
}

// kTwoLinkUrdf with the shoulder's <limit> (line 15) replaced.
std::string WithShoulderLimit(const std::string& limit) {
  std::string urdf = kTwoLinkUrdf;
  const std::string old = "<limit lower=\"-2\" upper=\"2\" velocity=\"1.5\" effort=\"10\"/>";
  urdf.replace(urdf.find(old), old.size(), limit);
  return urdf;
}

TEST(UrdfTest, NonPositiveVelocityLimitInAChainIsAnErrorWithTheUrdfLine) {
  for (const char* velocity : {"0", "-1.5"}) {
    const RobotModel robot =
        ParseUrdf(WithShoulderLimit(std::string("<limit lower=\"-2\" upper=\"2\" velocity=\"") +
                                    velocity + "\" effort=\"10\"/>"),
                  "slow.urdf");
    ExpectInputError([&] { MakeChain(robot, "base", "tip"); }, "slow.urdf", 12,
                     std::string("slow.urdf:12: joint[shoulder].limit.velocity: joint 'shoulder' "
                                 "(slow.urdf:12): the URDF velocity limit must be > 0, got ") +
                         velocity);
  }
}

TEST(UrdfTest, NegativeEffortAndInvertedPositionLimitsAreErrorsWithTheUrdfLine) {
  const RobotModel weak =
      ParseUrdf(WithShoulderLimit("<limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"-3\"/>"),
                "weak.urdf");
  ExpectInputError([&] { MakeChain(weak, "base", "tip"); }, "weak.urdf", 12,
                   "joint[shoulder].limit.effort: joint 'shoulder' (weak.urdf:12): the URDF effort "
                   "limit must be ≥ 0 (0: unlimited), got -3");
  const RobotModel inverted =
      ParseUrdf(WithShoulderLimit("<limit lower=\"2\" upper=\"-2\" velocity=\"1\" effort=\"3\"/>"),
                "inverted.urdf");
  ExpectInputError([&] { MakeChain(inverted, "base", "tip"); }, "inverted.urdf", 12,
                   "joint[shoulder].limit.lower: joint 'shoulder' (inverted.urdf:12): the URDF "
                   "position limits need lower ≤ upper, got lower 2 > upper -2");
}

TEST(UrdfTest, ZeroEffortReadsAsUnlimited) {
  const RobotModel robot =
      ParseUrdf(WithShoulderLimit("<limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"0\"/>"),
                "free.urdf");
  EXPECT_TRUE(std::isinf(robot.joints()[robot.FindJoint("shoulder")].effort));
  EXPECT_EQ(MakeChain(robot, "base", "tip").dof(), 2);  // allowed: a warning in scenarios
}

constexpr const char* kMimicUrdf = R"(<?xml version="1.0"?>
<robot name="gripper">
  <link name="base"/><link name="left"/><link name="right"/>
  <joint name="finger_left" type="prismatic">
    <parent link="base"/><child link="left"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/>
  </joint>
  <joint name="finger_right" type="prismatic">
    <parent link="base"/><child link="right"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>
</robot>
)";

TEST(UrdfTest, MimicFollowerIsReadAndRefusedInAChainWithItsLine) {
  const RobotModel robot = ParseUrdf(kMimicUrdf, "gripper.urdf");
  const Joint& follower = robot.joints()[robot.FindJoint("finger_right")];
  EXPECT_EQ(follower.mimic_joint, "finger_left");
  EXPECT_EQ(follower.mimic_multiplier, 1.0);
  EXPECT_TRUE(robot.joints()[robot.FindJoint("finger_left")].mimic_joint.empty());
  // the leader alone is an ordinary chain; the follower is refused, naming its line
  EXPECT_EQ(MakeChain(robot, "base", "left").dof(), 1);
  ExpectInputError([&] { MakeChain(robot, "base", "right"); }, "gripper.urdf", 8,
                   "joint[finger_right].mimic: joint 'finger_right' (gripper.urdf:8) mimics joint "
                   "'finger_left': lc3sim does not simulate coupled joints in a controlled chain");
}

// --- xacro ----------------------------------------------------------------------------------

namespace fs = std::filesystem;

// Sets an environment variable for one scope.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) {
    const char* old = std::getenv("PATH");
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() {
    if (had_)
      setenv("PATH", old_.c_str(), 1);
    else
      unsetenv("PATH");
  }

 private:
  bool had_ = false;
  std::string old_;
};

fs::path FreshFolder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void WriteExecutable(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  fs::permissions(path, fs::perms::owner_all);
}

// kTwoLinkUrdf with the tool offset written as a xacro property.
std::string TwoLinkXacro() {
  std::string text = kTwoLinkUrdf;
  text.replace(text.find("<origin xyz=\"0 0 0.4\"/>"), 23, "<origin xyz=\"0 0 ${tool_length}\"/>");
  return text;
}

TEST(UrdfTest, XacroWithoutXacroOnPathSaysWhichCommandToRun) {
  const fs::path folder = FreshFolder("xacro_missing");
  const std::string xacro = (folder / "robot.urdf.xacro").string();
  std::ofstream(xacro) << TwoLinkXacro();
  const ScopedPath path((folder / "empty_bin").string());
  ExpectInputError([&] { LoadUrdf(xacro); }, xacro, 0,
                   "model: a .xacro description needs the xacro program, and none is on PATH");
  ExpectInputError([&] { LoadUrdf(xacro); }, xacro, 0, "`xacro " + xacro + " > " + "robot.urdf`");
}

// A xacro that never returns hung validate and run for good.
TEST(UrdfTest, AXacroThatDoesNotFinishIsStoppedAndNamed) {
  const fs::path folder = FreshFolder("xacro_blocked");
  fs::create_directories(folder / "bin");
  WriteExecutable(folder / "bin/xacro", "#!/bin/sh\nexec sleep 30\n");
  const std::string xacro = (folder / "robot.urdf.xacro").string();
  std::ofstream(xacro) << TwoLinkXacro();
  const ScopedPath path((folder / "bin").string() + ":" + std::getenv("PATH"));
  ::setenv("LC3SIM_XACRO_TIMEOUT_S", "1", 1);
  ExpectInputError([&] { LoadUrdf(xacro); }, xacro, 0,
                   "failed (did not finish within 1 s (LC3SIM_XACRO_TIMEOUT_S), and was stopped)");
  ::unsetenv("LC3SIM_XACRO_TIMEOUT_S");
}

TEST(UrdfTest, XacroOnPathIsRunWithTheFileAndItsOutputParsed) {
  // A stand-in for ROS's xacro that keeps its command-line contract: `xacro FILE`, the URDF
  // on standard output, exit status 0; here it expands the one property by sed.
  const fs::path folder = FreshFolder("xacro_present");
  fs::create_directories(folder / "bin");
  WriteExecutable(folder / "bin/xacro",
                  "#!/bin/sh\n"
                  "[ \"$#\" = 1 ] || { echo \"xacro: expected one file, got $#\" >&2; exit 7; }\n"
                  "exec sed -e 's/${tool_length}/0.25/' \"$1\"\n");
  const std::string xacro = (folder / "robot.urdf.xacro").string();
  std::ofstream(xacro) << TwoLinkXacro();
  const ScopedPath path((folder / "bin").string() + ":" + std::getenv("PATH"));
  const RobotModel robot = LoadUrdf(xacro);
  EXPECT_EQ(robot.source(), xacro);  // meshes and limits.yaml resolve beside the .xacro
  const ChainModel chain = MakeChain(robot, "base", "tip");
  EXPECT_DOUBLE_EQ(chain.X_LT().translation().z(), 0.25);
}

TEST(UrdfTest, XacroThatFailsReportsItsExitStatusAndMessage) {
  const fs::path folder = FreshFolder("xacro_failing");
  fs::create_directories(folder / "bin");
  WriteExecutable(folder / "bin/xacro",
                  "#!/bin/sh\necho \"name 'tool_length' is not defined\" >&2\nexit 2\n");
  const std::string xacro = (folder / "robot.urdf.xacro").string();
  std::ofstream(xacro) << TwoLinkXacro();
  const ScopedPath path((folder / "bin").string() + ":" + std::getenv("PATH"));
  ExpectInputError([&] { LoadUrdf(xacro); }, xacro, 0,
                   "failed (exit status 2): name 'tool_length' is not defined");
}

}  // namespace
}  // namespace lc3sim::kinematics
