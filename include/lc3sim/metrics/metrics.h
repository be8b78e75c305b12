#pragma once
/// \file
/// Metrics of SPEC §6, computed from a run's record (the same samples the trace holds),
/// and the per-run outputs metrics.json and trace.csv. README.md's metrics table gives
/// each metric's exact definition; keep the two in step.

#include <limits>
#include <string>
#include <vector>

#include "lc3sim/runner/run.h"

namespace lc3sim::metrics {

/// Relative tolerance for calling a value beyond a limit a violation: rounding must not count.
inline constexpr double kViolationTolerance = 1e-9;

/// Counts of steps in which at least one joint was beyond a limit.
struct ViolationCounts {
  long long position = 0, velocity = 0, acceleration = 0;
};
/// Largest amount beyond a limit [rad], [rad/s], [rad/s²].
struct ViolationMagnitudes {
  double position = 0.0, velocity = 0.0, acceleration = 0.0;
};

/// How one group of signals used the joint limits over a run (README, "Metrics"):
/// commanded (q_a + q̇_u Δt, q̇_u, (q̇_u − q̇_a)/Δt of Eq. 5), actual (the measured
/// state), true (the simulated state, free of noise and delay) and command_change
/// ((q̇_u[k] − q̇_u[k−1])/Δt, what the actuator sees; acceleration only).
struct LimitUsage {
  ViolationCounts violations;        ///< steps where some joint was beyond a limit
  ViolationMagnitudes max_violation;  ///< largest amount beyond a limit
  double peak_velocity_ratio = 0.0;      ///< max over steps, joints of value / limit [-]
  double peak_acceleration_ratio = 0.0;  ///< the same for acceleration [-]
};

/// The metrics of one chain over one run.
struct ChainMetrics {
  std::string chain, controller, mode, variant;
  bool converged = false;
  double convergence_time_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN: never
  /// First time from which the tip stays within the position tolerance of its final
  /// position, on the final target [s]
  double settling_time_s = 0.0;
  double final_position_error_m = 0.0;
  double final_orientation_error_rad = 0.0;
  LimitUsage commanded, actual, true_state, command_change;
  control::ControllerCounters counters;
  double controller_time_mean_us = 0.0, controller_time_p50_us = 0.0;
  double controller_time_p99_us = 0.0, controller_time_max_us = 0.0;
  double path_length_m = 0.0, path_max_deviation_m = 0.0;
  double jerk_rms = 0.0;  ///< RMS commanded joint jerk [rad/s³]
  /// Mean over joints of |q_a − q_c| / ((q_max − q_min)/2) at the first and the last step:
  /// 0 when every joint is at its range centre, 1 when at a limit (Eq. 17's aim).
  double joint_centring_start = 0.0, joint_centring_final = 0.0;
  std::vector<double> final_q;  ///< simulated (true) q at the last step [rad]
};

/// Computes the metrics of `chain` (one of record.chains) as README.md defines them.
ChainMetrics ComputeMetrics(const runner::RunRecord& record, const runner::ChainRecord& chain);

/// trace.csv text: t, then per chain <chain>.q.<joint>, <chain>.dq.<joint>,
/// <chain>.dq_cmd.<joint>, (when the measurement is not exact) <chain>.q_true.<joint>,
/// <chain>.dq_true.<joint>, then <chain>.pos_err, <chain>.ori_err,
/// <chain>.ee_x/ee_y/ee_z, <chain>.status; one row per control step.
std::string TraceCsv(const runner::RunRecord& record);

/// metrics.json text of a run (per chain as SPEC §6, plus run identity and sweep values).
std::string MetricsJson(const scenario::RunSpec& run, const runner::RunRecord& record);

/// Writes <out>/<run-id>/metrics.json and (unless `write_trace` is false) trace.csv,
/// atomically; returns the metrics text. Throws std::runtime_error when the folder cannot
/// be written.
std::string WriteRunOutputs(const std::string& out_dir, const scenario::RunSpec& run,
                            const runner::RunRecord& record, bool write_trace = true);

}  // namespace lc3sim::metrics
