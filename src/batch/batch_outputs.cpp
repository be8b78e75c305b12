// Per batch outputs: summary.csv, summary.md and batch.json.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/batch/statistics.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/json/reader.h"
#include "lc3sim/metrics/metric_table.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::batch {
namespace {

namespace fs = std::filesystem;
using json::Document;
using metrics::ChainMetrics;
using metrics::MetricDefinition;
using metrics::RunMetrics;

// A summary cell: a flag true/false (as CSV readers parse booleans), a count as is, a real
// to 6 digits, nothing for none.
std::string Cell(const metrics::MetricValue& value) {
  switch (value.kind) {
    case metrics::MetricValue::Kind::kFlag:
      return value.flag ? "true" : "false";
    case metrics::MetricValue::Kind::kCount:
      return std::to_string(value.count);
    case metrics::MetricValue::Kind::kReal:
      break;
  }
  if (!std::isfinite(value.real)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value.real);
  return buffer;
}

std::vector<const RunMetrics*> SortedById(const std::vector<RunMetrics>& runs) {
  std::vector<const RunMetrics*> sorted;
  for (const RunMetrics& run : runs) sorted.push_back(&run);
  std::sort(sorted.begin(), sorted.end(),
            [](const RunMetrics* a, const RunMetrics* b) { return a->run < b->run; });
  return sorted;
}

// A run's failure in one cell of both tables: no commas (CSV), no '|' (Markdown), no line
// breaks. Names in the other cells cannot hold these (common/safe_name.h).
std::string FailureCell(const RunMetrics& run) {
  std::string failure = run.failed ? run.failure : "";
  std::replace(failure.begin(), failure.end(), ',', ';');
  std::replace(failure.begin(), failure.end(), '|', '/');
  std::replace(failure.begin(), failure.end(), '\n', ' ');
  std::replace(failure.begin(), failure.end(), '\r', ' ');
  return failure;
}

// Every sweep path of the batch, sorted: one summary.csv column each.
std::vector<std::string> SweepPaths(const std::vector<const RunMetrics*>& runs) {
  std::vector<std::string> paths;
  for (const RunMetrics* run : runs) {
    for (const auto& entry : run->sweep) paths.push_back(entry.first);
  }
  std::sort(paths.begin(), paths.end());
  paths.erase(std::unique(paths.begin(), paths.end()), paths.end());
  return paths;
}

// The run's value at each of `paths` (empty where the run's scenario does not sweep it).
std::string SweepCells(const RunMetrics& run, const std::vector<std::string>& paths) {
  std::string cells;
  for (const std::string& path : paths) {
    cells += ',';
    for (const auto& [field, value] : run.sweep) {
      if (field != path) continue;
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.10g", value);
      cells += buffer;
    }
  }
  return cells;
}

// summary.csv: every run × chain with its sweep values and every summary column;
// summary.md: the narrower set.
void SummaryRows(const std::vector<const RunMetrics*>& runs, std::string& csv, std::string& md) {
  const std::vector<std::string> sweep_paths = SweepPaths(runs);
  csv = "run,scenario,variant,engine,chain,status,failure,controller,mode";
  for (const std::string& path : sweep_paths) csv += "," + path;
  md = "| run | chain | status | controller | mode";
  std::string rule = "|---|---|---|---|---";
  for (const MetricDefinition& metric : metrics::MetricTable()) {
    if (metric.summary_column == nullptr) continue;
    csv += std::string(",") + metric.summary_column;
    if (metric.in_summary_md) {
      md += std::string(" | ") + metric.summary_column;
      rule += "|---";
    }
  }
  csv += "\n";
  md += " |\n" + rule + "|\n";
  for (const RunMetrics* run : runs) {
    const std::string failure = FailureCell(*run);
    auto row = [&](const std::string& chain_name, const ChainMetrics* chain) {
      const std::string& variant = chain ? run->VariantOf(*chain) : run->variant;
      csv += run->run + "," + run->scenario + "," + variant + "," + run->engine + "," + chain_name +
             "," + (run->failed ? "failed" : "ok") + "," + failure;
      md += "| " + run->run + " | " + chain_name + " | " +
            (run->failed ? "FAILED: " + failure : "ok");
      const std::string controller = chain ? chain->controller : "",
                        mode = chain ? chain->mode : "";
      csv += "," + controller + "," + mode + SweepCells(*run, sweep_paths);
      md += " | " + controller + " | " + mode;
      for (const MetricDefinition& metric : metrics::MetricTable()) {
        if (metric.summary_column == nullptr) continue;
        const std::string value = chain != nullptr ? Cell(metrics::ValueOf(metric, *chain)) : "";
        csv += "," + value;
        if (metric.in_summary_md) md += " | " + value;
      }
      csv += "\n";
      md += " |\n";
    };
    if (run->chains.empty()) row("", nullptr);
    for (const ChainMetrics& chain : run->chains) row(chain.chain, &chain);
  }
}

// Totals per scenario × controller variant: how a sweep's runs add up.
std::string TotalsMd(const std::vector<const RunMetrics*>& runs) {
  struct Totals {
    long runs = 0, failed = 0, converged = 0;
    std::vector<long long> counts;
  };
  std::vector<const MetricDefinition*> totalled;
  std::string header = "| scenario | variant | chain | runs | failed | converged",
              rule = "|---|---|---|---|---|---";
  for (const MetricDefinition& metric : metrics::MetricTable()) {
    if (metric.total_column == nullptr) continue;
    totalled.push_back(&metric);
    header += std::string(" | ") + metric.total_column;
    rule += "|---";
  }
  std::map<std::tuple<std::string, std::string, std::string>, Totals> totals;
  for (const RunMetrics* run : runs) {
    for (const ChainMetrics& chain : run->chains) {
      Totals& t = totals[{run->scenario, run->VariantOf(chain), chain.chain}];
      t.counts.resize(totalled.size());
      ++t.runs;
      t.failed += run->failed;
      t.converged += chain.converged;
      for (size_t i = 0; i < totalled.size(); ++i)
        t.counts[i] += metrics::ValueOf(*totalled[i], chain).count;
    }
  }
  std::string md =
      "\n## Totals by scenario, controller variant and chain\n\n`runs`: the runs of that "
      "scenario × variant (every sweep point); `failed`, `converged`: how many of them; every "
      "other column: steps summed over those runs (`cmd`/`actual`: steps beyond that limit, "
      "once however many joints are beyond, of the command against the measured state and of "
      "the measured state; `true`: of the simulated state, free of measurement noise and "
      "delay; `cmd change`: of the command's own change per step, what the actuator sees; "
      "`lp`: the LP's infeasible and recovered steps, and the steps robust LC³ found blocked (a "
      "joint at a bound the task needs crossed; docs/controllers.md, \"Blocked steps\"); "
      "`effort sat`: steps with a motor at its "
      "effort limit, where the arm cannot follow its command). "
      "Distributions per variant and per sweep value are in statistics.md.\n\n" +
      header + " |\n" + rule + "|\n";
  for (const auto& [key, t] : totals) {
    const auto& [scenario, variant, chain] = key;
    md += "| " + scenario + " | " + variant + " | " + chain + " | " + std::to_string(t.runs) +
          " | " + std::to_string(t.failed) + " | " + std::to_string(t.converged);
    for (long long count : t.counts) md += " | " + std::to_string(count);
    md += " |\n";
  }
  return md;
}

std::string GitRevision() {
  const std::string command = "git -C '" LC3SIM_SOURCE_DIR "' rev-parse HEAD 2>/dev/null";
  std::string revision;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[128];
    while (fgets(buffer, sizeof buffer, pipe)) revision += buffer;
    pclose(pipe);
  }
  while (!revision.empty() && std::isspace(static_cast<unsigned char>(revision.back())))
    revision.pop_back();
  return revision.empty() ? "unknown" : revision;
}

Document Sweep(const std::vector<std::pair<std::string, double>>& sweep) {
  Document object = Document::object();
  for (const auto& [field, value] : sweep) object[field] = value;
  return object;
}

// FNV-1a, 64 bits, of a file's bytes: to tell one text from another, not a secure hash.
std::string FileDigest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t hash = 14695981039346656037ull;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      hash ^= static_cast<unsigned char>(buffer[i]);
      hash *= 1099511628211ull;
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string BatchJson(const std::vector<const RunMetrics*>& runs, const BatchInfo& info) {
  Document batch;
  batch["lc3sim_version"] = LC3SIM_VERSION;
  batch["git_revision"] = info.git_revision.empty() ? GitRevision() : info.git_revision;
  batch["versions"] = {
      {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"compiler", __VERSION__}};
  batch["inputs"] = info.inputs;
  if (!info.input_digests.empty()) batch["input_digests"] = info.input_digests;
  if (!info.model_digests.empty()) batch["model_digests"] = info.model_digests;
  batch["no_trace"] = info.no_trace;
  batch["shard"] = info.shard.empty() ? Document(nullptr) : Document(info.shard);
  batch["controllers"] = info.controllers.empty() ? Document(nullptr) : Document(info.controllers);
  if (!info.shards.empty()) batch["merged_from"] = info.shards;
  if (info.interrupted_of > 0) batch["interrupted"] = {{"runs_planned", info.interrupted_of}};
  if (!info.missing_shards.empty()) batch["missing_shards"] = info.missing_shards;
  Document list = Document::array();
  int failed = 0;
  for (const RunMetrics* run : runs) {
    list.push_back({{"id", run->run},
                    {"scenario_file", run->scenario_file},
                    {"variant", run->variant},
                    {"seed", run->seed},
                    {"sweep", Sweep(run->sweep)},
                    {"failed", run->failed},
                    {"failure", run->failed ? Document(run->failure) : Document(nullptr)}});
    failed += run->failed;
  }
  batch["runs"] = list;
  batch["failed"] = failed;
  return json::ToText(batch);
}

}  // namespace

std::string FilterText(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

void SetInputs(BatchInfo& info, std::vector<std::string> files) {
  info.input_digests.clear();
  for (const std::string& file : files) info.input_digests[file] = FileDigest(file);
  info.inputs = std::move(files);
}

void SetModelFiles(BatchInfo& info, const std::vector<scenario::RunSpec>& runs) {
  info.model_digests.clear();
  for (const scenario::RunSpec& run : runs) {
    for (const scenario::RobotSpec& robot : run.scenario.robots) {
      for (const std::string& file :
           {robot.robot_model ? robot.robot_model->source() : "", scenario::LimitsFileOf(robot)}) {
        const std::string path = fs::path(file).lexically_normal().string();  // a/../b: b
        if (!file.empty() && !info.model_digests.count(path))
          info.model_digests[path] = FileDigest(file);
      }
    }
  }
}

std::string WriteBatchOutputs(const std::string& out_dir, const std::vector<RunMetrics>& unsorted,
                              const BatchInfo& info) {
  const std::vector<const RunMetrics*> runs = SortedById(unsorted);
  std::string csv, rows;
  SummaryRows(runs, csv, rows);
  const size_t failed =
      std::count_if(runs.begin(), runs.end(), [](const RunMetrics* run) { return run->failed; });
  std::string stopped = info.interrupted_of > 0
                            ? "**Interrupted**: " + std::to_string(runs.size()) + " of the " +
                                  std::to_string(info.interrupted_of) + " runs finished.\n\n"
                            : "";
  if (!info.missing_shards.empty()) {
    std::string shards;
    for (const std::string& shard : info.missing_shards)
      shards += (shards.empty() ? "" : ", ") + shard;
    stopped += "**Incomplete**: merged without shard" +
               std::string(info.missing_shards.size() == 1 ? " " : "s ") + shards +
               " (--allow-incomplete).\n\n";
  }
  const std::string md = "# lc3sim batch summary\n\n" + stopped + std::to_string(runs.size()) +
                         " runs, " + std::to_string(failed) + " failed.\n\n" + rows +
                         TotalsMd(runs);
  WriteFileAtomically((fs::path(out_dir) / "summary.csv").string(), csv);
  WriteFileAtomically((fs::path(out_dir) / "summary.md").string(), md);
  std::vector<RunMetrics> ordered;
  for (const RunMetrics* run : runs) ordered.push_back(*run);
  std::vector<GroupStatistics> groups = ComputeStatistics(ordered);
  const std::vector<GroupStatistics> sweep_groups = ComputeSweepStatistics(ordered);
  groups.insert(groups.end(), sweep_groups.begin(), sweep_groups.end());
  WriteFileAtomically((fs::path(out_dir) / "statistics.csv").string(), StatisticsCsv(groups));
  WriteFileAtomically((fs::path(out_dir) / "statistics.md").string(), StatisticsMd(groups));
  WriteFileAtomically((fs::path(out_dir) / "batch.json").string(), BatchJson(runs, info));
  return md;
}

}  // namespace lc3sim::batch
