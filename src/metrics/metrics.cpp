#include "lc3sim/metrics/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lc3sim::metrics {
namespace {

// Amount by which `value` lies beyond [lo, hi] (0 inside, with the rounding tolerance).
double Beyond(double value, double lo, double hi) {
  const double tolerance_hi = kViolationTolerance * std::max(1.0, std::abs(hi));
  const double tolerance_lo = kViolationTolerance * std::max(1.0, std::abs(lo));
  if (value > hi + tolerance_hi) return value - hi;
  if (value < lo - tolerance_lo) return lo - value;
  return 0.0;
}

// |value| over the limit on its side.
double Ratio(double value, double lo, double hi) {
  return std::abs(SignedLimitRatio(value, lo, hi));
}

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

std::vector<double> ToVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// Accumulates one LimitUsage and its per-joint peak ratios (velocity, acceleration; either
// may be null): Add() every joint's value of a step, then EndStep().
class UsageCounter {
 public:
  enum Quantity { kPosition, kVelocity, kAcceleration };

  UsageCounter(LimitUsage& usage, int joints, std::vector<double>* joint_velocity,
               std::vector<double>* joint_acceleration)
      : usage_(usage), joint_velocity_(joint_velocity), joint_acceleration_(joint_acceleration) {
    for (std::vector<double>* peaks : {joint_velocity, joint_acceleration}) {
      if (peaks != nullptr) peaks->assign(joints, 0.0);
    }
  }

  void Add(Quantity quantity, int joint, double value, double lo, double hi) {
    const double beyond = Beyond(value, lo, hi);
    beyond_this_step_[quantity] |= beyond > 0.0;
    double& largest = quantity == kPosition   ? usage_.max_violation.position
                      : quantity == kVelocity ? usage_.max_violation.velocity
                                              : usage_.max_violation.acceleration;
    largest = std::max(largest, beyond);
    if (quantity == kPosition) return;
    const double ratio = Ratio(value, lo, hi);
    double& peak =
        quantity == kVelocity ? usage_.peak_ratio.velocity : usage_.peak_ratio.acceleration;
    peak = std::max(peak, ratio);
    std::vector<double>* joint_peaks =
        quantity == kVelocity ? joint_velocity_ : joint_acceleration_;
    if (joint_peaks != nullptr) (*joint_peaks)[joint] = std::max((*joint_peaks)[joint], ratio);
  }

  void EndStep() {
    usage_.violations.position += beyond_this_step_[kPosition];
    usage_.violations.velocity += beyond_this_step_[kVelocity];
    usage_.violations.acceleration += beyond_this_step_[kAcceleration];
    beyond_this_step_[0] = beyond_this_step_[1] = beyond_this_step_[2] = false;
  }

 private:
  LimitUsage& usage_;
  std::vector<double>* joint_velocity_;
  std::vector<double>* joint_acceleration_;
  bool beyond_this_step_[3] = {false, false, false};
};

// The four LimitUsage groups of README's metrics table, from the same samples as the trace.
void ComputeLimitUsage(const runner::RunRecord& record, const runner::ChainRecord& c,
                       ChainMetrics& m) {
  using Q = UsageCounter::Quantity;
  const int n = c.dof;
  JointPeakRatios& joints = m.joint_peak_ratio;
  UsageCounter commanded(m.commanded, n, &joints.commanded_velocity,
                         &joints.commanded_acceleration),
      actual(m.actual, n, &joints.actual_velocity, &joints.actual_acceleration),
      simulated(m.true_state, n, &joints.true_velocity, &joints.true_acceleration),
      command_change(m.command_change, n, nullptr, &joints.command_change_acceleration);
  const size_t steps = c.position_error.size();
  const double dt = record.dt;
  const auto& L = c.limits;
  for (size_t k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) {
      const size_t at = k * n + i;
      const double q = c.q[at], dq = c.dq[at], dq_cmd = c.dq_cmd[at];
      // commanded: where the command takes the joint, and Eq. (5)'s acceleration
      commanded.Add(Q::kPosition, i, q + dq_cmd * dt, L.q_min[i], L.q_max[i]);
      commanded.Add(Q::kVelocity, i, dq_cmd, L.dq_min[i], L.dq_max[i]);
      commanded.Add(Q::kAcceleration, i, (dq_cmd - dq) / dt, L.ddq_min[i], L.ddq_max[i]);
      // actual: the measured state; true: the simulated one; accelerations by finite
      // difference of their velocities
      actual.Add(Q::kPosition, i, q, L.q_min[i], L.q_max[i]);
      actual.Add(Q::kVelocity, i, dq, L.dq_min[i], L.dq_max[i]);
      simulated.Add(Q::kPosition, i, c.true_q[at], L.q_min[i], L.q_max[i]);
      simulated.Add(Q::kVelocity, i, c.true_dq[at], L.dq_min[i], L.dq_max[i]);
      if (k > 0) {
        actual.Add(Q::kAcceleration, i, (dq - c.dq[at - n]) / dt, L.ddq_min[i], L.ddq_max[i]);
        simulated.Add(Q::kAcceleration, i, (c.true_dq[at] - c.true_dq[at - n]) / dt, L.ddq_min[i],
                      L.ddq_max[i]);
      }
      // command_change: against the previous command; before the first, the joint's
      // simulated start velocity, where the actuator is
      const double previous = k > 0 ? c.dq_cmd[at - n] : c.true_dq[i];
      command_change.Add(Q::kAcceleration, i, (dq_cmd - previous) / dt, L.ddq_min[i], L.ddq_max[i]);
    }
    for (UsageCounter* counter : {&commanded, &actual, &simulated, &command_change})
      counter->EndStep();
  }
}

// Convergence: within both tolerances (the position one alone for a position task) from
// some step to the end, on the final target.
// Settling: within the position tolerance of where the tip ends, from some step to the end
// of the final target (a controller with a steady-state offset settles too).
void ComputeConvergence(const runner::RunRecord& record, const runner::ChainRecord& c,
                        ChainMetrics& m) {
  const long steps = static_cast<long>(c.position_error.size());
  m.final_position_error_m = c.position_error.back();
  m.final_orientation_error_rad = c.orientation_error.back();
  m.final_jacobian_min_singular_value = c.final_jacobian_min_singular_value;
  const int final_segment = c.segment.back();
  long first_converged = -1;
  for (long k = steps - 1; k >= 0; --k) {
    const bool within = c.position_error[k] <= c.position_tolerance &&
                        (c.task_axes == control::TaskAxes::kPosition ||
                         c.orientation_error[k] <= c.orientation_tolerance) &&
                        c.segment[k] == final_segment;
    if (!within) break;
    first_converged = k;
  }
  m.converged = first_converged >= 0 && c.final_target_is_last_segment;
  if (m.converged) m.convergence_time_s = record.t[first_converged];

  long first_settled = steps - 1;
  for (long k = first_settled; k >= 0 && c.segment[k] == final_segment; --k) {
    if (!((c.ee_position[k] - c.ee_position.back()).norm() <= c.position_tolerance)) break;
    first_settled = k;
  }
  m.settling_time_s = record.t[first_settled];
}

// Path length and the largest deviation from the straight segment (samples measured
// during an injected fault are not finite and are skipped).
void ComputePath(const runner::ChainRecord& c, ChainMetrics& m) {
  const size_t steps = c.position_error.size();
  for (size_t k = 1; k < steps; ++k) {
    const double step = (c.ee_position[k] - c.ee_position[k - 1]).norm();
    if (std::isfinite(step)) m.path.length_m += step;
  }
  for (size_t k = 0; k < steps; ++k) {
    if (!c.ee_position[k].allFinite()) continue;
    const double deviation =
        c.segment_start.empty() ? c.position_error[k]  // a circle: distance to the moving reference
                                : DistanceToSegment(c.ee_position[k], c.segment_start[c.segment[k]],
                                                    c.segment_end[c.segment[k]]);
    m.path.max_deviation_m = std::max(m.path.max_deviation_m, deviation);
  }
}

// RMS and max of the errors over the tracked steps (`tracked[k]`), finite samples only.
void TrackingErrors(const runner::ChainRecord& c, const std::vector<bool>& tracked,
                    TrackingMetrics& t) {
  double position2 = 0.0, orientation2 = 0.0, position_max = 0.0, orientation_max = 0.0;
  long count = 0;
  for (size_t k = 0; k < tracked.size(); ++k) {
    const double e = c.position_error[k], o = c.orientation_error[k];
    if (!tracked[k] || !std::isfinite(e) || !std::isfinite(o)) continue;
    position2 += e * e;
    orientation2 += o * o;
    position_max = std::max(position_max, e);
    orientation_max = std::max(orientation_max, o);
    ++count;
  }
  if (count == 0) return;
  t.position_rms_m = std::sqrt(position2 / count);
  t.orientation_rms_rad = std::sqrt(orientation2 / count);
  t.position_max_m = position_max;
  t.orientation_max_rad = orientation_max;
}

// A circle: tracked from the end of its ramp; the lag is how far the tip trails the
// reference along its velocity (central differences of the reference positions), in time.
void TrackCircle(const runner::RunRecord& record, const runner::ChainRecord& c,
                 TrackingMetrics& t) {
  const size_t steps = c.position_error.size();
  std::vector<bool> tracked(steps, false);
  double lag = 0.0;
  long count = 0;
  for (size_t k = 0; k < steps; ++k) {
    tracked[k] = record.t[k] >= c.tracking_start_s - 1e-12;
    if (!tracked[k] || k == 0 || k + 1 == steps) continue;  // the lag needs both neighbours
    const Eigen::Vector3d v =
        (c.reference_position[k + 1] - c.reference_position[k - 1]) / (2.0 * record.dt);
    if (!(v.squaredNorm() > 0.0)) continue;
    const double lag_k = (c.reference_position[k] - c.ee_position[k]).dot(v) / v.squaredNorm();
    if (std::isfinite(lag_k)) {
      lag += lag_k;
      ++count;
    }
  }
  TrackingErrors(c, tracked, t);
  if (count > 0) t.mean_lag_s = lag / count;
}

// A target sequence: each target tracked from when the tip first comes within the position
// tolerance of it; the lag is the mean time that took, over the targets reached.
void TrackTargets(const runner::RunRecord& record, const runner::ChainRecord& c,
                  TrackingMetrics& t) {
  const size_t steps = c.position_error.size();
  std::vector<bool> tracked(steps, false);
  double lag = 0.0;
  long reached = 0;
  for (size_t k = 0; k < steps;) {
    const size_t switched = k;
    bool on_target = false;
    for (; k < steps && c.segment[k] == c.segment[switched]; ++k) {
      if (!on_target && c.position_error[k] <= c.position_tolerance) {
        on_target = true;
        lag += record.t[k] - record.t[switched];
        ++reached;
      }
      tracked[k] = on_target;
    }
    if (!on_target) ++t.targets_missed;
  }
  TrackingErrors(c, tracked, t);
  if (reached > 0) t.mean_lag_s = lag / reached;
}

// Tracking metrics for a circle or a sequence of two or more targets; none for one target.
void ComputeTracking(const runner::RunRecord& record, const runner::ChainRecord& c,
                     ChainMetrics& m) {
  if (c.moving_reference) {
    if (c.reference_position.size() == c.position_error.size()) TrackCircle(record, c, m.tracking);
  } else if (c.segment_end.size() >= 2) {
    TrackTargets(record, c, m.tracking);
  }
}

// Commanded jerk of joint i at step k ≥ 2 (metrics::CommandJerk()).
double JointCommandJerk(const runner::ChainRecord& c, size_t k, int i, double dt) {
  const int n = c.dof;
  return CommandJerk(c.dq_cmd[k * n + i], c.dq_cmd[(k - 1) * n + i], c.dq_cmd[(k - 2) * n + i], dt);
}

// RMS of the commanded jerk.
double JerkRms(const runner::ChainRecord& c, double dt) {
  const size_t steps = c.position_error.size();
  double sum = 0.0;
  long count = 0;
  for (size_t k = 2; k < steps; ++k) {
    for (int i = 0; i < c.dof; ++i) {
      const double jerk = JointCommandJerk(c, k, i, dt);
      sum += jerk * jerk;
      ++count;
    }
  }
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

// The jerk limit's usage on the `ok` steps (JerkUsage); joints without a limit skipped.
JerkUsage ComputeJerkUsage(const runner::ChainRecord& c, double dt) {
  JerkUsage usage;
  usage.relaxed = c.counters.jerk_relaxed;
  const Eigen::VectorXd& jerk_max = c.limits.jerk_max;
  const int n = c.dof;
  const size_t steps = c.position_error.size();
  if (jerk_max.size() != n || c.status.size() != steps) return usage;
  for (size_t k = 2; k < steps; ++k) {
    if (c.status[k] != control::StepStatus::kOk) continue;
    bool beyond = false;
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(jerk_max[i])) continue;
      const double jerk = JointCommandJerk(c, k, i, dt);
      beyond |= Beyond(jerk, -jerk_max[i], jerk_max[i]) > 0.0;
      usage.peak_ratio = std::max(usage.peak_ratio, std::abs(jerk) / jerk_max[i]);
    }
    usage.violations += beyond;
  }
  return usage;
}

// The motors against their effort caps (EffortUsage), and each joint's peak |τ| / effort.
EffortUsage ComputeEffortUsage(const runner::ChainRecord& c, std::vector<double>& joint_peak) {
  const int n = c.dof;
  EffortUsage usage;
  joint_peak.assign(n, 0.0);
  if (c.limits.effort.size() != n) return usage;
  const size_t steps = c.effort.size() / n;  // 0 for a replay
  for (size_t k = 0; k < steps; ++k) {
    bool saturated = false;
    for (int i = 0; i < n; ++i) {
      const double effort = c.limits.effort[i];
      if (!(std::isfinite(effort) && effort > 0.0)) continue;
      const double ratio = std::abs(c.effort[k * n + i]) / effort;
      saturated |= ratio >= 1.0 - kViolationTolerance;
      joint_peak[i] = std::max(joint_peak[i], ratio);
    }
    usage.saturated_steps += saturated;
  }
  for (const double ratio : joint_peak) usage.peak_ratio = std::max(usage.peak_ratio, ratio);
  return usage;
}

// Joint centring (Eq. 17's aim) at step k: the mean over the joints with a finite range
// (the ones the centring term acts on; a continuous joint has no centre), NaN (null in
// metrics.json) when there is none.
double JointCentringAt(const runner::ChainRecord& c, size_t k) {
  const int n = c.dof;
  double total = 0.0;
  int ranged = 0;
  for (int i = 0; i < n; ++i) {
    const double half_range = 0.5 * (c.limits.q_max[i] - c.limits.q_min[i]);
    if (!(half_range > 0.0) || !std::isfinite(half_range)) continue;
    const double centre = 0.5 * (c.limits.q_max[i] + c.limits.q_min[i]);
    total += std::abs(c.true_q[k * n + i] - centre) / half_range;
    ++ranged;
  }
  return ranged > 0 ? total / ranged : std::numeric_limits<double>::quiet_NaN();
}

// Controller timing (wall clock; the one non-deterministic group).
ControllerTiming Timing(std::vector<double> times) {
  ControllerTiming timing;
  double total = 0.0;
  for (double t : times) total += t;
  std::sort(times.begin(), times.end());
  timing.mean = total / times.size();
  timing.p50 = times[times.size() / 2];
  timing.p99 = times[std::min(times.size() - 1, times.size() * 99 / 100)];
  timing.max = times.back();
  return timing;
}

}  // namespace

const ChainMetrics* RunMetrics::FindChain(const std::string& name) const {
  for (const ChainMetrics& c : chains) {
    if (c.chain == name) return &c;
  }
  return nullptr;
}

ChainMetrics ComputeMetrics(const runner::RunRecord& record, const runner::ChainRecord& c) {
  ChainMetrics m;
  m.chain = c.name;
  m.controller = c.controller;
  m.mode = c.mode;
  m.variant = c.variant;
  m.task_axes = control::ToString(c.task_axes);
  m.dt = record.dt;
  m.joints = c.joint_names;
  m.q_min = ToVector(c.limits.q_min);
  m.q_max = ToVector(c.limits.q_max);
  m.dq_min = ToVector(c.limits.dq_min);
  m.dq_max = ToVector(c.limits.dq_max);
  m.ddq_min = ToVector(c.limits.ddq_min);
  m.ddq_max = ToVector(c.limits.ddq_max);
  m.jerk_max = ToVector(c.limits.jerk_max);  // none: no jerk limit (metrics.json writes nulls)
  m.lp = {c.counters.lp_solves,     c.counters.infeasible,        c.counters.recovered,
          c.counters.solver_failed, c.counters.direction_blocked, c.counters.task_priority};
  m.invalid_input_steps = c.counters.invalid_input;
  m.velocity_fallback_steps = c.counters.velocity_fallbacks;
  const size_t steps = c.position_error.size();
  if (steps == 0) return m;
  ComputeLimitUsage(record, c, m);
  ComputeConvergence(record, c, m);
  ComputePath(c, m);
  m.jerk_rms = JerkRms(c, record.dt);
  ComputeTracking(record, c, m);
  m.joint_centring = {JointCentringAt(c, 0), JointCentringAt(c, steps - 1)};
  m.jerk = ComputeJerkUsage(c, record.dt);
  m.effort = ComputeEffortUsage(c, m.joint_peak_ratio.effort);
  m.final_q.assign(c.true_q.end() - c.dof, c.true_q.end());
  m.controller_time_us = Timing(c.controller_time_us);
  return m;
}

RunMetrics ComputeRunMetrics(const scenario::RunSpec& run, const runner::RunRecord& record) {
  RunMetrics m;
  m.run = record.id;
  m.scenario = record.scenario;
  m.scenario_file = run.scenario.file;
  m.variant = record.variant;
  m.engine = record.engine;
  m.seed = record.seed;
  m.steps = static_cast<std::int64_t>(record.t.size());
  m.failed = record.failed;
  m.failure = record.failed ? record.failure : "";
  m.sweep.assign(run.sweep_values.begin(), run.sweep_values.end());
  m.grid_paths = run.grid_paths;
  for (const runner::ChainRecord& c : record.chains) {
    m.chains.push_back(ComputeMetrics(record, c));
    for (const scenario::ChainSpec& spec : run.scenario.chains) {
      if (spec.name == c.name) m.chains.back().warnings = spec.warnings;
    }
    std::vector<std::string>& warnings = m.chains.back().warnings;
    warnings.insert(warnings.end(), c.warnings.begin(), c.warnings.end());
  }
  m.wall_time_s = record.wall_time_s;
  return m;
}

}  // namespace lc3sim::metrics
