#include "lc3sim/batch/batch.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <set>
#include <thread>

#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/metrics/metrics.h"
#include "lc3sim/runner/run.h"

namespace lc3sim::batch {

std::vector<scenario::RunSpec> LoadRuns(const std::vector<std::string>& files) {
  std::vector<scenario::RunSpec> runs;
  std::set<std::string> ids;
  for (const std::string& file : files) {
    for (scenario::RunSpec& run : scenario::LoadRuns(file)) {
      if (!ids.insert(run.id).second) {
        throw InputError(file, 0, "name", "run id '" + run.id + "' is also produced by another scenario file; give the scenarios distinct names");
      }
      runs.push_back(std::move(run));
    }
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return runs;
}

void RequireWritableFolder(const std::string& dir) {
  const std::string probe = dir + "/.lc3sim-write-test";
  try {
    WriteFileAtomically(probe, "");
  } catch (const std::exception& error) {
    throw InputError(dir, 0, "-o", std::string("output folder is not writable: ") + error.what());
  }
  std::remove(probe.c_str());
}

BatchResult ExecuteBatch(const std::vector<scenario::RunSpec>& runs, const BatchOptions& options,
                         const metrics::BatchInfo& info) {
  const int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::string> metrics_texts(runs.size());
  std::vector<std::string> failures(runs.size());
  std::atomic<size_t> next{0};
  size_t done = 0, failed = 0;
  std::mutex progress_mutex;
  auto worker = [&] {
    for (size_t i = next++; i < runs.size() && !runner::StopRequested(); i = next++) {
      runner::RunRecord record = runner::ExecuteRun(runs[i]);
      if (runner::StopRequested()) break;  // an interrupted run leaves no outputs
      try {
        metrics_texts[i] = metrics::WriteRunOutputs(options.output_dir, runs[i], record, !options.write_trace || options.write_trace(runs[i]));
      } catch (const std::exception& error) {
        record.failed = true;
        record.failure = error.what();
        metrics_texts[i] = metrics::MetricsJson(runs[i], record);
      }
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (record.failed) {
        failures[i] = record.failure.empty() ? "failed" : record.failure;
        ++failed;
      }
      ++done;
      if (options.progress) options.progress(done, failed);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::min<int>(jobs, static_cast<int>(std::max<size_t>(1, runs.size()))); ++j) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();

  BatchResult result;
  result.requested = runs.size();
  result.interrupted = runner::StopRequested();
  // Only finished runs go into the batch files (all of them, unless interrupted).
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!metrics_texts[i].empty()) result.metrics_texts.push_back(std::move(metrics_texts[i]));
    if (!failures[i].empty()) result.failures.push_back({runs[i].id, std::move(failures[i])});
  }
  result.summary_md = metrics::WriteBatchOutputs(options.output_dir, result.metrics_texts, info);
  return result;
}

}  // namespace lc3sim::batch
