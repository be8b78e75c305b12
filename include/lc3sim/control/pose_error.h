#pragma once
/// \file
/// The pose error twist that drives the workspace reference velocity (docs/controllers.md,
/// "Reference velocity").

#include <Eigen/Geometry>

#include "lc3sim/kinematics/chain.h"

namespace lc3sim::control {

using kinematics::Vector6d;

/// How the pose error is measured.
enum class PoseErrorKind {
  /// Eq. (16): ln(S_e* ⊗ S_r), the logarithm of the relative pose dual quaternion,
  /// i.e. the screw twist that carries E onto R in unit time, as a spatial velocity.
  kDualQuaternionLog,
  /// Position difference p_R − p_E and rotation vector of R_R R_Eᵀ, each independently.
  kSplit,
};

/// "dual_quaternion_log" or "split".
const char* ToString(PoseErrorKind kind);

/// Error twist e = [v; ω] ([m], [rad]) from the end-effector pose X_WE to the reference
/// pose X_WR, expressed in W. For kDualQuaternionLog, v is the velocity of E's origin and
/// ω the angular velocity of the constant twist that takes E to R in one second.
Vector6d PoseError(const Eigen::Isometry3d& X_WE, const Eigen::Isometry3d& X_WR,
                   PoseErrorKind kind);

/// Position error |p_R − p_E| [m] and rotation angle of R_Eᵀ R_R [rad], for metrics.
double PositionErrorNorm(const Eigen::Isometry3d& X_WE, const Eigen::Isometry3d& X_WR);
double OrientationErrorAngle(const Eigen::Isometry3d& X_WE, const Eigen::Isometry3d& X_WR);

}  // namespace lc3sim::control
