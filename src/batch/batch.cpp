#include "lc3sim/batch/batch.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "lc3sim/batch/output_folder.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/runner/run.h"

namespace lc3sim::batch {

void CheckRunIds(const std::string& file, const std::vector<scenario::RunSpec>& runs,
                 std::map<std::string, std::string>& ids) {
  for (const scenario::RunSpec& run : runs) {
    if (IsReservedOutputName(run.id)) {
      throw InputError(
          file, run.scenario.name_line, "name",
          "run id '" + run.id + "' is the name of a batch output file; rename the scenario");
    }
    const auto [it, inserted] = ids.emplace(run.id, file);
    if (!inserted) {
      throw InputError(file, run.scenario.name_line, "name",
                       "run id '" + run.id + "' is also produced by " + it->second +
                           "; give the scenarios distinct names (name:, default the file's stem)");
    }
  }
}

std::vector<scenario::RunSpec> ExpandScenarioFiles(const std::vector<std::string>& files) {
  std::vector<scenario::RunSpec> runs;
  std::map<std::string, std::string> ids;
  for (const std::string& file : files) {
    std::vector<scenario::RunSpec> loaded = scenario::LoadRuns(file);
    CheckRunIds(file, loaded, ids);
    for (scenario::RunSpec& run : loaded) runs.push_back(std::move(run));
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return runs;
}

namespace {

// "I/N" with 0 ≤ I < N.
std::pair<int, int> ParseShard(const std::string& text, const std::string& source,
                               const std::string& field) {
  int index = -1, count = 0;
  char slash = 0, extra = 0;
  std::istringstream in(text);
  if (!(in >> index >> slash >> count) || slash != '/' || (in >> extra) || count < 1 || index < 0 ||
      index >= count) {
    throw InputError(source, 0, field, "expected I/N with 0 ≤ I < N, got '" + text + "'");
  }
  return {index, count};
}

bool IsController(const scenario::ControllerSpec& spec, const std::string& name) {
  return name == spec.name || name == scenario::ToString(spec.type);
}

// A run of one of the `wanted` variants or types; every run when none is wanted, and a
// run whose chains are all pinned (no variant) always.
bool MatchesController(const scenario::RunSpec& run, const std::vector<std::string>& wanted) {
  if (wanted.empty() || run.variant.empty()) return true;
  for (const scenario::ControllerSpec& spec : run.scenario.controllers) {
    if (spec.name != run.variant) continue;
    for (const std::string& w : wanted) {
      if (IsController(spec, w)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<scenario::RunSpec> SelectRuns(std::vector<scenario::RunSpec> runs,
                                          const RunSelection& selection, const std::string& source,
                                          const std::string& option_prefix) {
  for (const std::string& w : selection.controllers) {
    const bool known = std::any_of(runs.begin(), runs.end(), [&](const scenario::RunSpec& run) {
      return std::any_of(run.scenario.controllers.begin(), run.scenario.controllers.end(),
                         [&](const auto& spec) { return IsController(spec, w); });
    });
    if (!known) {
      throw InputError(source, 0, option_prefix + "controllers",
                       "no scenario has a controller '" + w + "'");
    }
  }
  runs.erase(std::remove_if(
                 runs.begin(), runs.end(),
                 [&](const auto& run) { return !MatchesController(run, selection.controllers); }),
             runs.end());
  if (selection.shard.empty()) return runs;
  const auto [index, count] = ParseShard(selection.shard, source, option_prefix + "shard");
  std::vector<scenario::RunSpec> mine;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (static_cast<int>(i % count) == index) mine.push_back(std::move(runs[i]));
  }
  return mine;
}

BatchPlan PlanBatch(const std::vector<std::string>& paths, const RunSelection& selection,
                    const std::string& source, const std::string& option_prefix) {
  BatchPlan plan;
  SetInputs(plan.info, scenario::CollectScenarioFiles(paths, &plan.notes));
  std::vector<scenario::RunSpec> runs = ExpandScenarioFiles(plan.info.inputs);
  SetModelFiles(plan.info, runs);  // of every run, so that each shard records the same
  plan.warnings = scenario::CollectWarnings(runs);
  plan.runs = SelectRuns(std::move(runs), selection, source, option_prefix);
  plan.info.controllers = FilterText(selection.controllers);
  plan.info.shard = selection.shard;
  return plan;
}

namespace {

// Runs one run and writes its outputs; a run whose outputs cannot be written is failed
// with the reason.
metrics::RunMetrics ExecuteAndWrite(const scenario::RunSpec& run, const BatchOptions& options,
                                    bool& stopped) {
  const runner::RunRecord record = options.execute ? options.execute(run) : runner::ExecuteRun(run);
  stopped = runner::StopRequested();
  if (stopped) return {};  // an interrupted run leaves no outputs
  metrics::RunMetrics result = metrics::ComputeRunMetrics(run, record);
  try {
    const bool trace = !options.no_trace && (!options.write_trace || options.write_trace(run));
    WriteRunOutputs(options.output_dir, result, record, trace, options.final_output_dir);
  } catch (const std::exception& error) {
    result.failed = true;
    result.failure = error.what();
  }
  return result;
}

}  // namespace

BatchResult ExecuteBatch(const std::vector<scenario::RunSpec>& runs, const BatchOptions& options,
                         const BatchInfo& info) {
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  RemoveEarlierBatchFiles(options.output_dir);
  std::vector<std::optional<metrics::RunMetrics>> finished(runs.size());
  std::atomic<size_t> next{0};
  size_t done = 0, failed = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (size_t i = next++; i < runs.size() && !runner::StopRequested(); i = next++) {
      bool stopped = false;
      metrics::RunMetrics run = ExecuteAndWrite(runs[i], options, stopped);
      if (stopped) break;
      std::lock_guard<std::mutex> lock(progress_mutex);
      failed += run.failed;
      ++done;
      finished[i] = std::move(run);
      if (options.progress) options.progress(done, failed);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(std::max<size_t>(1, runs.size()))); ++j)
    threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();

  BatchResult result;
  result.requested = runs.size();
  // Only finished runs go into the batch files (all of them, unless interrupted).
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!finished[i]) continue;
    if (finished[i]->failed) {
      result.failures.push_back(
          {runs[i].id, finished[i]->failure.empty() ? "failed" : finished[i]->failure});
    }
    result.runs.push_back(std::move(*finished[i]));
  }
  // a signal after the last run finished stopped nothing: the batch is whole
  result.interrupted = runner::StopRequested() && result.runs.size() < runs.size();
  try {
    BatchInfo written = info;
    written.no_trace = options.no_trace;
    if (result.interrupted) written.interrupted_of = runs.size();
    result.summary_md = WriteBatchOutputs(options.output_dir, result.runs, written);
  } catch (const std::exception& error) {
    // the runs' own outputs are written; the caller still reports every failure
    result.summary_error = error.what();
  }
  return result;
}

std::string OtherBatchesNote(const BatchResult& result, const std::string& output_dir) {
  std::set<std::string> ours;  // failed runs are among result.runs too
  for (const metrics::RunMetrics& run : result.runs) ours.insert(run.run);
  std::vector<std::string> others;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(output_dir, error)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory(error) && !entry.is_symlink(error) && !ours.count(name) &&
        std::filesystem::exists(entry.path() / "metrics.json", error)) {
      others.push_back(name);
    }
  }
  if (others.empty()) return "";
  std::sort(others.begin(), others.end());
  std::string names;
  for (size_t i = 0; i < others.size() && i < 3; ++i) names += (i ? ", " : "") + others[i];
  if (others.size() > 3) names += ", …";
  const size_t n = others.size(), mine = result.runs.size();
  return output_dir + "/ also holds " + std::to_string(n) + " run folder" + (n == 1 ? "" : "s") +
         " of an earlier batch (" + names +
         "); summary.csv and batch.json list only this batch's " + std::to_string(mine) + " run" +
         (mine == 1 ? "" : "s");
}

}  // namespace lc3sim::batch
