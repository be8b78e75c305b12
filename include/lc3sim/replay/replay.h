#pragma once
/// \file
/// `lc3sim replay LOG.csv --scenario S.yaml -o DIR` (README, "Replaying a robot log"): the
/// log's joint states fed open loop through each controller variant of the scenario, one
/// run per variant (and per sweep point), written by the batch's writer like `lc3sim run`;
/// when the log has recorded commands, one more run, `<scenario>-recorded`, holds them,
/// so that their limit usage stands beside each controller's in summary.csv.

#include <string>
#include <vector>

#include "lc3sim/batch/batch.h"
#include "lc3sim/replay/joint_log.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::replay {

/// The variant, controller and mode of the recorded commands' run.
inline constexpr const char* kRecordedVariant = "recorded";

/// A replay read and checked; nothing written yet.
struct ReplayPlan {
  std::string scenario_file;  ///< as given
  JointLog log;
  std::vector<scenario::RunSpec> runs;  ///< the scenario's runs, then the recorded one
  std::string recorded_run;             ///< id of the recorded commands' run, or ""
  /// Why the results may mislead, for the caller to show (without "lc3sim: warning: "):
  /// a log whose rows are not sim.dt apart (LogRateWarnings()), or whose q lies far beyond
  /// the limits (LogRangeWarnings()).
  std::vector<std::string> warnings;
  /// What the caller should know to read the results (without "lc3sim: note: "): a log
  /// whose t does not start at 0 is replayed from 0.
  std::vector<std::string> notes;
};

/// A warning for each distinct sim.dt of `runs` that differs by more than 1 % from the
/// median interval of the log's rows: each controller takes its command to act for
/// sim.dt (its acceleration bounds and Ẍ_r are per sim.dt), so a 100 Hz log replayed at
/// the default 1 ms shows commands ten times as abrupt as they would be at the log's rate.
/// And one when some intervals are not within half of that median (dropped samples, a
/// pause, a burst), naming the furthest by its lines: each row is one step of sim.dt.
/// Throws InputError (field `t`) when that median exceeds scenario::kMaxDt: the log's t
/// is then not in seconds.
std::vector<std::string> LogRateWarnings(const JointLog& log,
                                         const std::vector<scenario::RunSpec>& runs);

/// A warning for each chain whose recorded q lies more than 0.5 rad (m) beyond a joint's
/// limits, or else whose q̇ exceeds 20× a joint's velocity limit, naming the joint and the
/// line: a log in degrees or millimetres, most likely.
std::vector<std::string> LogRangeWarnings(const JointLog& log, const scenario::Scenario& scenario);

/// Loads the scenario file and the log, checked against each other. Throws InputError
/// (naming file, line and field or column) before anything runs.
ReplayPlan PlanReplay(const std::string& log_path, const std::string& scenario_path,
                      bool log_reference);

/// Refuses, before the folder is touched, an output folder where the replay would write
/// over what it must not: the log it reads (a run's trace.csv, replayed into that run's
/// batch folder), or a run folder of the same id holding a run that is not a replay (a
/// simulation: `run` and `replay` give a scenario's runs the same ids). Throws InputError
/// naming the folder (field `field`: the caller's name for the output folder).
void CheckReplayOutputFolder(const ReplayPlan& plan, const std::string& output_dir,
                             const std::string& field);

/// The record of the recorded commands' run: the log's states and commands, with the
/// tip and the reference as a replay of `base` (any run of the scenario) computes them.
runner::RunRecord RecordedRun(const ReplayPlan& plan, const scenario::RunSpec& base);

/// Replays every run of `plan` with batch::ExecuteBatch (its threads, outputs and batch
/// files, `options.execute` set here); batch.json's inputs are the scenario file and the
/// log, and the robot files its runs load.
batch::BatchResult ExecuteReplay(const ReplayPlan& plan, batch::BatchOptions options);

}  // namespace lc3sim::replay
