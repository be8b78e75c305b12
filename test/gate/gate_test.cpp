// The regression gate (`lc3sim check`): claims and runs against a baseline, and the
// validating readers of baseline.json and claims.json.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

#include "support/input_error_text.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/gate/claims_file.h"
#include "lc3sim/gate/gate.h"
#include "support/run_command.h"

namespace lc3sim::gate {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

fs::path Fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lc3sim_gate_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

using test::ErrorOf;

void WriteClaims(const fs::path& dir, const std::vector<Claim>& claims) {
  WriteClaimsFile((dir / "claims.json").string(), claims);
}

// The gate: a claim's verdict must not flip and its value must stay within its tolerance.
TEST(ClaimsGateTest, AVerdictThatFlipsOrAValueThatMovesIsARegression) {
  const fs::path dir = Fresh("gate");
  const fs::path baseline = dir / "baseline.json";
  std::ofstream(baseline)
      << R"({"tolerances": {"default": {"abs": 0, "rel": 0}}, "runs": {"kept": {"failed": false, "chains": {}}}})";
  Claim a{"a", "paper", "A holds", "numbers", "a number", 1.0, true, 0.1, 0.0};
  Claim b{"b", "SPEC", "B holds", "numbers", "a count", 5.0, false, 0.0, 0.0};
  WriteClaims(dir, {a, b});
  UpdateBaseline(dir.string(), baseline.string());
  const Json written = Json::parse(std::ifstream(baseline));
  EXPECT_TRUE(written["runs"].contains("kept")) << "updating the claims keeps the runs";
  EXPECT_DOUBLE_EQ(written["claims"]["a"]["abs"].get<double>(), 0.1);

  CheckResult same = CheckAgainstBaseline(dir.string(), baseline.string());
  EXPECT_FALSE(same.regression());
  EXPECT_EQ(same.compared, 2);

  a.value = 1.05;  // within ±0.1
  WriteClaims(dir, {a, b});
  EXPECT_FALSE(CheckAgainstBaseline(dir.string(), baseline.string()).regression());

  a.value = 1.2;
  WriteClaims(dir, {a, b});
  CheckResult moved = CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(moved.moved.size(), 1u);
  EXPECT_NE(moved.moved[0].find("claim a: value 1 → 1.2"), std::string::npos) << moved.moved[0];

  a.value = 1.0;
  b.reproduced = true;
  WriteClaims(dir, {a, b});
  CheckResult flipped = CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(flipped.moved.size(), 1u);
  EXPECT_NE(flipped.moved[0].find("claim b: not reproduced → reproduced"), std::string::npos)
      << flipped.moved[0];

  WriteClaims(dir, {a});
  CheckResult missing = CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(missing.missing.size(), 1u);
  EXPECT_TRUE(missing.regression());

  Claim c{"c", "paper", "C holds", "numbers", "new", 2.0, true, 0.0, 0.0};
  WriteClaims(dir, {a, b, c});
  CheckResult added = CheckAgainstBaseline(dir.string(), baseline.string());
  ASSERT_EQ(added.added.size(), 1u);
  EXPECT_EQ(added.added[0], "claim c");
}

TEST(ClaimsGateTest, TheCommandExitsThreeOnARegressionAndTwoOnAFolderThatIsNeither) {
  const fs::path dir = Fresh("command");
  const fs::path baseline = dir / "baseline.json";
  WriteClaims(dir, {Claim{"a", "paper", "A holds", "numbers", "a number", 1.0, true, 0.0, 0.0}});
  const auto missing =
      test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no such baseline; to make one from this folder"),
            std::string::npos)
      << missing.output;
  ASSERT_EQ(
      test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string() + " --update")
          .exit_code,
      0);
  EXPECT_EQ(test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string()).exit_code,
            0);
  WriteClaims(dir, {Claim{"a", "paper", "A holds", "numbers", "a number", 1.0, false, 0.0, 0.0}});
  const auto flipped =
      test::RunLc3sim("check " + dir.string() + " --baseline " + baseline.string());
  EXPECT_EQ(flipped.exit_code, 3) << flipped.output;
  EXPECT_NE(flipped.output.find("REGRESSION"), std::string::npos);
  const fs::path empty = Fresh("neither");
  const auto neither =
      test::RunLc3sim("check " + empty.string() + " --baseline " + baseline.string());
  EXPECT_EQ(neither.exit_code, 2) << neither.output;
  EXPECT_NE(neither.output.find("neither a batch folder"), std::string::npos) << neither.output;
}

// --- the readers of baseline.json and claims.json ----------------------------------------

constexpr const char* kBaseline =
    R"({"tolerances": {"default": {"abs": 0, "rel": 0}, "lp": {"abs": 1, "rel": 0}},
  "runs": {"r1": {"failed": false, "chains": {"arm": {"converged": true, "convergence_time_s": null,
    "violations.true.position": 3, "path.length_m": 0.25, "lp.solves": 7}}}},
  "claims": {"a": {"value": 1.5, "reproduced": true, "abs": 0.1, "rel": 0.0}}})";

fs::path WriteJson(const fs::path& path, const Json& json) {
  std::ofstream(path) << json.dump(2);
  return path;
}

TEST(BaselineReaderTest, ReadsEverySectionInFileOrder) {
  const fs::path path = WriteJson(Fresh("baseline_ok") / "baseline.json", Json::parse(kBaseline));
  const Baseline baseline = ReadBaseline(path.string());
  ASSERT_TRUE(baseline.runs && baseline.claims);
  ASSERT_EQ(baseline.runs->size(), 1u);
  const auto& metrics = baseline.runs->at(0).second.chains.at(0).second;
  ASSERT_EQ(metrics.size(), 5u);
  EXPECT_EQ(metrics[0].first, "converged");
  EXPECT_EQ(metrics[0].second.AsNumber(), 1.0);
  EXPECT_TRUE(std::isnan(metrics[1].second.AsNumber()));
  EXPECT_EQ(metrics[2].second.kind, metrics::MetricValue::Kind::kCount);
  EXPECT_EQ(metrics[2].second.count, 3);
  EXPECT_DOUBLE_EQ(baseline.claims->at(0).second.tolerance.abs, 0.1);
  EXPECT_DOUBLE_EQ(baseline.ToleranceFor("lp.solves").abs, 1.0);
  EXPECT_DOUBLE_EQ(baseline.ToleranceFor("jerk_rms").abs, 0.0);
}

// A tolerance key names a metric or a group of them by whole dotted components: "jerk"
// had loosened "jerk_rms" too, and "violations.commanded.pos" the position count.
TEST(BaselineReaderTest, AToleranceKeyCoversWholeDottedComponents) {
  EXPECT_TRUE(KeyCovers("jerk", "jerk.violations"));
  EXPECT_TRUE(KeyCovers("jerk_rms", "jerk_rms"));
  EXPECT_FALSE(KeyCovers("jerk", "jerk_rms"));
  EXPECT_FALSE(KeyCovers("violations.commanded.pos", "violations.commanded.position"));
  EXPECT_FALSE(KeyCovers("converge", "converged"));
  EXPECT_FALSE(KeyCovers("", "converged"));
  Baseline baseline;
  baseline.tolerances = {{"default", {1, 0}}, {"jerk", {2, 0}}, {"jerk.violations", {3, 0}}};
  EXPECT_EQ(baseline.ToleranceFor("jerk_rms").abs, 1.0);
  EXPECT_EQ(baseline.ToleranceFor("jerk.peak_ratio").abs, 2.0);
  EXPECT_EQ(baseline.ToleranceFor("jerk.violations").abs, 3.0);
}

TEST(BaselineReaderTest, AWrongTypeNamesTheFileAndTheField) {
  const fs::path dir = Fresh("baseline_type");
  Json json = Json::parse(kBaseline);
  json["runs"]["r1"]["chains"]["arm"]["converged"] = "x";
  const fs::path path = WriteJson(dir / "baseline.json", json);
  EXPECT_NE(ErrorOf([&] { ReadBaseline(path.string()); })
                .find(path.string() + ":17: runs.r1.chains.arm.converged: expected true, false, a "
                                      "number or null, got \"x\""),
            std::string::npos);
  json = Json::parse(kBaseline);
  json["claims"]["a"]["reproduced"] = 1;
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] {
              ReadBaseline(path.string());
            }).find(path.string() + ":29: claims.a.reproduced: expected true or false, got 1"),
            std::string::npos);
  json = Json::parse(kBaseline);
  json["runs"] = Json::array();
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] {
              ReadBaseline(path.string());
            }).find(path.string() + ":12: runs: expected an object, got an array"),
            std::string::npos);
}

// A misspelt section or tolerance key was read as nothing: its metrics stayed on the
// default tolerance, unsaid.
TEST(BaselineReaderTest, AnUnknownKeyOrAToleranceThatAppliesToNoMetricIsRefused) {
  const fs::path dir = Fresh("baseline_keys");
  Json json = Json::parse(kBaseline);
  json["tolerances"]["violationz"] = {{"abs", 0}, {"rel", 0}};
  const fs::path path = WriteJson(dir / "baseline.json", json);
  const std::string typo = ErrorOf([&] { ReadBaseline(path.string()); });
  EXPECT_NE(typo.find(path.string() + ":11: tolerances.violationz: names no metric of the "
                                      "baseline's runs, nor a group of them (a typo?)"),
            std::string::npos)
      << typo;
  // a key covers whole dotted components: "violations.true.pos" is no group
  json = Json::parse(kBaseline);
  json["tolerances"]["violations.true.pos"] = {{"abs", 0}, {"rel", 0}};
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] {
              ReadBaseline(path.string());
            }).find("tolerances.violations.true.pos: names no metric"),
            std::string::npos);
  // a misspelt field beside abs and rel, and an empty key
  json = Json::parse(kBaseline);
  json["tolerances"]["lp"]["rell"] = 0.5;
  WriteJson(path, json);
  const std::string field = ErrorOf([&] { ReadBaseline(path.string()); });
  EXPECT_NE(field.find("tolerances.lp.rell: unknown key (allowed: abs, rel)"), std::string::npos)
      << field;
  json = Json::parse(kBaseline);
  json["tolerances"][""] = {{"abs", 1}, {"rel", 0}};
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] { ReadBaseline(path.string()); }).find("an empty key names no metric"),
            std::string::npos);
  json = Json::parse(kBaseline);
  json["tolerance"] = Json::object();
  WriteJson(path, json);
  const std::string unknown = ErrorOf([&] { ReadBaseline(path.string()); });
  EXPECT_NE(unknown.find("tolerance: unknown key (allowed: comment, tolerances, runs, claims)"),
            std::string::npos)
      << unknown;
}

TEST(BaselineReaderTest, AMissingKeyNamesTheFileAndTheField) {
  const fs::path dir = Fresh("baseline_missing");
  Json json = Json::parse(kBaseline);
  json["tolerances"]["default"].erase("abs");
  const fs::path path = WriteJson(dir / "baseline.json", json);
  EXPECT_NE(ErrorOf([&] {
              ReadBaseline(path.string());
            }).find(path.string() + ":3: tolerances.default.abs: missing"),
            std::string::npos);
  json = Json::parse(kBaseline);
  json["runs"]["r1"].erase("failed");
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] {
              ReadBaseline(path.string());
            }).find(path.string() + ":13: runs.r1.failed: missing"),
            std::string::npos);
}

TEST(BaselineReaderTest, NestingTooDeepIsRejectedBeforeParsingNamingTheField) {
  const fs::path path = Fresh("baseline_deep") / "baseline.json";
  std::ofstream(path) << R"({"runs": {"r1": )" << std::string(200000, '[')
                      << std::string(200000, ']') << "}}";
  const std::string message = ErrorOf([&] { ReadBaseline(path.string()); });
  EXPECT_NE(message.find(path.string() + ":1: runs.r1[0][0]"), std::string::npos)
      << message.substr(0, 300);
  EXPECT_NE(message.find("JSON nested deeper than 64 levels"), std::string::npos)
      << message.substr(0, 300);
}

TEST(BaselineReaderTest, MalformedJsonNamesTheFileAndTheLine) {
  const fs::path path = Fresh("baseline_malformed") / "baseline.json";
  std::ofstream(path) << "{\n  \"runs\": {\n    \"r1\": tru\n";
  const std::string message = ErrorOf([&] { ReadBaseline(path.string()); });
  EXPECT_NE(message.find(path.string() + ":3: malformed JSON"), std::string::npos) << message;
}

// claims.json as the report writes it.
Json ClaimsDocument() {
  return Json::parse(
      ClaimsJson({Claim{"a", "paper", "A holds", "numbers", "a number", 1.0, true, 0.1, 0.0},
                  Claim{"b", "docs", "B holds", "numbers", "a count", NAN, false, 0.0, 0.0}}));
}

TEST(ClaimsReaderTest, ReadsWhatTheReportWrites) {
  const fs::path path = WriteJson(Fresh("claims_ok") / "claims.json", ClaimsDocument());
  const std::vector<Claim> claims = ReadClaimsFile(path.string());
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_EQ(claims[0].id, "a");
  EXPECT_EQ(claims[0].statement, "A holds");
  EXPECT_DOUBLE_EQ(claims[0].abs_tolerance, 0.1);
  EXPECT_TRUE(std::isnan(claims[1].value)) << "a value that is not finite is written as null";
}

TEST(ClaimsReaderTest, WrongTypeMissingKeyTooDeepAndMalformedNameTheFileAndTheField) {
  const fs::path dir = Fresh("claims_bad");
  const fs::path path = dir / "claims.json";
  Json json = ClaimsDocument();
  json["claims"]["a"]["value"] = "x";
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] {
              ReadClaimsFile(path.string());
            }).find(path.string() + ":9: claims.a.value: expected a number or null, got \"x\""),
            std::string::npos);
  json = ClaimsDocument();
  json["claims"]["b"].erase("reproduced");
  WriteJson(path, json);
  EXPECT_NE(ErrorOf([&] {
              ReadClaimsFile(path.string());
            }).find(path.string() + ":14: claims.b.reproduced: missing"),
            std::string::npos);
  json.erase("claims");
  WriteJson(path, json);
  EXPECT_NE(
      ErrorOf([&] { ReadClaimsFile(path.string()); }).find(path.string() + ":1: claims: missing"),
      std::string::npos);
  std::ofstream(path) << R"({"claims": {"a": )" << std::string(200000, '{') << "}}";
  const std::string deep = ErrorOf([&] { ReadClaimsFile(path.string()); });
  EXPECT_NE(deep.find(path.string() + ":1: claims.a"), std::string::npos) << deep.substr(0, 300);
  EXPECT_NE(deep.find("nested deeper than 64"), std::string::npos) << deep.substr(0, 300);
  std::ofstream(path) << R"({"claims": {"a": )";
  EXPECT_NE(
      ErrorOf([&] { ReadClaimsFile(path.string()); }).find(path.string() + ":1: malformed JSON"),
      std::string::npos);
}

// A bad baseline or claims file is bad input: exit 2 with the file and the field, and a
// 200,000-deep array is refused rather than overflowing the stack.
TEST(ClaimsGateTest, TheCommandExitsTwoOnABaselineOrClaimsFileThatDoesNotMatchItsSchema) {
  const fs::path dir = Fresh("command_schema");
  WriteClaims(dir, {Claim{"a", "paper", "A holds", "numbers", "a number", 1.0, true, 0.0, 0.0}});
  Json baseline = Json::parse(kBaseline);
  baseline["claims"]["a"]["abs"] = "wide";
  const fs::path path = WriteJson(dir / "baseline.json", baseline);
  const auto wrong = test::RunLc3sim("check " + dir.string() + " --baseline " + path.string());
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find(path.string() + ":30: claims.a.abs: expected a number, got \"wide\""),
            std::string::npos)
      << wrong.output;
  baseline = Json::parse(kBaseline);
  baseline["tolerances"]["default"]["abs"] = -1;  // made equal values "moved"
  WriteJson(path, baseline);
  const auto negative = test::RunLc3sim("check " + dir.string() + " --baseline " + path.string());
  EXPECT_EQ(negative.exit_code, 2) << negative.output;
  EXPECT_NE(negative.output.find("tolerances.default.abs: expected a number ≥ 0, got -1"),
            std::string::npos)
      << negative.output;
  std::ofstream(path) << std::string(200000, '[') << std::string(200000, ']');
  const auto deep = test::RunLc3sim("check " + dir.string() + " --baseline " + path.string());
  EXPECT_EQ(deep.exit_code, 2) << deep.output.substr(0, 300);
  EXPECT_NE(deep.output.find("nested deeper than 64"), std::string::npos)
      << deep.output.substr(0, 300);
  WriteJson(path, Json::parse(kBaseline));
  std::ofstream(dir / "claims.json") << std::string(200000, '[') << std::string(200000, ']');
  const auto deep_claims =
      test::RunLc3sim("check " + dir.string() + " --baseline " + path.string() + " --update");
  EXPECT_EQ(deep_claims.exit_code, 2) << deep_claims.output.substr(0, 300);
  EXPECT_NE(deep_claims.output.find((dir / "claims.json").string() + ":1: [0][0]"),
            std::string::npos)
      << deep_claims.output.substr(0, 300);
}

}  // namespace
}  // namespace lc3sim::gate
