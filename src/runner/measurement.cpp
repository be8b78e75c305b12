#include "runner/measurement.h"

#include <cmath>
#include <limits>

namespace lc3sim::runner::internal {

MeasurementModel::MeasurementModel(const scenario::SimSpec& sim)
    : sim_(sim),
      exact_(sim.q_noise == 0.0 && sim.dq_noise == 0.0 && sim.delay_steps == 0 &&
             sim.faults.empty()),
      rng_(sim.seed),
      q_noise_(0.0, sim.q_noise > 0 ? sim.q_noise : 1.0),
      dq_noise_(0.0, sim.dq_noise > 0 ? sim.dq_noise : 1.0) {}

void MeasurementModel::Measure(double t, int robot_index, RobotState& robot) {
  // noise on the true state, optionally one step late (draws interleaved per joint, q then q̇)
  const std::vector<double>& source_q = sim_.delay_steps == 1 ? robot.previous_q : robot.q;
  const std::vector<double>& source_dq = sim_.delay_steps == 1 ? robot.previous_dq : robot.dq;
  for (size_t j = 0; j < robot.q.size(); ++j) {
    robot.measured_q[j] = source_q[j] + (sim_.q_noise > 0 ? q_noise_(rng_) : 0.0);
    robot.measured_dq[j] = source_dq[j] + (sim_.dq_noise > 0 ? dq_noise_(rng_) : 0.0);
  }
  if (sim_.delay_steps == 1) {  // only a delay reads them back
    robot.previous_q = robot.q;
    robot.previous_dq = robot.dq;
  }
  // injected measurement faults (sim.faults)
  for (const scenario::MeasurementFault& fault : sim_.faults) {
    // the robot and joint resolved when the scenario was read, not by name each step
    if (fault.robot != robot_index) continue;
    if (t < fault.at - 1e-12 || t >= fault.at + fault.duration - 1e-12) continue;
    const size_t j = static_cast<size_t>(fault.joint_index);
    const double bad = fault.infinite ? std::numeric_limits<double>::infinity() : std::nan("");
    robot.measured_q[j] = bad;
    robot.measured_dq[j] = bad;
  }
}

}  // namespace lc3sim::runner::internal
