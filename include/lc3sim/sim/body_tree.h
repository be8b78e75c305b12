#pragma once
/// \file
/// The rigid bodies a multibody engine simulates, derived from a RobotModel: every URDF
/// link welded to another by fixed joints is merged into the moving body it hangs off
/// (into the base body for links fixed to the root), and each body's mass properties are
/// expressed in its principal frame ("URDF inertias diagonalised into principal
/// axes").
///
/// Frames: A is a body's anchor link (the child link of its moving joint, or the root
/// link for the base body), B the body frame: origin at the body's centre of mass, axes
/// along the principal axes of its inertia (right-handed), L any URDF link frame.
///
/// Merging (all in A): m = Σ mᵢ, c = Σ mᵢ pᵢ / m, and
///     I_c = Σ [ Rᵢ I_Cᵢ Rᵢᵀ + mᵢ (|dᵢ|² 𝟙 − dᵢ dᵢᵀ) ],  dᵢ = pᵢ − c,
/// with (Rᵢ, pᵢ) the inertial frame Cᵢ of link i in A (parallel-axis theorem). Then
/// I_c = R_AB diag(λ) R_ABᵀ (SelfAdjointEigenSolver, det R_AB = +1), X_AB = (R_AB, c).

#include <Eigen/Geometry>
#include <vector>

#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::sim {

/// One rigid body: a link with a moving parent joint (or the root) plus every link
/// welded to it by fixed joints.
struct MergedBody {
  int anchor_link = -1;  ///< index into RobotModel::links() of A
  int joint = -1;        ///< moving joint that carries A (index into joints()); -1 for the base
  int parent_body = -1;  ///< index into BodyTree::bodies; -1 for the base
  double mass = 0.0;     ///< total mass [kg]
  Eigen::Vector3d principal_inertia =
      Eigen::Vector3d::Zero();  ///< λ, about c, along B's axes [kg·m²]
  Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();  ///< body frame B in anchor frame A
  std::vector<int> links;  ///< URDF links merged into this body (A first)
};

/// All bodies of a robot and where each URDF link sits on them.
struct BodyTree {
  /// bodies[0] is the base; every body comes after its parent.
  std::vector<MergedBody> bodies;
  /// Body that carries each URDF link (indexed like RobotModel::links()).
  std::vector<int> body_of_link;
  /// X_BL: frame of each URDF link in its body's frame B (indexed like links()).
  std::vector<Eigen::Isometry3d> X_BL;
  /// Body carried by each joint (indexed like RobotModel::joints()); -1 for fixed joints.
  std::vector<int> body_of_joint;
};

/// Builds the body tree of `robot`. Every joint that is not kFixed starts a new body.
/// Does not validate masses (see ValidateForDynamics()).
BodyTree BuildBodyTree(const kinematics::RobotModel& robot);

/// Throws std::invalid_argument, naming the robot's source file, the link or joint and
/// the value, for what a dynamic engine cannot simulate: a floating or planar joint, a
/// negative or non-finite link mass, a link inertia that is not symmetric positive
/// semi-definite, a moving body with total mass 0 or with a combined inertia that is not
/// positive definite.
void ValidateForDynamics(const kinematics::RobotModel& robot, const BodyTree& tree);

/// A warning `file:line: link[name].inertial.inertia: …` when the link's principal moments
/// of inertia break the triangle inequality (the largest exceeds the sum of the other two
/// by more than 0.1 %), which every rigid body's satisfies: the URDF's values are not
/// those of any body (a typo, a moment about the wrong axis), though positive definite
/// and simulated as given. "" for a link without an <inertial>, or a plausible one.
std::string ImplausibleInertiaWarning(const kinematics::RobotModel& robot, int link);

}  // namespace lc3sim::sim
