#pragma once
/// \file
/// Jacobian damped least-squares baseline (the paper's comparison; docs/controllers.md):
///
///     q̇_u = J⁺ Ẋ_r + g N q̇_rn
///
/// feed-forward only: it ignores the measured velocity and every joint limit, which is
/// why it produces the start-up spike of the paper's Figs. 4 and 6.

#include "lc3sim/control/controller.h"

namespace lc3sim::control {

/// DLS parameters.
struct DlsParameters {
  TaskParameters task;
  double nullspace_gain = 1.0;  ///< g ≥ 0, scale of the joint-centring term [-]
  /// N of the joint-centring term: kDamped (the paper's N = I − J⁺J) or kExact.
  NullspaceProjector nullspace = NullspaceProjector::kDamped;
};

/// The DLS baseline controller.
class DlsController final : public Controller {
 public:
  /// Limits are used only for joint centring (Eq. 17) and for braking: on a non-finite
  /// input (kInvalidInput), and where finite but extreme inputs (J entries of 1e160, whose
  /// JJᵀ overflows) give a non-finite command (kSolverFailed, counted in solver_failed,
  /// as LC³ reports its solver failing on them; BrakingCommand()).
  DlsController(const DlsParameters& parameters, const JointLimits& limits);

  std::string_view name() const override { return "dls"; }
  std::string_view mode() const override { return "baseline"; }
  const DlsParameters& parameters() const { return parameters_; }

 private:
  StepStatus ComputeStep(const ControllerInput& input, ControllerOutput& output) noexcept override;

  DlsParameters parameters_;
  DampedPseudoInverse pseudo_inverse_;
  Eigen::VectorXd dq_rn_;           // Eq. (17)
  Eigen::VectorXd nullspace_step_;  // N q̇_rn
};

}  // namespace lc3sim::control
