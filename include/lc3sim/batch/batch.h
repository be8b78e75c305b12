#pragma once
/// \file
/// Executes a list of runs in parallel and writes their outputs (outputs.h): the one batch
/// executor behind `lc3sim run` and `lc3sim report`. A failing run never stops the
/// others; after runner::RequestStop() (SIGINT/SIGTERM) runs in progress stop and only
/// finished runs are written and listed.

#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/metrics/metrics.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::batch {

/// Every run of every scenario file (scenario::LoadRuns of each), sorted by run id. Throws
/// InputError for any bad file, or a run id two files produce, before any run starts.
std::vector<scenario::RunSpec> ExpandScenarioFiles(const std::vector<std::string>& files);

/// Refuses (InputError naming `file`) a run id of `runs` that names a batch output file or
/// that an earlier file of the batch produces (`ids`: each id so far → its file; `runs`'
/// ids are added). `lc3sim run` and `lc3sim validate` check a batch's files alike.
void CheckRunIds(const std::string& file, const std::vector<scenario::RunSpec>& runs,
                 std::map<std::string, std::string>& ids);

/// Which of a batch's runs to execute: `lc3sim run --controllers … --shard I/N`, and the
/// same arguments of the Python module's run().
struct RunSelection {
  std::vector<std::string> controllers;  ///< variant names or types (lc3, dls); empty: all
  std::string shard;                     ///< "I/N": every N-th run from the I-th; "": all
};

/// The runs `selection` keeps, in order: those of the named controller variants or types
/// (a run whose chains are all pinned is always kept), then shard I of N of what is left.
/// Throws InputError naming `source` and the option (`option_prefix` + "controllers" or
/// "shard") for a name no scenario's controller has, or a shard that is not I/N with
/// 0 ≤ I < N.
std::vector<scenario::RunSpec> SelectRuns(std::vector<scenario::RunSpec> runs,
                                          const RunSelection& selection, const std::string& source,
                                          const std::string& option_prefix);

/// A batch ready to execute (`lc3sim run`, and the Python module's run()): the runs of the
/// scenario files of `paths` that a RunSelection keeps, batch.json's identity, and what to
/// tell the user before it runs.
struct BatchPlan {
  std::vector<scenario::RunSpec> runs;
  BatchInfo info;                     ///< inputs, controller filter (names joined by ","), shard
  std::vector<std::string> notes;     ///< limits files the folders skip (CollectScenarioFiles)
  std::vector<std::string> warnings;  ///< the scenarios' (scenario::CollectWarnings)
};

/// Collects, expands (ExpandScenarioFiles) and selects (SelectRuns, errors naming `source`
/// and `option_prefix`) the runs of `paths`. Throws InputError before anything runs.
BatchPlan PlanBatch(const std::vector<std::string>& paths, const RunSelection& selection,
                    const std::string& source, const std::string& option_prefix);

struct BatchOptions {
  std::string output_dir;
  /// Where output_dir ends up when the caller moves it afterwards (the report's staging
  /// folder), for each run's `scenario_file_from_run`; empty: output_dir itself.
  std::string final_output_dir;
  int jobs = 0;  ///< parallel runs; 0: all cores
  /// No run gets a trace.csv (`--no-trace`), which batch.json records (`no_trace`), so that
  /// merge can tell such shards from traced ones.
  bool no_trace = false;
  /// Which runs also get a trace.csv (default: all); the others write metrics.json only
  /// (large statistical sweeps).
  std::function<bool(const scenario::RunSpec&)> write_trace;
  /// Executes one run (default: runner::ExecuteRun, the simulation; `lc3sim replay` gives
  /// its open-loop replay). Must not throw: a failing run says so in its record.
  std::function<runner::RunRecord(const scenario::RunSpec&)> execute;
  /// Called (serialised) after each finished run with (finished, failed) so far.
  std::function<void(size_t, size_t)> progress;
};

struct BatchResult {
  std::vector<metrics::RunMetrics> runs;  ///< the finished runs, failed ones too, in run order
  struct Failure {
    std::string run_id, reason;
  };
  std::vector<Failure> failures;  ///< failed runs, in run order
  size_t requested = 0;           ///< runs asked for
  bool interrupted = false;       ///< RequestStop() ended the batch early
  std::string summary_md;         ///< summary.md of the finished runs
  std::string summary_error;      ///< why the batch files could not be written, or ""
};

/// Runs `runs` with `options.jobs` threads, writes <out>/<run-id>/{metrics.json,trace.csv}
/// per run and summary.csv, summary.md and batch.json over the finished ones. A run whose
/// outputs cannot be written counts as failed with the reason.
BatchResult ExecuteBatch(const std::vector<scenario::RunSpec>& runs, const BatchOptions& options,
                         const BatchInfo& info);

/// What to tell the user when `output_dir` holds run folders (a metrics.json inside, not
/// a symbolic link) that are not runs of `result`: an earlier batch's, kept, but in neither
/// its summary nor its batch.json, so a glob over the folder would take them in. "DIR/
/// also holds 3 run folders of an earlier batch (a, b, c); …"; "" when there are none.
std::string OtherBatchesNote(const BatchResult& result, const std::string& output_dir);

}  // namespace lc3sim::batch
