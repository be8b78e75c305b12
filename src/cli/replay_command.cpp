// lc3sim replay (README, "Replaying a robot log").
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "lc3sim/batch/output_folder.h"
#include "lc3sim/replay/replay.h"

namespace lc3sim::cli {

void AddReplayCommand(CLI::App& app, ReplayOptions& options) {
  CLI::App* r = app.add_subcommand(
      "replay",
      "Feed a recorded joint-state log (CSV) open loop through each controller of a scenario: "
      "the outputs of `run`, plus the recorded commands' run <scenario>-recorded");
  r->add_option("log", options.log, "the log: t, <chain>.q.<joint>, <chain>.dq.<joint>, ...")
      ->required();
  r->add_option("--scenario", options.scenario, "scenario file: robots, chains, controllers")
      ->required();
  r->add_option("-o,--output", options.output_dir, "output folder")->default_val("results/replay");
  r->add_option("-j,--jobs", options.jobs, "parallel runs (default: all cores)")
      ->check(CLI::Range(1, 1024));
  r->add_option("--reference", options.reference,
                "the reference: the scenario's targets, or the log's ref_* columns")
      ->check(CLI::IsMember({"scenario", "log"}))
      ->default_val("scenario");
  r->add_flag("--no-trace", options.no_trace, "write metrics.json only, no trace.csv");
}

int RunReplay(const ReplayOptions& options) {
  InstallStopHandlers();
  // the log and the scenario are read and checked before the output folder is touched
  const replay::ReplayPlan plan =
      replay::PlanReplay(options.log, options.scenario, options.reference == "log");
  PrintAll("note", plan.notes);
  PrintAll("warning", plan.warnings);
  replay::CheckReplayOutputFolder(plan, options.output_dir, "-o");
  if (StoppedBeforeAnyRun()) return kExitRunFailed;
  const batch::OutputFolder folder(options.output_dir);  // checked, locked, cleaned
  ProgressBar progress(plan.runs.size());
  batch::BatchOptions batch_options;
  batch_options.output_dir = options.output_dir;
  batch_options.jobs = options.jobs;
  batch_options.no_trace = options.no_trace;
  batch_options.progress = [&](size_t done, size_t failed) { progress.Update(done, failed); };
  const batch::BatchResult result = replay::ExecuteReplay(plan, batch_options);
  progress.Finish();
  return ReportBatchResult(result, options.output_dir);
}

}  // namespace lc3sim::cli
