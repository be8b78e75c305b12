#pragma once
/// \file
/// A serial chain base → tip cut from a RobotModel, with fixed joints folded away, and
/// the algorithms on it: forward kinematics and the geometric Jacobian (free functions
/// over model and data, as in Pinocchio).
///
/// Frames: B is the chain's base link, T its tip link, J_i the frame of moving joint i.
/// Twists and Jacobian rows are ordered [v; ω] (linear first) everywhere in lc3sim.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::kinematics {

/// 6-vector twist [v; ω]: linear [m/s] (or [m]) first, angular [rad/s] (or [rad]) second.
using Vector6d = Eigen::Matrix<double, 6, 1>;
/// Geometric Jacobian (6 × n), rows [v; ω].
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One moving joint of a chain.
struct ChainJoint {
  std::string name;
  JointType type = JointType::kRevolute;
  /// Joint frame J_i at q_i = 0 in the frame of the previous moving joint (after its
  /// motion), or in B for the first joint; folds in every fixed joint between them.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in J_i
  double lower = 0.0;                               ///< [rad] ([m] for kPrismatic)
  double upper = 0.0;                               ///< [rad] ([m])
  double velocity = 0.0;                            ///< [rad/s] ([m/s])
  double effort = 0.0;                              ///< [N·m] ([N]); +inf: unlimited
  int urdf_joint = -1;                              ///< index into RobotModel::joints()
};

/// The immutable kinematic model of a chain.
class ChainModel {
 public:
  /// Throws std::invalid_argument (naming the joint's index, its name and the field) for a
  /// joint whose type is not kRevolute, kContinuous or kPrismatic (fold fixed joints into
  /// the next joint's X_PJ or into X_LT), or whose axis is not finite, is zero or has a norm
  /// more than 1e-9 from 1 (normalise it). MakeChain() builds only valid joints.
  ChainModel(std::string base_link, std::string tip_link, std::vector<ChainJoint> joints,
             const Eigen::Isometry3d& X_LT);

  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }
  const std::vector<ChainJoint>& joints() const { return joints_; }
  /// Number of moving joints n.
  int dof() const { return static_cast<int>(joints_.size()); }
  /// Tip frame T in the frame of the last moving joint (or in B when n = 0).
  const Eigen::Isometry3d& X_LT() const { return X_LT_; }

 private:
  std::string base_link_;
  std::string tip_link_;
  std::vector<ChainJoint> joints_;
  Eigen::Isometry3d X_LT_;
};

/// Cuts the chain base_link → tip_link out of `robot`. Throws InputError (naming the
/// robot's source file, and the joint's line) for an unknown link, a tip that does not
/// descend from the base, a joint type other than revolute, continuous, prismatic or fixed
/// on the way, a <mimic> follower on the way, or a moving joint whose URDF velocity limit
/// is ≤ 0, whose effort is negative or whose lower limit exceeds its upper.
ChainModel MakeChain(const RobotModel& robot, const std::string& base_link,
                     const std::string& tip_link);

/// Per-chain state and scratch, sized once from the model; never reallocated.
struct ChainData {
  explicit ChainData(const ChainModel& model);

  /// X_BJ[i]: frame of joint i (after its motion) in B.
  std::vector<Eigen::Isometry3d> X_BJ;
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();  ///< tip pose in B
  Jacobian J_BT_B;  ///< (6 × n) geometric Jacobian of the tip origin, expressed in B
};

/// Forward kinematics: fills data.X_BJ and data.X_BT for joint positions q (n) [rad]
/// ([m] for prismatic joints, which translate J_i along their axis). Throws
/// std::invalid_argument (naming the function, the expected and the given size) when q or
/// `data` does not have the chain's n entries (a ChainData made for another chain): a size
/// compare, nothing more; Controller::Step() checks its own inputs separately.
void ForwardKinematics(const ChainModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       ChainData& data);

/// Geometric Jacobian of the tip at the configuration of the last ForwardKinematics():
/// column i = [a_i × (p_T − p_i); a_i] for a revolute joint, [a_i; 0] for a prismatic
/// one, with a_i the axis of joint i in B (docs/kinematics.md). Throws
/// std::invalid_argument, as ForwardKinematics() does, for a `data` of another chain.
void ComputeJacobian(const ChainModel& model, ChainData& data);

}  // namespace lc3sim::kinematics
