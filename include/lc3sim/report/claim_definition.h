#pragma once
/// \file
/// The claims file of `lc3sim report` (report/claims.yaml, docs/claims.md): each claim as
/// data, with its text, the named evaluator that computes its number and the evaluator's
/// parameters, the verdict rule, the gate tolerance, and text templates whose placeholders
/// are filled from computed numbers and the scenario files. Loaded and validated before
/// anything runs.

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "lc3sim/metrics/metric_table.h"
#include "lc3sim/batch/statistics.h"

namespace lc3sim::report {

// The statistics over chains are the batch's (`lc3sim run` writes the same statistics.csv).
using batch::ComputeStatistics;
using batch::FindGroup;
using batch::FindGroupField;
using batch::GroupField;
using batch::GroupFields;
using batch::GroupStatistics;
using batch::StatisticsCsv;

/// The runs `<prefix>-<variant>` of one chain: "ur10_point/arm" in the file.
struct ChainRef {
  std::string prefix;  ///< run id without the variant, e.g. "baxter_noisy-g001"
  std::string chain;
};

/// How an evaluator folds its items into one number. Max and min skip NaN items.
enum class Reduction { kMax, kMin, kSum, kMean };

/// chain_reduce: a chain metric of every chain × variant, reduced. An item's metric is the
/// sum of its variant's metrics (one, usually).
struct ChainReduce {
  std::vector<ChainRef> chains;
  std::vector<std::string> variants;
  std::vector<std::vector<const metrics::MetricDefinition*>> metrics;  ///< per variant
  Reduction reduce = Reduction::kMax;
};

/// One side of a ratio: a metric of the run of `variant`.
struct VariantMetric {
  std::string variant;
  const metrics::MetricDefinition* metric = nullptr;
};

/// chain_ratio: per chain, numerator / denominator, reduced.
struct ChainRatio {
  std::vector<ChainRef> chains;
  VariantMetric numerator, denominator;
  Reduction reduce = Reduction::kMax;
};

/// final_configuration_difference: per chain the largest |q_i − q'_i| of final_q between the
/// runs of `variant` and `other` [rad]; the largest over chains.
struct ConfigurationDifference {
  std::vector<ChainRef> chains;
  std::string variant, other;
};

/// mean_difference: the mean over chains of a metric for `variant` minus that for `baseline`;
/// also the two means (`mean`, `baseline_mean`) and `reduction` = (baseline_mean − mean) /
/// baseline_mean.
struct MeanDifference {
  std::vector<ChainRef> chains;
  const metrics::MetricDefinition* metric = nullptr;
  std::string variant, baseline;
};

/// group_sum: a statistics.csv column of the groups of `variant`, summed over `scenarios`
/// (a scenario without that variant adds nothing).
struct GroupSum {
  std::vector<std::string> scenarios;
  std::string variant;
  const GroupField* field = nullptr;
};

/// group_ratio: per scenario, a statistics.csv column of `numerator` over that of
/// `denominator`, reduced.
struct GroupRatio {
  std::vector<std::string> scenarios;
  std::string numerator, denominator;
  const GroupField* field = nullptr;
  Reduction reduce = Reduction::kMax;
};

/// bench_ratio: the median step time of `method` on `robot` over DLS-LU's (Fig. 3).
struct BenchRatio {
  std::string robot, method;
};

/// bench_max_p99: the largest p99 step time of `methods` over the robots [µs]; the text
/// `slowest` names the robot and method.
struct BenchMaxP99 {
  std::vector<std::string> methods;
};

/// An evaluator with its parameters; the alternative names the evaluator.
using EvaluatorCall = std::variant<ChainReduce, ChainRatio, ConfigurationDifference, MeanDifference,
                                   GroupSum, GroupRatio, BenchRatio, BenchMaxP99>;

/// The evaluator's name in the claims file ("chain_reduce", …).
const char* EvaluatorName(const EvaluatorCall& call);

/// A placeholder of a text template: `{ref}`, `{ref|scale}`, `{ref:spec}`, `{ref|scale:spec}`.
struct Placeholder {
  enum class Kind {
    kName,      ///< a computed number or text of the claim or item, or a threshold
    kItemStat,  ///< in an item: `METRIC` or `VARIANT.METRIC` (group items: a column)
    kItems,     ///< `items`: the rendered item list
    kRun,       ///< `run RUN/CHAIN/METRIC`: a chain metric
    kSetting,   ///< `setting RUN/FIELD`: a scenario setting of a run
    kGroup,     ///< `group SCENARIO/VARIANT/COLUMN`: a statistics.csv value
    kBench,     ///< `bench ROBOT/METHOD/FIELD`: a Fig. 3 timing
  } kind = Kind::kName;
  std::vector<std::string> parts;  ///< the name; the reference's parts; kItemStat: the variant
  const metrics::MetricDefinition* metric = nullptr;  ///< kRun; kItemStat of chain items
  const GroupField* field = nullptr;                  ///< kGroup; kItemStat of group items
  double scale = 1.0;                                 ///< mm and mrad: 1e3, percent: 100
  std::string spec;  ///< printf conversion ("%.3f"); empty: integers whole, others %g
};

/// Text with placeholders, as parsed; rendered when the claim is evaluated.
struct TextTemplate {
  std::vector<std::variant<std::string, Placeholder>> pieces;
  std::string field;  ///< where it was written, for errors while rendering: claims[3].evidence
  int line = 0;
};

/// One condition of the verdict: `lhs op rhs`, rhs `NUMBER`, `NAME` or `FACTOR * NAME`
/// (FACTOR a number or a threshold).
struct Condition {
  enum class Op { kLess, kLessEqual, kGreater, kGreaterEqual, kEqual };
  std::string lhs;
  Op op = Op::kLessEqual;
  std::string factor;  ///< threshold name or "" (a number: factor_value)
  double factor_value = 1.0;
  std::string name;  ///< rhs name; "" when the rhs is the factor alone
  std::string text;  ///< as written
};

/// One claim of the claims file.
struct ClaimDefinition {
  std::string id, source;
  TextTemplate statement, metric, evidence, item;
  std::string separator = ", ";                             ///< between rendered items
  EvaluatorCall evaluator;                                  ///< computes `value` (and items)
  std::vector<std::pair<std::string, EvaluatorCall>> also;  ///< more named numbers
  std::vector<std::pair<std::string, double>> thresholds;
  std::vector<Condition> reproduced_when;  ///< all must hold
  double abs_tolerance = 0.0, rel_tolerance = 0.0;
  std::string file;  ///< where it was defined, for errors while rendering
  int line = 0;
};

/// Parses claims-file text; `file` names it in errors. Throws InputError
/// `file:line: claims[i].field: problem` for anything wrong: an unknown key, an unknown
/// evaluator, metric, statistics column or placeholder, a wrong type.
std::vector<ClaimDefinition> ParseClaimDefinitions(const std::string& text,
                                                   const std::string& file);

/// Reads and parses the claims file at `path`. Throws InputError.
std::vector<ClaimDefinition> LoadClaimDefinitions(const std::string& path);

}  // namespace lc3sim::report
