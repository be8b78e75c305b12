// The robot description as plain data, and the poses of its links. Loading it from URDF
// is the urdf module's job (src/urdf/urdf.cpp); kinematics needs Eigen only.
#include "lc3sim/kinematics/robot_model.h"

#include <utility>

namespace lc3sim::kinematics {

const char* ToString(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
    case JointType::kFloating:
      return "floating";
    case JointType::kPlanar:
      return "planar";
  }
  return "unknown";
}

RobotModel::RobotModel(std::string name, std::string source, std::vector<Link> links,
                       std::vector<Joint> joints, int root_link)
    : name_(std::move(name)),
      source_(std::move(source)),
      links_(std::move(links)),
      joints_(std::move(joints)),
      root_link_(root_link) {}

int RobotModel::FindLink(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::FindJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<Eigen::Isometry3d> ComputeLinkPoses(const RobotModel& robot,
                                                const std::vector<double>& joint_positions) {
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  std::vector<Eigen::Isometry3d> X_RL(links.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> done(links.size(), false);
  std::vector<int> pending;  // a link's unresolved ancestors, nearest first
  // Iterative, not recursive: a URDF may hold thousands of links in one chain.
  for (size_t start = 0; start < links.size(); ++start) {
    pending.clear();
    for (int link = static_cast<int>(start); link >= 0 && !done[link];) {
      pending.push_back(link);
      const int j = links[link].parent_joint;
      link = j >= 0 ? joints[j].parent_link : -1;
    }
    for (auto it = pending.rbegin(); it != pending.rend(); ++it) {
      const int link = *it;
      const int j = links[link].parent_joint;
      if (j >= 0 && joints[j].parent_link >= 0) {
        const Joint& joint = joints[j];
        Eigen::Isometry3d X_PC = joint.X_PJ;
        if (joint.type == JointType::kRevolute || joint.type == JointType::kContinuous) {
          X_PC.linear() =
              X_PC.linear() * Eigen::AngleAxisd(joint_positions[j], joint.axis).toRotationMatrix();
        } else if (joint.type == JointType::kPrismatic) {
          X_PC.translation() += X_PC.linear() * (joint_positions[j] * joint.axis);
        }
        X_RL[link] = X_RL[joint.parent_link] * X_PC;
      }
      done[link] = true;
    }
  }
  return X_RL;
}

}  // namespace lc3sim::kinematics
