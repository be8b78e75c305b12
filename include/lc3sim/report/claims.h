#pragma once
/// \file
/// The claims table of `lc3sim report`: each qualitative claim of the paper (Figs. 3–8,
/// §III–IV) and of the robust extensions (docs/controllers.md), evaluated on the reproduction
/// batch, with its numbers and a verdict. The claims are data (report/claims.yaml,
/// docs/claims.md, claim_definition.h); the evaluators here compute their numbers. Each claim
/// is also one number (`value`) with a tolerance, gated in results/baseline.json ("claims")
/// so that CI catches a regression.

#include <map>
#include <string>
#include <vector>

#include "lc3sim/bench/bench.h"
#include "lc3sim/gate/claims_file.h"
#include "lc3sim/metrics/metrics.h"
#include "lc3sim/report/claim_definition.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::report {

/// What the claims are evaluated on.
struct Evidence {
  std::map<std::string, metrics::RunMetrics> runs;  ///< run id → its metrics
  std::vector<GroupStatistics> groups;              ///< per scenario × variant
  bench::BenchResult bench;                         ///< without growth
  /// run id → the scenario settings its claims may quote (ScenarioSettings()).
  std::map<std::string, std::map<std::string, double>> settings;
};

/// The settings of a run that `{setting RUN/FIELD}` placeholders quote, by the scenario
/// file's field path: sim.dt, sim.duration [s], sim.noise.q [rad], sim.noise.dq [rad/s],
/// sim.delay_steps, and of each chain chains.<chain>.task.damping (λ) and
/// chains.<chain>.convergence.{position [m], orientation [rad]}.
std::map<std::string, double> ScenarioSettings(const scenario::RunSpec& run);

/// A claim with its numbers and verdict, as claims.json (gate/claims_file.h) holds it.
using Claim = gate::Claim;

/// One item an evaluator folded: a (run prefix, chain[, variant]) or, for group evaluators,
/// a scenario (chain empty).
struct EvaluatedItem {
  std::string prefix, chain, variant;
  double value = 0.0;
};

/// What an evaluator computed: the claim's number, the evaluator's other named numbers and
/// texts (claim_definition.h lists them per evaluator) and the items, in order.
struct Evaluation {
  double value = 0.0;
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  std::vector<EvaluatedItem> items;
};

// The evaluators. Each throws std::out_of_range naming what is missing from the evidence.
Evaluation Evaluate(const ChainReduce& call, const Evidence& evidence);
Evaluation Evaluate(const ChainRatio& call, const Evidence& evidence);
Evaluation Evaluate(const ConfigurationDifference& call, const Evidence& evidence);
Evaluation Evaluate(const MeanDifference& call, const Evidence& evidence);
Evaluation Evaluate(const GroupSum& call, const Evidence& evidence);
Evaluation Evaluate(const GroupRatio& call, const Evidence& evidence);
Evaluation Evaluate(const BenchRatio& call, const Evidence& evidence);
Evaluation Evaluate(const BenchMaxP99& call, const Evidence& evidence);
/// The evaluator `call` names.
Evaluation Evaluate(const EvaluatorCall& call, const Evidence& evidence);

/// One claim: its evaluator and `also` numbers, the verdict, and its text rendered.
/// Throws std::out_of_range when a run, chain, group, setting or timing it needs is missing.
Claim EvaluateClaim(const ClaimDefinition& definition, const Evidence& evidence);

/// Every claim, in the file's order.
std::vector<Claim> EvaluateClaims(const std::vector<ClaimDefinition>& definitions,
                                  const Evidence& evidence);

}  // namespace lc3sim::report
