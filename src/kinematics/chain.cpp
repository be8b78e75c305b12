#include "lc3sim/kinematics/chain.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "lc3sim/common/input_error.h"

namespace lc3sim::kinematics {
namespace {

std::string LinkList(const RobotModel& robot) {
  std::string list;
  for (const Link& link : robot.links()) list += (list.empty() ? "" : ", ") + link.name;
  return list;
}

std::string Number(double value) {
  std::ostringstream out;
  out.precision(9);
  out << value;
  return out.str();
}

int RequireLink(const RobotModel& robot, const std::string& name, const char* field) {
  const int index = robot.FindLink(name);
  if (index < 0) {
    throw InputError(robot.source(), 0, field,
                     "unknown link '" + name + "' in robot '" + robot.name() +
                         "' (links: " + LinkList(robot) + ")");
  }
  return index;
}

// "file:line" of a joint, for problems found in a chain that point into the URDF.
std::string JointLocation(const RobotModel& robot, const Joint& joint) {
  return robot.source() + (joint.line > 0 ? ":" + std::to_string(joint.line) : "");
}

// A moving joint of a chain must be independent and have usable URDF limits: a <mimic>
// follower is refused (docs/kinematics.md, "Mimic joints"), as is a velocity limit ≤ 0
// (urdfdom reads a negative one without complaint) or a negative effort.
void RequireUsableInChain(const RobotModel& robot, const Joint& joint) {
  const std::string field = "joint[" + joint.name + "]";
  if (!joint.mimic_joint.empty()) {
    throw InputError(
        robot.source(), joint.line, field + ".mimic",
        "joint '" + joint.name + "' (" + JointLocation(robot, joint) + ") mimics joint '" +
            joint.mimic_joint +
            "': lc3sim does not simulate coupled joints in a controlled chain; make it a fixed "
            "joint, or end the chain before it");
  }
  if (!(joint.velocity > 0.0)) {
    throw InputError(robot.source(), joint.line, field + ".limit.velocity",
                     "joint '" + joint.name + "' (" + JointLocation(robot, joint) +
                         "): the URDF velocity limit must be > 0, got " + Number(joint.velocity));
  }
  if (joint.effort < 0.0) {
    throw InputError(robot.source(), joint.line, field + ".limit.effort",
                     "joint '" + joint.name + "' (" + JointLocation(robot, joint) +
                         "): the URDF effort limit must be ≥ 0 (0: unlimited), got " +
                         Number(joint.effort));
  }
  if (joint.type != JointType::kContinuous && !(joint.lower <= joint.upper)) {
    throw InputError(robot.source(), joint.line, field + ".limit.lower",
                     "joint '" + joint.name + "' (" + JointLocation(robot, joint) +
                         "): the URDF position limits need lower ≤ upper, got lower " +
                         Number(joint.lower) + " > upper " + Number(joint.upper));
  }
}

// How far an axis's norm may be from 1: a URDF axis normalised in double (urdf.cpp) is
// within 1e-15; FK's rotation is orthonormal only for a unit axis.
constexpr double kAxisNormTolerance = 1e-9;

// ChainModel's check of one joint built in code (MakeChain's come checked from the URDF):
// a zero, non-finite or non-unit axis gave a singular or non-orthonormal FK, and a fixed,
// floating or planar joint was counted as a DOF and moved as a revolute one, all silently.
void RequireValidJoint(const ChainJoint& joint, int index) {
  const std::string where = "ChainModel: joint " + std::to_string(index) + " (" + joint.name + ")";
  if (joint.type != JointType::kRevolute && joint.type != JointType::kContinuous &&
      joint.type != JointType::kPrismatic) {
    throw std::invalid_argument(where + ": type " + ToString(joint.type) +
                                " is not a moving joint (supported: revolute, continuous, "
                                "prismatic; fold a fixed joint into the next X_PJ)");
  }
  const Eigen::Vector3d& a = joint.axis;
  const std::string axis = "(" + Number(a.x()) + ", " + Number(a.y()) + ", " + Number(a.z()) + ")";
  if (!a.allFinite()) throw std::invalid_argument(where + ": axis " + axis + " is not finite");
  if (a.isZero(0.0)) throw std::invalid_argument(where + ": axis " + axis + " is zero");
  if (std::abs(a.norm() - 1.0) > kAxisNormTolerance) {
    throw std::invalid_argument(where + ": axis " + axis + " has norm " + Number(a.norm()) +
                                ", not 1: normalise it");
  }
}

}  // namespace

ChainModel::ChainModel(std::string base_link, std::string tip_link, std::vector<ChainJoint> joints,
                       const Eigen::Isometry3d& X_LT)
    : base_link_(std::move(base_link)),
      tip_link_(std::move(tip_link)),
      joints_(std::move(joints)),
      X_LT_(X_LT) {
  for (size_t i = 0; i < joints_.size(); ++i) RequireValidJoint(joints_[i], static_cast<int>(i));
}

ChainModel MakeChain(const RobotModel& robot, const std::string& base_link,
                     const std::string& tip_link) {
  const int base = RequireLink(robot, base_link, "base_link");
  const int tip = RequireLink(robot, tip_link, "tip_link");

  // Walk up from the tip to the base, collecting the URDF joints on the way.
  std::vector<int> path;
  for (int link = tip; link != base;) {
    const int joint = robot.links()[link].parent_joint;
    if (joint < 0) {
      throw InputError(
          robot.source(), 0, "tip_link",
          "link '" + tip_link + "' does not descend from base link '" + base_link + "'");
    }
    path.push_back(joint);
    link = robot.joints()[joint].parent_link;
  }
  std::reverse(path.begin(), path.end());

  // Fold fixed joints into the next moving joint's origin (or into the tip offset).
  std::vector<ChainJoint> joints;
  Eigen::Isometry3d X_accumulated = Eigen::Isometry3d::Identity();
  for (int index : path) {
    const Joint& joint = robot.joints()[index];
    switch (joint.type) {
      case JointType::kFixed:
        X_accumulated = X_accumulated * joint.X_PJ;
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
      case JointType::kPrismatic: {
        RequireUsableInChain(robot, joint);
        ChainJoint moving;
        moving.name = joint.name;
        moving.type = joint.type;
        moving.X_PJ = X_accumulated * joint.X_PJ;
        moving.axis = joint.axis;
        moving.lower = joint.lower;
        moving.upper = joint.upper;
        moving.velocity = joint.velocity;
        moving.effort = joint.effort;
        moving.urdf_joint = index;
        joints.push_back(moving);
        X_accumulated.setIdentity();
        break;
      }
      default:
        throw InputError(robot.source(), joint.line, "joint[" + joint.name + "].type",
                         std::string("unsupported joint type in chain ") + base_link + " → " +
                             tip_link + ", got " + ToString(joint.type) +
                             " (supported: revolute, continuous, prismatic, fixed)");
    }
  }
  return ChainModel(base_link, tip_link, std::move(joints), X_accumulated);
}

namespace {

// The size checks of ForwardKinematics() and ComputeJacobian(): a compare each on the hot
// path; the message is built only on a mismatch (a ChainData of another chain, or a q of
// the wrong size, wrote past the end of X_BJ and J_BT_B or read past the end of q).
void RequireSize(const char* function, const char* what, Eigen::Index given, int expected) {
  if (given == expected) return;
  throw std::invalid_argument(std::string(function) + ": " + what + " has " +
                              std::to_string(given) + " entries, expected " +
                              std::to_string(expected) + " (the chain's joints)");
}

void RequireData(const char* function, const ChainModel& model, const ChainData& data) {
  RequireSize(function, "data.X_BJ (ChainData made for another chain?)",
              static_cast<Eigen::Index>(data.X_BJ.size()), model.dof());
  RequireSize(function, "data.J_BT_B's column count (ChainData made for another chain?)",
              data.J_BT_B.cols(), model.dof());
}

}  // namespace

ChainData::ChainData(const ChainModel& model)
    : X_BJ(model.dof(), Eigen::Isometry3d::Identity()), J_BT_B(6, model.dof()) {
  J_BT_B.setZero();
}

void ForwardKinematics(const ChainModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       ChainData& data) {
  RequireSize("ForwardKinematics", "q", q.size(), model.dof());
  RequireData("ForwardKinematics", model, data);
  Eigen::Isometry3d X_BP = Eigen::Isometry3d::Identity();
  const auto& joints = model.joints();
  for (size_t i = 0; i < joints.size(); ++i) {
    const ChainJoint& joint = joints[i];
    // revolute: X_BJ = X_BP · X_PJ · Rot(axis, q_i); prismatic: X_BP · X_PJ · Trans(q_i axis)
    Eigen::Isometry3d X_PJ_moved = joint.X_PJ;
    if (joint.type == JointType::kPrismatic) {
      X_PJ_moved.translation() += joint.X_PJ.linear() * (q[i] * joint.axis);
    } else {
      X_PJ_moved.linear() =
          joint.X_PJ.linear() * Eigen::AngleAxisd(q[i], joint.axis).toRotationMatrix();
    }
    X_BP = X_BP * X_PJ_moved;
    data.X_BJ[i] = X_BP;
  }
  data.X_BT = X_BP * model.X_LT();
}

void ComputeJacobian(const ChainModel& model, ChainData& data) {
  RequireData("ComputeJacobian", model, data);
  const Eigen::Vector3d p_BT = data.X_BT.translation();
  for (int i = 0; i < model.dof(); ++i) {
    const Eigen::Vector3d a = data.X_BJ[i].linear() * model.joints()[i].axis;
    if (model.joints()[i].type == JointType::kPrismatic) {  // docs/kinematics.md
      data.J_BT_B.col(i).head<3>() = a;
      data.J_BT_B.col(i).tail<3>().setZero();
      continue;
    }
    const Eigen::Vector3d p = data.X_BJ[i].translation();
    data.J_BT_B.col(i).head<3>() = a.cross(p_BT - p);
    data.J_BT_B.col(i).tail<3>() = a;
  }
}

}  // namespace lc3sim::kinematics
