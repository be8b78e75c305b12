// The project's Franka Emika Panda (robots/panda): its URDF against Franka's published
// modified-DH table and limits, and its inertials against the rule its header states.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/urdf/urdf.h"

namespace lc3sim::kinematics {
namespace {

constexpr int kDof = 7;
constexpr double kTolerance = 1e-12;  // [m] and [rad]

// Franka's modified (Craig) DH table, one row per joint: a [m], d [m], α [rad]; then the
// flange, d = 0.107 m.
constexpr double kA[kDof] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
constexpr double kD[kDof] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
constexpr double kAlpha[kDof] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
constexpr double kFlangeD = 0.107;

// Franka's "Robot and interface specifications".
const double kQMin[kDof] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
const double kQMax[kDof] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
const double kDqMax[kDof] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
const double kDdqMax[kDof] = {15, 7.5, 10, 12.5, 15, 20, 20};
const double kTorque[kDof] = {87, 87, 87, 87, 12, 12, 12};
constexpr double kArmMass = 18.0;  // [kg], the published weight, carried by panda_link1..7

// Frames 1..7 and the flange of the modified-DH chain: frame i in frame i−1 is
// Rx(α) Tx(a) Rz(q_i) Tz(d), in Craig's order.
std::vector<Eigen::Isometry3d> DhFrames(const Eigen::VectorXd& q) {
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kDof; ++i) {
    T = T * Eigen::AngleAxisd(kAlpha[i], Eigen::Vector3d::UnitX()) *
        Eigen::Translation3d(kA[i], 0, 0) * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(0, 0, kD[i]);
    frames.push_back(T);
  }
  frames.push_back(T * Eigen::Translation3d(0, 0, kFlangeD));
  return frames;
}

double PoseError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.translation() - b.translation()).norm(),
                  Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
}

scenario::LoadedChain LoadPanda() {
  return scenario::LoadChain("panda", "panda_link0", "panda_link8");
}

Eigen::VectorXd RandomConfigurationWithinLimits(std::mt19937_64& rng) {
  Eigen::VectorXd q(kDof);
  for (int i = 0; i < kDof; ++i)
    q[i] = std::uniform_real_distribution<double>(kQMin[i], kQMax[i])(rng);
  return q;
}

TEST(PandaModelTest, EveryLinkFrameEqualsTheModifiedDhProductOfFrankasTable) {
  const scenario::LoadedChain panda = LoadPanda();
  ASSERT_EQ(panda.chain.dof(), kDof);
  ChainData data(panda.chain);
  std::mt19937_64 rng(23);
  double worst_flange = 0.0, worst_joint = 0.0;
  for (int sample = 0; sample < 2000; ++sample) {
    const Eigen::VectorXd q = RandomConfigurationWithinLimits(rng);
    ForwardKinematics(panda.chain, q, data);
    const std::vector<Eigen::Isometry3d> dh = DhFrames(q);
    for (int i = 0; i < kDof; ++i)
      worst_joint = std::max(worst_joint, PoseError(data.X_BJ[i], dh[i]));
    worst_flange = std::max(worst_flange, PoseError(data.X_BT, dh[kDof]));
  }
  EXPECT_LE(worst_flange, kTolerance);
  EXPECT_LE(worst_joint, kTolerance);
}

TEST(PandaModelTest, AtZeroTheArmStandsUpAndTheFlangePointsDownAtA7AndD1PlusD3PlusD5MinusDFlange) {
  const scenario::LoadedChain panda = LoadPanda();
  ChainData data(panda.chain);
  ForwardKinematics(panda.chain, Eigen::VectorXd::Zero(kDof), data);
  // x = a7 = 0.088; z = 0.333 + 0.316 + 0.384 − 0.107 = 0.926; z_flange = −z_base.
  EXPECT_LE((data.X_BT.translation() - Eigen::Vector3d(0.088, 0.0, 0.926)).norm(), kTolerance);
  EXPECT_LE((data.X_BT.linear() - Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()).norm(),
            kTolerance);
}

TEST(PandaModelTest, LimitsAreFrankasPublishedValues) {
  const scenario::LoadedChain panda = LoadPanda();
  ASSERT_EQ(panda.limits.size(), kDof);
  for (int i = 0; i < kDof; ++i) {
    EXPECT_EQ(panda.chain.joints()[i].name, "panda_joint" + std::to_string(i + 1));
    EXPECT_DOUBLE_EQ(panda.limits.q_min[i], kQMin[i]) << i;
    EXPECT_DOUBLE_EQ(panda.limits.q_max[i], kQMax[i]) << i;
    EXPECT_DOUBLE_EQ(panda.limits.dq_max[i], kDqMax[i]) << i;
    EXPECT_DOUBLE_EQ(panda.limits.dq_min[i], -kDqMax[i]) << i;
    EXPECT_DOUBLE_EQ(panda.limits.ddq_max[i], kDdqMax[i]) << i;
    EXPECT_DOUBLE_EQ(panda.limits.ddq_min[i], -kDdqMax[i]) << i;
    EXPECT_DOUBLE_EQ(panda.limits.effort[i], kTorque[i]) << i;
  }
  EXPECT_EQ(CheckLimits(panda.limits, panda.chain), "");
}

// --- inertials --------------------------------------------------------------------------

// Mass properties of one solid primitive of unit density, in the link frame.
struct MassProperties {
  double mass = 0.0;                                 // [kg]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // Σ m c [kg·m]
  Eigen::Matrix3d I_L = Eigen::Matrix3d::Zero();     // about the link origin [kg·m²]
  void Add(const Shape& shape) {
    const Geometry& g = shape.geometry;
    double m = 0.0;
    Eigen::Vector3d moments;  // principal moments per unit mass, about the centre, in G
    if (g.type == Geometry::Type::kCylinder) {
      m = M_PI * g.radius * g.radius * g.length;
      const double side = (3 * g.radius * g.radius + g.length * g.length) / 12;
      moments = Eigen::Vector3d(side, side, g.radius * g.radius / 2);
    } else {
      ASSERT_EQ(g.type, Geometry::Type::kBox);
      const Eigen::Vector3d s = g.box_size.cwiseAbs2();
      m = g.box_size.prod();
      moments = Eigen::Vector3d(s.y() + s.z(), s.x() + s.z(), s.x() + s.y()) / 12;
    }
    const Eigen::Matrix3d R = shape.X_LG.linear();
    const Eigen::Vector3d c = shape.X_LG.translation();
    mass += m;
    moment += m * c;
    I_L += m * (R * moments.asDiagonal() * R.transpose() +
                c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

TEST(PandaModelTest,
     InertialsAreTheCollisionPrimitivesAtOneDensityWithTheMovingLinksWeighingTheArm) {
  const RobotModel panda = urdf::LoadUrdf(scenario::ResolveUrdfPath("panda"));
  std::vector<MassProperties> links(panda.links().size());
  double moving_volume = 0.0, moving_mass = 0.0;
  for (size_t k = 0; k < panda.links().size(); ++k) {
    for (const Shape& shape : panda.links()[k].collisions) links[k].Add(shape);
    if (panda.links()[k].parent_joint >= 0 && panda.links()[k].inertial) {
      moving_volume += links[k].mass;
      moving_mass += panda.links()[k].inertial->mass;
    }
  }
  EXPECT_NEAR(moving_mass, kArmMass, 1e-6);
  const double density = kArmMass / moving_volume;  // [kg/m³]
  int checked = 0;
  for (size_t k = 0; k < panda.links().size(); ++k) {
    const Link& link = panda.links()[k];
    ASSERT_EQ(link.inertial.has_value(), !link.collisions.empty()) << link.name;
    if (!link.inertial) continue;
    const double mass = density * links[k].mass;
    const Eigen::Vector3d c = links[k].moment / links[k].mass;
    // the URDF tensor, moved from its centre of mass to the link origin
    const Eigen::Matrix3d R = link.inertial->X_LC.linear();
    const Eigen::Vector3d p = link.inertial->X_LC.translation();
    const Eigen::Matrix3d I_L =
        R * link.inertial->I_C * R.transpose() +
        link.inertial->mass * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    EXPECT_NEAR(link.inertial->mass, mass, 1e-8 * mass) << link.name;
    EXPECT_LE((p - c).norm(), 1e-9) << link.name;
    EXPECT_LE((I_L - density * links[k].I_L).norm(), 1e-8 * I_L.norm()) << link.name;
    ++checked;
  }
  EXPECT_EQ(checked, 8);  // panda_link0..7; panda_link8 is a bare frame
}

// What each moving joint j carries at joint positions `q` (per URDF joint): its static
// gravity torque τ_j = a_j · Σ_k (c_k − p_j) × m_k g and its composite inertia
// I_j = Σ_k a_jᵀ I_k a_j + m_k |a_j × (c_k − p_j)|², over the links k beyond j.
struct JointLoads {
  std::vector<double> gravity;  // [N·m]
  std::vector<double> inertia;  // [kg·m²]
};

JointLoads ComputeJointLoads(const RobotModel& robot, const std::vector<double>& q) {
  const std::vector<Eigen::Isometry3d> X_RL = ComputeLinkPoses(robot, q);
  const Eigen::Vector3d g(0, 0, -9.81);
  JointLoads loads{std::vector<double>(robot.joints().size(), 0.0),
                   std::vector<double>(robot.joints().size(), 0.0)};
  for (size_t k = 0; k < robot.links().size(); ++k) {
    const Link& link = robot.links()[k];
    if (!link.inertial) continue;
    const Eigen::Isometry3d X_RC = X_RL[k] * link.inertial->X_LC;
    const Eigen::Matrix3d I_R = X_RC.linear() * link.inertial->I_C * X_RC.linear().transpose();
    for (int j = link.parent_joint; j >= 0;
         j = robot.links()[robot.joints()[j].parent_link].parent_joint) {
      const Joint& joint = robot.joints()[j];
      if (joint.type == JointType::kFixed) continue;
      const Eigen::Isometry3d& X_RJ = X_RL[joint.child_link];  // a link's frame is its joint's
      const Eigen::Vector3d axis = X_RJ.linear() * joint.axis,
                            arm = X_RC.translation() - X_RJ.translation();
      loads.gravity[j] += axis.dot(arm.cross(link.inertial->mass * g));
      loads.inertia[j] +=
          axis.dot(I_R * axis) + link.inertial->mass * axis.cross(arm).squaredNorm();
    }
  }
  return loads;
}

// As the limits file says: anywhere within the position limits, each motor holds the arm
// against gravity and still has the torque to accelerate what it carries at its published
// acceleration limit (one joint at a time; coupling and velocity terms left out).
TEST(PandaModelTest, MotorsHoldTheArmAndReachTheAccelerationLimitsAgainstGravityEverywhere) {
  const RobotModel panda = urdf::LoadUrdf(scenario::ResolveUrdfPath("panda"));
  std::mt19937_64 rng(29);
  std::vector<int> joint(kDof);
  for (int i = 0; i < kDof; ++i) joint[i] = panda.FindJoint("panda_joint" + std::to_string(i + 1));
  std::vector<double> q(panda.joints().size(), 0.0), gravity(kDof, 0.0), needed(kDof, 0.0);
  for (int sample = 0; sample < 20000; ++sample) {
    const Eigen::VectorXd values = RandomConfigurationWithinLimits(rng);
    for (int i = 0; i < kDof; ++i) q[joint[i]] = values[i];
    const JointLoads loads = ComputeJointLoads(panda, q);
    for (int i = 0; i < kDof; ++i) {
      const double torque = std::abs(loads.gravity[joint[i]]);
      gravity[i] = std::max(gravity[i], torque);
      needed[i] = std::max(needed[i], torque + loads.inertia[joint[i]] * kDdqMax[i]);
    }
  }
  for (int i = 0; i < kDof; ++i) {
    std::cout << "panda_joint" << i + 1 << ": largest gravity torque " << gravity[i]
              << " N m, with the acceleration limit " << needed[i] << " N m, effort " << kTorque[i]
              << " N m\n";
    EXPECT_LT(needed[i], panda.joints()[joint[i]].effort) << "panda_joint" << i + 1;
  }
  EXPECT_GT(gravity[1], 30.0);  // the shoulder does carry the arm
}

}  // namespace
}  // namespace lc3sim::kinematics
