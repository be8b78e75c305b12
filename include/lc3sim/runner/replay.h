#pragma once
/// \file
/// A run's controllers fed open loop from recorded joint states (README, "Replaying a
/// robot log"): each step's measured state is the recorded one, whatever the commands; the
/// record is made by the same code as a simulated run's, so trace and metrics are too.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::runner {

/// One chain's recorded states, per step k (row-major, k·n + i for joint i).
struct RecordedChain {
  std::vector<double> q;   ///< measured q_a [rad]
  std::vector<double> dq;  ///< measured q̇_a [rad/s]
  /// The reference pose per step, in world; when empty, the scenario's targets.
  std::vector<Eigen::Isometry3d> X_WR;
};

/// Recorded joint states for every chain of a scenario, in its chain order.
struct RecordedStates {
  std::vector<double> t;  ///< [s] per step, increasing
  std::vector<RecordedChain> chains;
};

/// Runs `run`'s controllers on `states`: the start state is the first step's, the reference
/// is the scenario's (started from that state) or the recorded one, and the controllers'
/// Δt the scenario's `sim.dt`. Nothing is simulated (the record's engine is "replay"; true
/// and measured state are the recorded one). Deterministic; a failing replay never throws
/// (the record says why). `states` must fit the scenario's chains (replay::ReadJointLog).
RunRecord ReplayRun(const scenario::RunSpec& run, const RecordedStates& states);

}  // namespace lc3sim::runner
