#pragma once
/// \file
/// The claims table of `lc3sim report`: each qualitative claim of the paper (Figs. 3–8,
/// §III–IV) and of SPEC §2.5, evaluated on the reproduction batch, with its numbers and a
/// verdict. Each claim is also one number (`value`) with a tolerance, gated in
/// results/baseline.json ("claims") so that CI catches a regression.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lc3sim/bench/bench.h"
#include "lc3sim/report/statistics.h"

namespace lc3sim::report {

/// What the claims are evaluated on.
struct Evidence {
  std::map<std::string, nlohmann::json> runs;  ///< run id → parsed metrics.json
  std::vector<GroupStatistics> groups;         ///< per scenario × variant
  bench::BenchResult bench;                    ///< without growth
};

struct Claim {
  std::string id;         ///< stable key, e.g. "paper.lc3_within_acceleration_limits"
  std::string source;     ///< "paper Fig. 4, 6", "SPEC §2.5.2", …
  std::string statement;  ///< the claim as its source makes it
  std::string evidence;   ///< the numbers, in words (markdown)
  std::string metric;     ///< what `value` is
  double value = 0.0;
  bool reproduced = false;
  double abs_tolerance = 0.0, rel_tolerance = 0.0;  ///< default gate for `value`
};

/// Every claim, in table order. Throws std::out_of_range when a run or group the claims
/// need is missing from the evidence.
std::vector<Claim> EvaluateClaims(const Evidence& evidence);

/// claims.json: {"claims": {id: {source, statement, evidence, metric, value, reproduced,
/// abs, rel}}}.
std::string ClaimsJson(const std::vector<Claim>& claims);

}  // namespace lc3sim::report
