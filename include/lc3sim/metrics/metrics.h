#pragma once
/// \file
/// The metrics of a run, computed from its record (the same samples the trace holds):
/// one typed struct per run (RunMetrics) with one ChainMetrics per chain. README.md's
/// metrics table gives each metric's exact definition; metric_table.h names every metric
/// once (its dotted name in metrics.json, unit, whether the baseline gates it, whether it
/// is a summary column) and metrics_json.h writes and reads metrics.json through it.

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "lc3sim/runner/run.h"

namespace lc3sim::metrics {

/// Relative tolerance for calling a value beyond a limit a violation: rounding must not count.
inline constexpr double kViolationTolerance = 1e-9;

/// The commanded jerk at step k ≥ 2 from three consecutive commands q̇_u[k], q̇_u[k−1],
/// q̇_u[k−2]: their second difference over Δt² [rad/s³], the quantity of jerk_rms, of the
/// jerk block and of the plots' jerk row.
inline double CommandJerk(double now, double before, double before_that, double dt) {
  return (now - 2.0 * before + before_that) / (dt * dt);
}

/// `value` over the limit on its side, signed: value / hi when ≥ 0, value / |lo| below
/// (0 where that side has no positive limit). The ratio of peak_ratio.* and
/// joint_peak_ratio.* is its magnitude; the plots' ratio rows draw it, so that a joint at
/// an asymmetric lower limit is drawn at −1 as the metrics count it.
inline double SignedLimitRatio(double value, double lo, double hi) {
  if (value >= 0.0) return hi > 0.0 ? value / hi : 0.0;
  return lo < 0.0 ? value / -lo : 0.0;
}

/// Steps in which at least one joint was beyond a limit [steps].
struct ViolationCounts {
  std::int64_t position = 0, velocity = 0, acceleration = 0;
};
/// Largest amount beyond a limit [rad], [rad/s], [rad/s²].
struct ViolationMagnitudes {
  double position = 0.0, velocity = 0.0, acceleration = 0.0;
};
/// Max over steps and joints of value / limit on the value's side [-].
struct PeakRatios {
  double velocity = 0.0, acceleration = 0.0;
};

/// How one group of signals used the joint limits over a run (README, "Metrics"):
/// commanded (q_a + q̇_u Δt, q̇_u, (q̇_u − q̇_a)/Δt of Eq. 5), actual (the measured
/// state), true (the simulated state, free of noise and delay) and command_change
/// ((q̇_u[k] − q̇_u[k−1])/Δt, what the actuator sees; acceleration only).
struct LimitUsage {
  ViolationCounts violations;
  ViolationMagnitudes max_violation;
  PeakRatios peak_ratio;
};

/// The controller's LP counters [steps].
struct LpCounts {
  std::int64_t solves = 0;         ///< LPs solved
  std::int64_t infeasible = 0;     ///< LPs found infeasible
  std::int64_t recovered = 0;      ///< steps where robust recovery braked a joint
  std::int64_t solver_failed = 0;  ///< LP solver failures
  /// direction objective: blocked steps the linear-first LP commanded
  std::int64_t direction_blocked = 0;
  /// of those, steps where the joints not blocked took the task, the position first
  std::int64_t task_priority = 0;
};

/// The tip's path [m].
struct PathMetrics {
  double length_m = 0.0;         ///< Σ ‖p_E[k] − p_E[k−1]‖
  double max_deviation_m = 0.0;  ///< largest distance from the straight segment
};

/// Mean over joints of |q − q_c| / ((q_max − q_min)/2): 0 when every joint is at its range
/// centre, 1 when at a limit (Eq. 17's aim) [-].
struct JointCentring {
  double at_start = 0.0;  ///< at the first step
  double at_end = 0.0;    ///< at the last step
};

/// Wall time of the controller's Step() [µs]; the one non-deterministic group.
struct ControllerTiming {
  double mean = 0.0, p50 = 0.0, p99 = 0.0, max = 0.0;
};

/// Per joint, in chain order: max over steps of value / limit on the value's side [-], (n)
/// each; the joint-wise view of PeakRatios (README, "Metrics": joint_peak_ratio.*).
struct JointPeakRatios {
  std::vector<double> commanded_velocity, commanded_acceleration;
  std::vector<double> actual_velocity, actual_acceleration;
  std::vector<double> true_velocity, true_acceleration;
  std::vector<double> command_change_acceleration;
  std::vector<double> effort;  ///< |τ| / effort (EffortUsage); 0 for a joint without a finite one
};

/// How closely the tip followed a moving reference (a circle, from the end of its ramp) or
/// a target sequence (each target from when the tip first came within the position
/// tolerance of it to the next switch): README, "Metrics", tracking.*. NaN when there is
/// nothing to track (one fixed target, or no target reached).
struct TrackingMetrics {
  double position_rms_m = std::numeric_limits<double>::quiet_NaN();       ///< [m]
  double position_max_m = std::numeric_limits<double>::quiet_NaN();       ///< [m]
  double orientation_rms_rad = std::numeric_limits<double>::quiet_NaN();  ///< [rad]
  double orientation_max_rad = std::numeric_limits<double>::quiet_NaN();  ///< [rad]
  /// circle: mean of (p_R − p_E)·v_R / |v_R|², how far the tip trails along the path;
  /// targets: mean time from a target's switch until the tip is first within tolerance [s]
  double mean_lag_s = std::numeric_limits<double>::quiet_NaN();
  /// targets: how many of the sequence the tip never came within tolerance of (their steps
  /// are not in the values above); 0 for a circle and without a sequence [targets]
  std::int64_t targets_missed = 0;
};

/// The jerk limit (docs/controllers.md, "Jerk limit"): the commanded jerk
/// (q̇_u[k] − 2q̇_u[k−1] + q̇_u[k−2])/Δt² (steps k ≥ 2, as jerk_rms) against the chain's
/// jerk_max, on the steps the controller reports `ok`, i.e. not recovering and not giving
/// the jerk bound up; joints without a jerk limit are not counted.
struct JerkUsage {
  std::int64_t violations = 0;  ///< `ok` steps with a joint beyond its jerk limit [steps]
  double peak_ratio = 0.0;      ///< max over those steps of |jerk| / jerk_max [-]
  std::int64_t relaxed = 0;     ///< steps the controller gave the jerk bound up [steps]
};

/// The motors against their effort limits (README, "Metrics": effort.*): the generalised
/// force each joint's motor applied over a step (runner::ChainRecord::effort) against the
/// joint's effort (the URDF's), which caps it. A motor at its cap cannot hold the commanded
/// velocity, gravity or inertia wins: an arm too weak for its task, or a command too fast
/// for its motors, shows here first. Joints without a finite effort are not counted; 0 on
/// the kinematic engine and in replays, which have no motors.
struct EffortUsage {
  /// steps with a motor at its cap, |τ| ≥ (1 − kViolationTolerance) · effort [steps]
  std::int64_t saturated_steps = 0;
  double peak_ratio = 0.0;  ///< max over steps and joints of |τ| / effort [-]
};

/// One chain of a run: what ran it, its limits, and every metric.
struct ChainMetrics {
  std::string chain;                 ///< chain name
  std::string controller;            ///< "lc3" or "dls"
  std::string mode;                  ///< "paper", "robust", "custom" or "baseline"
  std::string variant;               ///< controller variant, e.g. "lc3_robust"
  std::string task_axes = "pose";    ///< "pose" or "position" (`task.axes`)
  double dt = 0.0;                   ///< control period [s]
  std::vector<std::string> joints;   ///< chain order, base → tip
  std::vector<double> q_min, q_max;  ///< (n) [rad]; NaN where not finite
  /// (n) [rad/s]; dq_min ≤ 0 ≤ dq_max, asymmetric where the limits file says so
  std::vector<double> dq_min, dq_max;
  /// (n) [rad/s²]; a ratio divides by the limit on the value's side (README, "Metrics")
  std::vector<double> ddq_min, ddq_max;
  std::vector<double> jerk_max;  ///< (n, or none) [rad/s³]; NaN or none: no jerk limit there
  /// What validation warned about (scenario::ChainSpec::warnings), e.g. a joint the Bullet
  /// engine drives with unlimited effort, then what setting up the controller did
  /// (runner::ChainRecord::warnings, e.g. the jerk limit capping the gains); not gated.
  std::vector<std::string> warnings;

  bool converged = false;
  double convergence_time_s = std::numeric_limits<double>::quiet_NaN();  ///< [s]; NaN: never
  /// First time from which the tip stays within the position tolerance of its final
  /// position, on the final target [s]
  double settling_time_s = 0.0;
  double final_position_error_m = 0.0;       ///< [m]
  double final_orientation_error_rad = 0.0;  ///< [rad]
  /// runner::ChainRecord::final_jacobian_min_singular_value: below the damping λ the damped
  /// pseudo-inverse no longer follows the task, so a chain that stops short with a small
  /// value stopped at a singularity [m per rad for the position rows]
  double final_jacobian_min_singular_value = std::numeric_limits<double>::quiet_NaN();
  LimitUsage commanded, actual, true_state, command_change;
  LpCounts lp;
  std::int64_t invalid_input_steps = 0;      ///< steps with a non-finite measured state
  std::int64_t velocity_fallback_steps = 0;  ///< steps the controller followed the measurement
  PathMetrics path;
  double jerk_rms = 0.0;  ///< RMS commanded joint jerk [rad/s³]
  JointCentring joint_centring;

  // The jerk limit's block.
  JerkUsage jerk;
  EffortUsage effort;

  std::vector<double> final_q;  ///< simulated (true) q at the last step, (n) [rad]
  ControllerTiming controller_time_us;

  // Analysis (README, "Analysing a batch"): limit usage per joint, tracking quality.
  JointPeakRatios joint_peak_ratio;
  TrackingMetrics tracking;
};

/// One run: its identity, sweep values and chains.
struct RunMetrics {
  std::string run;            ///< run id
  std::string scenario;       ///< scenario name
  std::string scenario_file;  ///< as given to `lc3sim run`
  /// scenario_file relative to the run's folder, so that `plot` and `render` find it from
  /// any working folder ("" where unknown: metrics.json of versions before it was recorded)
  std::string scenario_file_from_run;
  std::string variant;  ///< controller variant of unpinned chains ("" when all are pinned)
  std::string engine;   ///< "bullet" or "kinematic"
  std::uint32_t seed = 0;
  std::int64_t steps = 0;  ///< control steps recorded
  bool failed = false;
  std::string failure;                                ///< why the run failed, when it did
  std::vector<std::pair<std::string, double>> sweep;  ///< field path → value, sorted by path
  std::vector<std::string> grid_paths;                ///< the sweep paths from `sweep.grid`, sorted
  std::vector<ChainMetrics> chains;                   ///< in the scenario's chain order
  double wall_time_s = 0.0;                           ///< [s] (not deterministic)

  /// The chain `name`, or nullptr.
  const ChainMetrics* FindChain(const std::string& name) const;
  /// The controller variant `chain` ran with: the one it is pinned to, else the run's.
  const std::string& VariantOf(const ChainMetrics& chain) const {
    return chain.variant.empty() ? variant : chain.variant;
  }
};

/// Computes the metrics of `chain` (one of record.chains) as README.md defines them.
ChainMetrics ComputeMetrics(const runner::RunRecord& record, const runner::ChainRecord& chain);

/// The metrics of a whole run: identity from `run` and `record`, every chain.
RunMetrics ComputeRunMetrics(const scenario::RunSpec& run, const runner::RunRecord& record);

}  // namespace lc3sim::metrics
