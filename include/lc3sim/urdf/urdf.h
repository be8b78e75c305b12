#pragma once
/// \file
/// Loading a kinematics::RobotModel from URDF (urdfdom, with tinyxml for line numbers).
/// The only module that links urdfdom; no urdfdom or tinyxml type leaks out of here.

#include <string>

#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::urdf {

/// Loads a URDF file. Throws InputError naming the file (and line where known) for a
/// missing or unreadable file, malformed XML, or a model urdfdom rejects.
kinematics::RobotModel LoadUrdf(const std::string& path);

/// Parses URDF text; `source` names it in error messages. Throws InputError as LoadUrdf().
/// Also rejects what urdfdom lets through: a joint with a zero-length axis, a <link>
/// without a name, joints that form a loop, links that do not hang from the root.
kinematics::RobotModel ParseUrdf(const std::string& xml, const std::string& source);

}  // namespace lc3sim::urdf
