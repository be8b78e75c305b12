#pragma once
/// \file
/// Batch outputs (SPEC §6): summary.csv, summary.md and batch.json over the runs of a
/// batch; the baseline check (`lc3sim check`) and the merge of shards (`lc3sim merge`).
/// All work from the metrics.json texts of the runs, so a merge of shards writes exactly
/// what one unsharded batch writes.

#include <string>
#include <vector>

namespace lc3sim::metrics {

/// Identity of a batch, for batch.json.
struct BatchInfo {
  std::vector<std::string> inputs;  ///< scenario files
  std::string shard;                ///< "I/N", or "" for a whole batch
  std::string controllers;          ///< the --controllers filter, or ""
  std::vector<std::string> shards;  ///< for a merge: the merged folders
};

/// Writes summary.csv, summary.md and batch.json into out_dir for the runs whose
/// metrics.json texts are given (any order: runs are sorted by id). Returns summary.md.
std::string WriteBatchOutputs(const std::string& out_dir, std::vector<std::string> metrics_texts,
                              const BatchInfo& info);

/// Reads <dir>/batch.json and the metrics.json of each run it lists. Throws InputError.
std::vector<std::string> ReadBatchMetrics(const std::string& dir);

/// Result of comparing a batch against a baseline.
struct CheckResult {
  std::vector<std::string> moved;    ///< "run/chain/metric: 1.2 → 1.5 (tolerance ±0.1)"
  std::vector<std::string> missing;  ///< runs or metrics in the baseline but not the batch
  std::vector<std::string> added;    ///< "run ID" / "claim ID" not in the baseline (a note)
  int compared = 0;                  ///< metrics compared
  bool regression() const { return !moved.empty() || !missing.empty(); }
};

/// Compares `dir` with `baseline_path`: a batch folder (batch.json) by every gated run
/// metric against the baseline's "runs", a report folder (claims.json, `lc3sim report`)
/// by each claim's value and verdict against its "claims". Throws InputError for a folder
/// that is neither.
CheckResult CheckAgainstBaseline(const std::string& dir, const std::string& baseline_path);

/// Rewrites the section(s) of the baseline that `dir` provides ("runs" from a batch
/// folder, "claims" from a report folder), keeping the other section and the tolerances
/// (defaults for a new file or a new claim).
void UpdateBaseline(const std::string& dir, const std::string& baseline_path);

/// Merges shard folders: copies their run folders into out_dir and writes the batch files.
/// Throws InputError for a folder that is not a batch, or a run id in two shards.
std::string MergeBatches(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace lc3sim::metrics
