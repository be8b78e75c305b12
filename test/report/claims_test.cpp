// The claims of lc3sim report: each evaluator on small hand-built evidence, the claims
// file's reader and its errors, a claim evaluated and written from its template, and the
// shipped report/claims.yaml.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lc3sim/common/input_error.h"
#include "lc3sim/report/claim_definition.h"
#include "lc3sim/report/claims.h"

namespace lc3sim::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kFile = "claims.yaml";

const metrics::MetricDefinition* M(const char* name) { return metrics::FindMetric(name); }

metrics::ChainMetrics Chain(const std::string& name, double peak, double settling,
                            std::vector<double> final_q, double centring) {
  metrics::ChainMetrics c;
  c.chain = name;
  c.commanded.peak_ratio.acceleration = peak;
  c.settling_time_s = settling;
  c.final_q = std::move(final_q);
  c.joint_centring.at_end = centring;
  return c;
}

void AddRun(Evidence& evidence, const std::string& id, std::vector<metrics::ChainMetrics> chains,
            bool failed = false) {
  metrics::RunMetrics run;
  run.run = id;
  run.failed = failed;
  run.chains = std::move(chains);
  evidence.runs[id] = run;
}

GroupStatistics Group(const std::string& scenario, const std::string& variant, size_t chains,
                      double median_deviation) {
  GroupStatistics g;
  g.scenario = scenario;
  g.variant = variant;
  g.chains = chains;
  g.commanded_acceleration_chains = chains / 2;
  g.path_max_deviation_m.median = median_deviation;
  return g;
}

bench::MethodTiming Timing(const std::string& robot, const std::string& method, double p99,
                           double ratio) {
  bench::MethodTiming m;
  m.robot = robot;
  m.method = method;
  m.label = method + "-label";
  m.timing.p99_us = p99;
  m.ratio_to_dls_lu = ratio;
  return m;
}

// Two figure-like run prefixes a and b, each with an lc3 and a dls run of chain arm; three
// groups; four timings; the settings of one run.
Evidence SmallEvidence() {
  Evidence e;
  AddRun(e, "a-lc3", {Chain("arm", 0.8, 2.0, {0.1, 0.2}, 0.2)});
  AddRun(e, "a-dls", {Chain("arm", 40.0, 1.6, {0.1, 0.5}, 0.4)});
  AddRun(e, "b-lc3", {Chain("arm", 1.0, 3.0, {0.05, -0.01}, 0.4)});
  AddRun(e, "b-dls", {Chain("arm", 25.0, 3.0, {0.0, 0.0}, 0.6)});
  e.runs["a-lc3"].chains[0].lp.infeasible = 3;
  e.runs["a-lc3"].chains[0].true_state.violations.position = 2;
  e.runs["b-lc3"].chains[0].lp.infeasible = 4;
  e.groups = {Group("s1", "v", 4, 0.01), Group("s2", "v", 6, 0.03), Group("s1", "w", 14, 0.04),
              Group("s2", "w", 1, 0.02)};
  e.bench.methods = {Timing("r1", "m1", 10.0, 1.0), Timing("r1", "m2", 30.0, 20.0),
                     Timing("r2", "m1", 30.0, 1.0), Timing("r1", "m3", 100.0, 3.0)};
  e.settings["a-lc3"] = {{"sim.duration", 8.0}, {"sim.noise.q", 0.0005}};
  return e;
}

TEST(EvaluatorTest, ChainReduceFoldsAMetricOverChainsAndVariants) {
  const Evidence e = SmallEvidence();
  const std::vector<ChainRef> chains = {{"a", "arm"}, {"b", "arm"}};
  const auto peak = M("peak_ratio.commanded.acceleration");
  Evaluation max = Evaluate(ChainReduce{chains, {"lc3"}, {{peak}}, Reduction::kMax}, e);
  EXPECT_DOUBLE_EQ(max.value, 1.0);
  ASSERT_EQ(max.items.size(), 2u);
  EXPECT_EQ(max.items[0].prefix, "a");
  EXPECT_EQ(max.items[0].variant, "lc3");
  EXPECT_DOUBLE_EQ(max.items[0].value, 0.8);
  EXPECT_DOUBLE_EQ(max.numbers.at("failed_runs"), 0.0);
  EXPECT_DOUBLE_EQ(Evaluate(ChainReduce{chains, {"dls"}, {{peak}}, Reduction::kMin}, e).value, 25);
  EXPECT_DOUBLE_EQ(Evaluate(ChainReduce{chains, {"lc3"}, {{peak}}, Reduction::kMean}, e).value,
                   0.9);
  // Per variant its own metric; a list of metrics is summed per item: (3 + 2) + (4 + 0).
  const Evaluation mixed = Evaluate(
      ChainReduce{chains, {"lc3", "dls"}, {{peak}, {M("settling_time_s")}}, Reduction::kMax}, e);
  EXPECT_DOUBLE_EQ(mixed.value, 3.0);  // b-dls settling time
  EXPECT_EQ(mixed.items.size(), 4u);
  const Evaluation sum = Evaluate(
      ChainReduce{
          chains, {"lc3"}, {{M("lp.infeasible"), M("violations.true.position")}}, Reduction::kSum},
      e);
  EXPECT_DOUBLE_EQ(sum.value, 9.0);
}

TEST(EvaluatorTest, ChainReduceSkipsNaNAndCountsFailedRuns) {
  Evidence e = SmallEvidence();
  e.runs["a-lc3"].chains[0].convergence_time_s = 1.5;  // b-lc3 never converged: NaN
  e.runs["b-lc3"].failed = true;
  const ChainReduce call{
      {{"a", "arm"}, {"b", "arm"}}, {"lc3"}, {{M("convergence_time_s")}}, Reduction::kMax};
  const Evaluation result = Evaluate(call, e);
  EXPECT_DOUBLE_EQ(result.value, 1.5);
  EXPECT_DOUBLE_EQ(result.numbers.at("failed_runs"), 1.0);
  ChainReduce none = call;
  none.chains = {{"b", "arm"}};
  EXPECT_TRUE(std::isnan(Evaluate(none, e).value));
}

TEST(EvaluatorTest, ChainRatioDividesTwoVariantsPerChain) {
  const Evidence e = SmallEvidence();
  const ChainRatio call{{{"a", "arm"}, {"b", "arm"}},
                        {"lc3", M("settling_time_s")},
                        {"dls", M("settling_time_s")},
                        Reduction::kMax};
  const Evaluation result = Evaluate(call, e);
  EXPECT_DOUBLE_EQ(result.value, 1.25);  // a: 2.0 / 1.6; b: 3.0 / 3.0
  ASSERT_EQ(result.items.size(), 2u);
  EXPECT_DOUBLE_EQ(result.items[1].value, 1.0);
  ChainRatio least = call;
  least.reduce = Reduction::kMin;
  EXPECT_DOUBLE_EQ(Evaluate(least, e).value, 1.0);
}

TEST(EvaluatorTest, ConfigurationDifferenceIsTheLargestJointDifference) {
  const Evaluation result = Evaluate(
      ConfigurationDifference{{{"a", "arm"}, {"b", "arm"}}, "lc3", "dls"}, SmallEvidence());
  EXPECT_DOUBLE_EQ(result.value, 0.3);  // a: |0.2 − 0.5|; b: |0.05 − 0| = 0.05
  EXPECT_DOUBLE_EQ(result.items[1].value, 0.05);
}

TEST(EvaluatorTest, MeanDifferenceGivesBothMeansAndTheReduction) {
  const Evaluation result = Evaluate(
      MeanDifference{{{"a", "arm"}, {"b", "arm"}}, M("joint_centring.final"), "lc3", "dls"},
      SmallEvidence());
  EXPECT_DOUBLE_EQ(result.numbers.at("mean"), 0.3);           // (0.2 + 0.4) / 2
  EXPECT_DOUBLE_EQ(result.numbers.at("baseline_mean"), 0.5);  // (0.4 + 0.6) / 2
  EXPECT_DOUBLE_EQ(result.value, 0.3 - 0.5);
  EXPECT_DOUBLE_EQ(result.numbers.at("reduction"), (0.5 - 0.3) / 0.5);
}

TEST(EvaluatorTest, GroupSumAddsAColumnOverScenariosThatHaveTheVariant) {
  const Evidence e = SmallEvidence();
  EXPECT_DOUBLE_EQ(Evaluate(GroupSum{{"s1", "s2", "s3"}, "v", FindGroupField("chains")}, e).value,
                   10.0);
  EXPECT_DOUBLE_EQ(
      Evaluate(GroupSum{{"s1", "s2"}, "w", FindGroupField("commanded_acceleration_chains")}, e)
          .value,
      7.0);  // 14 / 2 + 1 / 2
  EXPECT_DOUBLE_EQ(Evaluate(GroupSum{{"s3"}, "v", FindGroupField("chains")}, e).value, 0.0);
}

TEST(EvaluatorTest, GroupRatioDividesTwoVariantsPerScenario) {
  const Evidence e = SmallEvidence();
  const GroupRatio call{
      {"s1", "s2"}, "v", "w", FindGroupField("path_deviation_median_m"), Reduction::kMax};
  const Evaluation result = Evaluate(call, e);
  EXPECT_DOUBLE_EQ(result.value, 1.5);  // s1: 0.01 / 0.04; s2: 0.03 / 0.02
  ASSERT_EQ(result.items.size(), 2u);
  EXPECT_EQ(result.items[0].prefix, "s1");
  EXPECT_DOUBLE_EQ(result.items[0].value, 0.25);
  GroupRatio missing = call;
  missing.scenarios = {"s3"};
  EXPECT_THROW(Evaluate(missing, e), std::out_of_range);
}

TEST(EvaluatorTest, BenchEvaluatorsReadTheTimings) {
  const Evidence e = SmallEvidence();
  EXPECT_DOUBLE_EQ(Evaluate(BenchRatio{"r1", "m2"}, e).value, 20.0);
  EXPECT_THROW(Evaluate(BenchRatio{"r2", "m2"}, e), std::out_of_range);
  // m3 is not asked for; of the two 30 µs, the first is named.
  const Evaluation slowest = Evaluate(BenchMaxP99{{"m1", "m2"}}, e);
  EXPECT_DOUBLE_EQ(slowest.value, 30.0);
  EXPECT_EQ(slowest.texts.at("slowest"), "r1 m2-label");
  EXPECT_THROW(Evaluate(BenchMaxP99{{"m9"}}, e), std::out_of_range);
}

TEST(EvaluatorTest, AMissingRunOrChainIsNamed) {
  const Evidence e = SmallEvidence();
  const auto peak = M("peak_ratio.commanded.acceleration");
  try {
    Evaluate(ChainReduce{{{"c", "arm"}}, {"lc3"}, {{peak}}, Reduction::kMax}, e);
    FAIL() << "no error";
  } catch (const std::out_of_range& error) {
    EXPECT_NE(std::string(error.what()).find("'c-lc3'"), std::string::npos) << error.what();
  }
  EXPECT_THROW(Evaluate(ChainReduce{{{"a", "leg"}}, {"lc3"}, {{peak}}, Reduction::kMax}, e),
               std::out_of_range);
}

// One claim using most of the file's features.
const char* const kClaim = R"yaml(sets:
  pair: [a/arm, b/arm]
claims:
  - id: test.ramp
    source: docs/claims.md
    statement: "LC³ stays within {limit}× the limit"
    metric: largest peak / limit
    evaluator: chain_reduce
    parameters: {chains: pair, variants: [lc3], metric: peak_ratio.commanded.acceleration,
                 reduce: max}
    also:
      spike:
        evaluator: chain_reduce
        parameters: {chains: pair, variants: [dls], metric: peak_ratio.commanded.acceleration,
                     reduce: min}
    thresholds: {limit: 1.0, spike_at_least: 10}
    reproduced_when: [value <= limit, spike > spike_at_least, spike > 20 * value]
    tolerance: {abs: 1.0e-6, rel: 0}
    evidence: >-
      {items}; DLS {spike:.0f}×; {run a-lc3/arm/lp.infeasible} infeasible;
      {setting a-lc3/sim.duration} s, σ_q {setting a-lc3/sim.noise.q|mrad} mrad;
      {group s1/w/path_deviation_median_m|mm:.1f} mm; {bench r1/m2/ratio_to_dls_lu:.1f}×;
      {value|percent:.0f}%
    item: "{scenario}/{chain} {variant} {value:.2f} ({lp.infeasible}, {dls.settling_time_s:.1f} s)"
    separator: " | "
)yaml";

TEST(ClaimTest, AClaimIsEvaluatedAndItsTextFilledIn) {
  const std::vector<ClaimDefinition> definitions = ParseClaimDefinitions(kClaim, kFile);
  ASSERT_EQ(definitions.size(), 1u);
  EXPECT_STREQ(EvaluatorName(definitions[0].evaluator), "chain_reduce");
  Evidence e = SmallEvidence();
  const Claim claim = EvaluateClaim(definitions[0], e);
  EXPECT_EQ(claim.id, "test.ramp");
  EXPECT_EQ(claim.source, "docs/claims.md");
  EXPECT_EQ(claim.statement, "LC³ stays within 1× the limit");
  EXPECT_DOUBLE_EQ(claim.value, 1.0);
  EXPECT_TRUE(claim.reproduced);  // 1.0 ≤ 1; 25 > 10; 25 > 20
  EXPECT_DOUBLE_EQ(claim.abs_tolerance, 1e-6);
  EXPECT_EQ(claim.evidence,
            "a/arm lc3 0.80 (3, 1.6 s) | b/arm lc3 1.00 (4, 3.0 s); DLS 25×; 3 infeasible; 8 s, "
            "σ_q 0.5 mrad; 40.0 mm; 20.0×; 100%");
  // Each condition can fail the verdict.
  e.runs["b-lc3"].chains[0].commanded.peak_ratio.acceleration = 1.01;
  EXPECT_FALSE(EvaluateClaim(definitions[0], e).reproduced);
  e = SmallEvidence();
  e.runs["b-dls"].chains[0].commanded.peak_ratio.acceleration = 19.0;  // > 10 but < 20 × 1.0
  EXPECT_FALSE(EvaluateClaim(definitions[0], e).reproduced);
  e = SmallEvidence();
  e.settings.clear();
  EXPECT_THROW(EvaluateClaim(definitions[0], e), std::out_of_range);
}

// The error of parsing kClaim with `from` replaced by `to` (once).
InputError ErrorWith(const std::string& from, const std::string& to) {
  std::string text = kClaim;
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  try {
    ParseClaimDefinitions(text, kFile);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no error for " << to;
  return InputError("", 0, "", "");
}

TEST(ClaimsFileTest, AnUnknownKeyNamesTheFileTheLineAndTheField) {
  const InputError error = ErrorWith("    source:", "    sources: x\n    source:");
  EXPECT_EQ(error.file(), kFile);
  EXPECT_EQ(error.line(), 5);
  EXPECT_EQ(error.field(), "claims[0].sources");
  EXPECT_NE(error.problem().find("unknown key"), std::string::npos) << error.what();
}

TEST(ClaimsFileTest, AnUnknownEvaluatorIsAnErrorListingTheKnownOnes) {
  const InputError error = ErrorWith("evaluator: chain_reduce\n    parameters",
                                     "evaluator: chain_maximum\n    parameters");
  EXPECT_EQ(error.line(), 8);
  EXPECT_EQ(error.field(), "claims[0].evaluator");
  EXPECT_NE(error.problem().find("unknown evaluator 'chain_maximum'"), std::string::npos);
  EXPECT_NE(error.problem().find("group_ratio"), std::string::npos) << error.what();
}

TEST(ClaimsFileTest, AWrongTypeNamesTheField) {
  InputError error = ErrorWith("reduce: max}", "reduce: [max]}");
  EXPECT_EQ(error.line(), 10);
  EXPECT_EQ(error.field(), "claims[0].parameters.reduce");
  EXPECT_NE(error.problem().find("expected a non-empty string"), std::string::npos);
  error = ErrorWith("limit: 1.0", "limit: one");
  EXPECT_EQ(error.line(), 16);
  EXPECT_EQ(error.field(), "claims[0].thresholds.limit");
  error = ErrorWith("reduce: max}", "reduce: largest}");
  EXPECT_NE(error.problem().find("expected max, min, sum or mean"), std::string::npos);
}

TEST(ClaimsFileTest, UnknownMetricsColumnsSetsAndParametersAreErrors) {
  InputError error =
      ErrorWith("metric: peak_ratio.commanded.acceleration,\n                 reduce",
                "metric: peak_ratio.commanded.jerk,\n                 reduce");
  EXPECT_EQ(error.field(), "claims[0].parameters.metric");
  EXPECT_NE(error.problem().find("not a scalar metric"), std::string::npos) << error.what();
  error = ErrorWith("metric: peak_ratio.commanded.acceleration,\n                 reduce",
                    "metric: final_q,\n                 reduce");  // per joint
  EXPECT_EQ(error.field(), "claims[0].parameters.metric");
  error = ErrorWith("{chains: pair, variants: [lc3]", "{chains: pairs, variants: [lc3]");
  EXPECT_EQ(error.field(), "claims[0].parameters.chains");
  EXPECT_NE(error.problem().find("not a set"), std::string::npos);
  error = ErrorWith("{chains: pair, variants: [lc3]", "{chains: [a], variants: [lc3]");
  EXPECT_NE(error.problem().find("RUN_PREFIX/CHAIN"), std::string::npos);
  error = ErrorWith("{chains: pair, variants: [lc3]", "{chain: pair, variants: [lc3]");
  EXPECT_EQ(error.field(), "claims[0].parameters.chain");
  error = ErrorWith("path_deviation_median_m|mm", "path_deviation_mean_m|mm");
  EXPECT_EQ(error.field(), "claims[0].evidence");
  EXPECT_NE(error.problem().find("statistics.csv"), std::string::npos) << error.what();
}

TEST(ClaimsFileTest, PlaceholdersAreCheckedWhenTheFileIsRead) {
  InputError error = ErrorWith("DLS {spike:.0f}", "DLS {spikes:.0f}");
  EXPECT_EQ(error.field(), "claims[0].evidence");
  EXPECT_EQ(error.line(), 19);  // where the (folded) evidence starts
  EXPECT_NE(error.problem().find("unknown name '{spikes}'"), std::string::npos) << error.what();
  error = ErrorWith("{spike:.0f}", "{spike:5d}");
  EXPECT_NE(error.problem().find("format"), std::string::npos) << error.what();
  error = ErrorWith("{value|percent", "{value|permille");
  EXPECT_NE(error.problem().find("scale"), std::string::npos) << error.what();
  error = ErrorWith("{setting a-lc3/sim.duration}", "{setting a-lc3/sim.length}");
  EXPECT_NE(error.problem().find("settings are"), std::string::npos) << error.what();
  error = ErrorWith("{dls.settling_time_s:.1f}", "{dls.settling:.1f}");
  EXPECT_EQ(error.field(), "claims[0].item");
  error = ErrorWith("{items}; DLS", "{spike}; DLS");  // an item without {items}
  EXPECT_EQ(error.field(), "claims[0].item");
  error = ErrorWith("{value|percent:.0f}%", "{value|percent:.0f%");
  EXPECT_NE(error.problem().find("without its '}'"), std::string::npos) << error.what();
  error = ErrorWith("{items}; DLS", "{items {spike}}; DLS");
  EXPECT_NE(error.problem().find("inside"), std::string::npos) << error.what();
}

TEST(ClaimsFileTest, ConditionsNameNumbersOfTheClaim) {
  InputError error = ErrorWith("value <= limit,", "value <= limits,");
  EXPECT_EQ(error.field(), "claims[0].reproduced_when[0]");
  EXPECT_EQ(error.line(), 17);
  error = ErrorWith("value <= limit,", "value =< limit,");
  EXPECT_NE(error.problem().find("comparison"), std::string::npos) << error.what();
  error = ErrorWith("value <= limit,", "value <= small,");
  EXPECT_NE(error.problem().find("'small' is neither"), std::string::npos) << error.what();
  error = ErrorWith("spike > 20 * value", "spike > 20 * values");
  EXPECT_EQ(error.field(), "claims[0].reproduced_when[2]");
  error = ErrorWith("spike_at_least: 10", "spike: 10");  // a threshold named like a number
  EXPECT_EQ(error.field(), "claims[0].thresholds.spike");
  EXPECT_NE(error.problem().find("taken"), std::string::npos);
}

TEST(ClaimsFileTest, TheShippedClaimsFileReadsAndNamesEveryGatedClaim) {
  const std::vector<ClaimDefinition> definitions =
      LoadClaimDefinitions(std::string(LC3SIM_SOURCE_DIR) + "/report/claims.yaml");
  EXPECT_EQ(definitions.size(), 21u);
  for (const ClaimDefinition& d : definitions) {
    EXPECT_EQ(d.source.find("SPEC"), std::string::npos) << d.id;
    EXPECT_GE(d.abs_tolerance, 0.0);
    EXPECT_FALSE(d.reproduced_when.empty()) << d.id;
  }
  EXPECT_THROW(LoadClaimDefinitions("no/such/claims.yaml"), InputError);
}

}  // namespace
}  // namespace lc3sim::report
