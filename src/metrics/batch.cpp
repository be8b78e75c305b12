#include "lc3sim/metrics/batch.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"

namespace lc3sim::metrics {
namespace fs = std::filesystem;
namespace {

using Json = nlohmann::ordered_json;

Json ParseJson(const std::string& text, const std::string& source) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& error) {
    throw InputError(source, 0, "", std::string("malformed JSON: ") + error.what());
  }
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The metrics a baseline gates, flattened to dotted names (timing and limits excluded).
std::vector<std::pair<std::string, Json>> GatedMetrics(const Json& chain) {
  std::vector<std::pair<std::string, Json>> out;
  for (const char* key : {"converged", "convergence_time_s", "settling_time_s", "final_position_error_m",
                          "final_orientation_error_rad", "jerk_rms", "invalid_input_steps",
                          "velocity_fallback_steps"}) {
    if (chain.contains(key)) out.emplace_back(key, chain[key]);
  }
  if (chain.contains("joint_centring")) {
    for (const auto& [name, value] : chain["joint_centring"].items()) out.emplace_back("joint_centring." + name, value);
  }
  for (const char* group : {"violations", "max_violation", "peak_ratio"}) {
    for (const char* kind : {"commanded", "actual", "true", "command_change"}) {
      if (!chain[group].contains(kind)) continue;
      for (const auto& [name, value] : chain[group][kind].items()) {
        out.emplace_back(std::string(group) + "." + kind + "." + name, value);
      }
    }
  }
  for (const char* group : {"lp", "path"}) {
    for (const auto& [name, value] : chain[group].items()) out.emplace_back(std::string(group) + "." + name, value);
  }
  return out;
}

std::string GitRevision() {
  const std::string command = "git -C '" LC3SIM_SOURCE_DIR "' rev-parse HEAD 2>/dev/null";
  std::string revision;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[128];
    while (fgets(buffer, sizeof buffer, pipe)) revision += buffer;
    pclose(pipe);
  }
  while (!revision.empty() && std::isspace(static_cast<unsigned char>(revision.back()))) revision.pop_back();
  return revision.empty() ? "unknown" : revision;
}

std::string Cell(const Json& value) {
  if (value.is_null()) return "";
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number_float()) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value.get<double>());
    return buffer;
  }
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

struct Column {
  const char* header;
  const char* path;  // JSON pointer inside a chain object
};
constexpr Column kColumns[] = {
    {"controller", "/controller"},
    {"mode", "/mode"},
    {"converged", "/converged"},
    {"convergence_time_s", "/convergence_time_s"},
    {"final_position_error_m", "/final_position_error_m"},
    {"final_orientation_error_rad", "/final_orientation_error_rad"},
    {"cmd_position_violations", "/violations/commanded/position"},
    {"cmd_velocity_violations", "/violations/commanded/velocity"},
    {"cmd_acceleration_violations", "/violations/commanded/acceleration"},
    {"actual_position_violations", "/violations/actual/position"},
    {"actual_velocity_violations", "/violations/actual/velocity"},
    {"actual_acceleration_violations", "/violations/actual/acceleration"},
    {"peak_cmd_velocity_ratio", "/peak_ratio/commanded/velocity"},
    {"peak_cmd_acceleration_ratio", "/peak_ratio/commanded/acceleration"},
    {"peak_actual_acceleration_ratio", "/peak_ratio/actual/acceleration"},
    {"lp_solves", "/lp/solves"},
    {"lp_infeasible", "/lp/infeasible"},
    {"lp_recovered", "/lp/recovered"},
    {"path_max_deviation_m", "/path/max_deviation_m"},
    {"jerk_rms", "/jerk_rms"},
};

// The narrower set shown in summary.md and on the terminal.
constexpr const char* kReadableColumns[] = {"controller", "mode", "converged", "convergence_time_s",
                                            "final_position_error_m", "cmd_acceleration_violations",
                                            "actual_position_violations", "peak_cmd_acceleration_ratio",
                                            "lp_infeasible", "lp_recovered", "path_max_deviation_m"};

std::vector<Json> SortedRuns(const std::vector<std::string>& texts) {
  std::vector<Json> runs;
  for (const std::string& text : texts) runs.push_back(ParseJson(text, "metrics.json"));
  std::sort(runs.begin(), runs.end(), [](const Json& a, const Json& b) {
    return a["run"].get<std::string>() < b["run"].get<std::string>();
  });
  return runs;
}

}  // namespace

std::string WriteBatchOutputs(const std::string& out_dir, std::vector<std::string> metrics_texts,
                              const BatchInfo& info) {
  const std::vector<Json> runs = SortedRuns(metrics_texts);

  // summary.csv: every run × chain, the full column set
  std::string csv = "run,scenario,variant,engine,chain,status,failure";
  for (const Column& column : kColumns) csv += std::string(",") + column.header;
  csv += "\n";
  std::string md = "| run | chain | status";
  std::string rule = "|---|---|---";
  for (const char* header : kReadableColumns) {
    md += std::string(" | ") + header;
    rule += "|---";
  }
  md += " |\n" + rule + "|\n";
  int failed = 0;
  for (const Json& run : runs) {
    const bool run_failed = run["failed"].get<bool>();
    failed += run_failed;
    std::string failure = run_failed ? run["failure"].get<std::string>() : "";
    std::replace(failure.begin(), failure.end(), ',', ';');
    std::replace(failure.begin(), failure.end(), '\n', ' ');
    const Json& chains = run["chains"];
    auto row = [&](const std::string& chain_name, const Json* chain) {
      csv += Cell(run["run"]) + "," + Cell(run["scenario"]) + "," + Cell(run["variant"]) + "," +
             Cell(run["engine"]) + "," + chain_name + "," + (run_failed ? "failed" : "ok") + "," + failure;
      md += "| " + Cell(run["run"]) + " | " + chain_name + " | " + (run_failed ? "FAILED: " + failure : "ok");
      for (const Column& column : kColumns) {
        const std::string value = chain != nullptr ? Cell(chain->value(Json::json_pointer(column.path), Json())) : "";
        csv += "," + value;
        for (const char* readable : kReadableColumns) {
          if (std::string(readable) == column.header) md += " | " + value;
        }
      }
      csv += "\n";
      md += " |\n";
    };
    if (chains.empty()) row("", nullptr);
    for (const auto& [name, chain] : chains.items()) row(name, &chain);
  }
  md = "# lc3sim batch summary\n\n" + std::to_string(runs.size()) + " runs, " + std::to_string(failed) +
       " failed.\n\n" + md;

  // Totals per scenario × controller variant: how a sweep's runs add up.
  struct Totals {
    long runs = 0, failed = 0, converged = 0;
    long long counts[8] = {};
  };
  constexpr const char* kTotalled[8] = {"/violations/commanded/position", "/violations/commanded/velocity",
                                        "/violations/commanded/acceleration", "/violations/actual/position",
                                        "/violations/actual/velocity", "/violations/actual/acceleration",
                                        "/lp/infeasible", "/lp/recovered"};
  std::map<std::pair<std::string, std::string>, Totals> totals;
  for (const Json& run : runs) {
    for (const auto& [name, chain] : run["chains"].items()) {
      Totals& t = totals[{run["scenario"].get<std::string>(), run["variant"].get<std::string>() + "/" + name}];
      ++t.runs;
      t.failed += run["failed"].get<bool>();
      t.converged += chain.value("converged", false);
      for (int i = 0; i < 8; ++i) t.counts[i] += chain.value(Json::json_pointer(kTotalled[i]), 0LL);
    }
  }
  md += "\n## Totals by scenario and controller\n\nStep counts summed over the runs.\n\n"
        "| scenario | variant/chain | runs | failed | converged | cmd pos | cmd vel | cmd acc | actual pos | actual vel | actual acc | lp infeasible | lp recovered |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [key, t] : totals) {
    md += "| " + key.first + " | " + key.second + " | " + std::to_string(t.runs) + " | " + std::to_string(t.failed) +
          " | " + std::to_string(t.converged);
    for (long long count : t.counts) md += " | " + std::to_string(count);
    md += " |\n";
  }

  Json batch;
  batch["lc3sim_version"] = LC3SIM_VERSION;
  batch["git_revision"] = GitRevision();
  batch["versions"] = {{"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                     std::to_string(EIGEN_MINOR_VERSION)},
                       {"compiler", __VERSION__}};
  batch["inputs"] = info.inputs;
  batch["shard"] = info.shard.empty() ? Json(nullptr) : Json(info.shard);
  batch["controllers"] = info.controllers.empty() ? Json(nullptr) : Json(info.controllers);
  if (!info.shards.empty()) batch["merged_from"] = info.shards;
  Json list = Json::array();
  for (const Json& run : runs) {
    list.push_back({{"id", run["run"]}, {"scenario_file", run["scenario_file"]}, {"variant", run["variant"]},
                    {"seed", run["seed"]}, {"sweep", run["sweep"]}, {"failed", run["failed"]},
                    {"failure", run["failure"]}});
  }
  batch["runs"] = list;
  batch["failed"] = failed;

  WriteFileAtomically((fs::path(out_dir) / "summary.csv").string(), csv);
  WriteFileAtomically((fs::path(out_dir) / "summary.md").string(), md);
  WriteFileAtomically((fs::path(out_dir) / "batch.json").string(), batch.dump(2) + "\n");
  return md;
}

std::vector<std::string> ReadBatchMetrics(const std::string& dir) {
  const std::string batch_path = (fs::path(dir) / "batch.json").string();
  if (!fs::exists(batch_path)) throw InputError(dir, 0, "", "not a batch folder: no batch.json");
  const Json batch = ParseJson(ReadText(batch_path), batch_path);
  std::vector<std::string> texts;
  for (const Json& run : batch.value("runs", Json::array())) {
    const std::string id = run.value("id", "");
    texts.push_back(ReadText((fs::path(dir) / id / "metrics.json").string()));
  }
  return texts;
}

namespace {

struct Tolerance {
  double abs = 1e-6, rel = 1e-3;
};

Json DefaultTolerances() {
  return {{"default", {{"abs", 1e-6}, {"rel", 1e-3}}},
          {"converged", {{"abs", 0}, {"rel", 0}}},
          {"convergence_time_s", {{"abs", 0.01}, {"rel", 0.0}}},
          {"violations", {{"abs", 0}, {"rel", 0}}},
          {"lp", {{"abs", 0}, {"rel", 0}}},
          {"invalid_input_steps", {{"abs", 0}, {"rel", 0}}}};
}

// The tolerance whose key is the longest prefix of `metric` ("default" otherwise).
Tolerance ToleranceFor(const Json& tolerances, const std::string& metric) {
  const Json* best = &tolerances["default"];
  size_t best_length = 0;
  for (const auto& [key, value] : tolerances.items()) {
    if (key != "default" && metric.rfind(key, 0) == 0 && key.size() > best_length) {
      best = &value;
      best_length = key.size();
    }
  }
  return Tolerance{best->value("abs", 0.0), best->value("rel", 0.0)};
}

Json BaselineRuns(const std::string& dir) {
  Json runs = Json::object();
  for (const Json& run : SortedRuns(ReadBatchMetrics(dir))) {
    Json chains = Json::object();
    for (const auto& [name, chain] : run["chains"].items()) {
      Json metrics = Json::object();
      for (const auto& [metric, value] : GatedMetrics(chain)) metrics[metric] = value;
      chains[name] = metrics;
    }
    runs[run["run"].get<std::string>()] = {{"failed", run["failed"]}, {"chains", chains}};
  }
  return runs;
}

double AsNumber(const Json& value) {
  if (value.is_boolean()) return value.get<bool>() ? 1.0 : 0.0;
  if (value.is_number()) return value.get<double>();
  return std::nan("");
}

}  // namespace

namespace {

bool IsBatch(const std::string& dir) { return fs::exists(fs::path(dir) / "batch.json"); }
bool IsReport(const std::string& dir) { return fs::exists(fs::path(dir) / "claims.json"); }

void RequireBatchOrReport(const std::string& dir) {
  if (!IsBatch(dir) && !IsReport(dir)) {
    throw InputError(dir, 0, "", "neither a batch folder (batch.json) nor a report folder (claims.json)");
  }
}

Json ReadClaims(const std::string& dir) {
  const std::string path = (fs::path(dir) / "claims.json").string();
  const Json claims = ParseJson(ReadText(path), path);
  if (!claims.contains("claims") || !claims["claims"].is_object()) {
    throw InputError(path, 0, "claims", "a claims file needs a 'claims' object");
  }
  return claims["claims"];
}

void CheckRuns(const std::string& dir, const Json& baseline, const std::string& baseline_path, CheckResult& result) {
  if (!baseline.contains("runs") || !baseline["runs"].is_object()) {
    throw InputError(baseline_path, 0, "runs", "a baseline needs a 'runs' object");
  }
  const Json tolerances = baseline.value("tolerances", DefaultTolerances());
  const Json current = BaselineRuns(dir);
  for (const auto& [run_id, expected_run] : baseline["runs"].items()) {
    if (!current.contains(run_id)) {
      result.missing.push_back(run_id + ": run missing from the batch");
      continue;
    }
    const Json& actual_run = current[run_id];
    if (actual_run["failed"] != expected_run.value("failed", Json(false))) {
      result.moved.push_back(run_id + ": failed " + actual_run["failed"].dump() + ", baseline " +
                             expected_run.value("failed", Json(false)).dump());
    }
    for (const auto& [chain, expected_metrics] : expected_run["chains"].items()) {
      if (!actual_run["chains"].contains(chain)) {
        result.missing.push_back(run_id + "/" + chain + ": chain missing");
        continue;
      }
      const Json& actual_metrics = actual_run["chains"][chain];
      for (const auto& [metric, expected] : expected_metrics.items()) {
        const std::string where = run_id + "/" + chain + "/" + metric;
        if (!actual_metrics.contains(metric)) {
          result.missing.push_back(where + ": metric missing");
          continue;
        }
        ++result.compared;
        const double a = AsNumber(actual_metrics[metric]), e = AsNumber(expected);
        const Tolerance tolerance = ToleranceFor(tolerances, metric);
        const double allowed = tolerance.abs + tolerance.rel * std::abs(e);
        const bool both_null = std::isnan(a) && std::isnan(e);
        if (!both_null && !(std::abs(a - e) <= allowed)) {
          char line[512];
          std::snprintf(line, sizeof line, "%s: %s → %s (tolerance ±%.3g)", where.c_str(),
                        expected.dump().c_str(), actual_metrics[metric].dump().c_str(), allowed);
          result.moved.push_back(line);
        }
      }
    }
  }
  for (const auto& [run_id, run] : current.items()) {
    (void)run;
    if (!baseline["runs"].contains(run_id)) result.added.push_back("run " + run_id);
  }
}

// Each claim: its verdict must not flip, its value must stay within the claim's tolerance.
void CheckClaims(const std::string& dir, const Json& baseline, const std::string& baseline_path, CheckResult& result) {
  if (!baseline.contains("claims") || !baseline["claims"].is_object()) {
    throw InputError(baseline_path, 0, "claims", "the baseline has no 'claims' object; add one with --update");
  }
  const Json current = ReadClaims(dir);
  for (const auto& [id, expected] : baseline["claims"].items()) {
    const std::string where = "claim " + id;
    if (!current.contains(id)) {
      result.missing.push_back(where + ": missing from the report");
      continue;
    }
    const Json& actual = current[id];
    ++result.compared;
    if (actual.value("reproduced", false) != expected.value("reproduced", false)) {
      result.moved.push_back(where + ": " + (expected.value("reproduced", false) ? "reproduced" : "not reproduced") +
                             " → " + (actual.value("reproduced", false) ? "reproduced" : "not reproduced"));
    }
    const double a = AsNumber(actual.value("value", Json(nullptr))), e = AsNumber(expected.value("value", Json(nullptr)));
    const double allowed = expected.value("abs", 0.0) + expected.value("rel", 0.0) * std::abs(e);
    if (!(std::isnan(a) && std::isnan(e)) && !(std::abs(a - e) <= allowed)) {
      char line[512];
      std::snprintf(line, sizeof line, "%s: value %.6g → %.6g (tolerance ±%.3g)", where.c_str(), e, a, allowed);
      result.moved.push_back(line);
    }
  }
  for (const auto& [id, claim] : current.items()) {
    (void)claim;
    if (!baseline["claims"].contains(id)) result.added.push_back("claim " + id);
  }
}

}  // namespace

CheckResult CheckAgainstBaseline(const std::string& dir, const std::string& baseline_path) {
  RequireBatchOrReport(dir);
  const Json baseline = ParseJson(ReadText(baseline_path), baseline_path);
  CheckResult result;
  if (IsBatch(dir)) CheckRuns(dir, baseline, baseline_path, result);
  if (IsReport(dir)) CheckClaims(dir, baseline, baseline_path, result);
  return result;
}

void UpdateBaseline(const std::string& dir, const std::string& baseline_path) {
  RequireBatchOrReport(dir);
  Json old = Json::object();
  if (fs::exists(baseline_path)) old = ParseJson(ReadText(baseline_path), baseline_path);
  Json baseline;
  baseline["comment"] =
      "lc3sim regression baseline: `lc3sim check DIR --baseline FILE` compares a batch folder's gated run metrics "
      "with 'runs' and a report folder's claims with 'claims'. A tolerance applies to every run metric whose name "
      "starts with its key (longest key wins): allowed |actual - baseline| <= abs + rel * |baseline|; each claim "
      "carries its own abs and rel, and its verdict must not change. Regenerate with --update.";
  baseline["tolerances"] = old.value("tolerances", DefaultTolerances());
  baseline["runs"] = IsBatch(dir) ? BaselineRuns(dir) : old.value("runs", Json::object());
  if (IsReport(dir)) {
    Json claims = Json::object();
    const Json previous = old.value("claims", Json::object());
    const Json current = ReadClaims(dir);
    for (const auto& [id, claim] : current.items()) {
      // A claim keeps the tolerance it had; a new one takes the report's default.
      const Json& tolerance = previous.contains(id) ? previous[id] : claim;
      claims[id] = {{"value", claim["value"]}, {"reproduced", claim["reproduced"]},
                    {"abs", tolerance.value("abs", 0.0)}, {"rel", tolerance.value("rel", 0.0)}};
    }
    baseline["claims"] = claims;
  } else if (old.contains("claims")) {
    baseline["claims"] = old["claims"];
  }
  WriteFileAtomically(baseline_path, baseline.dump(2) + "\n");
}

std::string MergeBatches(const std::vector<std::string>& dirs, const std::string& out_dir) {
  std::vector<std::string> texts;
  std::map<std::string, std::string> owner;
  BatchInfo info;
  std::error_code error;
  for (const std::string& dir : dirs) {
    const std::string batch_path = (fs::path(dir) / "batch.json").string();
    if (!fs::exists(batch_path)) throw InputError(dir, 0, "", "not a batch folder: no batch.json");
    const Json batch = ParseJson(ReadText(batch_path), batch_path);
    for (const Json& input : batch.value("inputs", Json::array())) {
      const std::string file = input.get<std::string>();
      if (std::find(info.inputs.begin(), info.inputs.end(), file) == info.inputs.end()) info.inputs.push_back(file);
    }
    if (batch.contains("controllers") && batch["controllers"].is_string()) info.controllers = batch["controllers"];
    info.shards.push_back(dir);
    for (const Json& run : batch.value("runs", Json::array())) {
      const std::string id = run.value("id", "");
      if (owner.count(id)) throw InputError(dir, 0, "", "run '" + id + "' is also in " + owner[id]);
      owner[id] = dir;
      const fs::path source = fs::path(dir) / id;
      const fs::path target = fs::path(out_dir) / id;
      texts.push_back(ReadText((source / "metrics.json").string()));
      if (fs::weakly_canonical(source, error) != fs::weakly_canonical(target, error)) {
        for (const char* file : {"trace.csv", "metrics.json"}) {
          if (fs::exists(source / file)) WriteFileAtomically((target / file).string(), ReadText((source / file).string()));
        }
      }
    }
  }
  std::sort(info.inputs.begin(), info.inputs.end());
  return WriteBatchOutputs(out_dir, texts, info);
}

}  // namespace lc3sim::metrics
