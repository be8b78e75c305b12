#pragma once
/// \file
/// The robots lc3sim ships (robots/<name>/<name>.urdf with robots/<name>/limits.yaml) and
/// how a robot name or URDF path becomes a chain with its limits.

#include <string>
#include <vector>

#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::scenario {

/// Folder of the built-in robots: $LC3SIM_ROBOTS_DIR if set; else, for an installed
/// lc3sim, share/lc3sim/robots of the prefix the running executable is in (PREFIX/bin);
/// else the robots/ folder of the source tree lc3sim was built from.
std::string RobotsDirectory();

/// Names of the built-in robots ("baxter", "panda", "ur10"): the UR10 and Baxter of the
/// paper and a Franka Emika Panda (7 DOF, redundant); see README "Robots".
std::vector<std::string> BuiltinRobots();

/// The built-in names for messages and help texts: "baxter, panda, ur10".
std::string BuiltinRobotNames();

/// A built-in name → its URDF path; anything else is taken as a URDF path.
std::string ResolveUrdfPath(const std::string& robot);

/// The limits file that goes with a URDF: robots/<name>/limits.yaml for built-ins, or
/// limits.yaml beside a URDF given by path; empty when there is none.
std::string LimitsPathFor(const std::string& robot);

/// Sets limits of `limits` from a limits YAML file, in one of two formats (README, "Bring
/// your own robot"; docs/scenarios.md, "Limits files"). lc3sim's own:
///     robot: ur10
///     joints:
///       shoulder_pan_joint: {ddq_max: 3.0}      # [rad/s²]; ddq_min defaults to −ddq_max
/// (also dq_max, jerk_max), or MoveIt's joint_limits.yaml, recognised by its top-level
/// `joint_limits:` key (has_velocity_limits/max_velocity, has_acceleration_limits/
/// max_acceleration, has_deceleration_limits/max_deceleration, has_jerk_limits/max_jerk,
/// has_position_limits/min_position/max_position; a limit whose flag is false is not set).
/// Joints of the file that are not in the chain are ignored (the file covers every chain
/// of the robot). Throws InputError `file:line: joints.NAME.ddq_max: ...`.
void ApplyLimitsFile(const std::string& path, const kinematics::ChainModel& chain,
                     kinematics::JointLimits& limits);

/// The limits file `path` against the whole robot it is for: a joint the robot does not
/// have is a typo in lc3sim's own format (InputError naming its line, the robot's joints and
/// the nearest name) and a warning in a MoveIt file (which may cover joints of a larger
/// description, e.g. a gripper); `robot:` naming another robot than the URDF's is a warning.
/// Returns the warnings, as `file:line: field: problem`.
std::vector<std::string> CheckLimitsFileJoints(const std::string& path,
                                               const kinematics::RobotModel& robot);

/// Why `base_link` cannot be a chain's base, or "": the controller takes the base frame B
/// as fixed in the world, so no moving joint may lie between it and the robot's root.
std::string MovingBaseProblem(const kinematics::RobotModel& model, const std::string& base_link);

/// A chain ready for a controller.
struct LoadedChain {
  kinematics::RobotModel robot;
  kinematics::ChainModel chain;
  kinematics::JointLimits limits;
  std::vector<std::string> warnings;  ///< the limits file's (CheckLimitsFileJoints())
};

/// Loads `robot` (name or URDF path), cuts base → tip (empty base: the URDF's root link)
/// and applies its limits file: `limits_file` when given, instead of the one beside the
/// URDF, as a scenario's `robots[i].limits_file` is. Throws InputError (also for a chain
/// without a moving joint).
LoadedChain LoadChain(const std::string& robot, const std::string& base_link,
                      const std::string& tip_link, const std::string& limits_file = "");

}  // namespace lc3sim::scenario
