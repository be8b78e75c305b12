#pragma once
// The reference pose of a chain over time (private to runner/): piecewise-constant targets
// held in turn, or a circle with a smooth angular-speed ramp; all in the chain base B.
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "lc3sim/control/controller.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::runner::internal {

class Reference {
 public:
  Reference() = default;
  // Targets relative to the start pose X_BE0 of the tip, for a chain whose base sits at
  // X_WB in the world (scenario::TargetPose gives each target's world pose).
  Reference(const scenario::ChainSpec& spec, const Eigen::Isometry3d& X_WB,
            const Eigen::Isometry3d& X_BE0);

  bool is_circle() const { return circle_.has_value(); }
  // Index of the target active at t (0 for a circle).
  int ActiveTarget(double t) const;
  // Pose X_BR and feed-forward twist V_ff [m/s; rad/s] at time t [s].
  void At(double t, Eigen::Isometry3d& X_BR, control::Vector6d& V_ff) const;
  // World positions of the targets, in order (empty for a circle).
  const std::vector<Eigen::Vector3d>& target_positions_W() const { return p_WR_; }

 private:
  std::vector<Eigen::Isometry3d> X_BR_;  // targets
  std::vector<double> switch_time_;      // target j is active from switch_time_[j]
  std::vector<Eigen::Vector3d> p_WR_;
  std::optional<scenario::CircleReference> circle_;
  Eigen::Isometry3d X_BE0_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d circle_center_B_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d circle_normal_B_ = Eigen::Vector3d::UnitZ();
};

}  // namespace lc3sim::runner::internal
