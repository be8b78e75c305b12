#include "lc3sim/sim/physics_engine.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/engines.h"

namespace lc3sim::sim {

const char* ToString(EngineKind kind) {
  switch (kind) {
    case EngineKind::kBullet:
      return "bullet";
    case EngineKind::kKinematic:
      return "kinematic";
  }
  return "unknown";
}

std::unique_ptr<PhysicsEngine> MakePhysicsEngine(const EngineOptions& options) {
  if (!(std::isfinite(options.dt) && options.dt > 0.0)) {
    throw std::invalid_argument("sim: dt must be finite and > 0 s, got " +
                                std::to_string(options.dt));
  }
  if (!options.gravity.allFinite()) {
    throw std::invalid_argument("sim: gravity must be finite");
  }
  if (options.solver_iterations < 1) {
    throw std::invalid_argument("sim: solver_iterations must be >= 1, got " +
                                std::to_string(options.solver_iterations));
  }
  switch (options.kind) {
    case EngineKind::kBullet:
      return internal::MakeBulletEngine(options);
    case EngineKind::kKinematic:
      return internal::MakeKinematicEngine(options);
  }
  throw std::invalid_argument("sim: unknown engine kind");
}

namespace internal {

void ThrowModelError(const kinematics::RobotModel& robot, int line, const std::string& field,
                     const std::string& problem) {
  std::string message = robot.source().empty() ? robot.name() : robot.source();
  if (line > 0) message += ":" + std::to_string(line);
  message += ": " + field + ": " + problem;
  throw std::invalid_argument(message);
}

void RequireSupportedJointTypes(const kinematics::RobotModel& model) {
  for (const auto& joint : model.joints()) {
    if (joint.type == kinematics::JointType::kFloating ||
        joint.type == kinematics::JointType::kPlanar) {
      ThrowModelError(
          model, joint.line, "joint[" + joint.name + "].type",
          std::string("the simulator takes fixed-base robots with revolute, continuous, "
                      "prismatic and fixed joints only, got ") +
              kinematics::ToString(joint.type));
    }
  }
}

void RequireRobotIndex(int robot, int robot_count) {
  if (robot < 0 || robot >= robot_count) {
    throw std::out_of_range("sim: robot index " + std::to_string(robot) + " out of range [0, " +
                            std::to_string(robot_count) + ")");
  }
}

void RequireJointVectorSize(const char* what, size_t size, size_t joint_count) {
  if (size != joint_count) {
    throw std::invalid_argument(std::string("sim: ") + what + " has " + std::to_string(size) +
                                " entries, the robot has " + std::to_string(joint_count) +
                                " joints (one entry per URDF joint, fixed ones included)");
  }
}

void RequireLinkIndex(int link, size_t link_count) {
  if (link < 0 || static_cast<size_t>(link) >= link_count) {
    throw std::out_of_range("sim: link index " + std::to_string(link) + " out of range [0, " +
                            std::to_string(link_count) + ")");
  }
}

}  // namespace internal
}  // namespace lc3sim::sim
