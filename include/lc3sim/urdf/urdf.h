#pragma once
/// \file
/// Loading a kinematics::RobotModel from URDF (urdfdom, with tinyxml for line numbers).
/// The only module that links urdfdom; no urdfdom or tinyxml type leaks out of here.

#include <string>

#include "lc3sim/kinematics/robot_model.h"

namespace lc3sim::urdf {

/// Loads a URDF file. A path ending in `.xacro` is expanded first by the `xacro` program
/// on PATH (`xacro FILE`, URDF on standard output); the model's source stays the .xacro
/// path, so relative meshes and a limits.yaml resolve beside it. Throws InputError naming
/// the file (and line where known) for a missing or unreadable file, malformed XML, a
/// model urdfdom rejects, or a .xacro with no xacro on PATH (the message gives the command
/// to expand it by hand) or that xacro fails on (with xacro's standard error).
kinematics::RobotModel LoadUrdf(const std::string& path);

/// Parses URDF text; `source` names it in error messages. Throws InputError as LoadUrdf().
/// Also rejects what urdfdom lets through: a joint with a zero-length axis, a <link>
/// without a name, joints that form a loop, links that do not hang from the root.
kinematics::RobotModel ParseUrdf(const std::string& xml, const std::string& source);

}  // namespace lc3sim::urdf
