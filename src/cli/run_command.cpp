// lc3sim run / validate / check / merge.
#include <algorithm>
#include <filesystem>
#include <map>
#include <unistd.h>

#include <csignal>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli/commands.h"
#include "lc3sim/batch/batch.h"
#include "lc3sim/batch/output_folder.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/gate/gate.h"
#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::cli {

namespace {
extern "C" void StopOnSignal(int) { runner::RequestStop(); }
}  // namespace

// SIGINT/SIGTERM: runs in progress stop, finished ones keep their outputs, and the batch
// files are written for them (WriteFileAtomically never leaves a partial file).
void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = StopOnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool StoppedBeforeAnyRun() {
  if (!runner::StopRequested()) return false;
  std::fprintf(stderr, "lc3sim: interrupted before any run began: nothing was written\n");
  return true;
}

std::string FormatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s < 60)
    std::snprintf(text, sizeof text, "%ld s", s);
  else if (s < 3600)
    std::snprintf(text, sizeof text, "%ld min %02ld s", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return text;
}

ProgressBar::ProgressBar(size_t total)
    : total_(total),
      terminal_(isatty(STDERR_FILENO) == 1),
      interval_s_(10.0),
      started_(std::chrono::steady_clock::now()) {
  if (const char* interval = std::getenv("LC3SIM_PROGRESS_INTERVAL")) {
    char* end = nullptr;
    const double value = std::strtod(interval, &end);
    if (end != interval && *end == '\0' && value >= 0.0) interval_s_ = value;
  }
}

void ProgressBar::Update(size_t done, size_t failed) {
  done_ = done;
  failed_ = failed;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  // the runs are alike on average: the time left scales with the runs left
  const std::string eta =
      done > 0 && done < total_
          ? ", ETA " + FormatDuration(elapsed / done * static_cast<double>(total_ - done))
          : "";
  const std::string failures = failed ? ", " + std::to_string(failed) + " failed" : "";
  if (terminal_) {
    const int width = 30;
    const int filled = total_ == 0 ? width : static_cast<int>(width * done / total_);
    std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu runs%s, %s elapsed%s   ", filled,
                 "==============================", width - filled, "", done, total_,
                 failures.c_str(), FormatDuration(elapsed).c_str(), eta.c_str());
  } else {
    if (done < total_ && elapsed - last_line_s_ < interval_s_) return;
    last_line_s_ = elapsed;
    std::fprintf(stderr, "lc3sim: %zu/%zu runs done%s, %s elapsed%s\n", done, total_,
                 failures.c_str(), FormatDuration(elapsed).c_str(), eta.c_str());
  }
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (terminal_) std::fprintf(stderr, "\n");
}

void AddRunCommands(CLI::App& app, RunOptions& run, CheckOptions& check, MergeOptions& merge,
                    ValidateOptions& validate) {
  CLI::App* r = app.add_subcommand(
      "run",
      "Run scenario files or folders (default scenarios/): per run "
      "metrics.json and trace.csv, per batch summary.csv, summary.md, batch.json");
  r->add_option("paths", run.paths, "scenario files or folders")
      ->default_val(std::vector<std::string>{"scenarios"});
  r->add_option("-o,--output", run.output_dir, "output folder")->default_val("results/run");
  r->add_option("-j,--jobs", run.jobs, "parallel runs (default: all cores)")
      ->check(CLI::Range(1, 1024));
  r->add_option("--shard", run.shard,
                "run only shard I of N (I/N, 0-based) of the expanded, sorted run list");
  r->add_option("--controllers", run.controllers,
                "comma-separated controller variants or types to run (e.g. lc3,dls or lc3_robust)");
  r->add_flag("--no-trace", run.no_trace,
              "write metrics.json only, no trace.csv (large statistical sweeps)");

  CLI::App* c = app.add_subcommand(
      "check", "Compare a batch's metrics with a baseline; exit 3 on regression");
  c->add_option("dir", check.dir, "batch output folder")->required();
  c->add_option("--baseline", check.baseline, "baseline JSON (e.g. results/baseline.json)")
      ->required();
  c->add_flag("--update", check.update, "rewrite the baseline's values from this batch");
  c->add_flag("--allow-failed", check.allow_failed,
              "with --update: take failed runs into the baseline (their failure is expected)");

  CLI::App* m = app.add_subcommand("merge", "Merge shard output folders into one batch");
  m->add_option("dirs", merge.dirs, "shard output folders")->required();
  m->add_option("-o,--output", merge.output_dir, "merged output folder")->required();
  m->add_flag("--allow-incomplete", merge.allow_incomplete,
              "merge even when shards of the batch are missing");
  m->add_flag("--allow-mismatch", merge.allow_mismatch,
              "merge shards of different revisions, versions, inputs or controller filters");

  CLI::App* v = app.add_subcommand("validate", "Check scenario files without running them");
  v->add_option("paths", validate.paths, "scenario files or folders")->required();
}

namespace {

// Prints each line on stderr as "lc3sim: KIND: line".
}  // namespace

int RunBatch(const RunOptions& options) {
  InstallStopHandlers();
  const batch::BatchPlan plan = batch::PlanBatch(
      options.paths, {SplitList(options.controllers), options.shard}, "command line", "--");
  PrintAll("note", plan.notes);
  PrintAll("warning", plan.warnings);
  const std::vector<scenario::RunSpec>& runs = plan.runs;
  if (StoppedBeforeAnyRun()) return kExitRunFailed;

  const batch::OutputFolder folder(options.output_dir);  // checked, locked, cleaned
  ProgressBar progress(runs.size());
  batch::BatchOptions batch_options;
  batch_options.output_dir = options.output_dir;
  batch_options.jobs = options.jobs;
  batch_options.no_trace = options.no_trace;
  batch_options.progress = [&](size_t done, size_t failed) { progress.Update(done, failed); };
  const batch::BatchResult result = batch::ExecuteBatch(runs, batch_options, plan.info);
  progress.Finish();
  return ReportBatchResult(result, options.output_dir);
}

int ReportBatchResult(const batch::BatchResult& result, const std::string& output_dir) {
  if (result.interrupted) {
    std::fprintf(stderr,
                 "lc3sim: interrupted: %zu of %zu runs finished; their outputs and a summary of "
                 "them are in %s/\n",
                 result.runs.size(), result.requested, output_dir.c_str());
    return kExitRunFailed;
  }
  if (result.summary_error.empty()) {
    std::printf("%s\nOutputs in %s/\n", result.summary_md.c_str(), output_dir.c_str());
    std::fflush(stdout);
    const std::string note = batch::OtherBatchesNote(result, output_dir);
    if (!note.empty()) std::fprintf(stderr, "lc3sim: note: %s\n", note.c_str());
  }
  for (const auto& failure : result.failures) {
    std::fprintf(stderr, "lc3sim: run %s failed: %s\n", failure.run_id.c_str(),
                 failure.reason.c_str());
  }
  if (!result.summary_error.empty()) {
    std::fprintf(stderr, "lc3sim: error: the batch files were not written: %s\n",
                 result.summary_error.c_str());
    return kExitRunFailed;
  }
  return result.failures.empty() ? kExitOk : kExitRunFailed;
}

int RunCheck(const CheckOptions& options) {
  if (options.update) {
    const gate::UpdateResult update =
        gate::UpdateBaseline(options.dir, options.baseline, options.allow_failed);
    if (!update.warning.empty())
      std::fprintf(stderr, "lc3sim: warning: %s\n", update.warning.c_str());
    for (const std::string& line : update.changed) std::printf("changed: %s\n", line.c_str());
    for (const std::string& line : update.added) std::printf("added: %s\n", line.c_str());
    std::printf("check: baseline %s updated from %s: %zu value%s changed, %zu added\n",
                options.baseline.c_str(), options.dir.c_str(), update.changed.size(),
                update.changed.size() == 1 ? "" : "s", update.added.size());
    const std::vector<std::string>& kept = update.kept;
    if (!kept.empty()) {
      std::printf(
          "note: kept the baseline's %zu run%s that %s does not have (%s%s); remove "
          "them from %s by hand if they are gone for good\n",
          kept.size(), kept.size() == 1 ? "" : "s", options.dir.c_str(), kept.front().c_str(),
          kept.size() > 1 ? ", …" : "", options.baseline.c_str());
    }
    return kExitOk;
  }
  const gate::CheckResult result = gate::CheckAgainstBaseline(options.dir, options.baseline);
  for (const std::string& line : result.moved) std::printf("moved: %s\n", line.c_str());
  for (const std::string& line : result.missing) std::printf("missing: %s\n", line.c_str());
  for (const std::string& line : result.added)
    std::printf("note: %s is not in the baseline\n", line.c_str());
  std::printf("check: %d metrics compared, %zu moved, %zu missing: %s\n", result.compared,
              result.moved.size(), result.missing.size(),
              result.compared == 0  ? "REGRESSION: nothing was compared (no run or claim of the "
                                      "folder is in the baseline)"
              : result.regression() ? "REGRESSION"
                                    : "ok");
  return result.regression() ? kExitRegression : kExitOk;
}

namespace {

// A merge into one of its shards (or into a folder inside one) rewrote that shard's
// batch.json, and the shard could not be merged again. A shard inside -o is fine.
void RequireOutputOutsideShards(const MergeOptions& options) {
  namespace fs = std::filesystem;
  auto resolved = [](const std::string& dir) {
    std::error_code error;
    fs::path path = fs::weakly_canonical(fs::absolute(dir), error);
    return path.filename().empty() ? path.parent_path() : path;  // "shards/0/"
  };
  const fs::path out = resolved(options.output_dir);
  for (const std::string& dir : options.dirs) {
    const fs::path shard = resolved(dir);
    const auto [shard_end, out_at] =
        std::mismatch(shard.begin(), shard.end(), out.begin(), out.end());
    if (shard_end == shard.end()) {
      throw InputError(
          "command line", 0, "-o",
          "'" + options.output_dir + "' is " +
              (out_at == out.end() ? "the shard folder " : "inside the shard folder ") + dir +
              ": the merge would write over that shard's batch files; choose "
              "another -o");
    }
  }
}

}  // namespace

int RunMerge(const MergeOptions& options) {
  batch::MergePolicy policy;
  policy.allow_incomplete = options.allow_incomplete;
  policy.allow_mismatch = options.allow_mismatch;
  RequireOutputOutsideShards(options);
  const batch::MergePlan plan = batch::PlanMerge(options.dirs, policy);  // nothing written yet
  const batch::OutputFolder folder(options.output_dir);
  const std::string summary = batch::WriteMerge(plan, options.output_dir);
  std::printf("%s\nMerged %zu folders into %s/\n", summary.c_str(), options.dirs.size(),
              options.output_dir.c_str());
  // as `run` of the whole batch would exit
  size_t failed = 0;
  for (const metrics::RunMetrics& run : plan.runs) {
    if (!run.failed) continue;
    std::fprintf(stderr, "lc3sim: run %s failed: %s\n", run.run.c_str(),
                 run.failure.empty() ? "failed" : run.failure.c_str());
    ++failed;
  }
  return failed == 0 ? kExitOk : kExitRunFailed;
}

// The scenario files of each path, in order; a path that names none (missing, a device, an
// empty folder) is reported and counted in *invalid, and the others are still checked.
std::vector<std::string> ValidatedFiles(const std::vector<std::string>& paths,
                                        std::size_t* invalid) {
  std::vector<std::string> notes;
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    try {
      const std::vector<std::string> found = scenario::CollectScenarioFiles({path}, &notes);
      files.insert(files.end(), found.begin(), found.end());
    } catch (const InputError& error) {
      ReportInputError(error);
      ++*invalid;
    }
  }
  // a file given twice (also through a folder) is read once, as `run` reads it; the files
  // are those already found, so this throws nothing
  files = scenario::CollectScenarioFiles(files, &notes);
  PrintAll("note", notes);
  return files;
}

// Every file is checked, a bad one does not hide the next one's problems: each error is
// printed as `run` would print it, and any makes the exit code 2.
int RunValidate(const ValidateOptions& options) {
  std::size_t invalid = 0;
  const std::vector<std::string> files = ValidatedFiles(options.paths, &invalid);
  const std::size_t paths_invalid = invalid;
  std::map<std::string, std::string> ids;  // as `run` checks the batch's files together
  for (const std::string& file : files) {
    try {
      const auto runs = scenario::LoadRuns(file);
      batch::CheckRunIds(file, runs, ids);
      PrintAll("warning", scenario::CollectWarnings(runs));
      std::printf("ok: %s (%zu runs)\n", file.c_str(), runs.size());
    } catch (const InputError& error) {
      std::fflush(stdout);  // the lines in the order of the files
      ReportInputError(error);
      ++invalid;
    }
  }
  if (invalid == 0) return kExitOk;
  if (files.size() + paths_invalid > 1) {
    std::fprintf(stderr, "lc3sim: validate: %zu of %zu scenario files are invalid\n", invalid,
                 files.size() + paths_invalid);
  }
  return kExitBadInput;
}

}  // namespace lc3sim::cli
