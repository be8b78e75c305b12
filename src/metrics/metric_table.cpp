#include "lc3sim/metrics/metric_table.h"

#include <iterator>
#include <stdexcept>

namespace lc3sim::metrics {
namespace {

constexpr bool kGated = true, kNotGated = false;
constexpr bool kInSummaryMd = true, kNotInSummaryMd = false;
constexpr bool kAbsentInOlderFiles = true;

// One row per metric, in metrics.json's order: name, unit, gated, summary.csv column,
// also in summary.md, summary.md totals column, where it lives.
using M = ChainMetrics;
const MetricDefinition kTable[] = {
    {"converged", "bool", kGated, "converged", kInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.converged; }},
    {"convergence_time_s", "s", kGated, "convergence_time_s", kInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.convergence_time_s; }},
    {"settling_time_s", "s", kGated, "settling_time_s", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.settling_time_s; }},
    {"final_position_error_m", "m", kGated, "final_position_error_m", kInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.final_position_error_m; }},
    // in summary.md beside the position: a pose task that keeps the position and gives up
    // the orientation (a wrist at its limit) reads "not converged" with a tiny position error
    {"final_orientation_error_rad", "rad", kGated, "final_orientation_error_rad", kInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.final_orientation_error_rad; }},
    {"final_jacobian_min_singular_value", "-", kGated, "final_jacobian_min_singular_value",
     kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.final_jacobian_min_singular_value; }, kAbsentInOlderFiles},

    {"violations.commanded.position", "steps", kGated, "cmd_position_violations", kNotInSummaryMd,
     "cmd pos", [](M& m) -> MetricSlot { return &m.commanded.violations.position; }},
    {"violations.commanded.velocity", "steps", kGated, "cmd_velocity_violations", kNotInSummaryMd,
     "cmd vel", [](M& m) -> MetricSlot { return &m.commanded.violations.velocity; }},
    {"violations.commanded.acceleration", "steps", kGated, "cmd_acceleration_violations",
     kInSummaryMd, "cmd acc",
     [](M& m) -> MetricSlot { return &m.commanded.violations.acceleration; }},
    {"violations.actual.position", "steps", kGated, "actual_position_violations", kInSummaryMd,
     "actual pos", [](M& m) -> MetricSlot { return &m.actual.violations.position; }},
    {"violations.actual.velocity", "steps", kGated, "actual_velocity_violations", kNotInSummaryMd,
     "actual vel", [](M& m) -> MetricSlot { return &m.actual.violations.velocity; }},
    {"violations.actual.acceleration", "steps", kGated, "actual_acceleration_violations",
     kNotInSummaryMd, "actual acc",
     [](M& m) -> MetricSlot { return &m.actual.violations.acceleration; }},
    // With noise or delay the commanded and actual groups are of the measurement; these are
    // of the simulated robot and of the command sequence itself (what the actuator sees).
    {"violations.true.position", "steps", kGated, "true_position_violations", kNotInSummaryMd,
     "true pos", [](M& m) -> MetricSlot { return &m.true_state.violations.position; }},
    {"violations.true.velocity", "steps", kGated, "true_velocity_violations", kNotInSummaryMd,
     "true vel", [](M& m) -> MetricSlot { return &m.true_state.violations.velocity; }},
    {"violations.true.acceleration", "steps", kGated, "true_acceleration_violations",
     kNotInSummaryMd, "true acc",
     [](M& m) -> MetricSlot { return &m.true_state.violations.acceleration; }},
    {"violations.command_change.acceleration", "steps", kGated,
     "command_change_acceleration_violations", kNotInSummaryMd, "cmd change acc",
     [](M& m) -> MetricSlot { return &m.command_change.violations.acceleration; }},

    {"max_violation.commanded.position", "rad", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.commanded.max_violation.position; }},
    {"max_violation.commanded.velocity", "rad/s", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.commanded.max_violation.velocity; }},
    {"max_violation.commanded.acceleration", "rad/s²", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.commanded.max_violation.acceleration; }},
    {"max_violation.actual.position", "rad", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.actual.max_violation.position; }},
    {"max_violation.actual.velocity", "rad/s", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.actual.max_violation.velocity; }},
    {"max_violation.actual.acceleration", "rad/s²", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.actual.max_violation.acceleration; }},
    {"max_violation.true.position", "rad", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.true_state.max_violation.position; }},
    {"max_violation.true.velocity", "rad/s", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.true_state.max_violation.velocity; }},
    {"max_violation.true.acceleration", "rad/s²", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.true_state.max_violation.acceleration; }},
    {"max_violation.command_change.acceleration", "rad/s²", kGated, nullptr, kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.command_change.max_violation.acceleration; }},

    {"peak_ratio.commanded.velocity", "-", kGated, "peak_cmd_velocity_ratio", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.commanded.peak_ratio.velocity; }},
    {"peak_ratio.commanded.acceleration", "-", kGated, "peak_cmd_acceleration_ratio", kInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.commanded.peak_ratio.acceleration; }},
    {"peak_ratio.actual.velocity", "-", kGated, "peak_actual_velocity_ratio", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.actual.peak_ratio.velocity; }},
    {"peak_ratio.actual.acceleration", "-", kGated, "peak_actual_acceleration_ratio",
     kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.actual.peak_ratio.acceleration; }},
    {"peak_ratio.true.velocity", "-", kGated, "peak_true_velocity_ratio", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.true_state.peak_ratio.velocity; }},
    {"peak_ratio.true.acceleration", "-", kGated, "peak_true_acceleration_ratio", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.true_state.peak_ratio.acceleration; }},
    {"peak_ratio.command_change.acceleration", "-", kGated,
     "peak_command_change_acceleration_ratio", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.command_change.peak_ratio.acceleration; }},

    {"lp.solves", "steps", kGated, "lp_solves", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.lp.solves; }},
    {"lp.infeasible", "steps", kGated, "lp_infeasible", kInSummaryMd, "lp infeasible",
     [](M& m) -> MetricSlot { return &m.lp.infeasible; }},
    {"lp.recovered", "steps", kGated, "lp_recovered", kInSummaryMd, "lp recovered",
     [](M& m) -> MetricSlot { return &m.lp.recovered; }},
    {"lp.solver_failed", "steps", kGated, "lp_solver_failed", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.lp.solver_failed; }},
    // in summary.md: the steps on which robust LC³ could not move the way the task needs (a
    // joint at a bound it must cross), the first thing to look at when it does not converge
    {"lp.direction_blocked", "steps", kGated, "lp_direction_blocked", kInSummaryMd, "lp blocked",
     [](M& m) -> MetricSlot { return &m.lp.direction_blocked; }},
    {"lp.task_priority", "steps", kGated, "lp_task_priority", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.lp.task_priority; }},
    {"invalid_input_steps", "steps", kGated, "invalid_input_steps", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.invalid_input_steps; }},
    {"velocity_fallback_steps", "steps", kGated, "velocity_fallback_steps", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.velocity_fallback_steps; }},
    {"path.length_m", "m", kGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.path.length_m; }},
    {"path.max_deviation_m", "m", kGated, "path_max_deviation_m", kInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.path.max_deviation_m; }},
    {"jerk_rms", "rad/s³", kGated, "jerk_rms", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.jerk_rms; }},
    {"joint_centring.start", "-", kGated, "joint_centring_start", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_centring.at_start; }},
    {"joint_centring.final", "-", kGated, "joint_centring_final", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_centring.at_end; }},

    // The jerk limit (JerkUsage).
    {"jerk.violations", "steps", kGated, "jerk_violations", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.jerk.violations; }},
    {"jerk.peak_ratio", "-", kGated, "jerk_peak_ratio", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.jerk.peak_ratio; }},
    {"jerk.relaxed", "steps", kGated, "jerk_relaxed", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.jerk.relaxed; }},

    // The motors against their effort limits (EffortUsage).
    {"effort.saturated_steps", "steps", kGated, "effort_saturated_steps", kNotInSummaryMd,
     "effort sat", [](M& m) -> MetricSlot { return &m.effort.saturated_steps; },
     kAbsentInOlderFiles},
    {"effort.peak_ratio", "-", kGated, "peak_effort_ratio", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.effort.peak_ratio; }, kAbsentInOlderFiles},

    {"final_q", "rad", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.final_q; }},
    {"controller_time_us.mean", "µs", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.controller_time_us.mean; }},
    {"controller_time_us.p50", "µs", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.controller_time_us.p50; }},
    {"controller_time_us.p99", "µs", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.controller_time_us.p99; }},
    {"controller_time_us.max", "µs", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.controller_time_us.max; }},

    // Analysis (README, "Analysing a batch"): per-joint limit usage (one value per joint, so
    // not gated, like final_q) and tracking.
    {"joint_peak_ratio.commanded.velocity", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.commanded_velocity; }},
    {"joint_peak_ratio.commanded.acceleration", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.commanded_acceleration; }},
    {"joint_peak_ratio.actual.velocity", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.actual_velocity; }},
    {"joint_peak_ratio.actual.acceleration", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.actual_acceleration; }},
    {"joint_peak_ratio.true.velocity", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.true_velocity; }},
    {"joint_peak_ratio.true.acceleration", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.true_acceleration; }},
    {"joint_peak_ratio.command_change.acceleration", "-", kNotGated, nullptr, kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.joint_peak_ratio.command_change_acceleration; }},
    {"joint_peak_ratio.effort", "-", kNotGated, nullptr, kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.joint_peak_ratio.effort; }, kAbsentInOlderFiles},
    {"tracking.position_rms_m", "m", kGated, "tracking_position_rms_m", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.tracking.position_rms_m; }},
    {"tracking.position_max_m", "m", kGated, "tracking_position_max_m", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.tracking.position_max_m; }},
    {"tracking.orientation_rms_rad", "rad", kGated, "tracking_orientation_rms_rad", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.tracking.orientation_rms_rad; }},
    {"tracking.orientation_max_rad", "rad", kGated, "tracking_orientation_max_rad", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.tracking.orientation_max_rad; }},
    {"tracking.mean_lag_s", "s", kGated, "tracking_mean_lag_s", kNotInSummaryMd, nullptr,
     [](M& m) -> MetricSlot { return &m.tracking.mean_lag_s; }},
    {"tracking.targets_missed", "targets", kGated, "tracking_targets_missed", kNotInSummaryMd,
     nullptr, [](M& m) -> MetricSlot { return &m.tracking.targets_missed; }, kAbsentInOlderFiles},
};

}  // namespace

const std::vector<MetricDefinition>& MetricTable() {
  static const std::vector<MetricDefinition> table(std::begin(kTable), std::end(kTable));
  return table;
}

const MetricDefinition* FindMetric(std::string_view name) {
  for (const MetricDefinition& metric : MetricTable()) {
    if (name == metric.name) return &metric;
  }
  return nullptr;
}

double MetricValue::AsNumber() const {
  switch (kind) {
    case Kind::kFlag:
      return flag ? 1.0 : 0.0;
    case Kind::kCount:
      return static_cast<double>(count);
    case Kind::kReal:
      return real;
  }
  return real;
}

bool IsScalar(const MetricDefinition& metric) {
  ChainMetrics probe;
  return !std::holds_alternative<std::vector<double>*>(metric.slot(probe));
}

MetricValue ValueOf(const MetricDefinition& metric, const ChainMetrics& chain) {
  // The slot only reads here: it takes a mutable chain so one accessor serves readers too.
  const MetricSlot slot = metric.slot(const_cast<ChainMetrics&>(chain));
  MetricValue value;
  if (const auto* flag = std::get_if<bool*>(&slot)) {
    value.kind = MetricValue::Kind::kFlag;
    value.flag = **flag;
  } else if (const auto* count = std::get_if<std::int64_t*>(&slot)) {
    value.kind = MetricValue::Kind::kCount;
    value.count = **count;
  } else if (const auto* real = std::get_if<double*>(&slot)) {
    value.kind = MetricValue::Kind::kReal;
    value.real = **real;
  } else {
    throw std::logic_error(std::string("metric ") + metric.name + " is not a scalar");
  }
  return value;
}

std::vector<std::pair<const MetricDefinition*, MetricValue>> GatedValues(
    const ChainMetrics& chain) {
  std::vector<std::pair<const MetricDefinition*, MetricValue>> values;
  for (const MetricDefinition& metric : MetricTable()) {
    if (metric.gated) values.emplace_back(&metric, ValueOf(metric, chain));
  }
  return values;
}

}  // namespace lc3sim::metrics
