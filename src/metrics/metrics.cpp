#include "lc3sim/metrics/metrics.h"

#include <algorithm>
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
  const auto& L = c.limits;
  if (steps == 0) return m;

  // violations and peaks
  for (size_t k = 0; k < steps; ++k) {
    bool commanded[3] = {false, false, false}, actual[3] = {false, false, false};
    for (int i = 0; i < n; ++i) {
      const double q = c.q[k * n + i], dq = c.dq[k * n + i], dq_cmd = c.dq_cmd[k * n + i];
      // commanded: where the command takes the joint (SPEC §6, Eq. 5)
      const double cmd_position = Beyond(q + dq_cmd * dt, L.q_min[i], L.q_max[i]);
      const double cmd_velocity = Beyond(dq_cmd, L.dq_min[i], L.dq_max[i]);
      const double cmd_acceleration_value = (dq_cmd - dq) / dt;
      const double cmd_acceleration = Beyond(cmd_acceleration_value, L.ddq_min[i], L.ddq_max[i]);
      commanded[0] |= cmd_position > 0;
      commanded[1] |= cmd_velocity > 0;
      commanded[2] |= cmd_acceleration > 0;
      m.commanded_max_violation.position = std::max(m.commanded_max_violation.position, cmd_position);
      m.commanded_max_violation.velocity = std::max(m.commanded_max_violation.velocity, cmd_velocity);
      m.commanded_max_violation.acceleration = std::max(m.commanded_max_violation.acceleration, cmd_acceleration);
      m.peak_ratio_commanded_velocity = std::max(m.peak_ratio_commanded_velocity, Ratio(dq_cmd, L.dq_min[i], L.dq_max[i]));
      m.peak_ratio_commanded_acceleration = std::max(m.peak_ratio_commanded_acceleration,
                                                     Ratio(cmd_acceleration_value, L.ddq_min[i], L.ddq_max[i]));
      // actual: the measured state; acceleration by finite difference of measured velocity
      const double act_position = Beyond(q, L.q_min[i], L.q_max[i]);
      const double act_velocity = Beyond(dq, L.dq_min[i], L.dq_max[i]);
      actual[0] |= act_position > 0;
      actual[1] |= act_velocity > 0;
      m.actual_max_violation.position = std::max(m.actual_max_violation.position, act_position);
      m.actual_max_violation.velocity = std::max(m.actual_max_violation.velocity, act_velocity);
      m.peak_ratio_actual_velocity = std::max(m.peak_ratio_actual_velocity, Ratio(dq, L.dq_min[i], L.dq_max[i]));
      if (k > 0) {
        const double act_acceleration_value = (dq - c.dq[(k - 1) * n + i]) / dt;
        const double act_acceleration = Beyond(act_acceleration_value, L.ddq_min[i], L.ddq_max[i]);
        actual[2] |= act_acceleration > 0;
        m.actual_max_violation.acceleration = std::max(m.actual_max_violation.acceleration, act_acceleration);
        m.peak_ratio_actual_acceleration = std::max(m.peak_ratio_actual_acceleration,
                                                    Ratio(act_acceleration_value, L.ddq_min[i], L.ddq_max[i]));
      }
    }
    m.commanded_violations.position += commanded[0];
    m.commanded_violations.velocity += commanded[1];
    m.commanded_violations.acceleration += commanded[2];
    m.actual_violations.position += actual[0];
    m.actual_violations.velocity += actual[1];
    m.actual_violations.acceleration += actual[2];
  }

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
      total += half_range > 0.0 ? std::abs(c.q[k * n + i] - centre) / half_range : 0.0;
    }
    return n > 0 ? total / n : 0.0;
  };
  if (steps > 0) {
    m.joint_centring_start = centring(0);
    m.joint_centring_final = centring(steps - 1);
    m.final_q.assign(c.q.end() - n, c.q.end());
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
  for (const auto& c : record.chains) {
    for (const char* field : {"q", "dq", "dq_cmd"}) {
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
      for (const std::vector<double>* field : {&c.q, &c.dq, &c.dq_cmd}) {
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
    j["final_position_error_m"] = m.final_position_error_m;
    j["final_orientation_error_rad"] = m.final_orientation_error_rad;
    auto counts = [](const ViolationCounts& v) {
      return Json{{"position", v.position}, {"velocity", v.velocity}, {"acceleration", v.acceleration}};
    };
    auto magnitudes = [](const ViolationMagnitudes& v) {
      return Json{{"position", v.position}, {"velocity", v.velocity}, {"acceleration", v.acceleration}};
    };
    j["violations"] = {{"commanded", counts(m.commanded_violations)}, {"actual", counts(m.actual_violations)}};
    j["max_violation"] = {{"commanded", magnitudes(m.commanded_max_violation)},
                          {"actual", magnitudes(m.actual_max_violation)}};
    j["peak_ratio"] = {
        {"commanded", {{"velocity", m.peak_ratio_commanded_velocity}, {"acceleration", m.peak_ratio_commanded_acceleration}}},
        {"actual", {{"velocity", m.peak_ratio_actual_velocity}, {"acceleration", m.peak_ratio_actual_acceleration}}}};
    j["lp"] = {{"solves", m.counters.lp_solves},
               {"infeasible", m.counters.infeasible},
               {"recovered", m.counters.recovered},
               {"solver_failed", m.counters.solver_failed}};
    j["invalid_input_steps"] = m.counters.invalid_input;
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
