#include "lc3sim/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace lc3sim::report {
namespace {

Distribution Summarise(std::vector<double> values) {
  Distribution d;
  d.count = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double p) {  // linear interpolation between order statistics
    const double position = p * static_cast<double>(values.size() - 1);
    const size_t below = static_cast<size_t>(std::floor(position));
    const size_t above = std::min(below + 1, values.size() - 1);
    return values[below] +
           (position - static_cast<double>(below)) * (values[above] - values[below]);
  };
  d.median = quantile(0.5);
  d.p90 = quantile(0.9);
  d.max = values.back();
  double sum = 0.0;
  for (double v : values) sum += v;
  d.mean = sum / static_cast<double>(values.size());
  return d;
}

struct Samples {
  std::vector<double> convergence, deviation, peak, overshoot, jerk_rms, jerk_peak;
};

// Adds one chain to its group.
void AddChain(const metrics::ChainMetrics& chain, GroupStatistics& g, Samples& s) {
  g.controller = chain.controller;
  g.mode = chain.mode;
  ++g.chains;
  struct Tally {
    std::int64_t steps;
    size_t* chains;
    long long* total;
  };
  const Tally tallies[] = {
      {chain.commanded.violations.position, &g.commanded_position_chains,
       &g.commanded_position_steps},
      {chain.commanded.violations.velocity, &g.commanded_velocity_chains,
       &g.commanded_velocity_steps},
      {chain.commanded.violations.acceleration, &g.commanded_acceleration_chains,
       &g.commanded_acceleration_steps},
      {chain.actual.violations.position, &g.actual_position_chains, &g.actual_position_steps},
      {chain.actual.violations.velocity, &g.actual_velocity_chains, &g.actual_velocity_steps},
      {chain.actual.violations.acceleration, &g.actual_acceleration_chains,
       &g.actual_acceleration_steps},
  };
  for (const Tally& t : tallies) {
    *t.total += t.steps;
    if (t.steps > 0) ++*t.chains;
  }
  g.infeasible_steps += chain.lp.infeasible;
  if (chain.lp.infeasible > 0) ++g.infeasible_chains;
  g.recovered_steps += chain.lp.recovered;
  g.solves += chain.lp.solves;
  if (chain.converged) {
    ++g.converged_chains;
    s.convergence.push_back(chain.convergence_time_s);
  }
  s.deviation.push_back(chain.path.max_deviation_m);
  s.peak.push_back(chain.commanded.peak_ratio.acceleration);
  if (chain.actual.violations.position > 0)
    s.overshoot.push_back(chain.actual.max_violation.position);
  s.jerk_rms.push_back(chain.jerk_rms);
  s.jerk_peak.push_back(chain.jerk.peak_ratio);
  g.jerk_violation_steps += chain.jerk.violations;
  g.jerk_relaxed_steps += chain.jerk.relaxed;
}

}  // namespace

std::vector<GroupStatistics> ComputeStatistics(const std::vector<metrics::RunMetrics>& runs) {
  std::vector<GroupStatistics> groups;
  std::map<std::pair<std::string, std::string>, size_t> index;
  std::vector<Samples> samples;
  for (const metrics::RunMetrics& run : runs) {
    const auto key = std::make_pair(run.scenario, run.variant);
    if (!index.count(key)) {
      index[key] = groups.size();
      groups.emplace_back();
      groups.back().scenario = run.scenario;
      groups.back().variant = run.variant;
      groups.back().engine = run.engine;
      samples.emplace_back();
    }
    GroupStatistics& g = groups[index[key]];
    if (run.failed) ++g.failed_runs;
    for (const metrics::ChainMetrics& chain : run.chains) AddChain(chain, g, samples[index[key]]);
  }
  for (size_t i = 0; i < groups.size(); ++i) {
    groups[i].convergence_time_s = Summarise(samples[i].convergence);
    groups[i].path_max_deviation_m = Summarise(samples[i].deviation);
    groups[i].peak_commanded_acceleration_ratio = Summarise(samples[i].peak);
    groups[i].max_actual_position_violation_rad = Summarise(samples[i].overshoot);
    groups[i].jerk_rms = Summarise(samples[i].jerk_rms);
    groups[i].jerk_peak_ratio = Summarise(samples[i].jerk_peak);
  }
  return groups;
}

const GroupStatistics& FindGroup(const std::vector<GroupStatistics>& groups,
                                 const std::string& scenario, const std::string& variant) {
  for (const GroupStatistics& g : groups) {
    if (g.scenario == scenario && g.variant == variant) return g;
  }
  throw std::out_of_range("report: no runs of scenario '" + scenario + "' with controller '" +
                          variant + "'");
}

const std::vector<GroupField>& GroupFields() {
  using G = GroupStatistics;
  constexpr bool kCount = true, kReal = false;
  static const std::vector<GroupField> fields = {
      {"chains", kCount, [](const G& g) { return static_cast<double>(g.chains); }},
      {"failed_runs", kCount, [](const G& g) { return static_cast<double>(g.failed_runs); }},
      {"commanded_position_chains", kCount,
       [](const G& g) { return static_cast<double>(g.commanded_position_chains); }},
      {"commanded_position_steps", kCount,
       [](const G& g) { return static_cast<double>(g.commanded_position_steps); }},
      {"commanded_velocity_chains", kCount,
       [](const G& g) { return static_cast<double>(g.commanded_velocity_chains); }},
      {"commanded_velocity_steps", kCount,
       [](const G& g) { return static_cast<double>(g.commanded_velocity_steps); }},
      {"commanded_acceleration_chains", kCount,
       [](const G& g) { return static_cast<double>(g.commanded_acceleration_chains); }},
      {"commanded_acceleration_steps", kCount,
       [](const G& g) { return static_cast<double>(g.commanded_acceleration_steps); }},
      {"actual_position_chains", kCount,
       [](const G& g) { return static_cast<double>(g.actual_position_chains); }},
      {"actual_position_steps", kCount,
       [](const G& g) { return static_cast<double>(g.actual_position_steps); }},
      {"actual_velocity_chains", kCount,
       [](const G& g) { return static_cast<double>(g.actual_velocity_chains); }},
      {"actual_velocity_steps", kCount,
       [](const G& g) { return static_cast<double>(g.actual_velocity_steps); }},
      {"actual_acceleration_chains", kCount,
       [](const G& g) { return static_cast<double>(g.actual_acceleration_chains); }},
      {"actual_acceleration_steps", kCount,
       [](const G& g) { return static_cast<double>(g.actual_acceleration_steps); }},
      {"lp_solves", kCount, [](const G& g) { return static_cast<double>(g.solves); }},
      {"lp_infeasible_chains", kCount,
       [](const G& g) { return static_cast<double>(g.infeasible_chains); }},
      {"lp_infeasible_steps", kCount,
       [](const G& g) { return static_cast<double>(g.infeasible_steps); }},
      {"lp_recovered_steps", kCount,
       [](const G& g) { return static_cast<double>(g.recovered_steps); }},
      {"converged_chains", kCount,
       [](const G& g) { return static_cast<double>(g.converged_chains); }},
      {"convergence_time_median_s", kReal, [](const G& g) { return g.convergence_time_s.median; }},
      {"convergence_time_p90_s", kReal, [](const G& g) { return g.convergence_time_s.p90; }},
      {"path_deviation_median_m", kReal, [](const G& g) { return g.path_max_deviation_m.median; }},
      {"path_deviation_p90_m", kReal, [](const G& g) { return g.path_max_deviation_m.p90; }},
      {"path_deviation_max_m", kReal, [](const G& g) { return g.path_max_deviation_m.max; }},
      {"peak_cmd_acceleration_ratio_median", kReal,
       [](const G& g) { return g.peak_commanded_acceleration_ratio.median; }},
      {"peak_cmd_acceleration_ratio_max", kReal,
       [](const G& g) { return g.peak_commanded_acceleration_ratio.max; }},
      {"max_actual_position_violation_median_rad", kReal,
       [](const G& g) { return g.max_actual_position_violation_rad.median; }},
      {"max_actual_position_violation_max_rad", kReal,
       [](const G& g) { return g.max_actual_position_violation_rad.max; }},
      // The jerk limit.
      {"jerk_rms_median", kReal, [](const G& g) { return g.jerk_rms.median; }},
      {"jerk_peak_ratio_max", kReal, [](const G& g) { return g.jerk_peak_ratio.max; }},
      {"jerk_violation_steps", kCount,
       [](const G& g) { return static_cast<double>(g.jerk_violation_steps); }},
      {"jerk_relaxed_steps", kCount,
       [](const G& g) { return static_cast<double>(g.jerk_relaxed_steps); }},
  };
  return fields;
}

const GroupField* FindGroupField(std::string_view name) {
  for (const GroupField& field : GroupFields()) {
    if (name == field.name) return &field;
  }
  return nullptr;
}

std::string StatisticsCsv(const std::vector<GroupStatistics>& groups) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "scenario,variant,controller,mode,engine";
  for (const GroupField& field : GroupFields()) csv << ',' << field.name;
  csv << '\n';
  for (const GroupStatistics& g : groups) {
    csv << g.scenario << ',' << g.variant << ',' << g.controller << ',' << g.mode << ','
        << g.engine;
    for (const GroupField& field : GroupFields()) {
      // Counts are exact in a double (below 2^53); they are written as integers.
      if (field.integer)
        csv << ',' << static_cast<long long>(field.value(g));
      else
        csv << ',' << field.value(g);
    }
    csv << '\n';
  }
  return csv.str();
}

}  // namespace lc3sim::report
