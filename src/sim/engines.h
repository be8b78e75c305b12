#pragma once
// The engine implementations behind MakePhysicsEngine(), and what they share.
#include <memory>
#include <string>

#include "lc3sim/sim/physics_engine.h"

namespace lc3sim::sim::internal {

std::unique_ptr<PhysicsEngine> MakeBulletEngine(const EngineOptions& options);
std::unique_ptr<PhysicsEngine> MakeKinematicEngine(const EngineOptions& options);

// Throws std::invalid_argument reading `file:line: field: problem` (as InputError
// formats it), with the robot's source file (its name if none); line 0: none.
[[noreturn]] void ThrowModelError(const kinematics::RobotModel& robot, int line,
                                  const std::string& field, const std::string& problem);

// Throws std::invalid_argument for a floating or planar joint (no engine takes them).
void RequireSupportedJointTypes(const kinematics::RobotModel& model);

// Throws std::out_of_range unless 0 <= robot < robot_count.
void RequireRobotIndex(int robot, int robot_count);
// Throws std::invalid_argument unless size == joint_count; `what` names the vector.
void RequireJointVectorSize(const char* what, size_t size, size_t joint_count);
// Throws std::out_of_range unless 0 <= link < link_count.
void RequireLinkIndex(int link, size_t link_count);

}  // namespace lc3sim::sim::internal
