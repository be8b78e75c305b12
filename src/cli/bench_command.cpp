// lc3sim bench: per-step controller timing like the paper's Fig. 3; with --sim,
// the simulation speed per engine and robot.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "lc3sim/batch/output_folder.h"
#include "lc3sim/bench/bench.h"
#include "lc3sim/bench/sim_bench.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/control/lp.h"

namespace lc3sim::cli {

void AddBenchCommand(CLI::App& app, BenchOptions& options) {
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Time one controller step: DLS-LU, DLS-SVD, LC3-LU, LC3-SVD on UR10 and a "
      "Baxter arm, normalised to DLS-LU (paper Fig. 3); or, with --sim, one physics "
      "step and one loop step of each engine");
  bench->add_option(
      "-o,--output", options.output_dir,
      "folder for bench.json and bench.png (Fig. 3 bar chart); with --sim, sim_bench.json");
  bench->add_option("--json", options.json_path, "write the timings as JSON to this file");
  bench->add_option("--iterations", options.iterations, "timed steps per method")
      ->check(CLI::Range(100, 100000000));
  bench->add_option("--states", options.states, "seeded random states cycled through")
      ->check(CLI::Range(1, 1000000));
  bench->add_option("--seed", options.seed, "random seed");
  bench->add_flag(
      "--sim", options.sim,
      "time the simulation instead: us per physics step and per loop step (robust LC3 at "
      "1 kHz) for the bullet and kinematic engines on UR10 and Baxter with both arms");
  bench
      ->add_option("--sim-duration", options.sim_duration,
                   "with --sim: simulated seconds per timed run")
      ->check(CLI::Range(0.01, 1000.0));
  bench
      ->add_option("--sim-repetitions", options.sim_repetitions,
                   "with --sim: timed runs per engine and robot")
      ->check(CLI::Range(1, 1000));
  CLI::Option* robot = bench->add_option(
      "--robot", options.robot,
      "time this robot's chain instead of UR10 and the Baxter arm: a built-in name or a URDF "
      "path (with the limits.yaml beside it)");
  bench->add_option("--tip", options.tip, "with --robot: the chain's tip link")->needs(robot);
  bench->add_option("--base", options.base, "with --robot: the chain's base link (default: root)")
      ->needs(robot);
  bench
      ->add_option("--limits-file", options.limits_file,
                   "with --robot: limits over the URDF's, instead of a limits.yaml beside it "
                   "(lc3sim's format or MoveIt's joint_limits.yaml), e.g. the accelerations a "
                   "URDF lacks")
      ->needs(robot);
  robot->excludes(bench->get_option("--sim"));
}

namespace {

// Writes `text` to --json and to DIR/`file_name` when asked.
void WriteJson(const BenchOptions& options, const std::string& text, const char* file_name) {
  if (!options.json_path.empty()) {
    WriteFileAtomically(options.json_path, text);
    std::printf("wrote %s\n", options.json_path.c_str());
  }
  if (options.output_dir.empty()) return;
  const std::string json_file = (std::filesystem::path(options.output_dir) / file_name).string();
  WriteFileAtomically(json_file, text);
  std::printf("wrote %s\n", json_file.c_str());
}

int RunSimBench(const BenchOptions& options) {
  bench::SimBenchOptions sim_options;
  sim_options.duration = options.sim_duration;
  sim_options.repetitions = options.sim_repetitions;
  const bench::SimBenchResult result = bench::RunSimBench(sim_options);
  std::printf("%s", bench::SimBenchTable(result).c_str());
  WriteJson(options, bench::SimBenchJson(result), "sim_bench.json");
  return kExitOk;
}

// --robot's chain, named in the table by the built-in name or the URDF's file stem
// (bench::RunBench() loads and checks it before timing anything: a bad URDF, link or
// limit is exit 2 without any timing).
bench::BenchChain ChainToTime(const BenchOptions& options) {
  if (options.tip.empty()) {
    throw InputError("command line", 0, "--tip", "--robot needs the chain's tip link");
  }
  const std::string key = std::filesystem::path(options.robot).stem().string();
  return bench::BenchChain{key, options.robot, options.base, options.tip, options.limits_file};
}

}  // namespace

int RunBench(const BenchOptions& options) {
  bench::BenchOptions bench_options;
  if (!options.robot.empty()) {  // a bad chain is exit 2 before -o is made
    bench_options.chains = {ChainToTime(options)};
    bench::CheckBenchChain(bench_options.chains.front());
  }
  if (!options.output_dir.empty()) {  // before any work
    batch::RequireWritableFile((std::filesystem::path(options.output_dir) / "bench.json").string(),
                               "-o", batch::OutputKind::kJson);
  }
  if (!options.json_path.empty())
    batch::RequireWritableFile(options.json_path, "--json", batch::OutputKind::kJson);
  if (options.sim) return RunSimBench(options);
  if (!control::HasLpBackend(control::LpBackend::kLpSolve)) {
    std::fprintf(
        stderr,
        "lc3sim bench: this lc3sim was built without lp_solve, on which Fig. 3 times the paper's "
        "LC³ (configure with -DLC3SIM_WITH_LPSOLVE=ON)\n");
    return kExitBadInput;
  }
  bench_options.iterations = options.iterations;
  bench_options.states = options.states;
  bench_options.seed = options.seed;
  InstallStopHandlers();
  const bench::BenchResult result = bench::RunBench(bench_options);
  if (result.interrupted) {
    std::fprintf(stderr, "lc3sim bench: interrupted; nothing written\n");
    return kExitRunFailed;
  }
  std::printf("%s", bench::BenchTables(result).c_str());
  WriteJson(options, bench::BenchJson(result), "bench.json");
  if (!options.output_dir.empty()) {
    WriteBenchChart((std::filesystem::path(options.output_dir) / "bench.png").string(), result);
  }
  return kExitOk;
}

}  // namespace lc3sim::cli
