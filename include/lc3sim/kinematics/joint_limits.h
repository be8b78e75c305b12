#pragma once
/// \file
/// Joint limits of a chain: the one place lc3sim keeps them. Position, velocity and
/// effort come from the URDF; acceleration limits from the robot's limits YAML
/// (robots/<name>/limits.yaml), which scenarios may override.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lc3sim/kinematics/chain.h"

namespace lc3sim::kinematics {

/// Per-joint limits, each (n).
struct JointLimits {
  Eigen::VectorXd q_min, q_max;      ///< [rad]; ±inf for continuous joints
  Eigen::VectorXd dq_min, dq_max;    ///< [rad/s]
  Eigen::VectorXd ddq_min, ddq_max;  ///< [rad/s²]
  Eigen::VectorXd effort;            ///< [N·m]
  /// [rad/s³] per joint, > 0; +inf (or an empty vector) means no jerk limit. Only
  /// controllers with a jerk bound read it (docs/controllers.md).
  Eigen::VectorXd jerk_max;

  int size() const { return static_cast<int>(q_min.size()); }
};

/// Limits as the URDF gives them; accelerations are ±inf until set, jerk +inf (none).
JointLimits LimitsFromChain(const ChainModel& chain);

/// Empty when `limits` is usable by a controller of `dof` joints; otherwise the first
/// problem, e.g. "joint 3 (elbow_joint): q_min 1 > q_max 0" (the name when `joint_names`
/// has one). Requires `dof` entries in every vector, finite velocity and acceleration
/// limits, min ≤ max, q_min < +inf and q_max > −inf (±inf only on its own side: no limit),
/// min ≤ 0 ≤ max for velocity, min < 0 < max for acceleration, no NaN;
/// `jerk_max` empty or `dof` entries, each > 0 (+inf allowed).
/// The one limits check: scenario validation and every controller's constructor use it.
std::string CheckLimits(const JointLimits& limits, int dof,
                        const std::vector<std::string>& joint_names = {});

/// The same for the joints of `chain`, named.
std::string CheckLimits(const JointLimits& limits, const ChainModel& chain);

}  // namespace lc3sim::kinematics
