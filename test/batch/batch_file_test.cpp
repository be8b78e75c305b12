// batch.json: written with the summaries, read back through a validating reader, and
// `lc3sim merge` refusing shards whose files do not match their schema.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/input_error_text.h"
#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/metrics/metrics_json.h"
#include "support/run_command.h"

namespace lc3sim::batch {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

using test::ErrorOf;

// A batch folder of one run, "run1", written as `lc3sim run` writes it.
fs::path WriteBatch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lc3sim_batch_file_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  metrics::RunMetrics run;
  run.run = "run1";
  run.scenario = "s";
  run.scenario_file = "scenarios/s.yaml";
  run.variant = "dls";
  run.engine = "bullet";
  run.seed = 3;
  run.sweep = {{"sim.dt", 0.002}};
  metrics::ChainMetrics chain;
  chain.chain = "arm";
  chain.controller = "dls";
  chain.mode = "baseline";
  run.chains.push_back(chain);
  metrics::WriteMetricsJson((dir / "run1" / "metrics.json").string(), run);
  BatchInfo info;
  info.inputs = {"scenarios/s.yaml"};
  info.shard = "0/2";
  WriteBatchOutputs(dir.string(), {run}, info);
  return dir;
}

Json BatchJsonOf(const fs::path& dir) { return Json::parse(std::ifstream(dir / "batch.json")); }

void Rewrite(const fs::path& dir, const Json& json) {
  std::ofstream(dir / "batch.json") << json.dump(2);
}

TEST(BatchFileTest, ReadsBackWhatTheBatchWrote) {
  const fs::path dir = WriteBatch("ok");
  const BatchFile batch = ReadBatchFile(dir.string());
  EXPECT_EQ(batch.info.inputs, std::vector<std::string>{"scenarios/s.yaml"});
  EXPECT_EQ(batch.info.shard, "0/2");
  EXPECT_EQ(batch.info.controllers, "");
  ASSERT_EQ(batch.runs.size(), 1u);
  EXPECT_EQ(batch.runs[0].id, "run1");
  EXPECT_EQ(batch.runs[0].seed, 3u);
  EXPECT_EQ(batch.runs[0].sweep.at(0).first, "sim.dt");
  EXPECT_EQ(batch.failed, 0);
  const std::vector<metrics::RunMetrics> runs = ReadBatchMetrics(dir.string());
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].chains.at(0).controller, "dls");
}

TEST(BatchFileTest, AWrongTypeOrABadRunIdNamesTheFileAndTheField) {
  const fs::path dir = WriteBatch("type");
  const std::string file = (dir / "batch.json").string();
  const Json original = BatchJsonOf(dir);
  Json json = original;
  json["runs"][0]["seed"] = "x";
  Rewrite(dir, json);
  EXPECT_NE(ErrorOf([&] {
              ReadBatchFile(dir.string());
            }).find(file + ":19: runs[0].seed: expected an integer, got \"x\""),
            std::string::npos);
  for (const char* id : {"../x", "a/b", "..", ""}) {
    json = original;
    json["runs"][0]["id"] = id;
    Rewrite(dir, json);
    EXPECT_NE(ErrorOf([&] {
                ReadBatchFile(dir.string());
              }).find(file + ":16: runs[0].id: expected a run id"),
              std::string::npos)
        << id;
  }
}

TEST(BatchFileTest, AMissingKeyNamesTheFileAndTheField) {
  const fs::path dir = WriteBatch("missing");
  const std::string file = (dir / "batch.json").string();
  const Json original = BatchJsonOf(dir);
  Json json = original;
  json.erase("inputs");
  Rewrite(dir, json);
  EXPECT_NE(ErrorOf([&] { ReadBatchFile(dir.string()); }).find(file + ":1: inputs: missing"),
            std::string::npos);
  json = original;
  json["runs"][0].erase("failed");
  Rewrite(dir, json);
  EXPECT_NE(
      ErrorOf([&] { ReadBatchFile(dir.string()); }).find(file + ":15: runs[0].failed: missing"),
      std::string::npos);
  fs::remove(dir / "batch.json");
  EXPECT_NE(ErrorOf([&] {
              ReadBatchFile(dir.string());
            }).find(dir.string() + ": not a batch folder: no batch.json"),
            std::string::npos);
}

TEST(BatchFileTest, NestingTooDeepAndMalformedJsonNameTheFile) {
  const fs::path dir = WriteBatch("deep");
  const std::string file = (dir / "batch.json").string();
  std::ofstream(file) << R"({"runs": [)" << std::string(200000, '[') << std::string(200000, ']')
                      << "]}";
  const std::string deep = ErrorOf([&] { ReadBatchFile(dir.string()); });
  EXPECT_NE(deep.find(file + ":1: runs[0][0]"), std::string::npos) << deep.substr(0, 300);
  EXPECT_NE(deep.find("nested deeper than 64"), std::string::npos) << deep.substr(0, 300);
  std::ofstream(file) << "{\"runs\": [\n";
  EXPECT_NE(ErrorOf([&] { ReadBatchFile(dir.string()); }).find(file + ":2: malformed JSON"),
            std::string::npos);
}

TEST(BatchFileTest, ARunsMetricsMustBeTheRunBatchJsonLists) {
  const fs::path dir = WriteBatch("mismatch");
  const fs::path metrics_file = dir / "run1" / "metrics.json";
  Json metrics = Json::parse(std::ifstream(metrics_file));
  metrics["run"] = "other";
  std::ofstream(metrics_file) << metrics.dump();
  EXPECT_NE(ErrorOf([&] { ReadBatchMetrics(dir.string()); })
                .find(metrics_file.string() +
                      ":1: run: expected 'run1' as batch.json lists it, got 'other'"),
            std::string::npos);
  metrics["run"] = "run1";
  metrics["chains"]["arm"]["lp"]["infeasible"] = true;
  std::ofstream(metrics_file) << metrics.dump();
  EXPECT_NE(ErrorOf([&] { ReadBatchMetrics(dir.string()); })
                .find(metrics_file.string() +
                      ":1: chains.arm.lp.infeasible: expected an integer, got true"),
            std::string::npos);
}

// merge and check of a shard with a 200,000-deep metrics.json: exit 2 naming the file, no
// crash, nothing merged.
TEST(BatchFileTest, MergeAndCheckRefuseADeeplyNestedMetricsFileWithExitTwo) {
  const fs::path dir = WriteBatch("merge_deep");
  const fs::path metrics_file = dir / "run1" / "metrics.json";
  std::ofstream(metrics_file) << std::string(200000, '[') << std::string(200000, ']');
  const fs::path out = dir.string() + "_merged";
  fs::remove_all(out);
  const auto merged = test::RunLc3sim("merge " + dir.string() + " -o " + out.string());
  EXPECT_EQ(merged.exit_code, 2) << merged.output.substr(0, 300);
  EXPECT_NE(merged.output.find(metrics_file.string() + ":1: [0][0]"), std::string::npos)
      << merged.output.substr(0, 300);
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
  std::ofstream(dir / "baseline.json") << R"({"runs": {}})";
  const auto checked =
      test::RunLc3sim("check " + dir.string() + " --baseline " + (dir / "baseline.json").string());
  EXPECT_EQ(checked.exit_code, 2) << checked.output.substr(0, 300);
  EXPECT_NE(checked.output.find("nested deeper than 64"), std::string::npos)
      << checked.output.substr(0, 300);
}

}  // namespace
}  // namespace lc3sim::batch
