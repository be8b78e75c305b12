// One DLS step on a two-joint planar arm built in code, compiled with pkg-config only:
//   g++ -std=c++17 dls_step.cpp $(pkg-config --cflags --libs lc3sim) -o dls_step
// (PKG_CONFIG_PATH=PREFIX/lib/pkgconfig for an lc3sim installed under PREFIX). Prints the
// commanded joint velocity towards a tip target 5 cm away; exit 1 if it is not finite.
#include <cstdio>
#include <vector>

#include "lc3sim/control/dls.h"
#include "lc3sim/kinematics/joint_limits.h"

int main() {
  using lc3sim::kinematics::ChainJoint;
  // two revolute joints about z, 0.5 m links along x
  std::vector<ChainJoint> joints(2);
  joints[0].name = "shoulder";
  joints[1].name = "elbow";
  joints[1].X_PJ.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  for (ChainJoint& joint : joints) {
    joint.axis = Eigen::Vector3d::UnitZ();
    joint.lower = -3.0, joint.upper = 3.0, joint.velocity = 2.0, joint.effort = 10.0;
  }
  Eigen::Isometry3d X_LT = Eigen::Isometry3d::Identity();
  X_LT.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
  const lc3sim::kinematics::ChainModel chain("base", "tip", joints, X_LT);
  lc3sim::kinematics::JointLimits limits = lc3sim::kinematics::LimitsFromChain(chain);
  limits.ddq_max.setConstant(5.0);
  limits.ddq_min.setConstant(-5.0);

  lc3sim::kinematics::ChainData data(chain);
  lc3sim::control::ControllerInput input(2);
  input.q << 0.3, 0.6;
  lc3sim::kinematics::ForwardKinematics(chain, input.q, data);
  lc3sim::kinematics::ComputeJacobian(chain, data);
  input.J = data.J_BT_B;
  input.X_BE = data.X_BT;
  input.X_BR = data.X_BT;
  input.X_BR.translation() += Eigen::Vector3d(0.0, 0.05, 0.0);

  lc3sim::control::DlsController dls(lc3sim::control::DlsParameters{}, limits);
  lc3sim::control::ControllerOutput output(2);
  const lc3sim::control::StepStatus status = dls.Step(input, output);
  std::printf("dls: %s, dq_command = [%.6f, %.6f] rad/s\n", lc3sim::control::ToString(status),
              output.dq_command[0], output.dq_command[1]);
  return output.dq_command.allFinite() && status == lc3sim::control::StepStatus::kOk ? 0 : 1;
}
