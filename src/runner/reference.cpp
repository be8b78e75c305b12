#include "runner/reference.h"

#include <cmath>

namespace lc3sim::runner::internal {

Reference::Reference(const scenario::ChainSpec& spec, const Eigen::Isometry3d& X_WB,
                     const Eigen::Isometry3d& X_BE0)
    : X_BE0_(X_BE0) {
  const Eigen::Isometry3d X_WE0 = X_WB * X_BE0;
  if (spec.circle) {
    circle_ = spec.circle;
    circle_center_B_ = X_WB.inverse() * (X_WE0.translation() + spec.circle->center_offset);
    circle_normal_B_ = X_WB.linear().transpose() * spec.circle->normal;
    return;
  }
  std::vector<scenario::Target> targets = spec.targets;
  if (targets.empty()) targets.push_back(scenario::Target{});  // hold the start pose
  double time = 0.0;
  for (const scenario::Target& target : targets) {
    const Eigen::Isometry3d X_WR = scenario::TargetPose(target, X_WE0);
    X_BR_.push_back(X_WB.inverse() * X_WR);
    p_WR_.push_back(X_WR.translation());
    switch_time_.push_back(time);
    time += target.hold;
  }
}

int Reference::ActiveTarget(double t) const {
  int active = 0;
  for (size_t j = 1; j < switch_time_.size(); ++j) {
    if (t >= switch_time_[j] - 1e-12) active = static_cast<int>(j);
  }
  return active;
}

void Reference::At(double t, Eigen::Isometry3d& X_BR, control::Vector6d& V_ff) const {
  V_ff.setZero();
  if (!circle_) {
    X_BR = X_BR_[ActiveTarget(t)];
    return;
  }
  // Angular speed ramps up linearly over `ramp` seconds, then stays at 2π/period.
  const double omega = 2.0 * M_PI / circle_->period;
  const double ramp = circle_->ramp;
  const double angle = t < ramp ? 0.5 * omega * t * t / ramp : omega * (t - 0.5 * ramp);
  const double rate = t < ramp ? omega * t / ramp : omega;
  const Eigen::Vector3d arm = X_BE0_.translation() - circle_center_B_;
  const Eigen::Vector3d rotated = Eigen::AngleAxisd(angle, circle_normal_B_) * arm;
  X_BR = X_BE0_;
  X_BR.translation() = circle_center_B_ + rotated;
  V_ff.head<3>() = rate * circle_normal_B_.cross(rotated);
}

}  // namespace lc3sim::runner::internal
