#pragma once
/// \file
/// `lc3sim report`: runs the reproduction batch (the shipped scenarios/ and
/// scenarios/report/), times the controllers (Fig. 3), renders Figs. 4–8 from
/// render/fig4–8.yaml, and writes report.md with the key numbers, the statistics over the
/// random start batches and the claims table; claims.json for the regression gate.
/// Paths are relative to the working directory (the repository root).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lc3sim/batch/batch.h"
#include "lc3sim/report/claims.h"

namespace lc3sim::report {

struct ReportOptions {
  std::string output_dir = "results/report";
  int jobs = 0;                                          ///< parallel runs; 0: all cores
  int bench_iterations = 20000;                          ///< timed steps per method for Fig. 3
  std::function<void(const std::string&)> log;           ///< progress lines
  std::function<void(size_t, size_t, size_t)> progress;  ///< (finished, failed, total) runs
};

struct ReportResult {
  std::vector<Claim> claims;
  size_t runs = 0;
  std::vector<batch::BatchResult::Failure> failures;
  bool interrupted = false;  ///< stopped by a signal: no report written, an earlier one kept
  std::string report_path;   ///< <output_dir>/report.md
};

/// Generates the report. Throws InputError for a bad scenario or figure file (before
/// anything runs) and std::runtime_error when an output cannot be written.
ReportResult GenerateReport(const ReportOptions& options);

}  // namespace lc3sim::report
