#pragma once
/// \file
/// The outputs of a batch (README, "Outputs"): per run metrics.json and trace.csv, per
/// batch summary.csv, summary.md and batch.json; batch.json read back, and the merge of
/// shard folders (`lc3sim merge`). All work from typed RunMetrics, so a merge of shards
/// writes exactly what one unsharded batch writes.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lc3sim/metrics/metrics.h"
#include "lc3sim/runner/run.h"

namespace lc3sim::batch {

/// Identity of a batch, for batch.json.
struct BatchInfo {
  std::vector<std::string> inputs;  ///< scenario files (and a replay's log)
  /// input file → "fnv1a64:<16 hex digits>" of its bytes when the batch was planned
  /// (SetInputs), so that `merge` can tell an edited file from the same one typed otherwise;
  /// empty in the batch.json of versions before it was recorded.
  std::map<std::string, std::string> input_digests;
  /// The robot files the runs load (each URDF or xacro, and its limits file) → digest, as
  /// input_digests (SetModelFiles): a URDF or limits file edited between two shards is an
  /// input changed as much as a scenario file. Merges compare the digests, not the paths
  /// (nodes may install lc3sim's built-in robots under other prefixes).
  std::map<std::string, std::string> model_digests;
  bool no_trace = false;            ///< run with --no-trace: no run has a trace.csv
  std::string shard;                ///< "I/N", or "" for a whole batch
  std::string controllers;          ///< the --controllers filter, or ""
  std::vector<std::string> shards;  ///< for a merge: the merged folders (batch.json `merged_from`)
  std::string git_revision;         ///< for a merge: the shards' revision ("" → this build's)
  /// A batch stopped early (SIGINT, SIGTERM): how many runs it was to have, 0 when it was
  /// not stopped. batch.json then says `"interrupted": {"runs_planned": N}` and summary.md
  /// says so, so that `merge` can tell a stopped shard from a whole one.
  size_t interrupted_of = 0;
  /// A merge made with --allow-incomplete while shards were missing: those shards ("I/N"),
  /// batch.json `missing_shards`, so that a later merge of the folder without the flag
  /// refuses it as it refused the shards.
  std::vector<std::string> missing_shards;
};

/// The --controllers filter as batch.json records it and merge compares it: the names
/// sorted, each once, joined by "," ("dls,lc3" selects what "lc3,dls" does).
std::string FilterText(std::vector<std::string> names);

/// Sets info.inputs to `files` and info.input_digests to their contents' digests ("" for a
/// file that cannot be read).
void SetInputs(BatchInfo& info, std::vector<std::string> files);

/// Sets info.model_digests from the robots of `runs` (every run the inputs expand to, so
/// that each shard of a batch records the same files).
void SetModelFiles(BatchInfo& info, const std::vector<scenario::RunSpec>& runs);

/// trace.csv text: t, then per chain <chain>.q.<joint>, <chain>.dq.<joint>,
/// <chain>.dq_cmd.<joint>, (when the measurement is not exact) <chain>.q_true.<joint>,
/// <chain>.dq_true.<joint>, then <chain>.pos_err, <chain>.ori_err,
/// <chain>.ee_x/ee_y/ee_z, the reference pose <chain>.ref_x/ref_y/ref_z and
/// <chain>.ref_qw/ref_qx/ref_qy/ref_qz (world), the active target index <chain>.target,
/// <chain>.status; one row per control step.
std::string TraceCsv(const runner::RunRecord& record);

/// The folder of run `id` inside out_dir. Throws std::runtime_error when the id is not a
/// safe folder name (batch/output_folder.h) or the folder is a symbolic link or a file.
std::filesystem::path RunFolder(const std::string& out_dir, const std::string& id);

/// `file` (absolute, or relative to the current folder) as a path from `folder`, lexically
/// (metrics.json `scenario_file_from_run`); "" when either cannot be made absolute.
std::string PathFromFolder(const std::filesystem::path& folder, const std::string& file);

/// Writes <out_dir>/<run id>/metrics.json and (unless `write_trace` is false) trace.csv,
/// atomically. When the trace cannot be written, `run` becomes failed with the reason and
/// metrics.json is still written. `scenario_file_from_run` is the path from
/// `final_out_dir`/<run id> when given (where the caller moves out_dir to), else from the run
/// folder. Throws std::runtime_error when the folder is not safe (RunFolder) or
/// metrics.json cannot be written.
void WriteRunOutputs(const std::string& out_dir, metrics::RunMetrics& run,
                     const runner::RunRecord& record, bool write_trace = true,
                     const std::string& final_out_dir = "");

/// Writes summary.csv, summary.md, statistics.csv, statistics.md (batch/statistics.h) and
/// batch.json into out_dir for `runs` (any order: they are sorted by id). Returns summary.md.
std::string WriteBatchOutputs(const std::string& out_dir,
                              const std::vector<metrics::RunMetrics>& runs, const BatchInfo& info);

/// One run as batch.json lists it.
struct BatchRun {
  std::string id;  ///< a run folder name inside the batch folder
  std::string scenario_file, variant;
  std::uint32_t seed = 0;
  std::vector<std::pair<std::string, double>> sweep;  ///< field path → value
  bool failed = false;
  std::string failure;
};

/// batch.json.
struct BatchFile {
  std::string lc3sim_version, git_revision;
  std::vector<std::pair<std::string, std::string>> versions;  ///< library → version
  BatchInfo info;
  std::vector<BatchRun> runs;
  std::int64_t failed = 0;  ///< failed runs
};

/// True when `dir` holds a batch.json.
bool IsBatchFolder(const std::string& dir);

/// Reads <dir>/batch.json, validated: every key with its type, run ids that name a folder
/// inside `dir`. Throws InputError naming the file and the field.
BatchFile ReadBatchFile(const std::string& dir);

/// Reads batch.json of `dir` and the metrics.json of each run it lists. Throws InputError.
std::vector<metrics::RunMetrics> ReadBatchMetrics(const std::string& dir);

/// What a merge accepts beyond shards that form one whole batch.
struct MergePolicy {
  bool allow_incomplete = false;  ///< merge even when shards of the batch are missing
  bool allow_mismatch = false;    ///< merge shards of other revisions, inputs or filters
};

/// A merge, read and checked: the runs' metrics, the folder each comes from, and the
/// merged batch's identity (batch.json records the shards' revision).
struct MergePlan {
  std::vector<metrics::RunMetrics> runs;
  std::map<std::string, std::string> source;  ///< run id → shard folder
  BatchInfo info;
};

/// Reads and checks every batch.json and metrics.json of the shard folders; writes
/// nothing. Throws InputError for a folder that is not a batch, a run id in two shards,
/// missing shards or shards of different revisions, versions, inputs or controller filters
/// (unless `policy` allows).
MergePlan PlanMerge(const std::vector<std::string>& dirs, const MergePolicy& policy = {});

/// Copies the planned runs' folders into out_dir and writes the batch files, so a merge
/// equals an unsharded run. Returns summary.md.
std::string WriteMerge(const MergePlan& plan, const std::string& out_dir);

}  // namespace lc3sim::batch
