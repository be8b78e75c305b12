#pragma once
// The measurement model of a run (private to runner/): what the controllers see of the
// simulated state — seeded Gaussian noise on q and q̇, an optional one-step delay, and
// injected faults that read NaN or Inf.
#include <random>

#include "lc3sim/scenario/scenario.h"
#include "runner/world.h"

namespace lc3sim::runner::internal {

class MeasurementModel {
 public:
  explicit MeasurementModel(const scenario::SimSpec& sim);

  // True when the controllers see the simulated state itself.
  bool exact() const { return exact_; }
  // Fills robot.measured_q/dq at time t [s] from robot.q/dq (and the previous step's
  // state under a delay), then remembers this step's state for the next.
  // `robot_index`: the robot's index in the scenario (the faults name theirs).
  void Measure(double t, int robot_index, RobotState& robot);

 private:
  const scenario::SimSpec& sim_;
  bool exact_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> q_noise_, dq_noise_;
};

}  // namespace lc3sim::runner::internal
