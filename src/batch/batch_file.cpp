// batch.json read back, and the merge of shard folders.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "lc3sim/batch/output_folder.h"
#include "lc3sim/common/input_file.h"
#include "lc3sim/common/safe_name.h"
#include "lc3sim/common/split.h"
#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/json/reader.h"
#include "lc3sim/metrics/metrics_json.h"

namespace lc3sim::batch {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const std::string& path) {
  return ReadInputFile(path, InputLimits::kTraceBytes, "run output");
}

// A run id names a folder inside the batch folder: one path component, not "." or "..".
std::string RunId(const json::Value& value) {
  const std::string id = value.String();
  if (!IsSafeName(id, kMaxRunIdLength) || IsReservedOutputName(id)) {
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
    throw InputError(path, json::FieldLine(path, "run"), "run",
                     "expected '" + id + "' as batch.json lists it, got '" + run.run + "'");
  return run;
}

// "I/N" with 0 ≤ I < N ≤ 1e6.
bool IsShard(const std::string& text) {
  int index = -1, count = 0;
  char extra = 0;
  return std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &extra) == 2 && count >= 1 &&
         count <= 1000000 && index >= 0 && index < count &&
         text == std::to_string(index) + "/" + std::to_string(count);
}

// A shard's metrics.json for its copy in `target`: `scenario_file_from_run` is a path from
// the run folder, so it is made again from the new folder (shards often sit at another
// depth than the merged batch); everything else as it was (ordered, so the same text).
std::string MetricsTextFor(const fs::path& source, const fs::path& target) {
  const std::string path = (source / "metrics.json").string();
  const std::string text = ReadText(path);
  json::Document document = json::Parse(text, path);
  const auto from_run = document.find("scenario_file_from_run");
  if (from_run == document.end() || !from_run->is_string() || from_run->get<std::string>().empty())
    return text;
  *from_run = PathFromFolder(target, (source / from_run->get<std::string>()).string());
  return json::ToText(document);
}

// Copies a run's files from a shard into out_dir (unless they are the same folder),
// into a folder of its own (RunFolder refuses a symbolic link there).
void CopyRunFolder(const std::string& dir, const std::string& out_dir, const std::string& id) {
  const fs::path source = fs::path(dir) / id;
  const fs::path target = RunFolder(out_dir, id);
  std::error_code error;
  if (fs::weakly_canonical(source, error) == fs::weakly_canonical(target, error)) return;
  if (fs::exists(source / "trace.csv"))
    WriteFileAtomically((target / "trace.csv").string(), ReadText((source / "trace.csv").string()));
  if (fs::exists(source / "metrics.json"))
    WriteFileAtomically((target / "metrics.json").string(), MetricsTextFor(source, target));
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
  if (root.Has("input_digests")) {  // absent in the batch.json of versions before it was recorded
    for (const auto& [file, digest] : root["input_digests"].Members())
      batch.info.input_digests[file] = digest.String();
  }
  if (root.Has("model_digests")) {  // absent before it was recorded
    for (const auto& [file, digest] : root["model_digests"].Members())
      batch.info.model_digests[file] = digest.String();
  }
  if (root.Has("no_trace")) batch.info.no_trace = root["no_trace"].Bool();
  if (root.Has("missing_shards")) batch.info.missing_shards = root["missing_shards"].Strings();
  batch.info.shard = root["shard"].StringOrNull();
  if (!batch.info.shard.empty() && !IsShard(batch.info.shard))
    root["shard"].Expected("a shard I/N with 0 ≤ I < N");
  batch.info.controllers = root["controllers"].StringOrNull();
  if (root.Has("merged_from")) batch.info.shards = root["merged_from"].Strings();
  if (root.Has("interrupted"))
    batch.info.interrupted_of = static_cast<size_t>(root["interrupted"]["runs_planned"].Integer(1));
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

namespace {

// The digest batch.json records for `file`, "" where it has none (an earlier version's
// batch.json, a file that could not be read).
std::string DigestOf(const BatchInfo& info, const std::string& file) {
  const auto digest = info.input_digests.find(file);
  return digest == info.input_digests.end() ? "" : digest->second;
}

// A batch's input files in order (the order they were typed in does not matter), each as
// its path or, where batch.json has it, its digest: the same file typed ./s.yaml, or from
// another folder, is the same input, and a file edited between shards is not.
std::vector<std::string> SortedInputs(const BatchInfo& info) {
  std::vector<std::string> inputs;
  for (const std::string& file : info.inputs) {
    const std::string digest = DigestOf(info, file);
    inputs.push_back(!digest.empty() ? digest : fs::path(file).lexically_normal().string());
  }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

// The inputs as a message shows them: each path, and its digest where it has one.
std::string ListedInputs(const BatchInfo& info) {
  std::string text;
  for (const std::string& file : info.inputs) {
    const std::string digest = DigestOf(info, file);
    text += (text.empty() ? "" : ", ") + file + (digest.empty() ? "" : " (" + digest + ")");
  }
  return "[" + text + "]";
}

// The digests of the robot files, sorted: the same files under other install prefixes
// are the same robots.
std::vector<std::string> SortedModelDigests(const BatchInfo& info) {
  std::vector<std::string> digests;
  for (const auto& [file, digest] : info.model_digests) digests.push_back(digest);
  std::sort(digests.begin(), digests.end());
  return digests;
}

std::string ListedModelFiles(const BatchInfo& info) {
  std::string text;
  for (const auto& [file, digest] : info.model_digests)
    text += (text.empty() ? "" : ", ") + file + " (" + digest + ")";
  return "[" + text + "]";
}

// Every field that makes shards one batch: one revision and version, the same scenario
// and robot files, the same controller filter and trace option. Names the first folder
// that differs from the first.
void CheckShardsMatch(const std::vector<std::string>& dirs, const std::vector<BatchFile>& batches) {
  const BatchFile& first = batches.front();
  for (size_t i = 1; i < batches.size(); ++i) {
    const BatchFile& b = batches[i];
    auto differ = [&](const char* field, const std::string& mine, const std::string& theirs) {
      throw InputError(dirs[i], 0, field,
                       "is '" + mine + "', in " + dirs[0] + " '" + theirs +
                           "': these shards are not of one batch (--allow-mismatch merges them "
                           "anyway)");
    };
    if (b.git_revision != first.git_revision)
      differ("git_revision", b.git_revision, first.git_revision);
    if (b.lc3sim_version != first.lc3sim_version)
      differ("lc3sim_version", b.lc3sim_version, first.lc3sim_version);
    if (SortedInputs(b.info) != SortedInputs(first.info))
      differ("inputs", ListedInputs(b.info), ListedInputs(first.info));
    if (SortedModelDigests(b.info) != SortedModelDigests(first.info))
      differ("model_digests", ListedModelFiles(b.info), ListedModelFiles(first.info));
    // as a set, also for batch.json files of versions that recorded the names as typed
    if (FilterText(SplitAt(b.info.controllers, ',')) !=
        FilterText(SplitAt(first.info.controllers, ',')))
      differ("controllers", b.info.controllers, first.info.controllers);
    if (b.info.no_trace != first.info.no_trace)
      differ("no_trace", b.info.no_trace ? "true" : "false",
             first.info.no_trace ? "true" : "false");
  }
}

// "I/N" → {I, N} with 0 ≤ I < N; {-1, -1} for anything else.
std::pair<int, int> ShardIndex(const std::string& shard) {
  int index = -1, count = -1;
  char end = 0;
  if (std::sscanf(shard.c_str(), "%d/%d%c", &index, &count, &end) != 2) return {-1, -1};
  if (index < 0 || index >= count) return {-1, -1};
  return {index, count};
}

// The shards of N that no folder holds, "I/N" each: a shard folder holds its own, a merge
// made with --allow-incomplete every shard but its missing_shards (so that the missing shard
// merged in later completes it), a whole batch every shard. N is that of the first folder
// that tells it. Throws for
// folders that are not shards of one N.
std::vector<std::string> MissingShards(const std::vector<std::string>& dirs,
                                       const std::vector<BatchFile>& batches) {
  int count = -1;
  size_t teller = 0;  // the folder that told N
  for (size_t i = 0; i < batches.size() && count < 0; ++i) {
    const BatchInfo& info = batches[i].info;
    const std::string told = !info.shard.empty()           ? info.shard
                             : info.missing_shards.empty() ? ""
                                                           : info.missing_shards[0];
    count = ShardIndex(told).second;
    teller = i;
  }
  if (count <= 0) return {};  // whole batches only
  std::vector<int> held(static_cast<size_t>(count), 0);
  for (size_t i = 0; i < batches.size(); ++i) {
    const BatchInfo& info = batches[i].info;
    if (info.shard.empty() && info.missing_shards.empty()) {  // a whole batch holds every shard
      for (int& shard : held) ++shard;
      continue;
    }
    const std::string& told = info.shard.empty() ? info.missing_shards[0] : info.shard;
    if (ShardIndex(told).second != count) {
      throw InputError(
          dirs[i], 0, info.shard.empty() ? "missing_shards" : "shard",
          "is '" + told + "', not a shard of " + std::to_string(count) + " like " + dirs[teller]);
    }
    if (!info.shard.empty()) {
      ++held[static_cast<size_t>(ShardIndex(info.shard).first)];
      continue;
    }
    std::vector<int> lacks(static_cast<size_t>(count), 0);
    for (const std::string& shard : info.missing_shards) {
      if (ShardIndex(shard).second != count) {
        throw InputError(dirs[i], 0, "missing_shards",
                         "holds '" + shard + "', not a shard of " + std::to_string(count));
      }
      lacks[static_cast<size_t>(ShardIndex(shard).first)] = 1;
    }
    for (int k = 0; k < count; ++k)
      held[static_cast<size_t>(k)] += 1 - lacks[static_cast<size_t>(k)];
  }
  std::vector<std::string> missing;
  for (int k = 0; k < count; ++k) {
    if (held[static_cast<size_t>(k)] == 0)
      missing.push_back(std::to_string(k) + "/" + std::to_string(count));
  }
  return missing;
}

// The shards must make one batch: every I of one N, none stopped early, from one revision,
// on the same inputs (unless the policy allows otherwise). Names the first folder that
// breaks it. Returns the missing shards a merge --allow-incomplete records.
std::vector<std::string> CheckShardsFormOneBatch(const std::vector<std::string>& dirs,
                                                 const std::vector<BatchFile>& batches,
                                                 const MergePolicy& policy) {
  if (!policy.allow_mismatch) CheckShardsMatch(dirs, batches);
  const std::vector<std::string> missing = MissingShards(dirs, batches);
  if (policy.allow_incomplete) return missing;
  for (size_t i = 0; i < batches.size(); ++i) {
    const BatchFile& b = batches[i];
    if (b.info.interrupted_of > 0) {
      throw InputError(dirs[i], 0, "interrupted",
                       "was stopped early: " + std::to_string(b.runs.size()) + " of its " +
                           std::to_string(b.info.interrupted_of) +
                           " runs finished, so the merge would be incomplete (run the shard "
                           "again, or --allow-incomplete merges what is there)");
    }
    const bool still_missing = std::any_of(
        b.info.missing_shards.begin(), b.info.missing_shards.end(), [&](const std::string& shard) {
          return std::find(missing.begin(), missing.end(), shard) != missing.end();
        });
    if (still_missing) {
      throw InputError(dirs[i], 0, "missing_shards",
                       "is a merge made with --allow-incomplete, without shard " +
                           b.info.missing_shards.front() +
                           (b.info.missing_shards.size() > 1 ? " and others" : "") +
                           ": merge the missing shards in with it (or --allow-incomplete again)");
    }
  }
  if (!missing.empty()) {
    std::string list;
    for (const std::string& shard : missing) list += (list.empty() ? "" : ", ") + shard;
    throw InputError(dirs[0], 0, "shard",
                     "shard " + list +
                         " missing: the merge would be incomplete "
                         "(--allow-incomplete merges what is there)");
  }
  return missing;
}

// For a merge that holds a stopped shard (--allow-incomplete): the runs its shards were to
// have (a whole shard's are all there), so that the merged summary says what is missing;
// 0 when none was stopped.
size_t MergedRunsPlanned(const std::vector<BatchFile>& batches) {
  size_t planned = 0;
  bool stopped = false;
  for (const BatchFile& b : batches) {
    stopped = stopped || b.info.interrupted_of > 0;
    planned += b.info.interrupted_of > 0 ? b.info.interrupted_of : b.runs.size();
  }
  return stopped ? planned : 0;
}

// The revision the merged batch ran on: the shards' (all the same unless allowed).
std::string MergedRevision(const std::vector<BatchFile>& batches) {
  std::string revision = batches.front().git_revision;
  for (const BatchFile& b : batches) {
    if (b.git_revision != batches.front().git_revision) return "mixed";
  }
  return revision;
}

// Adds `file` of a shard to the merged inputs, once: the same path, or the same content
// under another path (./s.yaml), is there already. The same path with other content (a
// merge --allow-mismatch) records the digest "mixed", as git_revision does.
void AddInput(const BatchInfo& shard, const std::string& file, BatchInfo& merged) {
  const std::string digest = DigestOf(shard, file);
  for (const std::string& input : merged.inputs) {
    if (!digest.empty() && DigestOf(merged, input) == digest) return;
    if (input == file) {
      if (DigestOf(merged, input) != digest) merged.input_digests[input] = "mixed";
      return;
    }
  }
  merged.inputs.push_back(file);
  if (!digest.empty()) merged.input_digests.emplace(file, digest);
}

void AddModelFiles(const BatchInfo& shard, BatchInfo& merged) {
  for (const auto& [file, digest] : shard.model_digests) {
    const auto [it, inserted] = merged.model_digests.emplace(file, digest);
    if (!inserted && it->second != digest) it->second = "mixed";
  }
}

}  // namespace

MergePlan PlanMerge(const std::vector<std::string>& dirs, const MergePolicy& policy) {
  std::vector<BatchFile> batches;
  for (const std::string& dir : dirs) batches.push_back(ReadBatchFile(dir));
  MergePlan plan;
  plan.info.git_revision = MergedRevision(batches);
  for (size_t d = 0; d < dirs.size(); ++d) {
    for (const std::string& file : batches[d].info.inputs)
      AddInput(batches[d].info, file, plan.info);
    AddModelFiles(batches[d].info, plan.info);
    plan.info.no_trace = plan.info.no_trace || batches[d].info.no_trace;
    if (!batches[d].info.controllers.empty()) plan.info.controllers = batches[d].info.controllers;
    plan.info.shards.push_back(dirs[d]);
    for (const BatchRun& listed : batches[d].runs) {
      if (plan.source.count(listed.id))
        throw InputError(dirs[d], 0, "",
                         "run '" + listed.id + "' is also in " + plan.source[listed.id]);
      plan.source[listed.id] = dirs[d];
      plan.runs.push_back(ReadListedRun(dirs[d], listed.id));
    }
  }
  plan.info.missing_shards = CheckShardsFormOneBatch(dirs, batches, policy);
  plan.info.interrupted_of = MergedRunsPlanned(batches);
  std::sort(plan.info.inputs.begin(), plan.info.inputs.end());
  return plan;
}

std::string WriteMerge(const MergePlan& plan, const std::string& out_dir) {
  for (const metrics::RunMetrics& run : plan.runs)
    CopyRunFolder(plan.source.at(run.run), out_dir, run.run);
  return WriteBatchOutputs(out_dir, plan.runs, plan.info);
}

}  // namespace lc3sim::batch
