#pragma once
// The subcommands of the lc3sim executable. Each Run* returns the process exit code.

#include <cstddef>
#include <chrono>
#include <string>
#include <vector>

namespace CLI {
class App;
}
namespace lc3sim::bench {
struct BenchResult;
}
namespace lc3sim::batch {
struct BatchResult;
}

namespace lc3sim {
class InputError;
}

namespace lc3sim::cli {

// Exit codes (README, "Using it").
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitRegression = 3;

// Prints a bad input's error on stderr as every command does: `lc3sim: file:line: field: …`.
void ReportInputError(const InputError& error);

// Prints each line on stderr as `lc3sim: <kind>: <line>` (kind "note" or "warning").
void PrintAll(const char* kind, const std::vector<std::string>& lines);

// "a,b,,c" → {a, b, c}: a comma-separated option's items, empty ones dropped.
std::vector<std::string> SplitList(const std::string& text);

// "0.1,2,3" → {0.1, 2, 3}; an InputError naming `option` and the entry otherwise, e.g.
// "--q: entry 2 is not a finite number, got 'abc'". `noun` names what an entry is.

std::vector<double> ParseNumberList(const std::string& text, const std::string& option,
                                    const std::string& noun);

// Progress of finished runs on stderr, with the elapsed time and an estimate of the time
// left (README, "Analysing a batch"): on a terminal a bar redrawn in place; otherwise (a log
// file, Slurm, CI) one line every LC3SIM_PROGRESS_INTERVAL seconds (default 10) and at the
// end.
class ProgressBar {
 public:
  explicit ProgressBar(size_t total);
  void Update(size_t done, size_t failed);
  void Finish();

 private:
  size_t total_;
  bool terminal_;
  double interval_s_;
  std::chrono::steady_clock::time_point started_;
  double last_line_s_ = 0.0;  // elapsed time of the last line written (non-terminal)
  size_t done_ = 0, failed_ = 0;
};

// "45 s", "3 min 05 s", "1 h 02 min": a duration for progress lines [s].
std::string FormatDuration(double seconds);

// SIGINT/SIGTERM: runs in progress stop, finished ones keep their outputs, and the batch
// files are written for them (WriteFileAtomically never leaves a partial file).
void InstallStopHandlers();
// True, after saying so, when a SIGINT or SIGTERM came while the batch was planned: the
// caller then exits 1 with -o untouched (before the handlers, the signal had ended the
// process with 128 + its number).
bool StoppedBeforeAnyRun();

// Parses the command line and runs the chosen subcommand.
int Main(int argc, char** argv);

// lc3sim fk
struct FkOptions {
  std::string robot;
  std::string tip;
  std::string base;
  std::string q;  // comma-separated joint values, base → tip
};
void AddFkCommand(CLI::App& app, FkOptions& options);
int RunFk(const FkOptions& options);

// lc3sim bench
struct BenchOptions {
  std::string output_dir;
  std::string json_path;
  int iterations = 20000;
  int states = 256;
  unsigned seed = 1;
  bool sim = false;           // time the simulation engines instead of the controllers
  double sim_duration = 2.0;  // simulated time per timed run [s]
  int sim_repetitions = 5;
  // --robot: time this chain instead of UR10 and the Baxter arm
  std::string robot, base, tip, limits_file;
};
void AddBenchCommand(CLI::App& app, BenchOptions& options);
int RunBench(const BenchOptions& options);
// Writes the Fig. 3 bar chart of `result` to `png` and says so; in a build without
// figures only says that it was not written.
void WriteBenchChart(const std::string& png, const bench::BenchResult& result);

// lc3sim render / plot (and report, below): with -DLC3SIM_WITH_FIGURES=OFF they stay in
// --help, marked as not built, and exit 2 saying so (without_figures.cpp).
struct RenderOptions {
  std::string input;  // FIGURE.yaml or RUN-DIR
  std::string at;     // comma-separated times [s]
  std::string runs_dir = "results/run";
  std::string output;
};
struct PlotOptions {
  std::vector<std::string> inputs;  // RUN-DIR..., FIGURE.yaml, or a batch folder (--compare)
  std::string runs_dir = "results/run";
  std::string output;
  std::string rows;      // comma-separated row names; empty: the figure's
  bool overlay = false;  // every run in one panel per row
  std::string compare;   // a metric: the comparison figure of a batch folder
  std::string time;      // "T0,T1": the x range [s]; empty: the figure's (the whole runs)
};
void AddFigureCommands(CLI::App& app, RenderOptions& render, PlotOptions& plot);
int RunRender(const RenderOptions& options);
int RunPlot(const PlotOptions& options);

// lc3sim run / check / merge / validate
struct RunOptions {
  std::vector<std::string> paths;
  std::string output_dir;
  int jobs = 0;  // 0: all cores
  std::string shard;
  std::string controllers;
  bool no_trace = false;
};
struct CheckOptions {
  std::string dir;
  std::string baseline;
  bool update = false;
  bool allow_failed = false;
};
struct MergeOptions {
  std::vector<std::string> dirs;
  std::string output_dir;
  bool allow_incomplete = false, allow_mismatch = false;
};
struct ValidateOptions {
  std::vector<std::string> paths;
};
void AddRunCommands(CLI::App& app, RunOptions& run, CheckOptions& check, MergeOptions& merge,
                    ValidateOptions& validate);
int RunBatch(const RunOptions& options);
int RunCheck(const CheckOptions& options);
int RunMerge(const MergeOptions& options);
int RunValidate(const ValidateOptions& options);
// Prints a finished batch's summary and failures as `run` does; returns the exit code.
int ReportBatchResult(const batch::BatchResult& result, const std::string& output_dir);

// lc3sim replay
struct ReplayOptions {
  std::string log;
  std::string scenario;
  std::string output_dir;
  int jobs = 0;                        // 0: all cores
  std::string reference = "scenario";  // "scenario" or "log" (the log's ref_* columns)
  bool no_trace = false;
};
void AddReplayCommand(CLI::App& app, ReplayOptions& options);
int RunReplay(const ReplayOptions& options);

// lc3sim report
struct ReportOptions {
  std::string output_dir;
  int jobs = 0;  // 0: all cores
  int bench_iterations = 20000;
};
void AddReportCommand(CLI::App& app, ReportOptions& options);
int RunReport(const ReportOptions& options);

}  // namespace lc3sim::cli
