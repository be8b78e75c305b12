#pragma once
/// \file
/// A robot description: links (inertia, visual and collision shapes) and joints, as plain
/// data. Immutable once built. lc3sim::urdf loads one from a URDF (lc3sim/urdf/urdf.h);
/// a program may also build one in code. Needs Eigen only.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace lc3sim::kinematics {

/// URDF joint types. Chains support kRevolute, kContinuous, kPrismatic and kFixed.
enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed, kFloating, kPlanar };

/// "revolute", "continuous", ...
const char* ToString(JointType type);

/// Mass properties of a link.
struct Inertial {
  double mass = 0.0;                                       ///< [kg]
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();  ///< inertial frame C in link frame L
  Eigen::Matrix3d I_C = Eigen::Matrix3d::Zero();           ///< inertia about C, in C [kg·m²]
};

/// Geometry of a visual or collision element.
struct Geometry {
  enum class Type { kBox, kCylinder, kSphere, kMesh };
  Type type = Type::kBox;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full extents [m] (kBox)
  double radius = 0.0;                                 ///< [m] (kCylinder, kSphere)
  double length = 0.0;                                 ///< [m] along z (kCylinder)
  std::string mesh_uri;                                ///< as written in the URDF (kMesh)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

/// One visual or collision element, placed in its link's frame.
struct Shape {
  Eigen::Isometry3d X_LG = Eigen::Isometry3d::Identity();  ///< geometry frame in link frame
  Geometry geometry;
  std::optional<Eigen::Vector4d> rgba;  ///< material colour, if given
};

/// A URDF link.
struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  std::vector<Shape> visuals;
  std::vector<Shape> collisions;
  int parent_joint = -1;  ///< index into RobotModel::joints(); -1 for the root
  int line = 0;           ///< line of the <link> element in the URDF, for error messages
};

/// A URDF joint.
struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;  ///< index into RobotModel::links()
  int child_link = -1;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();         ///< unit axis in joint frame
  double lower = 0.0;  ///< position limit [rad] ([m] for prismatic); -inf for continuous
  double upper = 0.0;  ///< [rad] ([m]); +inf for continuous
  /// Velocity limit [rad/s] ([m/s]) as written (a chain refuses one ≤ 0); +inf when the
  /// URDF gives no <limit>.
  double velocity = 0.0;
  /// Effort limit [N·m] ([N] for prismatic); +inf when the URDF gives none or writes 0.
  double effort = 0.0;
  int line = 0;  ///< line of the <joint> element in the URDF, for error messages
  /// The joint this one follows by <mimic> (q = multiplier · q_leader + offset), or empty.
  /// Chains refuse a follower (docs/kinematics.md, "Mimic joints").
  std::string mimic_joint;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;  ///< [rad] ([m])
};

/// A robot description. Build with urdf::LoadUrdf() or urdf::ParseUrdf(), or from code.
class RobotModel {
 public:
  RobotModel(std::string name, std::string source, std::vector<Link> links,
             std::vector<Joint> joints, int root_link);

  const std::string& name() const { return name_; }
  /// The file the model came from (for error messages and mesh resolution).
  const std::string& source() const { return source_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  int root_link() const { return root_link_; }

  /// Index of the link called `name`, or -1.
  int FindLink(const std::string& name) const;
  /// Index of the joint called `name`, or -1.
  int FindJoint(const std::string& name) const;

 private:
  std::string name_;
  std::string source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  int root_link_;
};

/// Pose of every link in the root link's frame (indexed like RobotModel::links()), with
/// moving joints at `joint_positions[j]` (indexed like RobotModel::joints(); fixed joints
/// ignore their entry). Size of joint_positions must equal joints().size().
std::vector<Eigen::Isometry3d> ComputeLinkPoses(const RobotModel& robot,
                                                const std::vector<double>& joint_positions);

}  // namespace lc3sim::kinematics
