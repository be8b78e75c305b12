#pragma once
// Small robots for the sim tests, written inline, and helpers to run a world.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/sim/physics_engine.h"
#include "lc3sim/urdf/urdf.h"

namespace lc3sim::sim::test {

inline std::string Number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// `<inertia .../>` of a symmetric tensor.
inline std::string InertiaElement(const Eigen::Matrix3d& I) {
  return "<inertia ixx=\"" + Number(I(0, 0)) + "\" ixy=\"" + Number(I(0, 1)) + "\" ixz=\"" +
         Number(I(0, 2)) + "\" iyy=\"" + Number(I(1, 1)) + "\" iyz=\"" + Number(I(1, 2)) +
         "\" izz=\"" + Number(I(2, 2)) + "\"/>";
}

// A physical pendulum: massless root "world", hinge about y at height 1 m, bob of mass m
// with its centre of mass l below the hinge and inertia I_C about it. effort [N·m].
struct Pendulum {
  double mass = 2.0;                         // [kg]
  double length = 0.5;                       // hinge to COM [m]
  Eigen::Vector3d moments{0.1, 0.08, 0.02};  // principal moments about the COM [kg·m²]
  double effort = 1e-9;                      // ~ no motor
  // I about the hinge axis (y) [kg·m²]
  double PivotInertia() const { return moments.y() + mass * length * length; }
  std::string Urdf() const {
    return R"(<?xml version="1.0"?>
<robot name="pendulum">
  <link name="world"/>
  <joint name="hinge" type="revolute">
    <parent link="world"/><child link="bob"/>
    <origin xyz="0 0 1" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort=")" +
           Number(effort) + R"(" velocity="10"/>
  </joint>
  <link name="bob">
    <inertial><origin xyz="0 0 )" +
           Number(-length) + R"(" rpy="0 0 0"/><mass value=")" + Number(mass) + R"("/>
      )" + InertiaElement(moments.asDiagonal().toDenseMatrix()) +
           R"(</inertial>
  </link>
</robot>
)";
  }
  kinematics::RobotModel Model() const { return urdf::ParseUrdf(Urdf(), "pendulum.urdf"); }
};

inline kinematics::RobotModel LoadBuiltin(const std::string& name) {
  return urdf::LoadUrdf(std::string(LC3SIM_SOURCE_DIR) + "/robots/" + name + "/" + name + ".urdf");
}

// The same robot with every joint effort replaced (e.g. 1e-9: motors effectively off).
inline kinematics::RobotModel WithEffort(const kinematics::RobotModel& robot, double effort) {
  std::vector<kinematics::Joint> joints = robot.joints();
  for (auto& joint : joints) joint.effort = effort;
  return kinematics::RobotModel(robot.name(), robot.source(), robot.links(), joints,
                                robot.root_link());
}

// A smooth, seeded, "random-ish" velocity command per joint and step: two sinusoids
// (0.1–1 Hz and three times that) with random amplitudes and phases, at most
// min(1 rad/s, 0.6 × the velocity limit) and ~3 rad/s² (a UR10 or a Baxter can follow
// it); 0 for fixed joints.
class CommandSequence {
 public:
  CommandSequence(const kinematics::RobotModel& robot, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (const auto& joint : robot.joints()) {
      const double limit =
          joint.type == kinematics::JointType::kFixed ? 0.0 : std::min(1.0, 0.6 * joint.velocity);
      amplitude_.push_back(0.5 * limit * unit(rng));
      amplitude2_.push_back(0.5 * limit * unit(rng));
      frequency_.push_back(0.1 + 0.9 * unit(rng));
      phase_.push_back(2.0 * M_PI * unit(rng));
    }
  }
  void Fill(int step, double dt, std::vector<double>& dq_command) const {
    const double t = step * dt;
    for (size_t j = 0; j < dq_command.size(); ++j) {
      const double omega = 2.0 * M_PI * frequency_[j];
      dq_command[j] = amplitude_[j] * std::sin(omega * t + phase_[j]) +
                      amplitude2_[j] * std::sin(3.0 * omega * t);
    }
  }

 private:
  std::vector<double> amplitude_, amplitude2_, frequency_, phase_;
};

}  // namespace lc3sim::sim::test
