// A position task (TaskAxes::kPosition, docs/controllers.md "Task axes"): the controllers
// track the tip's point only. The target's orientation and the angular feed-forward change
// no command, and on a kinematic servo the tip reaches the point while its orientation,
// left free, stays away from the target's.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/kinematic_servo.h"
#include "support/random_states.h"

namespace lc3sim::control {
namespace {

// DLS, paper LC³ and robust LC³ with the given task axes and task gain K [1/s].
std::vector<std::unique_ptr<Controller>> Controllers(const JointLimits& limits, TaskAxes axes,
                                                     double gain = 1.0) {
  DlsParameters dls;
  Lc3Parameters paper = Lc3Parameters::Paper();
  Lc3Parameters robust = Lc3Parameters::Robust();
  for (TaskParameters* task : {&dls.task, &paper.task, &robust.task}) {
    task->axes = axes;
    task->gains.setConstant(gain);
  }
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(std::make_unique<DlsController>(dls, limits));
  controllers.push_back(std::make_unique<Lc3Controller>(paper, limits));
  controllers.push_back(std::make_unique<Lc3Controller>(robust, limits));
  return controllers;
}

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
  return Eigen::AngleAxisd(0.2 + 0.1 * std::abs(normal(rng)), axis.normalized()).toRotationMatrix();
}

// The same state twice, the second target turned and given an angular feed-forward: a
// position task commands the same bits for both (each on a controller of its own, as LC³
// builds on its previous command); with a pose task DLS's command changes every time (LC³'s
// may not, where its LP holds the task scale at a bound), so the comparison can fail.
TEST(TaskAxesTest, APositionTaskIgnoresTheTargetOrientation) {
  const scenario::LoadedChain chains[] = {scenario::LoadChain("ur10", "base_link", "tool0"),
                                          scenario::LoadChain("baxter", "base", "right_hand")};
  std::mt19937_64 rng(41);
  for (const scenario::LoadedChain& chain : chains) {
    const int n = chain.chain.dof();
    test::RandomStateGenerator states(chain, {2, 4}, 43);
    for (TaskAxes axes : {TaskAxes::kPosition, TaskAxes::kPose}) {
      int differing = 0;
      for (int trial = 0; trial < 40; ++trial) {
        ControllerInput input(n);
        states.Fill(test::StateKind::kOrdinary, input);
        ControllerInput turned = input;
        turned.X_BR.linear() = RandomRotation(rng) * input.X_BR.linear();
        turned.V_BR_feedforward.tail<3>() = Eigen::Vector3d(0.3, -0.2, 0.1);
        auto as_given = Controllers(chain.limits, axes);
        auto as_turned = Controllers(chain.limits, axes);
        for (size_t c = 0; c < as_given.size(); ++c) {
          ControllerOutput a(n), b(n);
          as_given[c]->Step(input, a);
          as_turned[c]->Step(turned, b);
          if (axes == TaskAxes::kPosition) {
            EXPECT_EQ(a.dq_command, b.dq_command)
                << as_given[c]->name() << " " << as_given[c]->mode() << ", trial " << trial;
          } else {
            differing += a.dq_command != b.dq_command;
          }
        }
      }
      if (axes == TaskAxes::kPose) {
        EXPECT_GE(differing, 40);
      }
    }
  }
}

// A UR10 from a bent start to a point 0.21 m away whose target orientation is turned by
// 0.5 rad, at K = 2/s for 8 s: with a position task every controller brings the tip to the
// point (robust LC³
// with its exact projector to 1e-6 m, DLS and paper LC³ to the damped projector's bias,
// below the 1 mm tolerance), and the orientation error stays where the task left it.
TEST(TaskAxesTest, OnAPositionTaskTheTipReachesThePointWithItsOrientationFree) {
  const scenario::LoadedChain ur10 = scenario::LoadChain("ur10", "base_link", "tool0");
  const int n = ur10.chain.dof();
  Eigen::VectorXd q0(n);
  q0 << 0.3, -1.2, 1.5, -1.9, -1.4, 0.2;
  const double dt = 1e-3;
  auto controllers = Controllers(ur10.limits, TaskAxes::kPosition, 2.0);
  for (auto& controller : controllers) {
    kinematics::ChainData data(ur10.chain);
    ControllerInput input = test::ServoStart(ur10.chain, data, q0, Eigen::VectorXd::Zero(n),
                                             Eigen::Vector3d(0.1, 0.15, -0.1));
    input.X_BR.linear() =
        Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()) * input.X_BR.linear();
    ControllerOutput output(n);
    for (int step = 0; step < 8000; ++step) {
      test::KinematicServoStep(ur10.chain, data, *controller, input, output, dt);
    }
    kinematics::ForwardKinematics(ur10.chain, input.q, data);
    const double position_error = PositionErrorNorm(data.X_BT, input.X_BR);
    const double orientation_error = OrientationErrorAngle(data.X_BT, input.X_BR);
    const bool exact = controller->mode() == "robust";
    EXPECT_LE(position_error, exact ? 1e-6 : 1e-3)
        << controller->name() << " " << controller->mode();
    EXPECT_GT(orientation_error, 0.3) << controller->name() << " " << controller->mode();
  }
}

}  // namespace
}  // namespace lc3sim::control
