// The statistics of a batch (batch/statistics.h) on synthetic run metrics, against values
// computed by hand: per scenario × variant, per grid-sweep value, statistics.csv and .md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "lc3sim/batch/statistics.h"
#include "lc3sim/common/quantile.h"

namespace lc3sim::batch {
namespace {

// A run's metrics as lc3sim computes them, one chain, with the fields the statistics read.
metrics::RunMetrics MakeRun(const std::string& scenario, const std::string& variant, bool converged,
                            double convergence_time, double deviation,
                            long long actual_position_steps, double overshoot,
                            long long infeasible) {
  metrics::ChainMetrics chain;
  chain.chain = "arm";
  chain.controller = variant == "dls" ? "dls" : "lc3";
  chain.mode = variant == "dls" ? "baseline" : "paper";
  chain.converged = converged;
  chain.convergence_time_s = converged ? convergence_time : std::nan("");
  chain.actual.violations.position = actual_position_steps;
  chain.actual.max_violation.position = overshoot;
  chain.commanded.peak_ratio.acceleration = 1.0;
  chain.lp = {100, infeasible, 0, 0};
  chain.path = {0.3, deviation};
  metrics::RunMetrics run;
  run.run = scenario + "-" + variant;
  run.scenario = scenario;
  run.variant = variant;
  run.engine = "kinematic";
  run.failed = false;
  run.chains.push_back(chain);
  return run;
}

TEST(StatisticsTest, GroupsByScenarioAndVariantAndSummarisesDistributions) {
  std::vector<metrics::RunMetrics> runs;
  for (int i = 0; i < 5; ++i) {
    runs.push_back(MakeRun("s", "lc3_paper", i < 4, 1.0 + i, 0.01 * (i + 1), i == 0 ? 7 : 0,
                           i == 0 ? 0.002 : 0.0, i == 0 ? 3 : 0));
    runs.push_back(MakeRun("s", "dls", true, 0.5, 0.001, 0, 0.0, 0));
  }
  runs.push_back(MakeRun("other", "dls", false, 0.0, 0.5, 0, 0.0, 0));
  const std::vector<GroupStatistics> groups = ComputeStatistics(runs);
  ASSERT_EQ(groups.size(), 3u);
  const GroupStatistics& paper = FindGroup(groups, "s", "lc3_paper");
  EXPECT_EQ(paper.chains, 5u);
  EXPECT_EQ(paper.converged_chains, 4u);
  EXPECT_EQ(paper.convergence_time_s.count, 4u);  // 1, 2, 3, 4 s
  EXPECT_DOUBLE_EQ(paper.convergence_time_s.median, 2.5);
  EXPECT_DOUBLE_EQ(paper.convergence_time_s.p90, 3.7);        // linear between order statistics
  EXPECT_DOUBLE_EQ(paper.path_max_deviation_m.median, 0.03);  // over all five chains
  EXPECT_DOUBLE_EQ(paper.path_max_deviation_m.max, 0.05);
  EXPECT_EQ(paper.actual_position_chains, 1u);
  EXPECT_EQ(paper.actual_position_steps, 7);
  EXPECT_DOUBLE_EQ(paper.max_actual_position_violation_rad.max, 0.002);
  EXPECT_EQ(paper.infeasible_chains, 1u);
  EXPECT_EQ(paper.infeasible_steps, 3);
  EXPECT_EQ(paper.solves, 500);
  EXPECT_EQ(FindGroup(groups, "other", "dls").converged_chains, 0u);
  EXPECT_EQ(FindGroup(groups, "other", "dls").convergence_time_s.count, 0u);
  EXPECT_THROW(FindGroup(groups, "s", "lc3_robust"), std::out_of_range);

  // statistics.csv: a header and one row per group, with as many fields.
  std::istringstream csv(StatisticsCsv(groups));
  std::string header, row;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    EXPECT_EQ(std::count(row.begin(), row.end(), ','),
              std::count(header.begin(), header.end(), ','))
        << row;
  }
  EXPECT_EQ(rows, 3);
}

// With measurement noise the measured groups and the simulated state's differ: each group
// is tallied from its own counts, and statistics.md shows the true ones beside the others.
TEST(StatisticsTest, TheTrueAndCommandChangeGroupsAreTalliedApartFromTheMeasuredOnes) {
  std::vector<metrics::RunMetrics> runs;
  for (int i = 0; i < 3; ++i) {
    metrics::RunMetrics run = MakeRun("noisy", "lc3_robust", true, 2.0, 0.001, 0, 0.0, 0);
    metrics::ChainMetrics& chain = run.chains[0];
    chain.commanded.violations.acceleration = 3900;  // against the noisy measured q̇
    chain.actual.violations.acceleration = 3950;
    chain.true_state.violations.position = i == 0 ? 4 : 0;
    chain.true_state.violations.velocity = i == 1 ? 6 : 0;
    chain.true_state.violations.acceleration = i == 2 ? 5 : 0;
    chain.command_change.violations.acceleration = i == 2 ? 2 : 0;
    chain.effort.saturated_steps = i == 0 ? 0 : 10 * i;  // a weak motor in two runs
    runs.push_back(run);
  }
  const std::vector<GroupStatistics> groups = ComputeStatistics(runs);
  const GroupStatistics& g = FindGroup(groups, "noisy", "lc3_robust");
  EXPECT_EQ(g.commanded_acceleration_chains, 3u);
  EXPECT_EQ(g.commanded_acceleration_steps, 3 * 3900);
  EXPECT_EQ(g.true_position_chains, 1u);
  EXPECT_EQ(g.true_position_steps, 4);
  EXPECT_EQ(g.true_velocity_chains, 1u);
  EXPECT_EQ(g.true_velocity_steps, 6);
  EXPECT_EQ(g.true_acceleration_chains, 1u);
  EXPECT_EQ(g.true_acceleration_steps, 5);
  EXPECT_EQ(g.command_change_acceleration_chains, 1u);
  EXPECT_EQ(g.command_change_acceleration_steps, 2);
  EXPECT_EQ(g.effort_saturated_chains, 2u);
  EXPECT_EQ(g.effort_saturated_steps, 10 + 20);
  const std::string csv = StatisticsCsv(groups);
  EXPECT_NE(csv.find("true_acceleration_steps"), std::string::npos);
  EXPECT_NE(csv.find("command_change_acceleration_chains"), std::string::npos);
  EXPECT_NE(csv.find("effort_saturated_chains"), std::string::npos);
  // cmd acc 3 (11700), actual pos 0 (0), true pos 1 (4), true acc 1 (5), effort 2 (30),
  // LP 0 (0), failed 0
  EXPECT_NE(StatisticsMd(groups).find("| 3 (11700) | 0 (0) | 1 (4) | 1 (5) | 2 (30) | 0 (0) | 0 |"),
            std::string::npos)
      << StatisticsMd(groups);
}

// A run whose chains are pinned to different controllers (Fig. 7: right LC³, left DLS; the
// run has no variant of its own): each chain is summarised with its controller, not
// together with the other (they were: one group "" of both chains).
TEST(StatisticsTest, ChainsPinnedToDifferentControllersAreGroupedByTheirController) {
  metrics::RunMetrics run = MakeRun("mirror", "", true, 3.0, 0.002, 0, 0.0, 0);
  run.chains[0].chain = "right";
  run.chains[0].variant = "lc3_robust";
  metrics::ChainMetrics left = run.chains[0];
  left.chain = "left";
  left.variant = "dls";
  left.controller = "dls";
  left.mode = "baseline";
  left.commanded.peak_ratio.acceleration = 80.0;
  left.commanded.violations.acceleration = 12;
  left.convergence_time_s = 2.0;
  run.chains.push_back(left);
  run.failed = true;  // counted once in each controller's group
  const std::vector<GroupStatistics> groups = ComputeStatistics({run});
  ASSERT_EQ(groups.size(), 2u);
  const GroupStatistics& lc3 = FindGroup(groups, "mirror", "lc3_robust");
  const GroupStatistics& dls = FindGroup(groups, "mirror", "dls");
  EXPECT_EQ(lc3.chains, 1u);
  EXPECT_EQ(dls.chains, 1u);
  EXPECT_EQ(lc3.controller, "lc3");
  EXPECT_EQ(dls.controller, "dls");
  EXPECT_DOUBLE_EQ(lc3.peak_commanded_acceleration_ratio.max, 1.0);
  EXPECT_DOUBLE_EQ(dls.peak_commanded_acceleration_ratio.max, 80.0);
  EXPECT_EQ(lc3.commanded_acceleration_steps, 0);
  EXPECT_EQ(dls.commanded_acceleration_steps, 12);
  EXPECT_DOUBLE_EQ(lc3.convergence_time_s.median, 3.0);
  EXPECT_DOUBLE_EQ(dls.convergence_time_s.median, 2.0);
  EXPECT_EQ(lc3.failed_runs, 1u);
  EXPECT_EQ(dls.failed_runs, 1u);
  EXPECT_THROW(FindGroup(groups, "mirror", ""), std::out_of_range);
}

// A sweep of chains[0].task.damping over 0.01 and 0.1 with two random starts each.
std::vector<metrics::RunMetrics> SweepRuns() {
  std::vector<metrics::RunMetrics> runs;
  const double dampings[] = {0.01, 0.1};
  for (int g = 0; g < 2; ++g) {
    for (int r = 0; r < 2; ++r) {
      for (const char* variant : {"lc3_robust", "dls"}) {
        const bool dls = std::string(variant) == "dls";
        // deviation: 1, 2 mm (robust, damping 0.01); 3, 4 (0.1); DLS ten times that
        const double deviation = (dls ? 10e-3 : 1e-3) * (2 * g + r + 1);
        metrics::RunMetrics run =
            MakeRun("sweep", variant, !(dls && g == 1), 1.0 + r + g, deviation, 0, 0.0, 0);
        run.run = "sweep-g00" + std::to_string(g) + "-r00" + std::to_string(r) + "-" + variant;
        run.chains[0].commanded.peak_ratio.acceleration = dls ? 100.0 * (g + 1) + r : 1.0;
        run.chains[0].commanded.violations.acceleration = dls ? 10 * (r + 1) : 0;
        run.chains[0].commanded.peak_ratio.velocity = 0.5 + 0.1 * r;
        run.sweep = {{"chains[0].start.dq[0]", 0.3 * r - 0.1 * g},
                     {"chains[0].task.damping", dampings[g]}};
        run.grid_paths = {"chains[0].task.damping"};
        runs.push_back(run);
      }
    }
  }
  return runs;
}

TEST(StatisticsTest, OneGroupPerValueOfEachGridSweepPathAndVariant) {
  const std::vector<GroupStatistics> groups = ComputeSweepStatistics(SweepRuns());
  // the random path gives no groups; damping 0.01 then 0.1, each robust then DLS
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[0].sweep_path, "chains[0].task.damping");
  EXPECT_DOUBLE_EQ(groups[0].sweep_value, 0.01);
  EXPECT_EQ(groups[0].variant, "lc3_robust");
  EXPECT_EQ(groups[1].variant, "dls");
  EXPECT_DOUBLE_EQ(groups[2].sweep_value, 0.1);
  const GroupStatistics& dls_low = groups[1];
  const GroupStatistics& dls_high = groups[3];
  EXPECT_EQ(dls_low.chains, 2u);
  EXPECT_EQ(dls_low.converged_chains, 2u);
  EXPECT_EQ(dls_high.converged_chains, 0u);
  // deviations 10 and 20 mm: median 15, p90 10 + 0.9 × 10 = 19
  EXPECT_NEAR(dls_low.path_max_deviation_m.median, 0.015, 1e-15);
  EXPECT_NEAR(dls_low.path_max_deviation_m.p90, 0.019, 1e-15);
  // peaks 200 and 201: median 200.5, max 201
  EXPECT_DOUBLE_EQ(dls_high.peak_commanded_acceleration_ratio.median, 200.5);
  EXPECT_DOUBLE_EQ(dls_high.peak_commanded_acceleration_ratio.max, 201.0);
  // 10 and 20 violating steps in both chains
  EXPECT_EQ(dls_high.commanded_acceleration_chains, 2u);
  EXPECT_EQ(dls_high.commanded_acceleration_steps, 30);
  // robust at damping 0.1: convergence times 2 and 3 s
  EXPECT_DOUBLE_EQ(groups[2].convergence_time_s.median, 2.5);
  EXPECT_DOUBLE_EQ(groups[2].peak_commanded_velocity_ratio.max, 0.6);
}

TEST(StatisticsTest, WholeGroupsAreFoundAndSweepGroupsAreNot) {
  std::vector<GroupStatistics> groups = ComputeSweepStatistics(SweepRuns());
  EXPECT_THROW(FindGroup(groups, "sweep", "dls"), std::out_of_range);
  const std::vector<GroupStatistics> whole = ComputeStatistics(SweepRuns());
  groups.insert(groups.begin(), whole.begin(), whole.end());
  const GroupStatistics& dls = FindGroup(groups, "sweep", "dls");
  EXPECT_TRUE(dls.sweep_path.empty());
  EXPECT_EQ(dls.chains, 4u);
  EXPECT_EQ(dls.converged_chains, 2u);
  EXPECT_DOUBLE_EQ(FindGroupField("converged_percent")->value(dls), 50.0);
}

TEST(StatisticsTest, CsvAndMarkdownHoldTheSweepValueAndTheNumbers) {
  std::vector<GroupStatistics> groups = ComputeStatistics(SweepRuns());
  const std::vector<GroupStatistics> sweep = ComputeSweepStatistics(SweepRuns());
  groups.insert(groups.end(), sweep.begin(), sweep.end());
  std::istringstream csv(StatisticsCsv(groups));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(
      header.rfind("scenario,variant,controller,mode,engine,sweep_path,sweep_value,chains,", 0), 0u)
      << header;
  std::vector<std::string> rows;
  while (std::getline(csv, row)) rows.push_back(row);
  ASSERT_EQ(rows.size(), 6u);
  EXPECT_EQ(rows[0].rfind("sweep,lc3_robust,lc3,paper,kinematic,,,4,", 0), 0u) << rows[0];
  EXPECT_EQ(rows[5].rfind("sweep,dls,dls,baseline,kinematic,chains[0].task.damping,0.1,2,", 0), 0u)
      << rows[5];
  const std::string md = StatisticsMd(groups);
  EXPECT_NE(md.find("## sweep"), std::string::npos);
  EXPECT_NE(md.find("### by `chains[0].task.damping`"), std::string::npos);
  // DLS at damping 0.1: 0 % converged, deviation median 35 mm (p90 39), peaks 200.5 (201)
  EXPECT_NE(md.find("| 0.1 | dls | 2 | 0% | — | 35 (39) mm | 200.5 (201) |"), std::string::npos)
      << md;
}

// The one quantile the statistics, the comparison boxes and the replay's period use,
// against values computed by hand: position p·(n − 1), linear between its neighbours.
TEST(QuantileTest, IsLinearBetweenTheOrderStatistics) {
  const std::vector<double> four{1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(QuantileOfSorted(four, 0.5), 2.5);         // position 1.5
  EXPECT_EQ(QuantileOfSorted(four, 0.25), 1.75);       // position 0.75
  EXPECT_DOUBLE_EQ(QuantileOfSorted(four, 0.9), 3.7);  // position 2.7
  EXPECT_EQ(QuantileOfSorted(four, 0.0), 1.0);
  EXPECT_EQ(QuantileOfSorted(four, 1.0), 4.0);
  EXPECT_EQ(QuantileOfSorted({5.0}, 0.9), 5.0);
  EXPECT_EQ(QuantileOfSorted({1.0, 2.0, 10.0}, 0.5), 2.0);  // an odd count: the middle value
}

}  // namespace
}  // namespace lc3sim::batch
