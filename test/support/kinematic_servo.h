#pragma once
// The kinematic servo loop of the controller tests: the state is the command integrated,
// q ← q + q̇_u Δt and q̇ ← q̇_u (the kinematic engine's model), with no Bullet in between.
#include "lc3sim/control/controller.h"
#include "lc3sim/kinematics/chain.h"

namespace lc3sim::test {

// The start of a servo run: the state (q0, dq0) and, as the target, the tool's start pose
// moved by `offset` [m]; `data` holds that start pose.
inline control::ControllerInput ServoStart(const kinematics::ChainModel& chain,
                                           kinematics::ChainData& data, const Eigen::VectorXd& q0,
                                           const Eigen::VectorXd& dq0,
                                           const Eigen::Vector3d& offset) {
  control::ControllerInput input(chain.dof());
  input.q = q0;
  input.dq = dq0;
  kinematics::ForwardKinematics(chain, input.q, data);
  input.X_BR = data.X_BT;
  input.X_BR.translation() += offset;
  return input;
}

// One loop step: forward kinematics and Jacobian at input.q into `data` (data.X_BT is then
// the tool pose the step saw), the controller's step, and the integration over `dt` [s].
inline control::StepStatus KinematicServoStep(const kinematics::ChainModel& chain,
                                              kinematics::ChainData& data,
                                              control::Controller& controller,
                                              control::ControllerInput& input,
                                              control::ControllerOutput& output, double dt) {
  kinematics::ForwardKinematics(chain, input.q, data);
  kinematics::ComputeJacobian(chain, data);
  input.X_BE = data.X_BT;
  input.J = data.J_BT_B;
  const control::StepStatus status = controller.Step(input, output);
  input.dq = output.dq_command;
  input.q += dt * output.dq_command;
  return status;
}

}  // namespace lc3sim::test
