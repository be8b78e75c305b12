#pragma once
/// \file
/// Per-step controller timing like the paper's Fig. 3 (README "Performance"): DLS-LU,
/// DLS-SVD, LC³-LU and LC³-SVD (paper LC³ on lp_solve, as the paper), the same LP on the
/// project's simplex, and robust LC³, for UR10 and a Baxter arm on seeded random servo
/// states, each unrelated to the one before (Fig. 3); the same on a servo sequence,
/// consecutive control steps as `lc3sim run` gives them, where the simplex's warm start
/// applies; and the growth of the step cost over synthetic chains of 6 to 48 joints.
/// Used by `lc3sim bench` and `lc3sim report`.

#include <string>
#include <vector>

namespace lc3sim::bench {

/// A chain to time: a built-in robot or a URDF path (with the limits.yaml beside it), cut
/// base → tip (empty base: the URDF's root), and a limits file applied over those limits
/// (lc3sim's or MoveIt's joint_limits.yaml; empty: none).
struct BenchChain {
  std::string key;  ///< the robot's name in the table and bench.json
  std::string robot;
  std::string base;
  std::string tip;
  std::string limits_file;
};

/// UR10 base_link → tool0 and Baxter base → right_hand: the paper's Fig. 3.
std::vector<BenchChain> PaperBenchChains();

struct BenchOptions {
  std::vector<BenchChain> chains = PaperBenchChains();  ///< the robots' rows
  int iterations = 20000;                               ///< timed steps per method
  int states = 256;                                     ///< seeded random states cycled through
  unsigned seed = 1;
  bool growth = true;      ///< also time the synthetic chains
  bool servo = true;       ///< also time the servo sequence
  int servo_segments = 8;  ///< servo sequence: runs from the first random states …
  int servo_steps = 256;   ///< … of this many consecutive control steps each
};

/// Wall time of one controller step [µs].
struct Timing {
  double median_us = 0.0, p99_us = 0.0, mean_us = 0.0, max_us = 0.0;
  /// The spread that the inputs cause (README "Performance"): each state's median over its
  /// samples, then the median and the 99th percentile of those over the states. A host
  /// interruption hits single samples and drops out; a state that costs more every time
  /// stays. Zero where the samples were not taken per state (the growth rows keep them).
  double state_median_us = 0.0, state_p99_us = 0.0;
};

struct MethodTiming {
  std::string robot;  ///< "ur10", "baxter"
  int dof = 0;
  std::string method;  ///< "dls_lu", "dls_svd", "lc3_lu", "lc3_svd", "lc3_lu_simplex", …
  std::string label;   ///< "DLS-LU", …
  Timing timing;       ///< on the random states
  double ratio_to_dls_lu = 0.0;        ///< median / the robot's DLS-LU median
  Timing servo;                        ///< on the servo sequence (zero when not timed)
  double servo_ratio_to_dls_lu = 0.0;  ///< servo median / the robot's DLS-LU servo median
};

struct GrowthTiming {
  int joints = 0;
  std::string method;
  Timing timing;
};

struct BenchResult {
  BenchOptions options;
  std::vector<MethodTiming> methods;  ///< per robot, per method, in table order
  std::vector<GrowthTiming> growth;   ///< per chain length, per method
  bool interrupted = false;           ///< runner::RequestStop() (SIGINT/SIGTERM) ended it early
};

/// Loads and checks `chain` as RunBench() does before timing it (InputError), so that a
/// command can refuse a bad one before it creates any output.
void CheckBenchChain(const BenchChain& chain);

/// Times every method (robots first, then growth). Deterministic inputs; times are not.
/// Throws InputError for a chain that cannot be loaded or whose limits a controller cannot
/// use (naming the ways to give them), before timing anything.
/// A stop request (runner::RequestStop) ends it within a few milliseconds, `interrupted`.
/// The LC³-LU/SVD rows run on lp_solve: call lpsolve::RegisterLpSolveBackend() first
/// (std::invalid_argument otherwise).
BenchResult RunBench(const BenchOptions& options);

/// The method of `robot` named `method`; throws std::out_of_range when it was not timed.
const MethodTiming& Find(const BenchResult& result, const std::string& robot,
                         const std::string& method);

/// The JSON of `lc3sim bench`: {"robots": {"ur10": {"dls_lu": {"median_us": …}, …}, …}, "growth":
/// …}.
std::string BenchJson(const BenchResult& result);

/// The printed tables: one row per robot and method, then the growth table.
std::string BenchTables(const BenchResult& result);

}  // namespace lc3sim::bench
