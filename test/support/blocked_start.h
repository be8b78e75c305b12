#pragma once
// A fast UR10 start that blocks the direction objective: run r002 of
// scenarios/report/ur10_random.yaml, whose elbow reaches its lower limit while the way to
// the target needs it further down (docs/controllers.md, "Direction objective", blocked
// steps). Shared by the controller tests and the allocation test.
#include "lc3sim/control/controller.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/kinematic_servo.h"

namespace lc3sim::test {

struct BlockedStart {
  scenario::LoadedChain loaded;    ///< the UR10 in the workcell's joint limits
  control::ControllerInput input;  ///< start state and target
};

inline BlockedStart Ur10BlockedStart() {
  BlockedStart start{scenario::LoadChain("ur10", "base_link", "tool0"),
                     control::ControllerInput(6)};
  scenario::LoadedChain& loaded = start.loaded;
  loaded.limits.q_min << -0.6, -2.17, 0.97, -2.17, -2.17, -0.6;
  loaded.limits.q_max << 0.6, -0.97, 2.17, -0.97, -0.97, 0.6;
  Eigen::VectorXd q(6), dq(6);
  q << 0.2122993918, -1.821250579, 1.303552865, -1.688274822, -1.805088172, -0.1305140069;
  dq << 0.9311351853, -1.261774935, 0.7755680068, 0.9926117807, -0.6706822446, -0.5653688524;
  kinematics::ChainData data(loaded.chain);
  start.input = ServoStart(loaded.chain, data, q, dq,
                           Eigen::Vector3d(0.1261550737, 0.03547974269, 0.0861915923));
  return start;
}

}  // namespace lc3sim::test
