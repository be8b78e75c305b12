#include "lc3sim/batch/statistics.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "lc3sim/common/quantile.h"

namespace lc3sim::batch {
namespace {

Distribution Summarise(std::vector<double> values) {
  Distribution d;
  d.count = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  d.median = QuantileOfSorted(values, 0.5);
  d.p90 = QuantileOfSorted(values, 0.9);
  d.max = values.back();
  double sum = 0.0;
  for (double v : values) sum += v;
  d.mean = sum / static_cast<double>(values.size());
  return d;
}

struct Samples {
  std::vector<double> convergence, deviation, peak, overshoot, peak_velocity, jerk_rms, jerk_peak;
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
      {chain.true_state.violations.position, &g.true_position_chains, &g.true_position_steps},
      {chain.true_state.violations.velocity, &g.true_velocity_chains, &g.true_velocity_steps},
      {chain.true_state.violations.acceleration, &g.true_acceleration_chains,
       &g.true_acceleration_steps},
      {chain.command_change.violations.acceleration, &g.command_change_acceleration_chains,
       &g.command_change_acceleration_steps},
      {chain.effort.saturated_steps, &g.effort_saturated_chains, &g.effort_saturated_steps},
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
  s.peak_velocity.push_back(chain.commanded.peak_ratio.velocity);
  if (chain.actual.violations.position > 0)
    s.overshoot.push_back(chain.actual.max_violation.position);
  s.jerk_rms.push_back(chain.jerk_rms);
  s.jerk_peak.push_back(chain.jerk.peak_ratio);
  g.jerk_violation_steps += chain.jerk.violations;
  g.jerk_relaxed_steps += chain.jerk.relaxed;
}

GroupStatistics Identity(const std::string& scenario, const std::string& variant,
                         const std::string& sweep_path = "",
                         double sweep_value = std::numeric_limits<double>::quiet_NaN()) {
  GroupStatistics g;
  g.scenario = scenario;
  g.variant = variant;
  g.sweep_path = sweep_path;
  g.sweep_value = sweep_value;
  return g;
}

// The variants the chains of `run` ran with, in chain order (the run's own for a run
// without chains, e.g. one that failed before its first step).
std::vector<std::string> VariantsOf(const metrics::RunMetrics& run) {
  std::vector<std::string> variants;
  for (const metrics::ChainMetrics& chain : run.chains) {
    const std::string& variant = run.VariantOf(chain);
    if (std::find(variants.begin(), variants.end(), variant) == variants.end())
      variants.push_back(variant);
  }
  if (variants.empty()) variants.push_back(run.variant);
  return variants;
}

// Collects chains into groups keyed by identity (scenario, variant, sweep path and value),
// in order of first appearance, then summarises each group's distributions. A chain goes to
// the group of the variant it ran with, so that the chains of one run pinned to different
// controllers (Fig. 7: right LC³, left DLS) are not summarised together.
class Grouper {
 public:
  // The chains of `run` that ran with identity.variant; a failed run counts once in the
  // group of each variant it ran.
  void Add(const metrics::RunMetrics& run, GroupStatistics identity) {
    const std::vector<std::string> variants = VariantsOf(run);
    if (std::find(variants.begin(), variants.end(), identity.variant) == variants.end()) return;
    const std::string variant = identity.variant;
    const auto key =
        std::make_tuple(identity.scenario, variant, identity.sweep_path, identity.sweep_value);
    auto found = index_.find(key);
    if (found == index_.end()) {
      found = index_.emplace(key, groups_.size()).first;
      identity.engine = run.engine;
      groups_.push_back(std::move(identity));
      samples_.emplace_back();
    }
    GroupStatistics& g = groups_[found->second];
    if (run.failed) ++g.failed_runs;
    for (const metrics::ChainMetrics& chain : run.chains) {
      if (run.VariantOf(chain) == variant) AddChain(chain, g, samples_[found->second]);
    }
  }

  std::vector<GroupStatistics> Finish() {
    for (size_t i = 0; i < groups_.size(); ++i) {
      groups_[i].convergence_time_s = Summarise(samples_[i].convergence);
      groups_[i].path_max_deviation_m = Summarise(samples_[i].deviation);
      groups_[i].peak_commanded_acceleration_ratio = Summarise(samples_[i].peak);
      groups_[i].max_actual_position_violation_rad = Summarise(samples_[i].overshoot);
      groups_[i].peak_commanded_velocity_ratio = Summarise(samples_[i].peak_velocity);
      groups_[i].jerk_rms = Summarise(samples_[i].jerk_rms);
      groups_[i].jerk_peak_ratio = Summarise(samples_[i].jerk_peak);
    }
    return std::move(groups_);
  }

 private:
  std::vector<GroupStatistics> groups_;
  std::vector<Samples> samples_;
  std::map<std::tuple<std::string, std::string, std::string, double>, size_t> index_;
};

}  // namespace

std::vector<GroupStatistics> ComputeStatistics(const std::vector<metrics::RunMetrics>& runs) {
  Grouper grouper;
  for (const metrics::RunMetrics& run : runs) {
    for (const std::string& variant : VariantsOf(run))
      grouper.Add(run, Identity(run.scenario, variant));
  }
  return grouper.Finish();
}

std::vector<GroupStatistics> ComputeSweepStatistics(const std::vector<metrics::RunMetrics>& runs) {
  // scenario → path → value → variant, each in its order; the variants as they first appear
  std::vector<std::string> scenarios, variants;
  std::map<std::string,
           std::map<std::string, std::map<double, std::vector<const metrics::RunMetrics*>>>>
      points;
  for (const metrics::RunMetrics& run : runs) {
    if (std::find(scenarios.begin(), scenarios.end(), run.scenario) == scenarios.end())
      scenarios.push_back(run.scenario);
    for (const std::string& variant : VariantsOf(run)) {
      if (std::find(variants.begin(), variants.end(), variant) == variants.end())
        variants.push_back(variant);
    }
    for (const auto& [path, value] : run.sweep) {
      if (std::find(run.grid_paths.begin(), run.grid_paths.end(), path) != run.grid_paths.end())
        points[run.scenario][path][value].push_back(&run);
    }
  }
  Grouper grouper;
  for (const std::string& scenario : scenarios) {
    for (const auto& [path, values] : points[scenario]) {
      for (const auto& [value, value_runs] : values) {
        for (const std::string& variant : variants) {
          for (const metrics::RunMetrics* run : value_runs)
            grouper.Add(*run, Identity(scenario, variant, path, value));
        }
      }
    }
  }
  return grouper.Finish();
}

const GroupStatistics& FindGroup(const std::vector<GroupStatistics>& groups,
                                 const std::string& scenario, const std::string& variant) {
  for (const GroupStatistics& g : groups) {
    if (g.scenario == scenario && g.variant == variant && g.sweep_path.empty()) return g;
  }
  throw std::out_of_range("statistics: no runs of scenario '" + scenario + "' with controller '" +
                          variant + "'");
}

const std::vector<GroupField>& GroupFields() {
  using G = GroupStatistics;
  constexpr bool kCount = true, kReal = false;
// a count column named as the member that holds it
// clang-format off
#define LC3SIM_COUNT_FIELD(member) \
  GroupField{#member, kCount, [](const G& g) { return static_cast<double>(g.member); }}
  // clang-format on
  static const std::vector<GroupField> fields = {
      LC3SIM_COUNT_FIELD(chains),
      LC3SIM_COUNT_FIELD(failed_runs),
      LC3SIM_COUNT_FIELD(commanded_position_chains),
      LC3SIM_COUNT_FIELD(commanded_position_steps),
      LC3SIM_COUNT_FIELD(commanded_velocity_chains),
      LC3SIM_COUNT_FIELD(commanded_velocity_steps),
      LC3SIM_COUNT_FIELD(commanded_acceleration_chains),
      LC3SIM_COUNT_FIELD(commanded_acceleration_steps),
      LC3SIM_COUNT_FIELD(actual_position_chains),
      LC3SIM_COUNT_FIELD(actual_position_steps),
      LC3SIM_COUNT_FIELD(actual_velocity_chains),
      LC3SIM_COUNT_FIELD(actual_velocity_steps),
      LC3SIM_COUNT_FIELD(actual_acceleration_chains),
      LC3SIM_COUNT_FIELD(actual_acceleration_steps),
      LC3SIM_COUNT_FIELD(true_position_chains),
      LC3SIM_COUNT_FIELD(true_position_steps),
      LC3SIM_COUNT_FIELD(true_velocity_chains),
      LC3SIM_COUNT_FIELD(true_velocity_steps),
      LC3SIM_COUNT_FIELD(true_acceleration_chains),
      LC3SIM_COUNT_FIELD(true_acceleration_steps),
      LC3SIM_COUNT_FIELD(command_change_acceleration_chains),
      LC3SIM_COUNT_FIELD(command_change_acceleration_steps),
      LC3SIM_COUNT_FIELD(effort_saturated_chains),
      LC3SIM_COUNT_FIELD(effort_saturated_steps),
      {"lp_solves", kCount, [](const G& g) { return static_cast<double>(g.solves); }},
      {"lp_infeasible_chains", kCount,
       [](const G& g) { return static_cast<double>(g.infeasible_chains); }},
      {"lp_infeasible_steps", kCount,
       [](const G& g) { return static_cast<double>(g.infeasible_steps); }},
      {"lp_recovered_steps", kCount,
       [](const G& g) { return static_cast<double>(g.recovered_steps); }},
      LC3SIM_COUNT_FIELD(converged_chains),
      {"converged_percent", kReal,
       [](const G& g) {
         return g.chains > 0 ? 100.0 * static_cast<double>(g.converged_chains) /
                                   static_cast<double>(g.chains)
                             : 0.0;
       }},
      {"convergence_time_median_s", kReal, [](const G& g) { return g.convergence_time_s.median; }},
      {"convergence_time_p90_s", kReal, [](const G& g) { return g.convergence_time_s.p90; }},
      {"path_deviation_median_m", kReal, [](const G& g) { return g.path_max_deviation_m.median; }},
      {"path_deviation_p90_m", kReal, [](const G& g) { return g.path_max_deviation_m.p90; }},
      {"path_deviation_max_m", kReal, [](const G& g) { return g.path_max_deviation_m.max; }},
      {"peak_cmd_acceleration_ratio_median", kReal,
       [](const G& g) { return g.peak_commanded_acceleration_ratio.median; }},
      {"peak_cmd_acceleration_ratio_max", kReal,
       [](const G& g) { return g.peak_commanded_acceleration_ratio.max; }},
      {"peak_cmd_velocity_ratio_median", kReal,
       [](const G& g) { return g.peak_commanded_velocity_ratio.median; }},
      {"peak_cmd_velocity_ratio_max", kReal,
       [](const G& g) { return g.peak_commanded_velocity_ratio.max; }},
      {"max_actual_position_violation_median_rad", kReal,
       [](const G& g) { return g.max_actual_position_violation_rad.median; }},
      {"max_actual_position_violation_max_rad", kReal,
       [](const G& g) { return g.max_actual_position_violation_rad.max; }},
      // The jerk limit.
      {"jerk_rms_median", kReal, [](const G& g) { return g.jerk_rms.median; }},
      {"jerk_peak_ratio_max", kReal, [](const G& g) { return g.jerk_peak_ratio.max; }},
      LC3SIM_COUNT_FIELD(jerk_violation_steps),
      LC3SIM_COUNT_FIELD(jerk_relaxed_steps),
  };
#undef LC3SIM_COUNT_FIELD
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
  csv << "scenario,variant,controller,mode,engine,sweep_path,sweep_value";
  for (const GroupField& field : GroupFields()) csv << ',' << field.name;
  csv << '\n';
  for (const GroupStatistics& g : groups) {
    csv << g.scenario << ',' << g.variant << ',' << g.controller << ',' << g.mode << ',' << g.engine
        << ',' << g.sweep_path << ',';
    if (!g.sweep_path.empty()) csv << g.sweep_value;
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

namespace {

std::string Printf(const char* format, double a, double b = 0.0) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

// "median (p90)" of a distribution, "—" when it has no values.
std::string MedianP90(const Distribution& d, double scale, const char* unit) {
  if (d.count == 0) return "—";
  return Printf("%.4g (%.4g)", scale * d.median, scale * d.p90) + unit;
}

std::string MedianMax(const Distribution& d) {
  if (d.count == 0) return "—";
  return Printf("%.4g (%.4g)", d.median, d.max);
}

std::string ChainsSteps(size_t chains, long long steps) {
  return std::to_string(chains) + " (" + std::to_string(steps) + ")";
}

constexpr const char* kMdHeader =
    "variant | chains | converged | convergence time median (p90) | path deviation median "
    "(p90) | peak cmd acceleration / limit median (max) | peak cmd velocity / limit median "
    "(max) | cmd acc violations: chains (steps) | actual pos violations: chains (steps) | true "
    "pos violations: chains (steps) | true acc violations: chains (steps) | effort saturated: "
    "chains (steps) | LP infeasible: chains (steps) | failed runs |\n";

std::string MdRow(const GroupStatistics& g) {
  const double percent =
      g.chains > 0 ? 100.0 * static_cast<double>(g.converged_chains) / g.chains : 0.0;
  return g.variant + " | " + std::to_string(g.chains) + " | " + Printf("%.0f%%", percent) + " | " +
         MedianP90(g.convergence_time_s, 1.0, " s") + " | " +
         MedianP90(g.path_max_deviation_m, 1e3, " mm") + " | " +
         MedianMax(g.peak_commanded_acceleration_ratio) + " | " +
         MedianMax(g.peak_commanded_velocity_ratio) + " | " +
         ChainsSteps(g.commanded_acceleration_chains, g.commanded_acceleration_steps) + " | " +
         ChainsSteps(g.actual_position_chains, g.actual_position_steps) + " | " +
         ChainsSteps(g.true_position_chains, g.true_position_steps) + " | " +
         ChainsSteps(g.true_acceleration_chains, g.true_acceleration_steps) + " | " +
         ChainsSteps(g.effort_saturated_chains, g.effort_saturated_steps) + " | " +
         ChainsSteps(g.infeasible_chains, g.infeasible_steps) + " | " +
         std::to_string(g.failed_runs) + " |\n";
}

std::string MdRule(int columns) {
  std::string rule = "|";
  for (int i = 0; i < columns; ++i) rule += "---|";
  return rule + "\n";
}

}  // namespace

std::string StatisticsMd(const std::vector<GroupStatistics>& groups) {
  constexpr int kColumns = 14;
  std::string md =
      "# lc3sim batch statistics\n\nPer scenario and controller variant, over every chain of "
      "every run (all sweep points); then per value of each grid-sweep field. Medians and p90 "
      "interpolate linearly between order statistics; convergence time is over the converged "
      "chains. statistics.csv holds every column.\n";
  std::vector<std::string> scenarios;
  for (const GroupStatistics& g : groups) {
    if (std::find(scenarios.begin(), scenarios.end(), g.scenario) == scenarios.end())
      scenarios.push_back(g.scenario);
  }
  for (const std::string& scenario : scenarios) {
    md += "\n## " + scenario + "\n\n| " + kMdHeader + MdRule(kColumns);
    std::string path;
    for (const GroupStatistics& g : groups) {
      if (g.scenario == scenario && g.sweep_path.empty()) md += "| " + MdRow(g);
    }
    for (const GroupStatistics& g : groups) {
      if (g.scenario != scenario || g.sweep_path.empty()) continue;
      if (g.sweep_path != path) {
        path = g.sweep_path;
        md += "\n### by `" + path + "`\n\n| " + path + " | " + kMdHeader + MdRule(kColumns + 1);
      }
      md += "| " + Printf("%.6g", g.sweep_value) + " | " + MdRow(g);
    }
  }
  return md;
}

}  // namespace lc3sim::batch
