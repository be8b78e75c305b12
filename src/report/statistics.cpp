#include "lc3sim/report/statistics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace lc3sim::report {
namespace {

using Json = nlohmann::json;

Distribution Summarise(std::vector<double> values) {
  Distribution d;
  d.count = values.size();
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  auto quantile = [&](double p) {  // linear interpolation between order statistics
    const double position = p * static_cast<double>(values.size() - 1);
    const size_t below = static_cast<size_t>(std::floor(position));
    const size_t above = std::min(below + 1, values.size() - 1);
    return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
  };
  d.median = quantile(0.5);
  d.p90 = quantile(0.9);
  d.max = values.back();
  double sum = 0.0;
  for (double v : values) sum += v;
  d.mean = sum / static_cast<double>(values.size());
  return d;
}

long long Count(const Json& chain, const char* kind, const char* limit) {
  return chain["violations"][kind][limit].get<long long>();
}

}  // namespace

std::vector<GroupStatistics> ComputeStatistics(const std::vector<Json>& runs) {
  std::vector<GroupStatistics> groups;
  std::map<std::pair<std::string, std::string>, size_t> index;
  struct Samples {
    std::vector<double> convergence, deviation, peak, overshoot;
  };
  std::vector<Samples> samples;
  for (const Json& run : runs) {
    const std::string scenario = run["scenario"].get<std::string>();
    const std::string variant = run["variant"].get<std::string>();
    const auto key = std::make_pair(scenario, variant);
    if (!index.count(key)) {
      index[key] = groups.size();
      groups.emplace_back();
      groups.back().scenario = scenario;
      groups.back().variant = variant;
      groups.back().engine = run.value("engine", "");
      samples.emplace_back();
    }
    GroupStatistics& g = groups[index[key]];
    Samples& s = samples[index[key]];
    if (run["failed"].get<bool>()) ++g.failed_runs;
    for (const auto& [name, chain] : run["chains"].items()) {
      (void)name;
      g.controller = chain["controller"].get<std::string>();
      g.mode = chain["mode"].get<std::string>();
      ++g.chains;
      struct Tally {
        const char* kind;
        const char* limit;
        size_t* chains;
        long long* steps;
      };
      const Tally tallies[] = {
          {"commanded", "position", &g.commanded_position_chains, &g.commanded_position_steps},
          {"commanded", "velocity", &g.commanded_velocity_chains, &g.commanded_velocity_steps},
          {"commanded", "acceleration", &g.commanded_acceleration_chains, &g.commanded_acceleration_steps},
          {"actual", "position", &g.actual_position_chains, &g.actual_position_steps},
          {"actual", "velocity", &g.actual_velocity_chains, &g.actual_velocity_steps},
          {"actual", "acceleration", &g.actual_acceleration_chains, &g.actual_acceleration_steps},
      };
      for (const Tally& t : tallies) {
        const long long steps = Count(chain, t.kind, t.limit);
        *t.steps += steps;
        if (steps > 0) ++*t.chains;
      }
      const Json& lp = chain["lp"];
      const long long infeasible = lp.value("infeasible", 0LL);
      g.infeasible_steps += infeasible;
      if (infeasible > 0) ++g.infeasible_chains;
      g.recovered_steps += lp.value("recovered", 0LL);
      g.solves += lp.value("solves", 0LL);
      if (chain["converged"].get<bool>()) {
        ++g.converged_chains;
        s.convergence.push_back(chain["convergence_time_s"].get<double>());
      }
      s.deviation.push_back(chain["path"]["max_deviation_m"].get<double>());
      s.peak.push_back(chain["peak_ratio"]["commanded"]["acceleration"].get<double>());
      if (Count(chain, "actual", "position") > 0) s.overshoot.push_back(chain["max_violation"]["actual"]["position"].get<double>());
    }
  }
  for (size_t i = 0; i < groups.size(); ++i) {
    groups[i].convergence_time_s = Summarise(samples[i].convergence);
    groups[i].path_max_deviation_m = Summarise(samples[i].deviation);
    groups[i].peak_commanded_acceleration_ratio = Summarise(samples[i].peak);
    groups[i].max_actual_position_violation_rad = Summarise(samples[i].overshoot);
  }
  return groups;
}

const GroupStatistics& FindGroup(const std::vector<GroupStatistics>& groups, const std::string& scenario,
                                 const std::string& variant) {
  for (const GroupStatistics& g : groups) {
    if (g.scenario == scenario && g.variant == variant) return g;
  }
  throw std::out_of_range("report: no runs of scenario '" + scenario + "' with controller '" + variant + "'");
}

std::string StatisticsCsv(const std::vector<GroupStatistics>& groups) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "scenario,variant,controller,mode,engine,chains,failed_runs,"
         "commanded_position_chains,commanded_position_steps,commanded_velocity_chains,commanded_velocity_steps,"
         "commanded_acceleration_chains,commanded_acceleration_steps,actual_position_chains,actual_position_steps,"
         "actual_velocity_chains,actual_velocity_steps,actual_acceleration_chains,actual_acceleration_steps,"
         "lp_solves,lp_infeasible_chains,lp_infeasible_steps,lp_recovered_steps,converged_chains,"
         "convergence_time_median_s,convergence_time_p90_s,path_deviation_median_m,path_deviation_p90_m,"
         "path_deviation_max_m,peak_cmd_acceleration_ratio_median,peak_cmd_acceleration_ratio_max,"
         "max_actual_position_violation_median_rad,max_actual_position_violation_max_rad\n";
  for (const GroupStatistics& g : groups) {
    csv << g.scenario << ',' << g.variant << ',' << g.controller << ',' << g.mode << ',' << g.engine << ',' << g.chains
        << ',' << g.failed_runs << ',' << g.commanded_position_chains << ',' << g.commanded_position_steps << ','
        << g.commanded_velocity_chains << ',' << g.commanded_velocity_steps << ',' << g.commanded_acceleration_chains
        << ',' << g.commanded_acceleration_steps << ',' << g.actual_position_chains << ',' << g.actual_position_steps
        << ',' << g.actual_velocity_chains << ',' << g.actual_velocity_steps << ',' << g.actual_acceleration_chains
        << ',' << g.actual_acceleration_steps << ',' << g.solves << ',' << g.infeasible_chains << ','
        << g.infeasible_steps << ',' << g.recovered_steps << ',' << g.converged_chains << ','
        << g.convergence_time_s.median << ',' << g.convergence_time_s.p90 << ',' << g.path_max_deviation_m.median
        << ',' << g.path_max_deviation_m.p90 << ',' << g.path_max_deviation_m.max << ','
        << g.peak_commanded_acceleration_ratio.median << ',' << g.peak_commanded_acceleration_ratio.max << ','
        << g.max_actual_position_violation_rad.median << ',' << g.max_actual_position_violation_rad.max << '\n';
  }
  return csv.str();
}

}  // namespace lc3sim::report
