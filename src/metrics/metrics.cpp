#include "lc3sim/metrics/metrics.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lc3sim/common/atomic_file.h"

namespace lc3sim::metrics {
namespace {

using Json = nlohmann::ordered_json;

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
  if (value >= 0.0) return hi > 0.0 ? value / hi : 0.0;
  return lo < 0.0 ? value / lo : 0.0;
}

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

Json Vector(const Eigen::VectorXd& v) {
  Json array = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) array.push_back(NumberOrNull(v[i]));
  return array;
}

void Append(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 10);
  out.append(buffer, result.ptr);
}

// Accumulates one LimitUsage: Add() every joint's value of a step, then EndStep().
class UsageCounter {
 public:
  enum Quantity { kPosition, kVelocity, kAcceleration };

  explicit UsageCounter(LimitUsage& usage) : usage_(usage) {}

  void Add(Quantity quantity, double value, double lo, double hi) {
    const double beyond = Beyond(value, lo, hi);
    beyond_this_step_[quantity] |= beyond > 0.0;
    double& largest = quantity == kPosition   ? usage_.max_violation.position
                      : quantity == kVelocity ? usage_.max_violation.velocity
                                              : usage_.max_violation.acceleration;
    largest = std::max(largest, beyond);
    if (quantity == kVelocity) usage_.peak_velocity_ratio = std::max(usage_.peak_velocity_ratio, Ratio(value, lo, hi));
    if (quantity == kAcceleration) {
      usage_.peak_acceleration_ratio = std::max(usage_.peak_acceleration_ratio, Ratio(value, lo, hi));
    }
  }

  void EndStep() {
    usage_.violations.position += beyond_this_step_[kPosition];
    usage_.violations.velocity += beyond_this_step_[kVelocity];
    usage_.violations.acceleration += beyond_this_step_[kAcceleration];
    beyond_this_step_[0] = beyond_this_step_[1] = beyond_this_step_[2] = false;
  }

 private:
  LimitUsage& usage_;
  bool beyond_this_step_[3] = {false, false, false};
};

// The four LimitUsage groups of README's metrics table, from the same samples as the trace.
void ComputeLimitUsage(const runner::RunRecord& record, const runner::ChainRecord& c, ChainMetrics& m) {
  using Q = UsageCounter::Quantity;
  UsageCounter commanded(m.commanded), actual(m.actual), simulated(m.true_state),
      command_change(m.command_change);
  const size_t steps = c.position_error.size();
  const int n = c.dof;
  const double dt = record.dt;
  const auto& L = c.limits;
  for (size_t k = 0; k < steps; ++k) {
    for (int i = 0; i < n; ++i) {
      const size_t at = k * n + i;
      const double q = c.q[at], dq = c.dq[at], dq_cmd = c.dq_cmd[at];
      // commanded: where the command takes the joint, and Eq. (5)'s acceleration
      commanded.Add(Q::kPosition, q + dq_cmd * dt, L.q_min[i], L.q_max[i]);
      commanded.Add(Q::kVelocity, dq_cmd, L.dq_min[i], L.dq_max[i]);
      commanded.Add(Q::kAcceleration, (dq_cmd - dq) / dt, L.ddq_min[i], L.ddq_max[i]);
      // actual: the measured state; true: the simulated one; accelerations by finite
      // difference of their velocities
      actual.Add(Q::kPosition, q, L.q_min[i], L.q_max[i]);
      actual.Add(Q::kVelocity, dq, L.dq_min[i], L.dq_max[i]);
      simulated.Add(Q::kPosition, c.true_q[at], L.q_min[i], L.q_max[i]);
      simulated.Add(Q::kVelocity, c.true_dq[at], L.dq_min[i], L.dq_max[i]);
      if (k > 0) {
        actual.Add(Q::kAcceleration, (dq - c.dq[at - n]) / dt, L.ddq_min[i], L.ddq_max[i]);
        simulated.Add(Q::kAcceleration, (c.true_dq[at] - c.true_dq[at - n]) / dt, L.ddq_min[i], L.ddq_max[i]);
      }
      // command_change: against the previous command; before the first, the joint's
      // simulated start velocity, where the actuator is
      const double previous = k > 0 ? c.dq_cmd[at - n] : c.true_dq[i];
      command_change.Add(Q::kAcceleration, (dq_cmd - previous) / dt, L.ddq_min[i], L.ddq_max[i]);
    }
    for (UsageCounter* counter : {&commanded, &actual, &simulated, &command_change}) counter->EndStep();
  }
}

}  // namespace

ChainMetrics ComputeMetrics(const runner::RunRecord& record, const runner::ChainRecord& c) {
  ChainMetrics m;
  m.chain = c.name;
  m.controller = c.controller;
  m.mode = c.mode;
  m.variant = c.variant;
  m.counters = c.counters;
  const size_t steps = c.position_error.size();
  const int n = c.dof;
  const double dt = record.dt;
  if (steps == 0) return m;
  ComputeLimitUsage(record, c, m);

  // convergence: within both tolerances from some step to the end, on the final target
  m.final_position_error_m = c.position_error.back();
  m.final_orientation_error_rad = c.orientation_error.back();
  const int final_segment = c.segment.back();
  long first_converged = -1;
  for (long k = static_cast<long>(steps) - 1; k >= 0; --k) {
    const bool within = c.position_error[k] <= c.position_tolerance &&
                        c.orientation_error[k] <= c.orientation_tolerance &&
                        c.segment[k] == final_segment;
    if (!within) break;
    first_converged = k;
  }
  m.converged = first_converged >= 0 && c.final_target_is_last_segment;
  if (m.converged) m.convergence_time_s = record.t[first_converged];

  // settling: within the position tolerance of where the tip ends, from some step to the
  // end of the final target (a controller with a steady-state offset settles too)
  long first_settled = static_cast<long>(steps) - 1;
  for (long k = first_settled; k >= 0 && c.segment[k] == final_segment; --k) {
    if (!((c.ee_position[k] - c.ee_position.back()).norm() <= c.position_tolerance)) break;
    first_settled = k;
  }
  m.settling_time_s = record.t[first_settled];

  // path
  // (samples measured during an injected fault are not finite and are skipped)
  for (size_t k = 1; k < steps; ++k) {
    const double step = (c.ee_position[k] - c.ee_position[k - 1]).norm();
    if (std::isfinite(step)) m.path_length_m += step;
  }
  for (size_t k = 0; k < steps; ++k) {
    if (!c.ee_position[k].allFinite()) continue;
    const double deviation =
        c.segment_start.empty()
            ? c.position_error[k]  // a circle: distance to the moving reference
            : DistanceToSegment(c.ee_position[k], c.segment_start[c.segment[k]], c.segment_end[c.segment[k]]);
    m.path_max_deviation_m = std::max(m.path_max_deviation_m, deviation);
  }

  // commanded jerk: second difference of q̇_u
  double sum = 0.0;
  long count = 0;
  for (size_t k = 2; k < steps; ++k) {
    for (int i = 0; i < n; ++i) {
      const double jerk = (c.dq_cmd[k * n + i] - 2 * c.dq_cmd[(k - 1) * n + i] + c.dq_cmd[(k - 2) * n + i]) / (dt * dt);
      sum += jerk * jerk;
      ++count;
    }
  }
  m.jerk_rms = count > 0 ? std::sqrt(sum / count) : 0.0;

  // joint centring (Eq. 17's aim) at the first and the last step
  auto centring = [&](size_t k) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      const double half_range = 0.5 * (c.limits.q_max[i] - c.limits.q_min[i]);
      const double centre = 0.5 * (c.limits.q_max[i] + c.limits.q_min[i]);
      total += half_range > 0.0 ? std::abs(c.true_q[k * n + i] - centre) / half_range : 0.0;
    }
    return n > 0 ? total / n : 0.0;
  };
  if (steps > 0) {
    m.joint_centring_start = centring(0);
    m.joint_centring_final = centring(steps - 1);
    m.final_q.assign(c.true_q.end() - n, c.true_q.end());
  }

  // controller timing (wall clock; the one non-deterministic group)
  std::vector<double> times = c.controller_time_us;
  double total = 0.0;
  for (double t : times) total += t;
  std::sort(times.begin(), times.end());
  m.controller_time_mean_us = total / times.size();
  m.controller_time_p50_us = times[times.size() / 2];
  m.controller_time_p99_us = times[std::min(times.size() - 1, times.size() * 99 / 100)];
  m.controller_time_max_us = times.back();
  return m;
}

std::string TraceCsv(const runner::RunRecord& record) {
  std::string out = "t";
  // the simulated state only when it differs from the measured one
  const std::vector<const char*> fields = record.measurement_is_exact
      ? std::vector<const char*>{"q", "dq", "dq_cmd"}
      : std::vector<const char*>{"q", "dq", "dq_cmd", "q_true", "dq_true"};
  for (const auto& c : record.chains) {
    for (const char* field : fields) {
      for (const auto& joint : c.joint_names) out += "," + c.name + "." + field + "." + joint;
    }
    for (const char* field : {"pos_err", "ori_err", "ee_x", "ee_y", "ee_z", "status"}) out += "," + c.name + "." + field;
  }
  out += "\n";
  const size_t steps = record.t.size();
  out.reserve(out.size() + steps * 16 * (1 + record.chains.size() * 30));
  for (size_t k = 0; k < steps; ++k) {
    Append(out, record.t[k]);
    for (const auto& c : record.chains) {
      if (k >= c.position_error.size()) break;  // a failed run's last partial step
      const int n = c.dof;
      const std::array<const std::vector<double>*, 5> values{&c.q, &c.dq, &c.dq_cmd, &c.true_q, &c.true_dq};
      for (size_t f = 0; f < fields.size(); ++f) {
        const std::vector<double>* field = values[f];
        for (int i = 0; i < n; ++i) {
          out += ',';
          Append(out, (*field)[k * n + i]);
        }
      }
      for (double value : {c.position_error[k], c.orientation_error[k], c.ee_position[k].x(),
                           c.ee_position[k].y(), c.ee_position[k].z()}) {
        out += ',';
        Append(out, value);
      }
      out += ',';
      out += control::ToString(c.status[k]);
    }
    out += '\n';
  }
  return out;
}

std::string MetricsJson(const scenario::RunSpec& run, const runner::RunRecord& record) {
  Json json;
  json["run"] = record.id;
  json["scenario"] = record.scenario;
  json["scenario_file"] = run.scenario.file;
  json["variant"] = record.variant;
  json["engine"] = record.engine;
  json["seed"] = record.seed;
  json["steps"] = record.t.size();
  json["failed"] = record.failed;
  json["failure"] = record.failed ? Json(record.failure) : Json(nullptr);
  Json sweep = Json::object();
  for (const auto& [field, value] : run.sweep_values) sweep[field] = value;
  json["sweep"] = sweep;
  Json chains = Json::object();
  for (const auto& c : record.chains) {
    const ChainMetrics m = ComputeMetrics(record, c);
    Json j;
    j["controller"] = m.controller;
    j["mode"] = m.mode;
    j["variant"] = m.variant;
    j["dt"] = record.dt;
    j["joints"] = c.joint_names;
    j["q_min"] = Vector(c.limits.q_min);
    j["q_max"] = Vector(c.limits.q_max);
    j["dq_max"] = Vector(c.limits.dq_max);
    j["ddq_max"] = Vector(c.limits.ddq_max);
    j["converged"] = m.converged;
    j["convergence_time_s"] = NumberOrNull(m.convergence_time_s);
    j["settling_time_s"] = m.settling_time_s;
    j["final_position_error_m"] = m.final_position_error_m;
    j["final_orientation_error_rad"] = m.final_orientation_error_rad;
    auto counts = [](const ViolationCounts& v) {
      return Json{{"position", v.position}, {"velocity", v.velocity}, {"acceleration", v.acceleration}};
    };
    auto magnitudes = [](const ViolationMagnitudes& v) {
      return Json{{"position", v.position}, {"velocity", v.velocity}, {"acceleration", v.acceleration}};
    };
    auto peaks = [](const LimitUsage& u) {
      return Json{{"velocity", u.peak_velocity_ratio}, {"acceleration", u.peak_acceleration_ratio}};
    };
    // command_change is about acceleration only
    j["violations"] = {{"commanded", counts(m.commanded.violations)},
                       {"actual", counts(m.actual.violations)},
                       {"true", counts(m.true_state.violations)},
                       {"command_change", {{"acceleration", m.command_change.violations.acceleration}}}};
    j["max_violation"] = {{"commanded", magnitudes(m.commanded.max_violation)},
                          {"actual", magnitudes(m.actual.max_violation)},
                          {"true", magnitudes(m.true_state.max_violation)},
                          {"command_change", {{"acceleration", m.command_change.max_violation.acceleration}}}};
    j["peak_ratio"] = {{"commanded", peaks(m.commanded)},
                       {"actual", peaks(m.actual)},
                       {"true", peaks(m.true_state)},
                       {"command_change", {{"acceleration", m.command_change.peak_acceleration_ratio}}}};
    j["lp"] = {{"solves", m.counters.lp_solves},
               {"infeasible", m.counters.infeasible},
               {"recovered", m.counters.recovered},
               {"solver_failed", m.counters.solver_failed}};
    j["invalid_input_steps"] = m.counters.invalid_input;
    j["velocity_fallback_steps"] = m.counters.velocity_fallbacks;
    j["path"] = {{"length_m", m.path_length_m}, {"max_deviation_m", m.path_max_deviation_m}};
    j["jerk_rms"] = m.jerk_rms;
    j["joint_centring"] = {{"start", m.joint_centring_start}, {"final", m.joint_centring_final}};
    j["final_q"] = m.final_q;
    j["controller_time_us"] = {{"mean", m.controller_time_mean_us},
                               {"p50", m.controller_time_p50_us},
                               {"p99", m.controller_time_p99_us},
                               {"max", m.controller_time_max_us}};
    chains[c.name] = j;
  }
  json["chains"] = chains;
  json["wall_time_s"] = record.wall_time_s;
  return json.dump(2) + "\n";
}

std::string WriteRunOutputs(const std::string& out_dir, const scenario::RunSpec& run,
                            const runner::RunRecord& record, bool write_trace) {
  const std::filesystem::path folder = std::filesystem::path(out_dir) / record.id;
  const std::string metrics = MetricsJson(run, record);
  if (write_trace) WriteFileAtomically((folder / "trace.csv").string(), TraceCsv(record));
  WriteFileAtomically((folder / "metrics.json").string(), metrics);
  return metrics;
}

}  // namespace lc3sim::metrics
