#pragma once
/// \file
/// The claims table of `lc3sim report`: each qualitative claim of the paper (Figs. 3–8,
/// §III–IV) and of the robust extensions (docs/controllers.md), evaluated on the reproduction
/// batch, with its numbers and a verdict. Each claim is also one number (`value`) with a tolerance,
/// gated in results/baseline.json ("claims") so that CI catches a regression.

#include <map>
#include <string>
#include <vector>

#include "lc3sim/bench/bench.h"
#include "lc3sim/gate/claims_file.h"
#include "lc3sim/metrics/metrics.h"
#include "lc3sim/report/statistics.h"

namespace lc3sim::report {

/// What the claims are evaluated on.
struct Evidence {
  std::map<std::string, metrics::RunMetrics> runs;  ///< run id → its metrics
  std::vector<GroupStatistics> groups;              ///< per scenario × variant
  bench::BenchResult bench;                         ///< without growth
};

/// A claim with its numbers and verdict, as claims.json (gate/claims_file.h) holds it.
using Claim = gate::Claim;

/// Every claim, in table order. Throws std::out_of_range when a run or group the claims
/// need is missing from the evidence.
std::vector<Claim> EvaluateClaims(const Evidence& evidence);

}  // namespace lc3sim::report
