#pragma once
/// \file
/// Statistics of a batch's chains per scenario and controller variant, and per value of
/// each grid-sweep path (README, "Analysing a batch"): how often and how much each limit
/// was violated, LP infeasible and recovered steps, convergence rate and time, path
/// deviation, peak ratios. Works from the runs' typed metrics. `lc3sim run` writes them as
/// statistics.csv and statistics.md (WriteBatchOutputs); `lc3sim report` evaluates its
/// claims on the same groups.

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "lc3sim/metrics/metrics.h"

namespace lc3sim::batch {

/// Distribution summary of one metric over chains.
struct Distribution {
  size_t count = 0;  ///< chains with a value
  double median = 0.0, p90 = 0.0, max = 0.0, mean = 0.0;
};

/// One scenario × variant group (every chain of every run of it), or, when `sweep_path`
/// is set, the chains of the runs whose grid-sweep value at that path is `sweep_value`.
struct GroupStatistics {
  std::string scenario, variant, controller, mode, engine;
  std::string sweep_path;  ///< "" for the whole scenario × variant
  double sweep_value = std::numeric_limits<double>::quiet_NaN();  ///< the path's value
  size_t chains = 0;
  size_t failed_runs = 0;
  // Chains with at least one step beyond a limit, and the steps summed over chains.
  size_t commanded_position_chains = 0, commanded_velocity_chains = 0,
         commanded_acceleration_chains = 0;
  size_t actual_position_chains = 0, actual_velocity_chains = 0, actual_acceleration_chains = 0;
  long long commanded_position_steps = 0, commanded_velocity_steps = 0,
            commanded_acceleration_steps = 0;
  long long actual_position_steps = 0, actual_velocity_steps = 0, actual_acceleration_steps = 0;
  // … of the simulated state (metrics' `true` group) and of the command's own change
  size_t true_position_chains = 0, true_velocity_chains = 0, true_acceleration_chains = 0,
         command_change_acceleration_chains = 0;
  long long true_position_steps = 0, true_velocity_steps = 0, true_acceleration_steps = 0,
            command_change_acceleration_steps = 0;
  // … and with a motor at its effort limit (metrics::EffortUsage)
  size_t effort_saturated_chains = 0;
  long long effort_saturated_steps = 0;
  size_t infeasible_chains = 0;
  long long infeasible_steps = 0, recovered_steps = 0, solves = 0;
  size_t converged_chains = 0;
  Distribution convergence_time_s;    ///< over converged chains
  Distribution path_max_deviation_m;  ///< over all chains
  Distribution peak_commanded_acceleration_ratio;
  Distribution max_actual_position_violation_rad;  ///< over chains that violated
  Distribution peak_commanded_velocity_ratio;      ///< over all chains

  // The jerk limit (metrics::JerkUsage).
  Distribution jerk_rms;         ///< over all chains [rad/s³]
  Distribution jerk_peak_ratio;  ///< over all chains, `ok` steps [-]
  long long jerk_violation_steps = 0, jerk_relaxed_steps = 0;
};

/// Groups the chains of `runs` by scenario and variant, in order of first appearance.
std::vector<GroupStatistics> ComputeStatistics(const std::vector<metrics::RunMetrics>& runs);

/// Groups the chains of `runs` by scenario, grid-sweep path (RunMetrics::grid_paths, in path
/// order), value (ascending) and variant (in order of first appearance): one group per
/// value of each swept field, so a gains × controller sweep reads as one table.
std::vector<GroupStatistics> ComputeSweepStatistics(const std::vector<metrics::RunMetrics>& runs);

/// The whole-scenario group of `scenario` and `variant` (not a sweep group); throws
/// std::out_of_range when there is none.
const GroupStatistics& FindGroup(const std::vector<GroupStatistics>& groups,
                                 const std::string& scenario, const std::string& variant);

/// One numeric column of statistics.csv: its name (claims.yaml names group statistics by
/// these, docs/claims.md) and how to read it from a group.
struct GroupField {
  const char* name;  ///< e.g. "lp_infeasible_steps", "path_deviation_median_m"
  bool integer;      ///< a count, written without a fraction
  double (*value)(const GroupStatistics&);
};

/// Every numeric column of statistics.csv, in its order.
const std::vector<GroupField>& GroupFields();

/// The column named `name`, or nullptr.
const GroupField* FindGroupField(std::string_view name);

/// statistics.csv: one row per group: scenario, variant, controller, mode, engine,
/// sweep_path, sweep_value (both empty for a whole group) and every GroupFields() column.
std::string StatisticsCsv(const std::vector<GroupStatistics>& groups);

/// statistics.md: per scenario a table of its controller variants, then one table per
/// grid-sweep path with a row per value × variant.
std::string StatisticsMd(const std::vector<GroupStatistics>& groups);

}  // namespace lc3sim::batch
