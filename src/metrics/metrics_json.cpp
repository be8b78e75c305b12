#include "lc3sim/metrics/metrics_json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/split.h"
#include "lc3sim/json/reader.h"
#include "lc3sim/metrics/metric_table.h"

namespace lc3sim::metrics {
namespace {

using json::Document;

Document NumberOrNull(double value) {
  return std::isfinite(value) ? Document(value) : Document(nullptr);
}

Document Numbers(const std::vector<double>& values) {
  Document array = Document::array();
  for (double value : values) array.push_back(NumberOrNull(value));
  return array;
}

Document SlotJson(const MetricSlot& slot) {
  if (const auto* flag = std::get_if<bool*>(&slot)) return Document(**flag);
  if (const auto* count = std::get_if<std::int64_t*>(&slot)) return Document(**count);
  if (const auto* real = std::get_if<double*>(&slot)) return NumberOrNull(**real);
  return Numbers(*std::get<std::vector<double>*>(slot));
}

Document ChainJson(const ChainMetrics& m) {
  Document j;
  j["controller"] = m.controller;
  j["mode"] = m.mode;
  j["variant"] = m.variant;
  j["task_axes"] = m.task_axes;
  j["dt"] = m.dt;
  j["joints"] = m.joints;
  j["q_min"] = Numbers(m.q_min);
  j["q_max"] = Numbers(m.q_max);
  j["dq_min"] = Numbers(m.dq_min);
  j["dq_max"] = Numbers(m.dq_max);
  j["ddq_min"] = Numbers(m.ddq_min);
  j["ddq_max"] = Numbers(m.ddq_max);
  // none (limits without jerk_max): no jerk limit on any joint
  j["jerk_max"] =
      Numbers(m.jerk_max.empty() ? std::vector<double>(m.joints.size(), std::nan("")) : m.jerk_max);
  j["warnings"] = m.warnings;
  // every metric at its dotted name, nested; a group's object is made by its first metric
  ChainMetrics& readable = const_cast<ChainMetrics&>(m);  // the slots are only read here
  for (const MetricDefinition& metric : MetricTable()) {
    const std::vector<std::string> parts = SplitAt(metric.name, '.');
    Document* node = &j;
    for (size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
    (*node)[parts.back()] = SlotJson(metric.slot(readable));
  }
  return j;
}

// An array of one number (or null) per joint.
std::vector<double> JointValues(const json::Value& value, size_t joints) {
  std::vector<double> values = value.NumbersOrNull();
  if (values.size() != joints) {
    value.Fail("expected " + std::to_string(joints) + " values, one per joint, got " +
               std::to_string(values.size()));
  }
  return values;
}

// The chain value at `metric`'s dotted name, read into its slot; a per-joint metric has
// one value per joint (none when the run recorded no step). A metric that older versions
// did not write (absent_in_older_files) keeps its default where the file has none.
void ReadMetric(const json::Value& chain, const MetricDefinition& metric, size_t joints,
                ChainMetrics& m) {
  json::Value node = chain;
  for (const std::string& part : SplitAt(metric.name, '.')) {
    if (metric.absent_in_older_files && !node.Has(part)) return;  // keeps its default
    node = node[part];
  }
  const MetricSlot slot = metric.slot(m);
  if (auto* flag = std::get_if<bool*>(&slot)) {
    **flag = node.Bool();
  } else if (auto* count = std::get_if<std::int64_t*>(&slot)) {
    **count = node.Integer();
  } else if (auto* real = std::get_if<double*>(&slot)) {
    **real = node.NumberOrNull();
  } else {
    std::vector<double>& values = *std::get<std::vector<double>*>(slot);
    values = node.NumbersOrNull().empty() ? std::vector<double>() : JointValues(node, joints);
  }
}

// −values, each: a lower limit where only the upper one was recorded.
std::vector<double> Negated(std::vector<double> values) {
  for (double& value : values) value = -value;
  return values;
}

ChainMetrics ReadChain(const std::string& name, const json::Value& chain) {
  ChainMetrics m;
  m.chain = name;
  m.controller = chain["controller"].String();
  m.mode = chain["mode"].String();
  m.variant = chain["variant"].String();
  // absent in the metrics.json of versions before position tasks
  if (chain.Has("task_axes")) m.task_axes = chain["task_axes"].String();
  m.dt = chain["dt"].Number();
  m.joints = chain["joints"].Strings();
  const size_t n = m.joints.size();
  m.q_min = JointValues(chain["q_min"], n);
  m.q_max = JointValues(chain["q_max"], n);
  m.dq_max = JointValues(chain["dq_max"], n);
  m.ddq_max = JointValues(chain["ddq_max"], n);
  // dq_min and ddq_min are absent in the metrics.json of versions before they were
  // recorded; those versions wrote only the upper limits, so the lower ones read as −max
  // (right for the symmetric limits of a URDF; an asymmetric limits file's lower limit is
  // then lost, as it was in that file)
  m.dq_min = chain.Has("dq_min") ? JointValues(chain["dq_min"], n) : Negated(m.dq_max);
  m.ddq_min = chain.Has("ddq_min") ? JointValues(chain["ddq_min"], n) : Negated(m.ddq_max);
  // absent in the metrics.json of versions before it was recorded: no jerk limit
  m.jerk_max = chain.Has("jerk_max") ? JointValues(chain["jerk_max"], n)
                                     : std::vector<double>(n, std::nan(""));
  // absent in the metrics.json of versions before it was recorded
  if (chain.Has("warnings")) m.warnings = chain["warnings"].Strings();
  for (const MetricDefinition& metric : MetricTable()) ReadMetric(chain, metric, n, m);
  return m;
}

}  // namespace

std::string MetricsJson(const RunMetrics& run) {
  Document j;
  j["run"] = run.run;
  j["scenario"] = run.scenario;
  j["scenario_file"] = run.scenario_file;
  j["scenario_file_from_run"] = run.scenario_file_from_run;
  j["variant"] = run.variant;
  j["engine"] = run.engine;
  j["seed"] = run.seed;
  j["steps"] = run.steps;
  j["failed"] = run.failed;
  j["failure"] = run.failed ? Document(run.failure) : Document(nullptr);
  Document sweep = Document::object();
  for (const auto& [field, value] : run.sweep) sweep[field] = value;
  j["sweep"] = sweep;
  j["sweep_grid"] = run.grid_paths;
  Document chains = Document::object();
  for (const ChainMetrics& chain : run.chains) chains[chain.chain] = ChainJson(chain);
  j["chains"] = chains;
  j["wall_time_s"] = run.wall_time_s;
  return json::ToText(j);
}

namespace {

RunMetrics ReadRun(const Document& document, const std::string& file) {
  const json::Value root(document, file);
  RunMetrics run;
  run.run = root["run"].String();
  run.scenario = root["scenario"].String();
  run.scenario_file = root["scenario_file"].String();
  // absent in the metrics.json of versions before it was recorded
  if (root.Has("scenario_file_from_run"))
    run.scenario_file_from_run = root["scenario_file_from_run"].String();
  run.variant = root["variant"].String();
  run.engine = root["engine"].String();
  run.seed = static_cast<std::uint32_t>(
      root["seed"].Integer(0, std::numeric_limits<std::uint32_t>::max()));
  run.steps = root["steps"].Integer(0);
  run.failed = root["failed"].Bool();
  run.failure = root["failure"].StringOrNull();
  for (const auto& [field, value] : root["sweep"].Members())
    run.sweep.emplace_back(field, value.Number());
  run.grid_paths = root["sweep_grid"].Strings();
  for (const std::string& path : run.grid_paths) {
    const bool swept = std::any_of(run.sweep.begin(), run.sweep.end(),
                                   [&](const auto& entry) { return entry.first == path; });
    if (!swept) root["sweep_grid"].Fail("'" + path + "' is not a path of `sweep`");
  }
  for (const auto& [name, chain] : root["chains"].Members())
    run.chains.push_back(ReadChain(name, chain));
  run.wall_time_s = root["wall_time_s"].Number();
  return run;
}

}  // namespace

void WriteMetricsJson(const std::string& path, const RunMetrics& run) {
  WriteFileAtomically(path, MetricsJson(run));
}

RunMetrics ParseMetricsJson(const std::string& text, const std::string& file) {
  return ReadRun(json::Parse(text, file), file);
}

RunMetrics ReadMetricsJson(const std::string& path) { return ReadRun(json::ReadFile(path), path); }

}  // namespace lc3sim::metrics
