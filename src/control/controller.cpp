#include "lc3sim/control/controller.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lc3sim/common/decimal.h"
#include "parameter_checks.h"

namespace lc3sim::control {

const char* ToString(StepStatus status) {
  switch (status) {
    case StepStatus::kOk:
      return "ok";
    case StepStatus::kRecovered:
      return "recovered";
    case StepStatus::kInfeasible:
      return "infeasible";
    case StepStatus::kSolverFailed:
      return "solver_failed";
    case StepStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

const char* ToString(TaskAxes axes) { return axes == TaskAxes::kPosition ? "position" : "pose"; }

namespace {

// A negative dof threw std::bad_alloc from Eigen, which names nothing.
int RequireDof(const char* owner, int dof) {
  if (dof < 0) {
    throw std::invalid_argument(std::string(owner) + ": dof must be ≥ 0, got " +
                                std::to_string(dof));
  }
  return dof;
}

}  // namespace

ControllerInput::ControllerInput(int dof)
    : q(Eigen::VectorXd::Zero(RequireDof("ControllerInput", dof))),
      dq(Eigen::VectorXd::Zero(dof)),
      J(6, dof) {
  J.setZero();
}

ControllerOutput::ControllerOutput(int dof)
    : dq_command(Eigen::VectorXd::Zero(RequireDof("ControllerOutput", dof))) {}

Controller::Controller(const TaskParameters& task, const JointLimits& limits)
    : task_(task), limits_(limits), task_jacobian_(Jacobian::Zero(6, limits.size())) {
  if (!(task.dt > 0.0) || !std::isfinite(task.dt)) {
    throw std::invalid_argument("controller: dt must be a positive number, got " +
                                ShortestDecimal(task.dt));
  }
  // the scenario loader's bound on sim.dt, in its words: dt = 1e6 s was taken
  if (task.dt > kMaxDt) {
    throw std::invalid_argument("controller: dt must be ≤ " + ShortestDecimal(kMaxDt) + " s, got " +
                                ShortestDecimal(task.dt));
  }
  internal::RequireKnown("controller", "pose_error", task.pose_error, PoseErrorKind::kSplit);
  internal::RequireKnown("controller", "pseudo_inverse", task.pseudo_inverse,
                         PseudoInverseMethod::kSvd);
  internal::RequireKnown("controller", "axes", task.axes, TaskAxes::kPosition);
  if (!task.gains.allFinite() || (task.gains.array() < 0.0).any()) {
    throw std::invalid_argument("controller: gains must be finite and ≥ 0");
  }
  if (limits.q_min.size() == 0) throw std::invalid_argument("controller: chain has no joints");
  if (const std::string problem = kinematics::CheckLimits(limits, limits.size());
      !problem.empty()) {
    throw std::invalid_argument("controller: " + problem);
  }
}

StepStatus Controller::Step(const ControllerInput& input, ControllerOutput& output) noexcept {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const Eigen::Index n = dof();
  StepStatus status;
  if (input.q.size() != n || input.dq.size() != n || input.J.cols() != n ||
      output.dq_command.size() != n) {
    ++counters_.steps;
    ++counters_.invalid_input;
    status = output.status = StepStatus::kInvalidInput;
  } else {
    status = ComputeStep(input, output);
  }
  output.step_duration_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  return status;
}

void ComputeReferenceVelocity(const TaskParameters& task, const ControllerInput& input,
                              ControllerOutput& output) {
  // A position task's error is p_R − p_E (the split error's linear part): the screw of the
  // dual-quaternion log would couple it to an orientation error that nothing corrects.
  const bool position_task = task.axes == TaskAxes::kPosition;
  output.pose_error =
      PoseError(input.X_BE, input.X_BR, position_task ? PoseErrorKind::kSplit : task.pose_error);
  output.V_reference = input.V_BR_feedforward + task.gains.cwiseProduct(output.pose_error);
  if (position_task) output.V_reference.tail<3>().setZero();
}

const Jacobian& Controller::TaskJacobian(const Jacobian& J) {
  if (task_.axes == TaskAxes::kPose) return J;
  // same size: a copy, no allocation; the angular rows stay the zeros of the constructor
  task_jacobian_.topRows<3>() = J.topRows<3>();
  return task_jacobian_;
}

void JointCentringVelocity(const JointLimits& limits, const Eigen::VectorXd& q,
                           Eigen::VectorXd& dq_rn) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double range = limits.q_max[i] - limits.q_min[i];
    if (std::isfinite(range) && range > 0.0) {
      const double centre = 0.5 * (limits.q_max[i] + limits.q_min[i]);
      dq_rn[i] = (centre - q[i]) / range;
    } else {
      dq_rn[i] = 0.0;
    }
  }
}

bool IsFinite(const ControllerInput& input) {
  return input.q.allFinite() && input.dq.allFinite() && input.J.allFinite() &&
         input.X_BE.matrix().allFinite() && input.X_BR.matrix().allFinite() &&
         input.V_BR_feedforward.allFinite();
}

void BrakingCommand(const JointLimits& limits, double dt, const Eigen::VectorXd& dq,
                    Eigen::VectorXd& dq_command) {
  for (Eigen::Index i = 0; i < dq.size(); ++i) {
    if (!std::isfinite(dq[i])) {
      dq_command[i] = 0.0;
      continue;
    }
    // Δq̇ towards zero, clamped to the acceleration box (Eq. 6).
    const double change = std::clamp(-dq[i], limits.ddq_min[i] * dt, limits.ddq_max[i] * dt);
    dq_command[i] = dq[i] + change;
  }
}

}  // namespace lc3sim::control
