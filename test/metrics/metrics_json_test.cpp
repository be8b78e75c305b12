// metrics.json: the metric table, the writer and the validating reader.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/input_error_text.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/metrics/metric_table.h"
#include "lc3sim/metrics/metrics_json.h"

namespace lc3sim::metrics {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFile = "out/run1/metrics.json";

using test::ErrorOf;

// A run with one two-joint chain and a distinct value in every metric.
RunMetrics SampleRun() {
  RunMetrics run;
  run.run = "run1";
  run.scenario = "s";
  run.scenario_file = "scenarios/s.yaml";
  run.variant = "lc3_robust";
  run.engine = "kinematic";
  run.seed = 7;
  run.steps = 100;
  run.sweep = {{"chains[0].task.gains", 2.0}, {"sim.noise.dq", 0.001}};
  run.wall_time_s = 0.25;
  ChainMetrics c;
  c.chain = "arm";
  c.controller = "lc3";
  c.mode = "robust";
  c.variant = "lc3_robust";
  c.task_axes = "position";
  c.dt = 0.001;
  c.joints = {"j1", "j2"};
  c.q_min = {-1.0, -NAN};
  c.q_max = {1.0, NAN};
  c.dq_min = {-2.0, -1.0};  // asymmetric on j2
  c.dq_max = {2.0, 2.5};
  c.ddq_min = {-5.0, -0.5};
  c.ddq_max = {5.0, 5.0};
  c.jerk_max = {400.0, NAN};  // a jerk limit on j1 only
  c.warnings = {"arm.urdf:12: joint[j2].limit.effort: no effort limit"};
  c.final_q = {0.5, -0.25};
  int i = 0;
  for (const MetricDefinition& metric : MetricTable()) {
    const MetricSlot slot = metric.slot(c);
    ++i;
    if (auto* count = std::get_if<std::int64_t*>(&slot)) **count = i;
    if (auto* real = std::get_if<double*>(&slot)) **real = 0.5 * i;
    if (auto* flag = std::get_if<bool*>(&slot)) **flag = true;
  }
  run.chains.push_back(c);
  return run;
}

TEST(MetricTableTest, NamesAndSummaryColumnsAreUniqueAndTimingAndPerJointValuesAreNotGated) {
  std::set<std::string> names, columns;
  for (const MetricDefinition& metric : MetricTable()) {
    EXPECT_TRUE(names.insert(metric.name).second) << metric.name;
    EXPECT_EQ(FindMetric(metric.name), &metric);
    if (metric.summary_column != nullptr) {
      EXPECT_TRUE(columns.insert(metric.summary_column).second) << metric.name;
    }
    if (metric.in_summary_md || metric.total_column != nullptr) {
      EXPECT_NE(metric.summary_column, nullptr) << metric.name;
    }
    // README, "Outputs": summary.csv has every gated flag, count and ratio
    const std::string unit = metric.unit;
    if (metric.gated && (unit == "bool" || unit == "steps" || unit == "-")) {
      EXPECT_NE(metric.summary_column, nullptr) << metric.name;
    }
    const bool timing = std::string(metric.name).rfind("controller_time_us.", 0) == 0;
    // one value per joint: final_q and the per-joint peak ratios
    const bool per_joint = std::string(metric.name) == "final_q" ||
                           std::string(metric.name).rfind("joint_peak_ratio.", 0) == 0;
    EXPECT_EQ(metric.gated, !timing && !per_joint) << metric.name;
    EXPECT_EQ(IsScalar(metric), !per_joint) << metric.name;
  }
  // + joint_peak_ratio.*, tracking.*, jerk.*, lp.direction_blocked and lp.task_priority,
  // effort.* and its joints
  EXPECT_EQ(names.size(), 49u + 7u + 6u + 3u + 2u + 3u);
  // + the tracking columns; the true and command-change groups; the other counts and
  // ratios; settling_time_s; the effort group
  EXPECT_EQ(columns.size(), 19u + 6u + 6u + 12u + 1u + 2u);
  EXPECT_EQ(FindMetric("violations.true"), nullptr);
  EXPECT_EQ(GatedValues(SampleRun().chains[0]).size(), 44u + 6u + 3u + 2u + 2u);
}

TEST(MetricsJsonTest, WritesNestedObjectsAndReadsBackWhatItWrote) {
  const RunMetrics run = SampleRun();
  const std::string text = MetricsJson(run);
  const Json json = Json::parse(text);
  const Json& arm = json["chains"]["arm"];
  EXPECT_TRUE(arm["violations"]["command_change"]["acceleration"].is_number_integer());
  EXPECT_TRUE(arm["convergence_time_s"].is_number_float());
  EXPECT_TRUE(arm["q_min"][1].is_null()) << "a limit that is not finite is written as null";
  // metrics.json's order: the chain's identity and limits, then the table's order
  std::vector<std::string> keys;
  for (const auto& [key, value] : arm.items()) keys.push_back(key);
  const std::vector<std::string> expected = {"controller",
                                             "mode",
                                             "variant",
                                             "task_axes",
                                             "dt",
                                             "joints",
                                             "q_min",
                                             "q_max",
                                             "dq_min",
                                             "dq_max",
                                             "ddq_min",
                                             "ddq_max",
                                             "jerk_max",
                                             "warnings",
                                             "converged",
                                             "convergence_time_s",
                                             "settling_time_s",
                                             "final_position_error_m",
                                             "final_orientation_error_rad",
                                             "final_jacobian_min_singular_value",
                                             "violations",
                                             "max_violation",
                                             "peak_ratio",
                                             "lp",
                                             "invalid_input_steps",
                                             "velocity_fallback_steps",
                                             "path",
                                             "jerk_rms",
                                             "joint_centring",
                                             "jerk",
                                             "effort",
                                             "final_q",
                                             "controller_time_us",
                                             "joint_peak_ratio",
                                             "tracking"};
  EXPECT_EQ(keys, expected);

  const RunMetrics back = ParseMetricsJson(text, kFile);
  EXPECT_EQ(MetricsJson(back), text);
  EXPECT_EQ(back.sweep, run.sweep);
  const ChainMetrics& c = back.chains.at(0);
  EXPECT_EQ(c.commanded.violations.velocity, run.chains[0].commanded.violations.velocity);
  EXPECT_DOUBLE_EQ(c.joint_centring.at_end, run.chains[0].joint_centring.at_end);
  EXPECT_EQ(c.final_q, run.chains[0].final_q);
  EXPECT_EQ(c.warnings, run.chains[0].warnings);
  ASSERT_EQ(c.jerk_max.size(), 2u);
  EXPECT_EQ(c.jerk_max[0], 400.0);
  EXPECT_TRUE(std::isnan(c.jerk_max[1]));
  // the lower limits are recorded, and those of a version before they were read as −max
  EXPECT_EQ(c.dq_min, run.chains[0].dq_min);
  EXPECT_EQ(c.ddq_min, run.chains[0].ddq_min);
  Json older = Json::parse(text);
  older["chains"]["arm"].erase("dq_min");
  older["chains"]["arm"].erase("ddq_min");
  const ChainMetrics symmetric = ParseMetricsJson(older.dump(), kFile).chains.at(0);
  EXPECT_EQ(symmetric.dq_min, (std::vector<double>{-2.0, -2.5}));
  EXPECT_EQ(symmetric.ddq_min, (std::vector<double>{-5.0, -5.0}));
  // a metrics.json of a version before jerk_max was recorded reads as no jerk limit
  older["chains"]["arm"].erase("jerk_max");
  const ChainMetrics old_chain = ParseMetricsJson(older.dump(), kFile).chains.at(0);
  ASSERT_EQ(old_chain.jerk_max.size(), 2u);
  EXPECT_TRUE(std::isnan(old_chain.jerk_max[0]) && std::isnan(old_chain.jerk_max[1]));
  // the effort group round-trips, and a metrics.json of a version before it reads as none
  EXPECT_EQ(c.effort.saturated_steps, run.chains[0].effort.saturated_steps);
  EXPECT_EQ(c.effort.peak_ratio, run.chains[0].effort.peak_ratio);
  EXPECT_GT(c.effort.saturated_steps, 0);
  older["chains"]["arm"].erase("effort");
  older["chains"]["arm"]["joint_peak_ratio"].erase("effort");
  const ChainMetrics before_effort = ParseMetricsJson(older.dump(), kFile).chains.at(0);
  EXPECT_EQ(before_effort.effort.saturated_steps, 0);
  EXPECT_EQ(before_effort.effort.peak_ratio, 0.0);
  EXPECT_TRUE(before_effort.joint_peak_ratio.effort.empty());
  // …but only that group: any other missing metric is still an error
  older["chains"]["arm"]["jerk"].erase("relaxed");
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(older.dump(), kFile);
            }).find("chains.arm.jerk.relaxed: missing"),
            std::string::npos);
}

TEST(MetricsJsonTest, AGridPathMustBeASweepPath) {
  RunMetrics run = SampleRun();
  run.sweep = {{"chains[0].task.gains", 2.0}};
  run.grid_paths = {"chains[0].task.gains"};
  EXPECT_EQ(ParseMetricsJson(MetricsJson(run), kFile).grid_paths, run.grid_paths);
  Json json = Json::parse(MetricsJson(run));
  json["sweep_grid"] = Json::array({"chains[0].task.damping"});
  EXPECT_NE(ErrorOf([&] { ParseMetricsJson(json.dump(), kFile); })
                .find("out/run1/metrics.json: sweep_grid: 'chains[0].task.damping' is not a path "
                      "of `sweep`"),
            std::string::npos);
}

TEST(MetricsJsonTest, AWrongTypeNamesTheFileAndTheFieldPath) {
  Json json = Json::parse(MetricsJson(SampleRun()));
  json["chains"]["arm"]["violations"]["commanded"]["position"] = "x";
  EXPECT_NE(ErrorOf([&] { ParseMetricsJson(json.dump(), kFile); })
                .find("out/run1/metrics.json: chains.arm.violations.commanded.position: expected "
                      "an integer, got \"x\""),
            std::string::npos);
  json = Json::parse(MetricsJson(SampleRun()));
  json["chains"]["arm"]["joints"][1] = 3;
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(json.dump(), kFile);
            }).find("out/run1/metrics.json: chains.arm.joints[1]: expected a string, got 3"),
            std::string::npos);
  json = Json::parse(MetricsJson(SampleRun()));
  json["chains"]["arm"]["lp"]["solves"] = 2.5;
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(json.dump(), kFile);
            }).find("chains.arm.lp.solves: expected an integer, got 2.5"),
            std::string::npos);
  json = Json::parse(MetricsJson(SampleRun()));
  json["seed"] = -1;
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(json.dump(), kFile);
            }).find(": seed: expected an integer in [0, 4294967295], got -1"),
            std::string::npos);
  json = Json::parse(MetricsJson(SampleRun()));
  json["chains"]["arm"]["q_max"].erase(0);
  EXPECT_NE(
      ErrorOf([&] {
        ParseMetricsJson(json.dump(), kFile);
      }).find("out/run1/metrics.json: chains.arm.q_max: expected 2 values, one per joint, got 1"),
      std::string::npos);
}

TEST(MetricsJsonTest, AMissingKeyNamesTheFileAndTheFieldPath) {
  Json json = Json::parse(MetricsJson(SampleRun()));
  json["chains"]["arm"]["path"].erase("max_deviation_m");
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(json.dump(), kFile);
            }).find("out/run1/metrics.json: chains.arm.path.max_deviation_m: missing"),
            std::string::npos);
  json = Json::parse(MetricsJson(SampleRun()));
  json.erase("run");
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(json.dump(), kFile);
            }).find("out/run1/metrics.json: run: missing"),
            std::string::npos);
  json = Json::parse(MetricsJson(SampleRun()));
  json["chains"]["arm"]["violations"] = 0;
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(json.dump(), kFile);
            }).find("out/run1/metrics.json: chains.arm.violations: expected an object, got 0"),
            std::string::npos);
}

TEST(MetricsJsonTest, NestingDeeperThan64LevelsIsRejectedBeforeParsing) {
  const std::string deep = R"({"chains": {"arm": {"final_q": )" + std::string(200000, '[') +
                           std::string(200000, ']') + "}}}";
  const std::string message = ErrorOf([&] { ParseMetricsJson(deep, kFile); });
  EXPECT_NE(message.find("out/run1/metrics.json:1: chains.arm.final_q[0][0]"), std::string::npos)
      << message.substr(0, 300);
  EXPECT_NE(message.find("JSON nested deeper than 64 levels"), std::string::npos)
      << message.substr(0, 300);
  // 64 levels are fine as far as depth goes (the schema then rejects the content)
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_NE(ErrorOf([&] {
              ParseMetricsJson(ok, kFile);
            }).find("out/run1/metrics.json: expected an object, got an array"),
            std::string::npos);
  // brackets inside strings do not count
  Json json = Json::parse(MetricsJson(SampleRun()));
  json["scenario"] = std::string(100, '[');
  EXPECT_EQ(ParseMetricsJson(json.dump(), kFile).scenario, std::string(100, '['));
}

TEST(MetricsJsonTest, MalformedJsonNamesTheFileAndTheLine) {
  std::string text = MetricsJson(SampleRun());
  text.replace(text.find("\"converged\": true"), 17, "\"converged\": tru");
  const std::string message = ErrorOf([&] { ParseMetricsJson(text, kFile); });
  EXPECT_NE(message.find("out/run1/metrics.json:"), std::string::npos) << message;
  EXPECT_NE(message.find(": malformed JSON"), std::string::npos) << message;
  const size_t line = std::stoul(message.substr(std::string(kFile).size() + 1));
  size_t expected_line = 1;
  for (size_t i = 0; i < text.find("\"converged\": tru"); ++i) expected_line += text[i] == '\n';
  EXPECT_EQ(line, expected_line) << message;
  EXPECT_NE(ErrorOf([&] {
              ReadMetricsJson("/no/such/run/metrics.json");
            }).find("/no/such/run/metrics.json: cannot open"),
            std::string::npos);
}

}  // namespace
}  // namespace lc3sim::metrics
