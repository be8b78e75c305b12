#pragma once
/// \file
/// One finished run read back from its folder (README, "Outputs"): metrics.json (through
/// metrics::ReadMetricsJson), trace.csv, and the RunSpec it came from (LoadRuns(scenario_file)
/// matched by run id), so the robots, their base poses, chains and targets are known to the
/// figures.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "lc3sim/figures/trace.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/metrics/metrics.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::figures {

/// A controlled chain of the run, cut from its robot's model.
struct RunChain {
  const scenario::ChainSpec* spec = nullptr;  ///< into RunData::spec
  int robot = -1;                             ///< index into RunData::robots
  kinematics::ChainModel model;               ///< joints with their URDF joint indices
  metrics::ChainMetrics metrics;              ///< the chain of metrics.json
};

/// Everything known about one finished run. Not copyable (chains point into `spec`).
struct RunData {
  std::string dir;            ///< the run folder as given
  std::string id;             ///< run id (metrics.json `run`)
  std::string metrics_file;   ///< dir/metrics.json
  std::string scenario_file;  ///< the scenario file found for it
  /// metrics.json `failed` and `failure`: a run that stopped early (e.g. "simulation
  /// unstable at t = 0.002 s"); its figures say so (FailedNote()), as its numbers are not
  /// those of a finished run
  bool failed = false;
  std::string failure;
  std::string engine;      ///< metrics.json `engine`: "bullet" or "kinematic" ("" in a replay)
  scenario::RunSpec spec;  ///< the run as LoadRuns(scenario_file) expands it
  std::vector<kinematics::RobotModel> robots;  ///< like spec.scenario.robots
  std::vector<RunChain> chains;                ///< like spec.scenario.chains
  Trace trace;

  RunData() = default;  ///< empty; made by LoadRun()
  RunData(const RunData&) = delete;
  RunData& operator=(const RunData&) = delete;

  /// Index of the robot instance `name` in spec.scenario.robots; an empty name picks the
  /// only robot. Throws InputError naming the metrics file and listing the robots.
  int FindRobot(const std::string& name) const;
  /// The chain `name`. Throws InputError listing the run's chains.
  const RunChain& chain(const std::string& name) const;
};

/// " (failed: <why, cut at 60 characters>)" for a failed run, "" for one that finished:
/// what titles and labels of its figures carry, so that a run stopped after two steps is
/// not read as a finished one.
std::string FailedNote(const RunData& run);

/// Loads `run_dir`/metrics.json and trace.csv and re-expands the scenario file the run
/// came from (metrics.json `scenario_file`; a relative path is looked up from the current
/// folder, then from each folder above the run folder). Checks that the trace has the q,
/// dq, dq_cmd and ee columns of every chain. Throws InputError naming the file.
std::unique_ptr<RunData> LoadRun(const std::string& run_dir);

/// Joint positions of robot `robot` of `run` (indexed like its RobotModel::joints()) at
/// trace row `row`: each chain's joints from its `<chain>.q.<joint>` columns, any other
/// joint at 0 as in the simulation's start state.
std::vector<double> RobotJointPositions(const RunData& run, int robot, size_t row);

/// Writes the q columns of `chain` at `row` into `q` (indexed like the robot's joints).
void SetChainJointPositions(const RunData& run, const RunChain& chain, size_t row,
                            std::vector<double>& q);

/// The target poses of `chain` in the scenario's world frame, in order (empty for a
/// circle reference); kStart targets are offsets from the chain's start tip pose, as the
/// runner computes them.
std::vector<Eigen::Isometry3d> TargetPoses(const RunData& run, const RunChain& chain);

}  // namespace lc3sim::figures
