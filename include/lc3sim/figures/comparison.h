#pragma once
/// \file
/// The comparison figure of a batch (`lc3sim plot DIR --compare METRIC`, README, "Analysing
/// a batch"): one scalar metric of every chain, per controller variant, across the values
/// of a grid sweep — a box (quartiles, median, whiskers to the extremes) with every chain's
/// value as a point beside it, one colour per variant.

#include <string>
#include <vector>

#include "lc3sim/metrics/metrics.h"
#include "lc3sim/render/image.h"

namespace lc3sim::figures {

/// One box of the figure: the finite values of one variant at one category.
struct ComparisonBox {
  std::string category;  ///< the sweep value ("kd = 0.05"), or "" without a sweep
  std::string variant;
  std::vector<double> values;               ///< sorted; empty when no chain has a value
  double q1 = 0.0, median = 0.0, q3 = 0.0;  ///< linear between order statistics
  /// Chains without a value (null in metrics.json: convergence_time_s of a chain that
  /// never converged, say), so that a box of few values, or none, says why.
  int without_value = 0;
  /// Runs left out because they failed (metrics.json `failed`): a run stopped after two
  /// steps has a "final error" that is no controller's result.
  int failed_runs = 0;
};

/// The boxes of `metric` (a scalar of metrics::MetricTable()) over `runs`: categories are
/// the values of the batch's one grid-sweep path (runs without it, or several paths: one
/// category), variants in order of first appearance; a (category, variant) whose chains all
/// lack a value, or whose runs all failed, has a box without values. Failed runs are left
/// out, counted in failed_runs. Throws InputError (`--compare`) naming the metric
/// when it is not a scalar metric.
std::vector<ComparisonBox> ComparisonBoxes(const std::vector<metrics::RunMetrics>& runs,
                                           const std::string& metric);

/// What the figure left out or pooled into one box, each a sentence for its note and for
/// stderr: "2 failed runs left out", "4 scenarios pooled into each box (a, b, c, d)",
/// "2 sweep paths pooled into one box per controller (x, y)". Empty when neither.
std::vector<std::string> ComparisonNotes(const std::vector<metrics::RunMetrics>& runs);

/// The figure as a width × height image, titled with the metric and its unit. Throws
/// InputError when no chain has a finite value.
render::Image RenderComparison(const std::vector<metrics::RunMetrics>& runs,
                               const std::string& metric, int width = 1400, int height = 800);

}  // namespace lc3sim::figures
