#pragma once
/// \file
/// Statistics of a batch's chains per scenario and controller variant (`lc3sim report`):
/// how often and how much each limit was violated, LP infeasible and recovered
/// steps, convergence rate and time, path deviation. Works from the runs' typed metrics.

#include <string>
#include <string_view>
#include <vector>

#include "lc3sim/metrics/metrics.h"

namespace lc3sim::report {

/// Distribution summary of one metric over chains.
struct Distribution {
  size_t count = 0;  ///< chains with a value
  double median = 0.0, p90 = 0.0, max = 0.0, mean = 0.0;
};

/// One scenario × variant group (every chain of every run of it).
struct GroupStatistics {
  std::string scenario, variant, controller, mode, engine;
  size_t chains = 0;
  size_t failed_runs = 0;
  // Chains with at least one step beyond a limit, and the steps summed over chains.
  size_t commanded_position_chains = 0, commanded_velocity_chains = 0,
         commanded_acceleration_chains = 0;
  size_t actual_position_chains = 0, actual_velocity_chains = 0, actual_acceleration_chains = 0;
  long long commanded_position_steps = 0, commanded_velocity_steps = 0,
            commanded_acceleration_steps = 0;
  long long actual_position_steps = 0, actual_velocity_steps = 0, actual_acceleration_steps = 0;
  size_t infeasible_chains = 0;
  long long infeasible_steps = 0, recovered_steps = 0, solves = 0;
  size_t converged_chains = 0;
  Distribution convergence_time_s;    ///< over converged chains
  Distribution path_max_deviation_m;  ///< over all chains
  Distribution peak_commanded_acceleration_ratio;
  Distribution max_actual_position_violation_rad;  ///< over chains that violated

  // The jerk limit (metrics::JerkUsage).
  Distribution jerk_rms;         ///< over all chains [rad/s³]
  Distribution jerk_peak_ratio;  ///< over all chains, `ok` steps [-]
  long long jerk_violation_steps = 0, jerk_relaxed_steps = 0;
};

/// Groups the chains of `runs` by scenario and variant, in order of first appearance.
std::vector<GroupStatistics> ComputeStatistics(const std::vector<metrics::RunMetrics>& runs);

/// The group of `scenario` and `variant`; throws std::out_of_range when there is none.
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

/// statistics.csv: one row per group: scenario, variant, controller, mode, engine and every
/// GroupFields() column.
std::string StatisticsCsv(const std::vector<GroupStatistics>& groups);

}  // namespace lc3sim::report
