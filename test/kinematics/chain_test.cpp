// The geometric Jacobian against central finite differences of forward kinematics.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/urdf/urdf.h"
#include "support/invalid_argument_text.h"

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

// A chain mixing prismatic and revolute joints at skew axes and tilted origins, with a fixed
// joint between two moving ones (docs/kinematics.md, "Prismatic joints").
constexpr const char* kMixedUrdf = R"(<?xml version="1.0"?>
<robot name="mixed">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <link name="e"/><link name="tip"/>
  <joint name="slide_1" type="prismatic">
    <parent link="base"/><child link="a"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.3 -0.2 0.5"/><axis xyz="1 2 -0.5"/>
    <limit lower="-1" upper="1" velocity="0.5" effort="100"/>
  </joint>
  <joint name="turn_1" type="revolute">
    <parent link="a"/><child link="b"/>
    <origin xyz="0 0.2 0.4" rpy="-0.4 0.1 0.2"/><axis xyz="0 1 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="10"/>
  </joint>
  <joint name="weld" type="fixed">
    <parent link="b"/><child link="c"/><origin xyz="0.3 0 0.1" rpy="0.7 0 -0.3"/>
  </joint>
  <joint name="slide_2" type="prismatic">
    <parent link="c"/><child link="d"/>
    <origin xyz="0 0 0.2" rpy="0 0.6 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.5" upper="0.5" velocity="0.5" effort="100"/>
  </joint>
  <joint name="turn_2" type="continuous">
    <parent link="d"/><child link="e"/>
    <origin xyz="0.25 0.1 0" rpy="0.2 0.3 0.4"/><axis xyz="1 0 0"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="e"/><child link="tip"/><origin xyz="0.1 0.2 0.3" rpy="0.1 0.2 0.3"/>
  </joint>
</robot>
)";

TEST(ChainTest, PrismaticColumnsEqualFiniteDifferences) {
  const RobotModel robot = urdf::ParseUrdf(kMixedUrdf, "mixed.urdf");
  const ChainModel chain = MakeChain(robot, "base", "tip");
  ASSERT_EQ(chain.dof(), 4);
  EXPECT_EQ(chain.joints()[0].type, JointType::kPrismatic);
  EXPECT_EQ(chain.joints()[2].type, JointType::kPrismatic);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> value(-1.5, 1.5);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::VectorXd q(4);
    for (int i = 0; i < 4; ++i) q[i] = value(rng);
    worst = std::max(worst, MaxJacobianError(chain, q));
    // a prismatic column moves the tip along the joint's axis and turns nothing
    ChainData data(chain);
    ForwardKinematics(chain, q, data);
    ComputeJacobian(chain, data);
    for (int i : {0, 2}) {
      EXPECT_NEAR(data.J_BT_B.col(i).head<3>().norm(), 1.0, 1e-12);
      EXPECT_EQ(data.J_BT_B.col(i).tail<3>(), Eigen::Vector3d::Zero());
    }
  }
  EXPECT_LE(worst, 1e-6);
}

TEST(ChainTest, PrismaticForwardKinematicsEqualsTheLinkPosesOfTheWholeModel) {
  // The chain's FK and kinematics::ComputeLinkPoses (rendering, the kinematic engine) agree.
  const RobotModel robot = urdf::ParseUrdf(kMixedUrdf, "mixed.urdf");
  const ChainModel chain = MakeChain(robot, "base", "tip");
  const Eigen::Vector4d q(0.4, -0.7, -0.3, 1.1);
  std::vector<double> joint_positions(robot.joints().size(), 0.0);
  for (int i = 0; i < chain.dof(); ++i) joint_positions[chain.joints()[i].urdf_joint] = q[i];
  const auto X_RL = ComputeLinkPoses(robot, joint_positions);
  ChainData data(chain);
  ForwardKinematics(chain, q, data);
  const Eigen::Isometry3d& expected = X_RL[robot.FindLink("tip")];
  EXPECT_LT((data.X_BT.matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14);
  // moving slide_1 by 0.25 m moves the tip by 0.25 m along its axis in the base frame
  Eigen::Vector4d moved = q;
  moved[0] += 0.25;
  ChainData shifted(chain);
  ForwardKinematics(chain, moved, shifted);
  const Eigen::Vector3d axis =
      robot.joints()[robot.FindJoint("slide_1")].X_PJ.linear() * chain.joints()[0].axis;
  EXPECT_LT((shifted.X_BT.translation() - data.X_BT.translation() - 0.25 * axis).norm(), 1e-14);
}

// A planar chain of `n` revolute joints about z, 0.5 m links along x, built in code.
ChainModel PlanarChain(int n) {
  std::vector<ChainJoint> joints(n);
  for (int i = 0; i < n; ++i) {
    joints[i].name = "joint" + std::to_string(i);
    if (i > 0) joints[i].X_PJ.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  }
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  X_LT.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  return ChainModel("base", "tip", joints, X_LT);
}

using test::InvalidArgumentMessage;

TEST(ChainTest, ForwardKinematicsRefusesAChainDataOfAnotherChain) {
  // A ChainData of a 2-joint chain used with a 6-joint one wrote past the end of X_BJ.
  const ChainModel six = PlanarChain(6);
  ChainData small(PlanarChain(2));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const std::string message = InvalidArgumentMessage([&] { ForwardKinematics(six, q, small); });
  EXPECT_NE(message.find("ForwardKinematics"), std::string::npos) << message;
  EXPECT_NE(message.find("has 2 entries, expected 6"), std::string::npos) << message;
  const std::string jacobian = InvalidArgumentMessage([&] { ComputeJacobian(six, small); });
  EXPECT_NE(jacobian.find("ComputeJacobian"), std::string::npos) << jacobian;
  EXPECT_NE(jacobian.find("has 2 entries, expected 6"), std::string::npos) << jacobian;
}

TEST(ChainTest, ForwardKinematicsRefusesAJointVectorOfTheWrongSize) {
  // A 3-vector q for 6 joints was read past its end, and gave a pose of garbage.
  const ChainModel six = PlanarChain(6);
  ChainData data(six);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  const std::string message = InvalidArgumentMessage([&] { ForwardKinematics(six, q, data); });
  EXPECT_NE(message.find("ForwardKinematics: q has 3 entries, expected 6"), std::string::npos)
      << message;
  // the right sizes still work
  EXPECT_NO_THROW(ForwardKinematics(six, Eigen::VectorXd::Zero(6), data));
  EXPECT_NO_THROW(ComputeJacobian(six, data));
  EXPECT_NEAR(data.X_BT.translation().x(), 3.0, 1e-15);
}

// The message of ChainModel's constructor for joint 1 of PlanarChain(2) changed by `edit`.
template <typename Edit>
std::string ChainModelMessage(Edit edit) {
  std::vector<ChainJoint> joints = PlanarChain(2).joints();
  joints[1].name = "elbow";
  edit(joints[1]);
  return InvalidArgumentMessage(
      [&] { ChainModel("base", "tip", joints, Eigen::Isometry3d::Identity()); });
}

TEST(ChainTest, ChainModelRefusesAnAxisThatIsNotAUnitVector) {
  // An axis of length 2 gave a non-orthonormal FK "rotation", a zero axis a singular one.
  const std::string long_axis = ChainModelMessage([](ChainJoint& j) { j.axis = {0, 0, 2}; });
  EXPECT_NE(long_axis.find("joint 1 (elbow): axis (0, 0, 2) has norm 2, not 1: normalise it"),
            std::string::npos)
      << long_axis;
  const std::string zero = ChainModelMessage([](ChainJoint& j) { j.axis.setZero(); });
  EXPECT_NE(zero.find("joint 1 (elbow): axis (0, 0, 0) is zero"), std::string::npos) << zero;
  const std::string nan = ChainModelMessage(
      [](ChainJoint& j) { j.axis.x() = std::numeric_limits<double>::quiet_NaN(); });
  EXPECT_NE(nan.find("joint 1 (elbow): axis (nan, 0, 1) is not finite"), std::string::npos) << nan;
  const std::string off = ChainModelMessage([](ChainJoint& j) { j.axis = {0, 0, 1 + 1e-8}; });
  EXPECT_NE(off.find("normalise it"), std::string::npos) << off;
  // within 1e-9 of unit length, as a normalised URDF axis is: accepted
  EXPECT_EQ(
      ChainModelMessage([](ChainJoint& j) { j.axis = Eigen::Vector3d(1, 2, 3).normalized(); }), "");
  EXPECT_EQ(ChainModelMessage([](ChainJoint& j) { j.axis = {0, 0, 1 + 1e-12}; }), "");
}

TEST(ChainTest, ChainModelRefusesJointTypesThatDoNotMove) {
  // A kFixed joint was counted as a DOF and moved like a revolute one.
  for (JointType type : {JointType::kFixed, JointType::kFloating, JointType::kPlanar}) {
    const std::string message = ChainModelMessage([&](ChainJoint& j) { j.type = type; });
    EXPECT_NE(message.find(std::string("joint 1 (elbow): type ") + ToString(type) +
                           " is not a moving joint"),
              std::string::npos)
        << message;
  }
  for (JointType type : {JointType::kRevolute, JointType::kContinuous, JointType::kPrismatic}) {
    EXPECT_EQ(ChainModelMessage([&](ChainJoint& j) { j.type = type; }), "") << ToString(type);
  }
}

TEST(ChainTest, UrdfChainsWithUnnormalisedAxesStillLoad) {
  // The URDF's axis is normalised when it is read, so MakeChain's ChainModel takes it.
  const RobotModel robot = urdf::ParseUrdf(kMixedUrdf, "mixed.urdf");
  const ChainModel chain = MakeChain(robot, "base", "tip");
  for (const ChainJoint& joint : chain.joints()) EXPECT_NEAR(joint.axis.norm(), 1.0, 1e-15);
  for (const char* robot_name : {"ur10", "panda"}) {
    const char* tip = std::string(robot_name) == "ur10" ? "tool0" : "panda_link8";
    const char* base = std::string(robot_name) == "ur10" ? "base_link" : "panda_link0";
    EXPECT_NO_THROW(scenario::LoadChain(robot_name, base, tip)) << robot_name;
  }
}

TEST(ChainTest, CheckLimitsRefusesPositionLimitsNoStateSatisfies) {
  // q_min = q_max = +inf passed (min ≤ max): paper LC³ was then infeasible on every step.
  const ChainModel chain = PlanarChain(3);
  JointLimits limits = LimitsFromChain(chain);
  limits.ddq_min.setConstant(-5.0);
  limits.ddq_max.setConstant(5.0);
  ASSERT_EQ(CheckLimits(limits, chain), "");
  const double inf = std::numeric_limits<double>::infinity();
  JointLimits high = limits;
  high.q_min[1] = high.q_max[1] = inf;
  EXPECT_EQ(CheckLimits(high, chain), "joint 1 (joint1): q_min is +inf: no position is ≥ it");
  JointLimits low = limits;
  low.q_min[2] = low.q_max[2] = -inf;
  EXPECT_EQ(CheckLimits(low, chain), "joint 2 (joint2): q_max is -inf: no position is ≤ it");
  // a continuous joint's ±inf is no limit, and still accepted
  JointLimits continuous = limits;
  continuous.q_min[0] = -inf;
  continuous.q_max[0] = inf;
  EXPECT_EQ(CheckLimits(continuous, chain), "");
}

}  // namespace
}  // namespace lc3sim::kinematics
