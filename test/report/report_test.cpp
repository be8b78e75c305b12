// lc3sim report: the statistics over chains and the report command's input checks.
// (The whole report is generated, and checked against results/baseline.json, by the
// README's test command: it takes minutes, too long for a unit test.)
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/report/claims.h"
#include "lc3sim/report/statistics.h"
#include "support/run_command.h"

namespace lc3sim::report {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lc3sim_report_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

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

TEST(ReportCommandTest, AnUnwritableOutputFolderFailsBeforeAnythingRuns) {
  // Run from the repository root, where the report finds scenarios/ and render/.
  const fs::path dir = Fresh("unwritable");
  std::ofstream(dir / "a_file") << "not a folder";
  const auto result =
      test::RunLc3sim("report -o " + (dir / "a_file" / "report").string(), LC3SIM_SOURCE_DIR);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("output folder is not writable"), std::string::npos)
      << result.output;
}

TEST(ReportCommandTest, AMistakeInTheClaimsFileFailsWithItsLineBeforeAnythingRuns) {
  // A copy of the repository's inputs with a claims file whose first claim has a typo.
  const fs::path dir = Fresh("claims_file");
  for (const char* input : {"scenarios", "render"})
    fs::create_directory_symlink(fs::path(LC3SIM_SOURCE_DIR) / input, dir / input);
  fs::create_directories(dir / "report");
  std::ifstream shipped(fs::path(LC3SIM_SOURCE_DIR) / "report" / "claims.yaml");
  std::stringstream text;
  text << shipped.rdbuf();
  std::string claims = text.str();
  const size_t at = claims.find("    statement:");
  ASSERT_NE(at, std::string::npos);
  claims.replace(at, 14, "    statment:");
  std::ofstream(dir / "report" / "claims.yaml") << claims;
  const int line = 1 + static_cast<int>(std::count(claims.begin(), claims.begin() + at, '\n'));

  const auto result = test::RunLc3sim("report -o out", dir.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("report/claims.yaml:" + std::to_string(line) +
                               ": claims[0].statment: unknown key"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "bench.json"));
}

TEST(ReportCommandTest, AnInterruptedReportKeepsTheEarlierOne) {
  const fs::path dir = Fresh("interrupted");
  std::ofstream(dir / "report.md") << "the earlier report\n";
  std::ofstream(dir / "claims.json") << "{}\n";
  // SIGTERM 1.5 s in: while the controllers are timed or the first runs run
  const std::string command = "cd '" + std::string(LC3SIM_SOURCE_DIR) +
                              "' && timeout -s TERM 1.5 " + LC3SIM_EXECUTABLE + " report -o '" +
                              dir.string() + "' > '" + (dir.string() + ".log") + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_NE(status, 0);
  std::ifstream log(dir.string() + ".log");
  std::stringstream output;
  output << log.rdbuf();
  EXPECT_NE(output.str().find("an earlier one in"), std::string::npos) << output.str();
  std::ifstream kept(dir / "report.md");
  std::stringstream text;
  text << kept.rdbuf();
  EXPECT_EQ(text.str(), "the earlier report\n");
  EXPECT_TRUE(fs::exists(dir / "claims.json"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

}  // namespace
}  // namespace lc3sim::report
