// lc3sim bench: per-step controller timing like the paper's Fig. 3 (SPEC §7).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "lc3sim/bench/bench.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/control/lp.h"

namespace lc3sim::cli {

void AddBenchCommand(CLI::App& app, BenchOptions& options) {
  CLI::App* bench = app.add_subcommand(
      "bench", "Time one controller step: DLS-LU, DLS-SVD, LC3-LU, LC3-SVD on UR10 and a "
               "Baxter arm, normalised to DLS-LU (paper Fig. 3)");
  bench->add_option("-o,--output", options.output_dir, "folder for bench.json and bench.png (Fig. 3 bar chart)");
  bench->add_option("--json", options.json_path, "write the timings as JSON to this file");
  bench->add_option("--iterations", options.iterations, "timed steps per method")
      ->check(CLI::Range(100, 100000000));
  bench->add_option("--states", options.states, "seeded random states cycled through")
      ->check(CLI::Range(1, 1000000));
  bench->add_option("--seed", options.seed, "random seed");
}

int RunBench(const BenchOptions& options) {
  if (!control::HasLpBackend(control::LpBackend::kLpSolve)) {
    std::fprintf(stderr, "lc3sim bench: this lc3sim was built without lp_solve, on which Fig. 3 times the paper's "
                         "LC³ (configure with -DLC3SIM_WITH_LPSOLVE=ON)\n");
    return kExitBadInput;
  }
  bench::BenchOptions bench_options;
  bench_options.iterations = options.iterations;
  bench_options.states = options.states;
  bench_options.seed = options.seed;
  const bench::BenchResult result = bench::RunBench(bench_options);
  std::printf("%s", bench::BenchTables(result).c_str());
  const std::string text = bench::BenchJson(result);
  if (!options.json_path.empty()) WriteFileAtomically(options.json_path, text);
  if (!options.output_dir.empty()) {
    const std::string json_file = (std::filesystem::path(options.output_dir) / "bench.json").string();
    WriteFileAtomically(json_file, text);
    std::printf("wrote %s\n", json_file.c_str());
    WriteBenchChart((std::filesystem::path(options.output_dir) / "bench.png").string(), result);
  }
  return kExitOk;
}

}  // namespace lc3sim::cli
