// batch.json read back, and the merge of shard folders.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/json/reader.h"
#include "lc3sim/metrics/metrics_json.h"

namespace lc3sim::batch {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A run id names a folder inside the batch folder: one path component, not "." or "..".
std::string RunId(const json::Value& value) {
  const std::string id = value.String();
  if (id.empty() || id == "." || id == ".." || id.find('/') != std::string::npos ||
      id.find('\0') != std::string::npos) {
    value.Expected("a run id (a folder name inside the batch folder)");
  }
  return id;
}

BatchRun ReadBatchRun(const json::Value& entry) {
  BatchRun run;
  run.id = RunId(entry["id"]);
  run.scenario_file = entry["scenario_file"].String();
  run.variant = entry["variant"].String();
  run.seed = static_cast<std::uint32_t>(
      entry["seed"].Integer(0, std::numeric_limits<std::uint32_t>::max()));
  for (const auto& [field, value] : entry["sweep"].Members())
    run.sweep.emplace_back(field, value.Number());
  run.failed = entry["failed"].Bool();
  run.failure = entry["failure"].StringOrNull();
  return run;
}

// The metrics.json of run `id` that batch.json of `dir` lists.
metrics::RunMetrics ReadListedRun(const std::string& dir, const std::string& id) {
  const std::string path = (fs::path(dir) / id / "metrics.json").string();
  metrics::RunMetrics run = metrics::ReadMetricsJson(path);
  if (run.run != id)
    throw InputError(path, 0, "run",
                     "expected '" + id + "' as batch.json lists it, got '" + run.run + "'");
  return run;
}

}  // namespace

bool IsBatchFolder(const std::string& dir) { return fs::exists(fs::path(dir) / "batch.json"); }

BatchFile ReadBatchFile(const std::string& dir) {
  const std::string path = (fs::path(dir) / "batch.json").string();
  if (!IsBatchFolder(dir)) throw InputError(dir, 0, "", "not a batch folder: no batch.json");
  const json::Document document = json::ReadFile(path);
  const json::Value root(document, path);
  BatchFile batch;
  batch.lc3sim_version = root["lc3sim_version"].String();
  batch.git_revision = root["git_revision"].String();
  for (const auto& [library, version] : root["versions"].Members())
    batch.versions.emplace_back(library, version.String());
  batch.info.inputs = root["inputs"].Strings();
  batch.info.shard = root["shard"].StringOrNull();
  batch.info.controllers = root["controllers"].StringOrNull();
  if (root.Has("merged_from")) batch.info.shards = root["merged_from"].Strings();
  for (const json::Value& entry : root["runs"].Items()) batch.runs.push_back(ReadBatchRun(entry));
  batch.failed = root["failed"].Integer(0);
  return batch;
}

std::vector<metrics::RunMetrics> ReadBatchMetrics(const std::string& dir) {
  std::vector<metrics::RunMetrics> runs;
  for (const BatchRun& listed : ReadBatchFile(dir).runs)
    runs.push_back(ReadListedRun(dir, listed.id));
  return runs;
}

std::string MergeBatches(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<metrics::RunMetrics> runs;
  std::map<std::string, std::string> owner;
  BatchInfo info;
  std::error_code error;
  for (const std::string& dir : dirs) {
    const BatchFile batch = ReadBatchFile(dir);
    for (const std::string& file : batch.info.inputs) {
      if (std::find(info.inputs.begin(), info.inputs.end(), file) == info.inputs.end())
        info.inputs.push_back(file);
    }
    if (!batch.info.controllers.empty()) info.controllers = batch.info.controllers;
    info.shards.push_back(dir);
    for (const BatchRun& listed : batch.runs) {
      const std::string& id = listed.id;
      if (owner.count(id)) throw InputError(dir, 0, "", "run '" + id + "' is also in " + owner[id]);
      owner[id] = dir;
      const fs::path source = fs::path(dir) / id;
      const fs::path target = fs::path(out_dir) / id;
      runs.push_back(ReadListedRun(dir, id));
      if (fs::weakly_canonical(source, error) != fs::weakly_canonical(target, error)) {
        for (const char* file : {"trace.csv", "metrics.json"}) {
          if (fs::exists(source / file))
            WriteFileAtomically((target / file).string(), ReadText((source / file).string()));
        }
      }
    }
  }
  std::sort(info.inputs.begin(), info.inputs.end());
  return WriteBatchOutputs(out_dir, runs, info);
}

}  // namespace lc3sim::batch
