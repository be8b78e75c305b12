#pragma once
/// \file
/// The regression gate (`lc3sim check`): compares a batch folder's gated run metrics
/// (metric_table.h) with the baseline's "runs", and a report folder's claims
/// (claims_file.h) with its "claims"; `--update` rewrites those sections from a folder.
/// The baseline file (results/baseline.json) is read through a validating reader.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lc3sim/metrics/metric_table.h"

namespace lc3sim::gate {

/// Allowed |actual − baseline| ≤ abs + rel · |baseline|.
struct Tolerance {
  double abs = 0.0, rel = 0.0;
};

/// A run as the baseline holds it: per chain the gated metrics by flattened name.
struct BaselineRun {
  bool failed = false;
  std::vector<std::pair<std::string, std::vector<std::pair<std::string, metrics::MetricValue>>>>
      chains;
};

/// A claim as the baseline holds it.
struct BaselineClaim {
  double value = 0.0;  ///< NaN: none
  bool reproduced = false;
  Tolerance tolerance;
};

/// True when tolerance key `key` covers `metric`: the key is the metric's dotted name or
/// its first components ("violations" covers "violations.true.position" and "jerk" covers
/// "jerk.violations", not "jerk_rms").
bool KeyCovers(const std::string& key, const std::string& metric);

/// baseline.json, in file order.
struct Baseline {
  /// Per metric name or group (the longest key that covers it wins; "default" otherwise).
  std::vector<std::pair<std::string, Tolerance>> tolerances;
  std::optional<std::vector<std::pair<std::string, BaselineRun>>> runs;  ///< absent: no "runs"
  std::optional<std::vector<std::pair<std::string, BaselineClaim>>>
      claims;  ///< absent: no "claims"

  /// The tolerance of `metric`: the longest key that covers it, else "default".
  Tolerance ToleranceFor(const std::string& metric) const;
};

/// Reads and validates the baseline at `path`. Throws InputError naming the file and field.
Baseline ReadBaseline(const std::string& path);

/// Result of comparing a batch against a baseline.
struct CheckResult {
  std::vector<std::string> moved;    ///< "run/chain/metric: 1.2 → 1.5 (tolerance ±0.1)"
  std::vector<std::string> missing;  ///< runs or metrics in the baseline but not the batch
  /// "run ID", "chain RUN/CHAIN", "metric NAME (…)", "claim ID" of the folder that the
  /// baseline does not hold, and so does not gate (a note)
  std::vector<std::string> added;
  int compared = 0;  ///< metrics (and claims) compared
  /// A gate that compared nothing (an empty baseline, a batch of runs the baseline does not
  /// have) has shown nothing, and fails as a regression does.
  bool regression() const { return !moved.empty() || !missing.empty() || compared == 0; }
};

/// Compares `dir` with `baseline_path`: a batch folder (batch.json) by every gated run
/// metric against the baseline's "runs", a report folder (claims.json, `lc3sim report`)
/// by each claim's value and verdict against its "claims". Throws InputError for a folder
/// that is neither, or a file that does not match its schema.
CheckResult CheckAgainstBaseline(const std::string& dir, const std::string& baseline_path);

/// What an update did.
struct UpdateResult {
  /// The baseline's runs the folder does not have, kept (a run gone for good is removed
  /// from the file by hand).
  std::vector<std::string> kept;
  std::vector<std::string> changed;  ///< the values it changed, as CheckResult::moved says them
  std::vector<std::string> added;    ///< what it added, as CheckResult::added says it
  std::string warning;  ///< the folder could not be locked (updated all the same), or ""
};

/// Rewrites the section(s) of the baseline that `dir` provides ("runs" from a batch
/// folder, "claims" from a report folder), keeping the other section, the tolerances and
/// the comment as they are (defaults for a new file; a new claim takes the report's
/// tolerance). A batch folder rewrites the runs it has and keeps the baseline's others.
/// Updates of baselines in one folder wait for each other (an flock on the folder; where
/// the file system has none, the update goes on and `warning` says so); a symbolic link's
/// target is rewritten. Throws InputError for a folder that is neither a
/// batch nor a report, a batch stopped early, or one with failed runs unless
/// `allow_failed`.
UpdateResult UpdateBaseline(const std::string& dir, const std::string& baseline_path,
                            bool allow_failed = false);

}  // namespace lc3sim::gate
