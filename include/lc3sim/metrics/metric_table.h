#pragma once
/// \file
/// Every metric of a chain, defined once: its dotted name in metrics.json (nested objects,
/// "violations.true.position" is chains.<chain>.violations.true.position), its unit,
/// whether the baseline gates it, its summary columns, and where ChainMetrics holds it.
/// metrics.json is written and read, summary.csv and summary.md are laid out, and the
/// baseline's flattened names are made from this table, in its order (metrics.json's).

#include <cstdint>
#include <string_view>
#include <variant>
#include <vector>

#include "lc3sim/metrics/metrics.h"

namespace lc3sim::metrics {

/// Where a ChainMetrics holds a metric: a flag, a step count, a real number (NaN: none)
/// or one value per joint.
using MetricSlot = std::variant<bool*, std::int64_t*, double*, std::vector<double>*>;

/// One metric of a chain.
struct MetricDefinition {
  const char* name;  ///< dotted path inside a chain of metrics.json
  const char* unit;  ///< "bool", "steps", "s", "m", "rad", "rad/s", "rad/s²", "rad/s³", "µs", "-"
  bool gated;        ///< compared with the baseline by `lc3sim check` (timing and final_q are not)
  const char* summary_column;         ///< summary.csv header, or nullptr when not a column
  bool in_summary_md;                 ///< also a column of summary.md
  const char* total_column;           ///< column of summary.md's totals (steps summed), or nullptr
  MetricSlot (*slot)(ChainMetrics&);  ///< where the metric lives
  /// Added after metrics.json files were committed and shared (the effort group): a file
  /// without it reads as its default (0, none) rather than as an error.
  bool absent_in_older_files = false;
};

/// Every metric, in metrics.json's order.
const std::vector<MetricDefinition>& MetricTable();

/// The metric named `name`, or nullptr.
const MetricDefinition* FindMetric(std::string_view name);

/// A scalar metric's value (every kind but per-joint values).
struct MetricValue {
  enum class Kind { kFlag, kCount, kReal } kind = Kind::kReal;
  bool flag = false;
  std::int64_t count = 0;
  double real = 0.0;  ///< NaN when the metric has no value (convergence time of a chain that did
                      ///< not converge)

  /// The value as a number: a flag 1 or 0, a count as is.
  double AsNumber() const;
};

/// True when `metric` is a scalar (not per joint).
bool IsScalar(const MetricDefinition& metric);

/// The value of a scalar `metric` of `chain`. Throws std::logic_error for a per-joint one.
MetricValue ValueOf(const MetricDefinition& metric, const ChainMetrics& chain);

/// The gated metrics of `chain` with their flattened names, in table order.
std::vector<std::pair<const MetricDefinition*, MetricValue>> GatedValues(const ChainMetrics& chain);

}  // namespace lc3sim::metrics
