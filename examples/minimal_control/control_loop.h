// A kinematic control loop (q ← q + q̇_u Δt, the robot follows its command exactly) that
// drives a chain's tip to a target pose with one controller, as lc3sim's kinematic engine
// does (sim.engine: kinematic).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lc3sim/control/controller.h"
#include "lc3sim/kinematics/chain.h"

namespace example {

struct LoopResult {
  double position_error_m = 0.0;         // ‖p_target − p_tip‖ at the end [m]
  double peak_acceleration_ratio = 0.0;  // max over steps, joints of |Δq̇_u/Δt| / limit [-]
};

// Runs `steps` control steps of `controller` from rest at q0 towards X_BR (tip pose in the
// chain's base frame B).
inline LoopResult RunControlLoop(const lc3sim::kinematics::ChainModel& chain,
                                 lc3sim::control::Controller& controller, const Eigen::VectorXd& q0,
                                 const Eigen::Isometry3d& X_BR, int steps) {
  const int n = chain.dof();
  const double dt = controller.task().dt;
  const lc3sim::control::JointLimits& limits = controller.limits();
  lc3sim::kinematics::ChainData data(chain);
  lc3sim::control::ControllerInput input(n);
  lc3sim::control::ControllerOutput output(n);
  input.q = q0;
  input.dq.setZero();
  input.X_BR = X_BR;
  LoopResult result;
  for (int k = 0; k < steps; ++k) {
    // measure: forward kinematics and the Jacobian at q
    lc3sim::kinematics::ForwardKinematics(chain, input.q, data);
    lc3sim::kinematics::ComputeJacobian(chain, data);
    input.X_BE = data.X_BT;
    input.J = data.J_BT_B;
    // control: one step; Step() never throws and reports faults as a status
    if (controller.Step(input, output) != lc3sim::control::StepStatus::kOk) {
      std::printf("  step %d: status %s\n", k, lc3sim::control::ToString(output.status));
    }
    // acceleration the command asks of each joint, against its limit
    for (int i = 0; i < n; ++i) {
      const double ddq = (output.dq_command[i] - input.dq[i]) / dt;
      const double limit = ddq >= 0.0 ? limits.ddq_max[i] : -limits.ddq_min[i];
      result.peak_acceleration_ratio =
          std::max(result.peak_acceleration_ratio, std::abs(ddq) / limit);
    }
    // integrate: the joints follow the command
    input.dq = output.dq_command;
    input.q += input.dq * dt;
  }
  lc3sim::kinematics::ForwardKinematics(chain, input.q, data);
  result.position_error_m = (X_BR.translation() - data.X_BT.translation()).norm();
  return result;
}

}  // namespace example
