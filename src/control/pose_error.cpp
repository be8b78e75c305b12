#include "lc3sim/control/pose_error.h"

#include <cmath>

namespace lc3sim::control {
namespace {

// Below this |vector part| of the rotation quaternion (≈ half the angle) the log uses its
// first-order series, which is exact to rounding there.
constexpr double kSmallHalfAngle = 1e-9;

// Eq. (16): ln(S) of the unit dual quaternion S = r + ε d of X_ER, with d = ½ t ⊗ r.
// Writing S = cos(Θ/2) + sin(Θ/2) L with the dual angle Θ and dual unit axis L,
// ln S = (Θ/2) L = ½ (ω + ε v), where (ω, v) is the body twist of E carrying it to R.
void DualQuaternionLog(const Eigen::Quaterniond& r, const Eigen::Vector3d& t,
                       Eigen::Vector3d& omega_E, Eigen::Vector3d& v_E) {
  // Shortest of the two dual quaternions of the same pose.
  const double s = r.w() < 0.0 ? -1.0 : 1.0;
  const double w = s * r.w();
  const Eigen::Vector3d u = s * r.vec();
  // d = ½ (0, t) ⊗ (w, u)
  const double d_w = -0.5 * t.dot(u);
  const Eigen::Vector3d d_u = 0.5 * (w * t + t.cross(u));

  const double norm_u = u.norm();
  if (norm_u < kSmallHalfAngle) {
    omega_E = 2.0 * u / w;
    v_E = t - 0.5 * omega_E.cross(t);
    return;
  }
  const double half_angle = std::atan2(norm_u, w);                      // real part of Θ/2
  const double norm_dual = u.dot(d_u) / norm_u;                         // dual part of |vector|
  const double half_angle_dual = w * norm_dual - norm_u * d_w;          // dual part of Θ/2
  const Eigen::Vector3d axis = u / norm_u;                              // real part of L
  const Eigen::Vector3d axis_dual = (d_u - axis * norm_dual) / norm_u;  // dual part of L
  omega_E = 2.0 * half_angle * axis;
  v_E = 2.0 * (half_angle_dual * axis + half_angle * axis_dual);
}

}  // namespace

const char* ToString(PoseErrorKind kind) {
  return kind == PoseErrorKind::kSplit ? "split" : "dual_quaternion_log";
}

Vector6d PoseError(const Eigen::Isometry3d& X_WE, const Eigen::Isometry3d& X_WR,
                   PoseErrorKind kind) {
  Vector6d e;
  if (kind == PoseErrorKind::kSplit) {
    e.head<3>() = X_WR.translation() - X_WE.translation();
    const Eigen::AngleAxisd rotation(X_WR.linear() * X_WE.linear().transpose());
    e.tail<3>() = rotation.angle() * rotation.axis();
    return e;
  }
  // Relative pose in E, S_e* ⊗ S_r = X_ER; its log is a body twist, rotated into W.
  const Eigen::Matrix3d& R_WE = X_WE.linear();
  const Eigen::Matrix3d R_ER = R_WE.transpose() * X_WR.linear();
  const Eigen::Vector3d p_ER = R_WE.transpose() * (X_WR.translation() - X_WE.translation());
  Eigen::Vector3d omega_E, v_E;
  DualQuaternionLog(Eigen::Quaterniond(R_ER).normalized(), p_ER, omega_E, v_E);
  e.head<3>() = R_WE * v_E;
  e.tail<3>() = R_WE * omega_E;
  return e;
}

double PositionErrorNorm(const Eigen::Isometry3d& X_WE, const Eigen::Isometry3d& X_WR) {
  return (X_WR.translation() - X_WE.translation()).norm();
}

double OrientationErrorAngle(const Eigen::Isometry3d& X_WE, const Eigen::Isometry3d& X_WR) {
  const Eigen::Quaterniond q(X_WE.linear().transpose() * X_WR.linear());
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

}  // namespace lc3sim::control
