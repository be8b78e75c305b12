#include "lc3sim/sim/body_tree.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/engines.h"

namespace lc3sim::sim {
namespace {

using internal::ThrowModelError;
using kinematics::JointType;
using kinematics::RobotModel;

std::string Format(const Eigen::Vector3d& v) {
  std::ostringstream out;
  out.precision(6);
  out << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return out.str();
}

std::string Format(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

bool IsExactlyDiagonal(const Eigen::Matrix3d& m) {
  return m(0, 1) == 0.0 && m(0, 2) == 0.0 && m(1, 2) == 0.0 && m(1, 0) == 0.0 && m(2, 0) == 0.0 &&
         m(2, 1) == 0.0;
}

// Combines the inertials of `body.links` (frames X_AL in the anchor frame A) and writes
// mass, principal moments and X_AB.
void ComputeMassProperties(const RobotModel& robot, const std::vector<Eigen::Isometry3d>& X_AL,
                           MergedBody& body) {
  const auto& links = robot.links();
  // total mass and centre of mass c in A
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (int link : body.links) {
    if (!links[link].inertial) continue;
    const auto& inertial = *links[link].inertial;
    mass += inertial.mass;
    moment += inertial.mass * (X_AL[link] * inertial.X_LC).translation();
  }
  const Eigen::Vector3d c = mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero();

  // inertia about c in A: rotate each tensor into A, then parallel-axis shift
  Eigen::Matrix3d I_A = Eigen::Matrix3d::Zero();
  for (int link : body.links) {
    if (!links[link].inertial) continue;
    const auto& inertial = *links[link].inertial;
    const Eigen::Isometry3d X_AC = X_AL[link] * inertial.X_LC;
    const Eigen::Matrix3d& R = X_AC.linear();
    const Eigen::Vector3d d = X_AC.translation() - c;
    I_A += R * inertial.I_C * R.transpose();
    I_A += inertial.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  I_A = 0.5 * (I_A + I_A.transpose()).eval();

  // principal axes (kept as A's axes when the tensor is already diagonal)
  Eigen::Matrix3d R_AB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d moments = I_A.diagonal();
  if (!IsExactlyDiagonal(I_A)) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(I_A);
    R_AB = solver.eigenvectors();
    moments = solver.eigenvalues();
    if (R_AB.determinant() < 0.0) R_AB.col(2) = -R_AB.col(2);  // right-handed
  }
  body.mass = mass;
  body.principal_inertia = moments;
  body.X_AB = Eigen::Isometry3d::Identity();
  body.X_AB.linear() = R_AB;
  body.X_AB.translation() = c;
}

}  // namespace

BodyTree BuildBodyTree(const RobotModel& robot) {
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  BodyTree tree;
  tree.body_of_link.assign(links.size(), -1);
  tree.X_BL.assign(links.size(), Eigen::Isometry3d::Identity());
  tree.body_of_joint.assign(joints.size(), -1);

  // child joints of each link, in joint order
  std::vector<std::vector<int>> child_joints(links.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].parent_link >= 0)
      child_joints[joints[j].parent_link].push_back(static_cast<int>(j));
  }

  // depth-first from the root (preorder, children in joint order): a fixed joint welds
  // its child to the current body; any other joint starts a new body when its child is
  // visited, so every body comes after its parent
  constexpr int kNewBody = -2;
  std::vector<Eigen::Isometry3d> X_AL(links.size(), Eigen::Isometry3d::Identity());
  std::vector<int> stack{robot.root_link()};
  tree.body_of_link[robot.root_link()] = kNewBody;
  while (!stack.empty()) {
    const int link = stack.back();
    stack.pop_back();
    if (tree.body_of_link[link] == kNewBody) {
      MergedBody body;
      body.anchor_link = link;
      body.joint = links[link].parent_joint;
      if (link != robot.root_link()) {
        body.parent_body = tree.body_of_link[joints[body.joint].parent_link];
        tree.body_of_joint[body.joint] = static_cast<int>(tree.bodies.size());
      } else {
        body.joint = -1;
      }
      tree.body_of_link[link] = static_cast<int>(tree.bodies.size());
      tree.bodies.push_back(body);
    }
    const int body = tree.body_of_link[link];
    tree.bodies[body].links.push_back(link);
    for (auto it = child_joints[link].rbegin(); it != child_joints[link].rend(); ++it) {
      const auto& joint = joints[*it];
      const int child = joint.child_link;
      if (joint.type == JointType::kFixed) {
        tree.body_of_link[child] = body;
        X_AL[child] = X_AL[link] * joint.X_PJ;
      } else {
        tree.body_of_link[child] = kNewBody;
      }
      stack.push_back(child);
    }
  }
  for (MergedBody& body : tree.bodies) {
    ComputeMassProperties(robot, X_AL, body);
    const Eigen::Isometry3d X_BA = body.X_AB.inverse();
    for (int link : body.links) tree.X_BL[link] = X_BA * X_AL[link];
  }
  return tree;
}

void ValidateForDynamics(const RobotModel& robot, const BodyTree& tree) {
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  internal::RequireSupportedJointTypes(robot);
  for (const auto& link : links) {
    if (!link.inertial) continue;
    const auto& inertial = *link.inertial;
    const std::string field = "link[" + link.name + "].inertial";
    if (!std::isfinite(inertial.mass) || inertial.mass < 0.0) {
      ThrowModelError(robot, link.line, field + ".mass",
                      "mass must be finite and >= 0, got " + Format(inertial.mass));
    }
    const Eigen::Matrix3d& I = inertial.I_C;
    if (!I.allFinite() ||
        (I - I.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + I.cwiseAbs().maxCoeff())) {
      ThrowModelError(robot, link.line, field + ".inertia", "inertia must be finite and symmetric");
    }
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    if (moments.minCoeff() < -1e-12 * (1.0 + moments.cwiseAbs().maxCoeff())) {
      ThrowModelError(robot, link.line, field + ".inertia",
                      "inertia must be positive semi-definite, got principal moments " +
                          Format(moments) + " kg m^2");
    }
  }
  for (size_t b = 1; b < tree.bodies.size(); ++b) {
    const MergedBody& body = tree.bodies[b];
    const auto& joint = joints[body.joint];
    // the field and its line are those of the link the joint moves, where the fix goes
    const auto& anchor = links[body.anchor_link];
    const std::string field = "link[" + anchor.name + "].inertial";
    const std::string what = "the body moved by joint '" + joint.name + "'" +
                             (body.links.size() > 1 ? " (with the links fixed to it)" : "");
    if (!(body.mass > 0.0)) {
      ThrowModelError(robot, anchor.line, field + ".mass",
                      what + " needs a total mass > 0, got " + Format(body.mass) + " kg");
    }
    if (!(body.principal_inertia.minCoeff() > 0.0)) {
      ThrowModelError(robot, anchor.line, field + ".inertia",
                      what + " needs a positive definite inertia, got principal moments " +
                          Format(body.principal_inertia) + " kg m^2");
    }
  }
}

std::string ImplausibleInertiaWarning(const RobotModel& robot, int link_index) {
  const auto& link = robot.links()[static_cast<size_t>(link_index)];
  if (!link.inertial || !link.inertial->I_C.allFinite()) return "";
  // ascending; a thin rod has I1 = 0 and I2 = I3, on the bound itself
  const Eigen::Vector3d moments =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(link.inertial->I_C).eigenvalues();
  constexpr double kRoundingOfUrdfValues = 1e-3;
  if (!(moments[2] > (moments[0] + moments[1]) * (1.0 + kRoundingOfUrdfValues) && moments[2] > 0.0))
    return "";
  std::string message = robot.source().empty() ? robot.name() : robot.source();
  if (link.line > 0) message += ":" + std::to_string(link.line);
  return message + ": link[" + link.name + "].inertial.inertia: principal moments " +
         Format(moments) +
         " kg m^2 break the triangle inequality (the largest exceeds the sum of the other "
         "two), which holds for every rigid body: Bullet simulates them as given; check the "
         "link's <inertia> (a typo, or a moment about another axis)";
}

}  // namespace lc3sim::sim
