// The claims' evaluators (claims.h; docs/claims.md describes each): short functions from
// typed parameters to numbers, items and the claim's value.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "lc3sim/report/claims.h"
#include "report/lookup.h"

namespace lc3sim::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Folds the items' values; max and min skip NaN (a chain that never converged has no
// convergence time). Nothing folded: 0 for a sum, NaN otherwise.
class Fold {
 public:
  explicit Fold(Reduction reduce) : reduce_(reduce) {}

  void Add(double value) {
    const bool extreme = reduce_ == Reduction::kMax || reduce_ == Reduction::kMin;
    if (extreme && std::isnan(value)) return;
    if (count_ == 0) {
      total_ = value;
    } else if (reduce_ == Reduction::kMax) {
      total_ = std::max(total_, value);
    } else if (reduce_ == Reduction::kMin) {
      total_ = std::min(total_, value);
    } else {
      total_ += value;
    }
    ++count_;
  }

  double Result() const {
    if (count_ == 0) return reduce_ == Reduction::kSum ? 0.0 : kNaN;
    return reduce_ == Reduction::kMean ? total_ / static_cast<double>(count_) : total_;
  }

 private:
  Reduction reduce_;
  double total_ = 0.0;
  size_t count_ = 0;
};

double Scalar(const metrics::MetricDefinition& metric, const metrics::ChainMetrics& chain) {
  return metrics::ValueOf(metric, chain).AsNumber();
}

// The sum of `metrics` of one chain.
double SumOf(const std::vector<const metrics::MetricDefinition*>& metrics,
             const metrics::ChainMetrics& chain) {
  double total = Scalar(*metrics.front(), chain);
  for (size_t i = 1; i < metrics.size(); ++i) total += Scalar(*metrics[i], chain);
  return total;
}

double Metric(const Evidence& evidence, const ChainRef& ref, const VariantMetric& side) {
  return Scalar(*side.metric, FindChain(evidence.runs, RunId(ref.prefix, side.variant), ref.chain));
}

}  // namespace

std::map<std::string, double> ScenarioSettings(const scenario::RunSpec& run) {
  const scenario::SimSpec& sim = run.scenario.sim;
  std::map<std::string, double> settings = {
      {"sim.dt", sim.dt},
      {"sim.duration", sim.duration},
      {"sim.noise.q", sim.q_noise},
      {"sim.noise.dq", sim.dq_noise},
      {"sim.delay_steps", static_cast<double>(sim.delay_steps)},
  };
  for (const scenario::ChainSpec& chain : run.scenario.chains) {
    const std::string field = "chains." + chain.name;
    settings[field + ".task.damping"] = chain.task.damping;
    settings[field + ".convergence.position"] = chain.position_tolerance;
    settings[field + ".convergence.orientation"] = chain.orientation_tolerance;
  }
  return settings;
}

Evaluation Evaluate(const ChainReduce& call, const Evidence& evidence) {
  Evaluation result;
  Fold fold(call.reduce);
  std::set<std::string> failed;
  for (const ChainRef& ref : call.chains) {
    for (size_t v = 0; v < call.variants.size(); ++v) {
      const std::string run = RunId(ref.prefix, call.variants[v]);
      if (FindRun(evidence.runs, run).failed) failed.insert(run);
      const double value = SumOf(call.metrics[v], FindChain(evidence.runs, run, ref.chain));
      fold.Add(value);
      result.items.push_back({ref.prefix, ref.chain, call.variants[v], value});
    }
  }
  result.value = fold.Result();
  result.numbers["failed_runs"] = static_cast<double>(failed.size());
  return result;
}

Evaluation Evaluate(const ChainRatio& call, const Evidence& evidence) {
  Evaluation result;
  Fold fold(call.reduce);
  for (const ChainRef& ref : call.chains) {
    const double ratio =
        Metric(evidence, ref, call.numerator) / Metric(evidence, ref, call.denominator);
    fold.Add(ratio);
    result.items.push_back({ref.prefix, ref.chain, "", ratio});
  }
  result.value = fold.Result();
  return result;
}

Evaluation Evaluate(const ConfigurationDifference& call, const Evidence& evidence) {
  Evaluation result;
  Fold fold(Reduction::kMax);
  for (const ChainRef& ref : call.chains) {
    const std::vector<double>& q =
        FindChain(evidence.runs, RunId(ref.prefix, call.variant), ref.chain).final_q;
    const std::vector<double>& other =
        FindChain(evidence.runs, RunId(ref.prefix, call.other), ref.chain).final_q;
    double difference = 0.0;
    for (size_t i = 0; i < q.size() && i < other.size(); ++i)
      difference = std::max(difference, std::abs(q[i] - other[i]));
    fold.Add(difference);
    result.items.push_back({ref.prefix, ref.chain, "", difference});
  }
  result.value = fold.Result();
  return result;
}

Evaluation Evaluate(const MeanDifference& call, const Evidence& evidence) {
  Fold mean(Reduction::kMean), baseline(Reduction::kMean);
  for (const ChainRef& ref : call.chains) {
    mean.Add(Metric(evidence, ref, {call.variant, call.metric}));
    baseline.Add(Metric(evidence, ref, {call.baseline, call.metric}));
  }
  Evaluation result;
  const double a = mean.Result(), b = baseline.Result();
  result.value = a - b;
  result.numbers = {{"mean", a}, {"baseline_mean", b}, {"reduction", (b - a) / b}};
  return result;
}

Evaluation Evaluate(const GroupSum& call, const Evidence& evidence) {
  Evaluation result;
  for (const std::string& scenario : call.scenarios) {
    for (const GroupStatistics& group : evidence.groups) {
      if (group.scenario == scenario && group.variant == call.variant)
        result.value += call.field->value(group);
    }
  }
  return result;
}

Evaluation Evaluate(const GroupRatio& call, const Evidence& evidence) {
  Evaluation result;
  Fold fold(call.reduce);
  for (const std::string& scenario : call.scenarios) {
    const double ratio = call.field->value(FindGroup(evidence.groups, scenario, call.numerator)) /
                         call.field->value(FindGroup(evidence.groups, scenario, call.denominator));
    fold.Add(ratio);
    result.items.push_back({scenario, "", "", ratio});
  }
  result.value = fold.Result();
  return result;
}

Evaluation Evaluate(const BenchRatio& call, const Evidence& evidence) {
  Evaluation result;
  result.value = bench::Find(evidence.bench, call.robot, call.method).ratio_to_dls_lu;
  return result;
}

Evaluation Evaluate(const BenchMaxP99& call, const Evidence& evidence) {
  Evaluation result;
  bool found = false;
  for (const bench::MethodTiming& m : evidence.bench.methods) {
    if (std::find(call.methods.begin(), call.methods.end(), m.method) == call.methods.end())
      continue;
    if (!found || m.timing.p99_us > result.value) {
      result.value = m.timing.p99_us;
      result.texts["slowest"] = m.robot + " " + m.label;
    }
    found = true;
  }
  if (!found) throw std::out_of_range("report: the timings have none of the methods asked for");
  return result;
}

Evaluation Evaluate(const EvaluatorCall& call, const Evidence& evidence) {
  return std::visit([&](const auto& parameters) { return Evaluate(parameters, evidence); }, call);
}

}  // namespace lc3sim::report
