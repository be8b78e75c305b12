// The shipped batch (scenarios/*.yaml) re-run through the whole loop, held to the traces
// the Bullet engine produced when test/sim/data/shipped_batch_traces.txt was recorded:
// every 1000th step's measured q and q̇ of every chain of every Bullet run, and its last
// step. It guards the engine's results against any change beyond round-off (restructuring
// the multibodies, the stepping path, Bullet's solver settings).
//
// By default a fixed sample of the runs is re-run (every run of the unswept scenarios and
// every 10th run of each sweep: UR10 and Baxter with both arms, every controller);
// LC3SIM_TRACE_TEST_ALL_RUNS=1 re-runs all of them (LC3SIM_TRACE_TEST_VERBOSE=1 prints
// each run's largest difference). To record the reference anew (after an
// intended change of the results, e.g. of a controller), run this test with
// LC3SIM_RECORD_TRACE_REFERENCE=<file>; it writes every run there instead of comparing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/scenario.h"
#include "support/test_paths.h"

namespace lc3sim {
namespace {

constexpr long kStride = 1000;        // steps between two recorded samples
constexpr double kTolerance = 1e-12;  // on q [rad] and q̇ [rad/s]
constexpr int kSweepSampling = 10;    // every 10th run of a sweep, unless all runs

std::string ReferencePath() {
  return test::SourceDir() + "/test/sim/data/shipped_batch_traces.txt";
}

// One recorded sample: q then q̇ of one chain at one step.
struct Sample {
  std::string run, chain;
  long step = 0;
  std::vector<double> values;  // (2 n)
};

// The runs of every shipped scenario, in file order, each file's runs in id order.
std::vector<scenario::RunSpec> ShippedRuns() {
  std::vector<scenario::RunSpec> runs;
  for (const std::string& file :
       scenario::CollectScenarioFiles({test::SourceDir() + "/scenarios"})) {
    for (scenario::RunSpec& run : scenario::LoadRuns(file)) runs.push_back(std::move(run));
  }
  return runs;
}

// The samples of one run: steps 0, kStride, 2 kStride, … and the last one.
std::vector<Sample> SamplesOf(const runner::RunRecord& record) {
  std::vector<Sample> samples;
  const long steps = static_cast<long>(record.t.size());
  for (const runner::ChainRecord& chain : record.chains) {
    const int n = chain.dof;
    for (long k = 0; k < steps; ++k) {
      if (k % kStride != 0 && k != steps - 1) continue;
      Sample sample{record.id, chain.name, k, {}};
      for (int i = 0; i < n; ++i) sample.values.push_back(chain.q[k * n + i]);
      for (int i = 0; i < n; ++i) sample.values.push_back(chain.dq[k * n + i]);
      samples.push_back(std::move(sample));
    }
  }
  return samples;
}

// "<run> <chain> <step> <q…> <q̇…>" per line, '#' comments; %.17g, exact on reading back.
std::map<std::string, std::vector<Sample>> ReadReference(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, std::vector<Sample>> samples;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Sample sample;
    fields >> sample.run >> sample.chain >> sample.step;
    for (double value = 0.0; fields >> value;) sample.values.push_back(value);
    samples[sample.run].push_back(std::move(sample));
  }
  return samples;
}

void WriteReference(const std::string& path, const std::vector<scenario::RunSpec>& runs) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  ASSERT_NE(file, nullptr) << "cannot write " << path;
  std::fprintf(
      file,
      "# Measured q [rad] then dq [rad/s] of every chain, every %ld steps and at the last\n"
      "# step, of every Bullet run of scenarios/*.yaml; read by shipped_batch_trace_test.cpp.\n"
      "# <run> <chain> <step> <q...> <dq...>\n",
      kStride);
  for (const scenario::RunSpec& run : runs) {
    if (run.scenario.sim.engine != sim::EngineKind::kBullet) continue;
    const runner::RunRecord record = runner::ExecuteRun(run);
    ASSERT_FALSE(record.failed) << run.id << ": " << record.failure;
    for (const Sample& sample : SamplesOf(record)) {
      std::fprintf(file, "%s %s %ld", sample.run.c_str(), sample.chain.c_str(), sample.step);
      for (double value : sample.values) std::fprintf(file, " %.17g", value);
      std::fprintf(file, "\n");
    }
  }
  ASSERT_EQ(std::fclose(file), 0);
}

bool AllRuns() {
  const char* all = std::getenv("LC3SIM_TRACE_TEST_ALL_RUNS");
  return all != nullptr && std::string(all) == "1";
}

TEST(ShippedBatchTraceTest, BulletRunsReproduceTheRecordedTracesWithin1e12) {
  const std::vector<scenario::RunSpec> runs = ShippedRuns();
  if (const char* record = std::getenv("LC3SIM_RECORD_TRACE_REFERENCE");
      record != nullptr && *record) {
    WriteReference(record, runs);
    GTEST_SKIP() << "recorded the reference to " << record << "; nothing compared";
  }
  const auto reference = ReadReference(ReferencePath());
  ASSERT_FALSE(reference.empty()) << "no reference in " << ReferencePath();

  // every Bullet run of the batch has a reference and every reference a run
  std::map<std::string, const scenario::RunSpec*> bullet_runs;
  for (const scenario::RunSpec& run : runs) {
    if (run.scenario.sim.engine == sim::EngineKind::kBullet) bullet_runs[run.id] = &run;
  }
  for (const auto& [id, run] : bullet_runs) {
    EXPECT_EQ(reference.count(id), 1u)
        << id << " has no reference: record it anew (see the file comment)";
  }
  for (const auto& [id, samples] : reference) {
    EXPECT_EQ(bullet_runs.count(id), 1u) << id << " is in the reference but not in the batch";
  }

  int compared = 0, robots_seen[2] = {0, 0};  // UR10 runs, Baxter runs with two chains
  int sweep_index = 0;
  double worst = 0.0;
  for (const auto& [id, run] : bullet_runs) {
    const bool swept = !run->sweep_values.empty();
    if (swept && !AllRuns() && sweep_index++ % kSweepSampling != 0) continue;
    if (reference.count(id) == 0) continue;
    const runner::RunRecord record = runner::ExecuteRun(*run);
    ASSERT_FALSE(record.failed) << id << ": " << record.failure;
    const std::vector<Sample> samples = SamplesOf(record);
    const std::vector<Sample>& expected = reference.at(id);
    ASSERT_EQ(samples.size(), expected.size()) << id << ": another number of steps or chains";
    double run_worst = 0.0;
    for (size_t s = 0; s < samples.size(); ++s) {
      ASSERT_EQ(samples[s].chain, expected[s].chain) << id;
      ASSERT_EQ(samples[s].step, expected[s].step) << id;
      ASSERT_EQ(samples[s].values.size(), expected[s].values.size()) << id;
      for (size_t i = 0; i < samples[s].values.size(); ++i) {
        run_worst = std::max(run_worst, std::abs(samples[s].values[i] - expected[s].values[i]));
      }
    }
    EXPECT_LE(run_worst, kTolerance) << id << ": q or dq moved by " << run_worst;
    if (std::getenv("LC3SIM_TRACE_TEST_VERBOSE")) std::printf("%s %.3g\n", id.c_str(), run_worst);
    worst = std::max(worst, run_worst);
    ++compared;
    const std::string& model = run->scenario.robots.front().model;
    if (model == "ur10") ++robots_seen[0];
    if (model == "baxter" && record.chains.size() == 2) ++robots_seen[1];
  }
  std::printf("compared %d runs (of %zu), largest difference %.3g\n", compared, bullet_runs.size(),
              worst);
  EXPECT_GT(robots_seen[0], 0) << "no UR10 run compared";
  EXPECT_GT(robots_seen[1], 0) << "no Baxter run with both arms compared";
}

}  // namespace
}  // namespace lc3sim
