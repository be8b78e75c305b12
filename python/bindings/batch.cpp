// Scenario batches (as `lc3sim run`) and log replays (as `lc3sim replay`) from Python; the
// GIL is released while they run, so other Python threads go on, and Ctrl-C stops them as
// it stops `lc3sim run`.
#include <pybind11/stl.h>

#include <chrono>
#include <future>
#include <string>
#include <vector>

#include "bindings/bindings.h"
#include "lc3sim/batch/batch.h"
#include "lc3sim/batch/output_folder.h"
#include "lc3sim/replay/replay.h"
#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/scenario.h"

namespace py = pybind11;

namespace lc3sim::python {
namespace {

// What a batch returns to Python: the summary and the failed runs.
py::dict Result(const batch::BatchResult& result, const std::string& output_dir) {
  py::dict d;
  d["output_dir"] = output_dir;
  d["runs"] = result.runs.size();
  std::vector<std::string> ids;
  for (const metrics::RunMetrics& run : result.runs) ids.push_back(run.run);
  d["run_ids"] = ids;
  py::dict failures;
  for (const auto& failure : result.failures) failures[py::str(failure.run_id)] = failure.reason;
  d["failures"] = failures;
  d["summary_md"] = result.summary_md;
  d["summary_error"] = result.summary_error;
  return d;
}

batch::BatchOptions Options(const std::string& output_dir, int jobs, bool trace) {
  batch::BatchOptions options;
  options.output_dir = output_dir;
  options.jobs = jobs;
  options.no_trace = !trace;
  return options;
}

// As `lc3sim run`; `warnings` gets what the CLI prints: before the runs the limits files its
// folders skip and the scenarios' warnings (also in each run's metrics.json), after them
// another batch's run folders in `output_dir`.
batch::BatchResult RunBatch(const std::vector<std::string>& paths, const std::string& output_dir,
                            int jobs, bool trace, const batch::RunSelection& selection,
                            std::vector<std::string>* warnings) {
  const batch::BatchPlan plan = batch::PlanBatch(paths, selection, "lc3sim.run", "");
  *warnings = plan.notes;
  warnings->insert(warnings->end(), plan.warnings.begin(), plan.warnings.end());
  const batch::OutputFolder folder(output_dir);
  batch::BatchResult result =
      batch::ExecuteBatch(plan.runs, Options(output_dir, jobs, trace), plan.info);
  const std::string note = batch::OtherBatchesNote(result, output_dir);
  if (!note.empty()) warnings->push_back(note);
  return result;
}

batch::BatchResult ReplayBatch(const std::string& log, const std::string& scenario_file,
                               const std::string& output_dir, int jobs, bool trace,
                               const std::string& reference, std::vector<std::string>* warnings) {
  if (reference != "scenario" && reference != "log")
    throw py::value_error("reference: expected 'scenario' or 'log', got '" + reference + "'");
  const replay::ReplayPlan plan = replay::PlanReplay(log, scenario_file, reference == "log");
  *warnings = plan.notes;
  warnings->insert(warnings->end(), plan.warnings.begin(), plan.warnings.end());
  replay::CheckReplayOutputFolder(plan, output_dir, "output_dir");
  const batch::OutputFolder folder(output_dir);
  return replay::ExecuteReplay(plan, Options(output_dir, jobs, trace));
}

// Runs `batch` (returning a BatchResult) on a thread of its own, the GIL released, while
// this thread lets Python handle its signals every 50 ms: a Ctrl-C (or any signal handler
// that raises) stops the batch as SIGINT stops `lc3sim run` (runs in progress stop,
// finished runs keep their outputs, batch.json and summary.md say it was interrupted),
// and its exception is raised once the batch has returned. Signals reach only the main
// thread, so a batch run from another Python thread runs to its end.
template <typename Batch>
batch::BatchResult RunInterruptibly(Batch batch) {
  std::future<batch::BatchResult> done = std::async(std::launch::async, std::move(batch));
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      if (interrupted) continue;
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;  // the exception stays set until it is raised below
        runner::RequestStop();
      }
    }
  }
  if (!interrupted) return done.get();
  runner::ClearStopRequest();  // the next batch runs
  try {
    done.get();  // the batch's own error, if it had one, gives way to the interrupt
  } catch (...) {
  }
  throw py::error_already_set();
}

}  // namespace

void BindBatch(py::module_& m) {
  m.def(
      "_run",
      [](const std::vector<std::string>& paths, const std::string& output_dir, int jobs, bool trace,
         const std::vector<std::string>& controllers, const std::string& shard) {
        std::vector<std::string> warnings;
        const batch::BatchResult result = RunInterruptibly([&] {
          return RunBatch(paths, output_dir, jobs, trace, {controllers, shard}, &warnings);
        });
        py::dict d = Result(result, output_dir);
        d["warnings"] = warnings;
        return d;
      },
      py::arg("paths"), py::arg("output_dir"), py::arg("jobs") = 0, py::arg("trace") = true,
      py::arg("controllers") = std::vector<std::string>{}, py::arg("shard") = "");
  m.def(
      "_replay",
      [](const std::string& log, const std::string& scenario_file, const std::string& output_dir,
         int jobs, bool trace, const std::string& reference) {
        std::vector<std::string> warnings;
        const batch::BatchResult result = RunInterruptibly([&] {
          return ReplayBatch(log, scenario_file, output_dir, jobs, trace, reference, &warnings);
        });
        py::dict d = Result(result, output_dir);
        d["warnings"] = warnings;
        return d;
      },
      py::arg("log"), py::arg("scenario"), py::arg("output_dir"), py::arg("jobs") = 0,
      py::arg("trace") = true, py::arg("reference") = "scenario");
}

}  // namespace lc3sim::python
