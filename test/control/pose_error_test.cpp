#include "lc3sim/control/pose_error.h"

#include <gtest/gtest.h>

namespace lc3sim::control {
namespace {

Eigen::Isometry3d Pose(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

const PoseErrorKind kKinds[] = {PoseErrorKind::kDualQuaternionLog, PoseErrorKind::kSplit};

TEST(PoseErrorTest, PureTranslationIsThePositionDifference) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto X_WE = Pose({1, 2, 3}, R);
  const auto X_WR = Pose({1.1, 1.8, 3.3}, R);
  for (PoseErrorKind kind : kKinds) {
    Vector6d expected;
    expected << 0.1, -0.2, 0.3, 0, 0, 0;
    EXPECT_LE((PoseError(X_WE, X_WR, kind) - expected).norm(), 1e-12) << ToString(kind);
  }
}

TEST(PoseErrorTest, PureRotationIsTheWorldRotationVector) {
  const Eigen::Vector3d axis = Eigen::Vector3d(-1, 0.5, 2).normalized();
  const Eigen::Matrix3d R_WE = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto X_WE = Pose({0.4, -0.2, 0.9}, R_WE);
  const auto X_WR = Pose({0.4, -0.2, 0.9}, Eigen::AngleAxisd(0.5, axis) * R_WE);
  for (PoseErrorKind kind : kKinds) {
    Vector6d expected;
    expected << 0, 0, 0, 0.5 * axis;
    EXPECT_LE((PoseError(X_WE, X_WR, kind) - expected).norm(), 1e-12) << ToString(kind);
  }
}

// R is E turned π/2 about z and moved 1 m along x. By hand: that is a rotation about the
// point c = (½, ½, 0), so the screw's ω = (0, 0, π/2) and the velocity of E's origin is
// ω × (0 − c) = (π/4, −π/4, 0). The split error is simply (1, 0, 0, 0, 0, π/2).
TEST(PoseErrorTest, TranslationAndRotationFollowTheScrew) {
  const auto X_WE = Eigen::Isometry3d::Identity();
  const auto X_WR =
      Pose({1, 0, 0}, Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  Vector6d screw, split;
  screw << M_PI / 4, -M_PI / 4, 0, 0, 0, M_PI / 2;
  split << 1, 0, 0, 0, 0, M_PI / 2;
  EXPECT_LE((PoseError(X_WE, X_WR, PoseErrorKind::kDualQuaternionLog) - screw).norm(), 1e-12);
  EXPECT_LE((PoseError(X_WE, X_WR, PoseErrorKind::kSplit) - split).norm(), 1e-12);
}

// The screw error is frame-consistent: moving both poses by the same world transform
// rotates the error twist (its velocity is that of E's origin, so no lever-arm term).
TEST(PoseErrorTest, DualQuaternionErrorIsEquivariantUnderWorldRotation) {
  const auto X_WE =
      Pose({0.3, 0.1, -0.2}, Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix());
  const auto X_WR =
      Pose({-0.1, 0.5, 0.4},
           Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix());
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const auto X_VW = Pose({0, 0, 0}, R);
  const Vector6d e = PoseError(X_WE, X_WR, PoseErrorKind::kDualQuaternionLog);
  const Vector6d e_rotated = PoseError(X_VW * X_WE, X_VW * X_WR, PoseErrorKind::kDualQuaternionLog);
  EXPECT_LE((e_rotated.head<3>() - R * e.head<3>()).norm(), 1e-12);
  EXPECT_LE((e_rotated.tail<3>() - R * e.tail<3>()).norm(), 1e-12);
}

TEST(PoseErrorTest, TinyRotationUsesTheSeriesWithoutLosingTranslation) {
  const auto X_WE = Eigen::Isometry3d::Identity();
  const auto X_WR =
      Pose({0.2, 0, 0}, Eigen::AngleAxisd(1e-12, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  const Vector6d e = PoseError(X_WE, X_WR, PoseErrorKind::kDualQuaternionLog);
  EXPECT_NEAR(e[0], 0.2, 1e-12);
  EXPECT_NEAR(e[5], 1e-12, 1e-18);
  EXPECT_TRUE(e.allFinite());
}

TEST(PoseErrorTest, ErrorNormsForMetrics) {
  const auto X_WE = Eigen::Isometry3d::Identity();
  const auto X_WR =
      Pose({0, 3, 4}, Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitX()).toRotationMatrix());
  EXPECT_DOUBLE_EQ(PositionErrorNorm(X_WE, X_WR), 5.0);
  EXPECT_NEAR(OrientationErrorAngle(X_WE, X_WR), 0.25, 1e-15);
}

}  // namespace
}  // namespace lc3sim::control
