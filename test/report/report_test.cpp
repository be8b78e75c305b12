// lc3sim report: the statistics over chains, the claims file and its regression gate.
// (The whole report is generated, and checked against results/baseline.json, by the
// README's test command: it takes minutes, too long for a unit test.)
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/metrics/batch.h"
#include "lc3sim/report/claims.h"
#include "lc3sim/report/statistics.h"
#include "support/run_command.h"

namespace lc3sim::report {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path Fresh(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("lc3sim_report_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A metrics.json as lc3sim writes it, one chain, with the fields the statistics read.
Json RunMetrics(const std::string& scenario, const std::string& variant, bool converged, double convergence_time,
         double deviation, long long actual_position_steps, double overshoot, long long infeasible) {
  Json chain;
  chain["controller"] = variant == "dls" ? "dls" : "lc3";
  chain["mode"] = variant == "dls" ? "baseline" : "paper";
  chain["converged"] = converged;
  chain["convergence_time_s"] = converged ? Json(convergence_time) : Json(nullptr);
  for (const char* kind : {"commanded", "actual"}) {
    for (const char* limit : {"position", "velocity", "acceleration"}) {
      chain["violations"][kind][limit] = 0;
      chain["max_violation"][kind][limit] = 0.0;
    }
  }
  chain["violations"]["actual"]["position"] = actual_position_steps;
  chain["max_violation"]["actual"]["position"] = overshoot;
  chain["peak_ratio"]["commanded"]["acceleration"] = 1.0;
  chain["lp"] = {{"solves", 100}, {"infeasible", infeasible}, {"recovered", 0}};
  chain["path"] = {{"length_m", 0.3}, {"max_deviation_m", deviation}};
  Json run;
  run["run"] = scenario + "-" + variant;
  run["scenario"] = scenario;
  run["variant"] = variant;
  run["engine"] = "kinematic";
  run["failed"] = false;
  run["chains"]["arm"] = chain;
  return run;
}

TEST(StatisticsTest, GroupsByScenarioAndVariantAndSummarisesDistributions) {
  std::vector<Json> runs;
  for (int i = 0; i < 5; ++i) {
    runs.push_back(RunMetrics("s", "lc3_paper", i < 4, 1.0 + i, 0.01 * (i + 1), i == 0 ? 7 : 0, i == 0 ? 0.002 : 0.0, i == 0 ? 3 : 0));
    runs.push_back(RunMetrics("s", "dls", true, 0.5, 0.001, 0, 0.0, 0));
  }
  runs.push_back(RunMetrics("other", "dls", false, 0.0, 0.5, 0, 0.0, 0));
  const std::vector<GroupStatistics> groups = ComputeStatistics(runs);
  ASSERT_EQ(groups.size(), 3u);
  const GroupStatistics& paper = FindGroup(groups, "s", "lc3_paper");
  EXPECT_EQ(paper.chains, 5u);
  EXPECT_EQ(paper.converged_chains, 4u);
  EXPECT_EQ(paper.convergence_time_s.count, 4u);            // 1, 2, 3, 4 s
  EXPECT_DOUBLE_EQ(paper.convergence_time_s.median, 2.5);
  EXPECT_DOUBLE_EQ(paper.convergence_time_s.p90, 3.7);      // linear between order statistics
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
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), std::count(header.begin(), header.end(), ',')) << row;
  }
  EXPECT_EQ(rows, 3);
}

void WriteClaims(const fs::path& dir, const std::vector<Claim>& claims) {
  std::ofstream(dir / "claims.json") << ClaimsJson(claims);
}

// The gate: a claim's verdict must not flip and its value must stay within its tolerance.
TEST(ClaimsGateTest, AVerdictThatFlipsOrAValueThatMovesIsARegression) {
  const fs::path dir = Fresh("gate");
  const fs::path baseline = dir / "baseline.json";
  std::ofstream(baseline) << R"({"tolerances": {"default": {"abs": 0, "rel": 0}}, "runs": {"kept": {"failed": false, "chains": {}}}})";
  Claim a{"a", "paper", "A holds", "numbers", "a number", 1.0, true, 0.1, 0.0};
  Claim b{"b", "SPEC", "B holds", "numbers", "a count", 5.0, false, 0.0, 0.0};
  WriteClaims(dir, {a, b});
  metrics::UpdateBaseline(dir.string(), baseline.string());
  const Json written = Json::parse(std::ifstream(baseline));
  EXPECT_TRUE(written["runs"].contains("kept")) << "updating the claims keeps the runs";
  EXPECT_DOUBLE_EQ(written["claims"]["a"]["abs"].get<double>(), 0.1);

  metrics::CheckResult same = metrics::CheckAgainstBaseline(dir.string(), baseline.string());
  EXPECT_FALSE(same.regression());
  EXPECT_EQ(same.compared, 2);

  a.value = 1.05;  // within ±0.1
  WriteClaims(dir, {a, b});
  EXPECT_FALSE(metrics::CheckAgainstBaseline(dir.string(), baseline.string()).regression());

  a.value = 1.2;
  WriteClaims(dir, {a, b});
  metrics::CheckResult moved = metrics::CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(moved.moved.size(), 1u);
  EXPECT_NE(moved.moved[0].find("claim a: value 1 → 1.2"), std::string::npos) << moved.moved[0];

  a.value = 1.0;
  b.reproduced = true;
  WriteClaims(dir, {a, b});
  metrics::CheckResult flipped = metrics::CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(flipped.moved.size(), 1u);
  EXPECT_NE(flipped.moved[0].find("claim b: not reproduced → reproduced"), std::string::npos) << flipped.moved[0];

  WriteClaims(dir, {a});
  metrics::CheckResult missing = metrics::CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(missing.missing.size(), 1u);
  EXPECT_TRUE(missing.regression());

  Claim c{"c", "paper", "C holds", "numbers", "new", 2.0, true, 0.0, 0.0};
  WriteClaims(dir, {a, b, c});
  metrics::CheckResult added = metrics::CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(added.added.size(), 1u);
  EXPECT_EQ(added.added[0], "claim c");
}

TEST(ClaimsGateTest, TheCommandExitsThreeOnARegressionAndTwoOnAFolderThatIsNeither) {
  const fs::path dir = Fresh("command");
  const fs::path baseline = dir / "baseline.json";
  WriteClaims(dir, {Claim{"a", "paper", "A holds", "numbers", "a number", 1.0, true, 0.0, 0.0}});
  ASSERT_EQ(test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string() + " --update").exit_code, 0);
  EXPECT_EQ(test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string()).exit_code, 0);
  WriteClaims(dir, {Claim{"a", "paper", "A holds", "numbers", "a number", 1.0, false, 0.0, 0.0}});
  const auto flipped = test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string());
  EXPECT_EQ(flipped.exit_code, 3) << flipped.output;
  EXPECT_NE(flipped.output.find("REGRESSION"), std::string::npos);
  const fs::path empty = Fresh("neither");
  const auto neither = test::RunLc3sim("check " + empty.string() + " --baseline " + baseline.string());
  EXPECT_EQ(neither.exit_code, 2) << neither.output;
  EXPECT_NE(neither.output.find("neither a batch folder"), std::string::npos) << neither.output;
}

TEST(ReportCommandTest, AnUnwritableOutputFolderFailsBeforeAnythingRuns) {
  // Run from the repository root, where the report finds scenarios/ and render/.
  const fs::path dir = Fresh("unwritable");
  std::ofstream(dir / "a_file") << "not a folder";
  const auto result = test::RunLc3sim("report -o " + (dir / "a_file" / "report").string(), LC3SIM_SOURCE_DIR);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("output folder is not writable"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace lc3sim::report
