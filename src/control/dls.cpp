#include "lc3sim/control/dls.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "lc3sim/common/decimal.h"

namespace lc3sim::control {

DlsController::DlsController(const DlsParameters& parameters, const JointLimits& limits)
    : Controller(parameters.task, limits),
      parameters_(parameters),
      pseudo_inverse_(limits.size(), parameters.task.pseudo_inverse, parameters.task.damping,
                      parameters.task.singular_threshold, parameters.nullspace),
      dq_rn_(Eigen::VectorXd::Zero(limits.size())),
      nullspace_step_(Eigen::VectorXd::Zero(limits.size())) {
  // a NaN gain made every command NaN, reported as "ok"; a negative one drives the joints
  // away from the centres of their ranges (Eq. 17)
  if (!(parameters.nullspace_gain >= 0.0) || !std::isfinite(parameters.nullspace_gain)) {
    throw std::invalid_argument("dls: nullspace_gain must be finite and ≥ 0, got " +
                                ShortestDecimal(parameters.nullspace_gain));
  }
}

StepStatus DlsController::ComputeStep(const ControllerInput& input,
                                      ControllerOutput& output) noexcept {
  ++counters_.steps;
  output.task_scale = 1.0;
  if (!IsFinite(input)) {
    ++counters_.invalid_input;
    BrakingCommand(limits_, task_.dt, input.dq, output.dq_command);
    output.nullspace_gain = 0.0;
    return output.status = StepStatus::kInvalidInput;
  }
  ComputeReferenceVelocity(task_, input, output);
  pseudo_inverse_.Compute(TaskJacobian(input.J));
  JointCentringVelocity(limits_, input.q, dq_rn_);
  // q̇_u = J⁺ Ẋ_r + g N q̇_rn
  output.dq_command.noalias() = pseudo_inverse_.pinv() * output.V_reference;
  pseudo_inverse_.ProjectOntoNullspace(dq_rn_, nullspace_step_);
  output.dq_command.noalias() += parameters_.nullspace_gain * nullspace_step_;
  if (!output.dq_command.allFinite()) {
    // Finite but extreme inputs (J entries of 1e160: JJᵀ overflows) gave a NaN command
    // reported as ok; LC³ reports kSolverFailed there, and so does DLS, braking instead.
    ++counters_.solver_failed;
    BrakingCommand(limits_, task_.dt, input.dq, output.dq_command);
    output.nullspace_gain = 0.0;
    return output.status = StepStatus::kSolverFailed;
  }
  output.nullspace_gain = parameters_.nullspace_gain;
  return output.status = StepStatus::kOk;
}

}  // namespace lc3sim::control
