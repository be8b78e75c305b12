// lc3sim report: the reproduction batch, Figs. 3-8, statistics and the claims table.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "lc3sim/control/lp.h"
#include "lc3sim/report/report.h"

namespace lc3sim::cli {

void AddReportCommand(CLI::App& app, ReportOptions& options) {
  CLI::App* r = app.add_subcommand(
      "report",
      "Reproduce the paper: run scenarios/ and scenarios/report/, time the controllers, render "
      "Figs. 3-8 "
      "and write report.md (key numbers, statistics, claims table) and claims.json");
  r->add_option("-o,--output", options.output_dir, "report folder")->default_val("results/report");
  r->add_option("-j,--jobs", options.jobs, "parallel runs (default: all cores)")
      ->check(CLI::Range(1, 1024));
  r->add_option("--bench-iterations", options.bench_iterations, "timed steps per method for Fig. 3")
      ->check(CLI::Range(100, 100000000));
}

int RunReport(const ReportOptions& options) {
  if (!control::HasLpBackend(control::LpBackend::kLpSolve)) {
    std::fprintf(
        stderr,
        "lc3sim report: this lc3sim was built without lp_solve, on which the report's Fig. 3 times "
        "the paper's LC³ (configure with -DLC3SIM_WITH_LPSOLVE=ON)\n");
    return kExitBadInput;
  }
  report::ReportOptions report_options;
  report_options.output_dir = options.output_dir;
  report_options.jobs = options.jobs;
  report_options.bench_iterations = options.bench_iterations;
  report_options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
  InstallStopHandlers();
  std::unique_ptr<ProgressBar> bar;
  report_options.progress = [&](size_t done, size_t failed, size_t total) {
    if (!bar) bar = std::make_unique<ProgressBar>(total);
    bar->Update(done, failed);
  };
  const report::ReportResult result = report::GenerateReport(report_options);
  if (bar) bar->Finish();
  if (result.interrupted) {
    std::fprintf(stderr,
                 "lc3sim: interrupted: no report written, an earlier one in %s/ is kept (finished "
                 "runs are in %s/.staging/runs/)\n",
                 options.output_dir.c_str(), options.output_dir.c_str());
    return kExitRunFailed;
  }
  for (const auto& failure : result.failures) {
    std::fprintf(stderr, "lc3sim: run %s failed: %s\n", failure.run_id.c_str(),
                 failure.reason.c_str());
  }
  size_t reproduced = 0;
  for (const report::Claim& claim : result.claims) {
    std::printf("%-16s %-48s %.6g\n", claim.reproduced ? "reproduced" : "not reproduced",
                claim.id.c_str(), claim.value);
    reproduced += claim.reproduced ? 1 : 0;
  }
  std::printf("%zu of %zu claims reproduced; %zu runs, %zu failed\nReport: %s\n", reproduced,
              result.claims.size(), result.runs, result.failures.size(),
              result.report_path.c_str());
  return result.failures.empty() ? kExitOk : kExitRunFailed;
}

}  // namespace lc3sim::cli
