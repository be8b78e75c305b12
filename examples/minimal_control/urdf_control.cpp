// lc3sim as a library with a robot from a URDF: urdf_control ROBOT.urdf BASE TIP Q0
// (e.g. PREFIX/share/lc3sim/robots/ur10/ur10.urdf base_link tool0 0,-1.57,1.57,-1.57,-1.57,0).
// Paper LC³ drives the tip 0.2 m from rest at Q0 [rad] with its LP on the built-in simplex
// and on lp_solve, which this program registers (lc3sim::lpsolve). Exit 1 when one
// misses, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>

#include "control_loop.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/lpsolve/lpsolve.h"
#include "lc3sim/urdf/urdf.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr,
                 "usage: urdf_control ROBOT.urdf BASE_LINK TIP_LINK Q0 (comma-separated [rad])\n");
    return 2;
  }
  lc3sim::lpsolve::RegisterLpSolveBackend();
  try {
    const lc3sim::kinematics::RobotModel robot = lc3sim::urdf::LoadUrdf(argv[1]);
    const lc3sim::kinematics::ChainModel chain =
        lc3sim::kinematics::MakeChain(robot, argv[2], argv[3]);
    lc3sim::kinematics::JointLimits limits = lc3sim::kinematics::LimitsFromChain(chain);
    limits.ddq_max.setConstant(5.0);  // [rad/s²]: URDF has no acceleration limits
    limits.ddq_min.setConstant(-5.0);

    // the start configuration, at rest
    const int n = chain.dof();
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    std::istringstream values(argv[4]);
    std::string value;
    int count = 0;
    for (; std::getline(values, value, ','); ++count) {
      if (count < n) q0[count] = std::stod(value);
    }
    if (count != n) {
      std::fprintf(stderr, "urdf_control: Q0: expected %d joint values, got %d\n", n, count);
      return 2;
    }
    lc3sim::kinematics::ChainData data(chain);
    lc3sim::kinematics::ForwardKinematics(chain, q0, data);
    Eigen::Isometry3d X_BR = data.X_BT;
    X_BR.translation() += Eigen::Vector3d(0.1, 0.1, -0.1414);

    std::printf("%s, %s → %s (%d joints), 0.2 m in 6 s, paper LC³:\n", robot.name().c_str(),
                argv[2], argv[3], n);
    bool ok = true;
    for (const lc3sim::control::LpBackend backend :
         {lc3sim::control::LpBackend::kSimplex, lc3sim::control::LpBackend::kLpSolve}) {
      lc3sim::control::Lc3Parameters parameters = lc3sim::control::Lc3Parameters::Paper();
      parameters.task.gains.setConstant(2.0);  // [1/s]
      parameters.lp_backend = backend;
      lc3sim::control::Lc3Controller controller(parameters, limits);
      const example::LoopResult result = example::RunControlLoop(chain, controller, q0, X_BR, 6000);
      std::printf("  LP on %-8s final position error %.3g m, peak acceleration %.3g x the limit\n",
                  std::string(lc3sim::control::ToString(backend)).c_str(), result.position_error_m,
                  result.peak_acceleration_ratio);
      // paper LC³ keeps the damped nullspace projector: about 1 mm off the target
      ok = ok && result.position_error_m < 5e-3 && result.peak_acceleration_ratio <= 1.0 + 1e-9;
    }
    return ok ? 0 : 1;
  } catch (const lc3sim::InputError& error) {
    std::fprintf(stderr, "urdf_control: %s\n", error.what());
    return 2;
  } catch (const std::invalid_argument& error) {  // std::stod
    std::fprintf(stderr, "urdf_control: Q0: not a number (%s)\n", error.what());
    return 2;
  }
}
