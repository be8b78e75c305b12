// The smallest use of lc3sim as a library: a UR10-like arm built in code from its DH
// parameters (no URDF), driven 0.2 m to a target by the DLS baseline and by robust LC³.
// Needs the control core only (lc3sim::control, Eigen). Exit 1 when a controller misses.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "control_loop.h"
#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/kinematics/joint_limits.h"

namespace {

using lc3sim::kinematics::ChainJoint;
using lc3sim::kinematics::ChainModel;

// Standard DH: T_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i) [m, rad].
struct DhRow {
  double d, a, alpha;
};
constexpr DhRow kUr10[] = {{0.1273, 0.0, M_PI / 2},   {0.0, -0.612, 0.0},       {0.0, -0.5723, 0.0},
                           {0.163941, 0.0, M_PI / 2}, {0.1157, 0.0, -M_PI / 2}, {0.0922, 0.0, 0.0}};

Eigen::Isometry3d DhOffset(const DhRow& row) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0.0, 0.0, row.d));
  X.translate(Eigen::Vector3d(row.a, 0.0, 0.0));
  X.rotate(Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX()));
  return X;
}

// Joint i rotates about z of its frame, which sits at the DH offset of joint i − 1.
ChainModel Ur10Chain() {
  std::vector<ChainJoint> joints;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    ChainJoint joint;
    joint.name = "joint" + std::to_string(i + 1);
    joint.X_PJ = X_PJ;
    joint.axis = Eigen::Vector3d::UnitZ();
    joint.lower = -2.0 * M_PI;
    joint.upper = 2.0 * M_PI;
    joint.velocity = i < 2 ? 2.0944 : 3.1416;  // UR10: 120 °/s base and shoulder, 180 °/s others
    joint.effort = i < 2 ? 330.0 : (i == 2 ? 150.0 : 56.0);
    joints.push_back(joint);
    X_PJ = DhOffset(kUr10[i]);
  }
  return ChainModel("base", "tool", joints, DhOffset(kUr10[5]));
}

}  // namespace

int main() {
  const ChainModel chain = Ur10Chain();
  lc3sim::kinematics::JointLimits limits = lc3sim::kinematics::LimitsFromChain(chain);
  limits.ddq_max.setConstant(5.0);  // [rad/s²]; not part of a URDF or DH table
  limits.ddq_min.setConstant(-5.0);

  Eigen::VectorXd q0(6);
  q0 << 0.0, -1.57, 1.57, -1.57, -1.57, 0.0;
  lc3sim::kinematics::ChainData data(chain);
  lc3sim::kinematics::ForwardKinematics(chain, q0, data);
  Eigen::Isometry3d X_BR = data.X_BT;  // the start pose, moved 0.2 m
  X_BR.translation() += Eigen::Vector3d(0.1, 0.1, -0.1414);

  lc3sim::control::TaskParameters task;
  task.dt = 1e-3;               // [s]
  task.gains.setConstant(2.0);  // [1/s]
  lc3sim::control::DlsParameters dls_parameters;
  dls_parameters.task = task;
  lc3sim::control::DlsController dls(dls_parameters, limits);
  lc3sim::control::Lc3Parameters lc3_parameters = lc3sim::control::Lc3Parameters::Robust();
  lc3_parameters.task = task;
  lc3sim::control::Lc3Controller lc3(lc3_parameters, limits);

  const int steps = 6000;  // 6 s
  const example::LoopResult dls_result = example::RunControlLoop(chain, dls, q0, X_BR, steps);
  const example::LoopResult lc3_result = example::RunControlLoop(chain, lc3, q0, X_BR, steps);
  std::printf("UR10 (DH, built in code), 0.2 m in %.1f s:\n", steps * task.dt);
  std::printf("  dls         final position error %.3g m, peak acceleration %.3g x the limit\n",
              dls_result.position_error_m, dls_result.peak_acceleration_ratio);
  std::printf("  lc3 robust  final position error %.3g m, peak acceleration %.3g x the limit\n",
              lc3_result.position_error_m, lc3_result.peak_acceleration_ratio);
  // DLS settles about 1 mm off (its damped nullspace projector); robust LC³ on the target,
  // within its acceleration limits.
  const bool ok = dls_result.position_error_m < 5e-3 && lc3_result.position_error_m < 1e-4 &&
                  lc3_result.peak_acceleration_ratio <= 1.0 + 1e-9;
  return ok ? 0 : 1;
}
