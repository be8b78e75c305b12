#include "lc3sim/gate/gate.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <map>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/atomic_file.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/gate/claims_file.h"
#include "lc3sim/json/reader.h"

namespace lc3sim::gate {
namespace {

namespace fs = std::filesystem;
using json::Document;
using metrics::MetricValue;

// The tolerance of a metric no key matches, when the baseline has no "default".
constexpr Tolerance kDefaultTolerance{1e-6, 1e-3};

// The tolerances of a new baseline.
Document DefaultTolerances() {
  return {{"default", {{"abs", kDefaultTolerance.abs}, {"rel", kDefaultTolerance.rel}}},
          {"converged", {{"abs", 0}, {"rel", 0}}},
          {"convergence_time_s", {{"abs", 0.01}, {"rel", 0.0}}},
          {"violations", {{"abs", 0}, {"rel", 0}}},
          {"lp", {{"abs", 0}, {"rel", 0}}},
          {"invalid_input_steps", {{"abs", 0}, {"rel", 0}}}};
}

// abs and rel, each finite and ≥ 0: a negative one made equal values "moved".
Tolerance ReadTolerance(const json::Value& value) {
  auto part = [&value](const char* key) {
    const double number = value[key].Number();
    if (!(number >= 0.0) || !std::isfinite(number)) value[key].Expected("a number ≥ 0");
    return number;
  };
  return Tolerance{part("abs"), part("rel")};
}

// A gated value as the baseline holds it: true/false, an integer count, a number, or null
// for none.
MetricValue ReadValue(const json::Value& value) {
  MetricValue v;
  if (value.IsBool()) {
    v.kind = MetricValue::Kind::kFlag;
    v.flag = value.Bool();
  } else if (value.IsInteger()) {
    v.kind = MetricValue::Kind::kCount;
    v.count = value.Integer();
  } else if (value.IsNumber() || value.IsNull()) {
    v.real = value.NumberOrNull();
  } else {
    value.Expected("true, false, a number or null");
  }
  return v;
}

// The value as metrics.json and the baseline write it.
Document ValueJson(const MetricValue& value) {
  switch (value.kind) {
    case MetricValue::Kind::kFlag:
      return Document(value.flag);
    case MetricValue::Kind::kCount:
      return Document(value.count);
    case MetricValue::Kind::kReal:
      break;
  }
  return std::isfinite(value.real) ? Document(value.real) : Document(nullptr);
}

BaselineRun ReadRun(const json::Value& value) {
  BaselineRun run;
  run.failed = value["failed"].Bool();
  for (const auto& [chain, metrics] : value["chains"].Members()) {
    std::vector<std::pair<std::string, MetricValue>> values;
    for (const auto& [name, metric] : metrics.Members())
      values.emplace_back(name, ReadValue(metric));
    run.chains.emplace_back(chain, std::move(values));
  }
  return run;
}

bool BeginsAMetricName(const Baseline& baseline, const std::string& key) {
  for (const auto& [id, run] : *baseline.runs) {
    for (const auto& [chain, values] : run.chains) {
      for (const auto& [name, value] : values) {
        if (KeyCovers(key, name)) return true;
      }
    }
  }
  return false;
}

// A tolerance key must be "default" or cover some metric (KeyCovers): a misspelt one
// (`violationz`) left its metrics on the default tolerance, unsaid. Each is an object of
// abs and rel alone: a misspelt `rell` beside them was ignored.
void RequireTolerancesThatApply(const json::Value& tolerances, const Baseline& baseline) {
  for (const auto& [key, tolerance] : tolerances.Members()) {
    for (const auto& [field, value] : tolerance.Members()) {
      if (field != "abs" && field != "rel") value.Fail("unknown key (allowed: abs, rel)");
    }
    if (key.empty()) tolerance.Fail("an empty key names no metric");
    if (!baseline.runs || baseline.runs->empty()) continue;  // a claims-only baseline
    if (key != "default" && !BeginsAMetricName(baseline, key))
      tolerance.Fail(
          "names no metric of the baseline's runs, nor a group of them (a typo?), so it "
          "applies to none");
  }
}

Baseline ReadBaselineDocument(const Document& document, const std::string& path) {
  const json::Value root(document, path);
  for (const auto& [key, value] : root.Members()) {  // a misspelt section would be unread
    if (key != "comment" && key != "tolerances" && key != "runs" && key != "claims")
      value.Fail("unknown key (allowed: comment, tolerances, runs, claims)");
  }
  Baseline baseline;
  const Document defaults = DefaultTolerances();
  const json::Value tolerances =
      root.Has("tolerances") ? root["tolerances"] : json::Value(defaults, path);
  for (const auto& [key, tolerance] : tolerances.Members())
    baseline.tolerances.emplace_back(key, ReadTolerance(tolerance));
  if (root.Has("runs")) {
    baseline.runs.emplace();
    for (const auto& [id, run] : root["runs"].Members())
      baseline.runs->emplace_back(id, ReadRun(run));
  }
  if (root.Has("tolerances")) RequireTolerancesThatApply(tolerances, baseline);
  if (root.Has("claims")) {
    baseline.claims.emplace();
    for (const auto& [id, claim] : root["claims"].Members()) {
      baseline.claims->emplace_back(
          id, BaselineClaim{claim["value"].NumberOrNull(), claim["reproduced"].Bool(),
                            ReadTolerance(claim)});
    }
  }
  return baseline;
}

bool Within(double actual, double expected, double allowed) {
  const bool both_none = std::isnan(actual) && std::isnan(expected);
  return both_none || std::abs(actual - expected) <= allowed;
}

}  // namespace

bool KeyCovers(const std::string& key, const std::string& metric) {
  return !key.empty() && metric.rfind(key, 0) == 0 &&
         (metric.size() == key.size() || metric[key.size()] == '.');
}

Tolerance Baseline::ToleranceFor(const std::string& metric) const {
  Tolerance best = kDefaultTolerance;
  size_t best_length = 0;
  for (const auto& [key, tolerance] : tolerances) {
    if (key == "default") {
      if (best_length == 0) best = tolerance;
    } else if (KeyCovers(key, metric) && key.size() > best_length) {
      best = tolerance;
      best_length = key.size();
    }
  }
  return best;
}

Baseline ReadBaseline(const std::string& path) {
  return ReadBaselineDocument(json::ReadFile(path), path);
}

namespace {

using CurrentRuns = std::map<std::string, metrics::RunMetrics>;

CurrentRuns ReadCurrentRuns(const std::string& dir) {
  CurrentRuns runs;
  for (metrics::RunMetrics& run : batch::ReadBatchMetrics(dir)) {
    const std::string id = run.run;
    runs.emplace(id, std::move(run));
  }
  return runs;
}

// The gated metrics of `actual_chain` that the baseline's chain does not hold, counted per
// name into `ungated` (a baseline written before a metric was added, or edited by hand).
void CountUngatedMetrics(const std::vector<std::pair<std::string, MetricValue>>& expected_metrics,
                         const metrics::ChainMetrics& actual_chain,
                         std::map<std::string, int>& ungated) {
  for (const auto& [definition, value] : metrics::GatedValues(actual_chain)) {
    const bool held =
        std::any_of(expected_metrics.begin(), expected_metrics.end(),
                    [&](const auto& expected) { return expected.first == definition->name; });
    if (!held) ++ungated[definition->name];
  }
}

// One chain of a run: every metric of the baseline against the batch's value.
void CheckChain(const std::string& where_chain,
                const std::vector<std::pair<std::string, MetricValue>>& expected_metrics,
                const metrics::ChainMetrics& actual_chain, const Baseline& baseline,
                CheckResult& result) {
  for (const auto& [metric, expected] : expected_metrics) {
    const std::string where = where_chain + "/" + metric;
    const metrics::MetricDefinition* definition = metrics::FindMetric(metric);
    if (definition == nullptr || !definition->gated) {
      result.missing.push_back(where + ": metric missing");
      continue;
    }
    ++result.compared;
    const MetricValue actual = metrics::ValueOf(*definition, actual_chain);
    const Tolerance tolerance = baseline.ToleranceFor(metric);
    // a null baseline (NaN) matches only null, whatever the tolerance: its abs part is shown
    const double magnitude = std::isnan(expected.AsNumber()) ? 0.0 : std::abs(expected.AsNumber());
    const double allowed = tolerance.abs + tolerance.rel * magnitude;
    if (!Within(actual.AsNumber(), expected.AsNumber(), allowed)) {
      char line[512];
      std::snprintf(line, sizeof line, "%s: %s → %s (tolerance ±%.3g)", where.c_str(),
                    ValueJson(expected).dump().c_str(), ValueJson(actual).dump().c_str(), allowed);
      result.moved.push_back(line);
    }
  }
}

void CheckRuns(const std::string& dir, const Baseline& baseline, const std::string& baseline_path,
               CheckResult& result) {
  if (!baseline.runs)
    throw InputError(baseline_path, json::FieldLine(baseline_path, ""), "runs",
                     "a baseline needs a 'runs' object");
  const CurrentRuns current = ReadCurrentRuns(dir);
  std::map<std::string, bool> in_baseline;
  std::map<std::string, int> ungated;  // metric → chains of the batch without it
  for (const auto& [run_id, expected_run] : *baseline.runs) {
    in_baseline[run_id] = true;
    const auto found = current.find(run_id);
    if (found == current.end()) {
      result.missing.push_back(run_id + ": run missing from the batch");
      continue;
    }
    const metrics::RunMetrics& actual_run = found->second;
    if (actual_run.failed != expected_run.failed) {
      result.moved.push_back(run_id + ": failed " + (actual_run.failed ? "true" : "false") +
                             ", baseline " + (expected_run.failed ? "true" : "false"));
    }
    for (const auto& [chain, expected_metrics] : expected_run.chains) {
      const metrics::ChainMetrics* actual_chain = actual_run.FindChain(chain);
      if (actual_chain == nullptr) {
        result.missing.push_back(run_id + "/" + chain + ": chain missing");
        continue;
      }
      CheckChain(run_id + "/" + chain, expected_metrics, *actual_chain, baseline, result);
      CountUngatedMetrics(expected_metrics, *actual_chain, ungated);
    }
    for (const metrics::ChainMetrics& chain : actual_run.chains) {
      const bool held =
          std::any_of(expected_run.chains.begin(), expected_run.chains.end(),
                      [&](const auto& expected) { return expected.first == chain.chain; });
      if (!held) result.added.push_back("chain " + run_id + "/" + chain.chain);
    }
  }
  for (const auto& entry : current) {
    if (!in_baseline.count(entry.first)) result.added.push_back("run " + entry.first);
  }
  for (const auto& [name, chains] : ungated) {
    result.added.push_back("metric " + name + " (of " + std::to_string(chains) + " chain" +
                           (chains == 1 ? "" : "s") + " the baseline has)");
  }
}

// Each claim: its verdict must not flip, its value must stay within the claim's tolerance.
void CheckClaims(const std::string& dir, const Baseline& baseline, const std::string& baseline_path,
                 CheckResult& result) {
  if (!baseline.claims) {
    throw InputError(baseline_path, json::FieldLine(baseline_path, ""), "claims",
                     "the baseline has no 'claims' object; add one with --update");
  }
  const std::vector<Claim> claims = ReadClaimsFile((fs::path(dir) / "claims.json").string());
  std::map<std::string, const Claim*> current;
  for (const Claim& claim : claims) current.emplace(claim.id, &claim);
  std::map<std::string, bool> in_baseline;
  for (const auto& [id, expected] : *baseline.claims) {
    in_baseline[id] = true;
    const std::string where = "claim " + id;
    const auto found = current.find(id);
    if (found == current.end()) {
      result.missing.push_back(where + ": missing from the report");
      continue;
    }
    const Claim& actual = *found->second;
    ++result.compared;
    if (actual.reproduced != expected.reproduced) {
      result.moved.push_back(where + ": " +
                             (expected.reproduced ? "reproduced" : "not reproduced") + " → " +
                             (actual.reproduced ? "reproduced" : "not reproduced"));
    }
    const double allowed =
        expected.tolerance.abs + expected.tolerance.rel * std::abs(expected.value);
    if (!Within(actual.value, expected.value, allowed)) {
      char line[512];
      std::snprintf(line, sizeof line, "%s: value %.6g → %.6g (tolerance ±%.3g)", where.c_str(),
                    expected.value, actual.value, allowed);
      result.moved.push_back(line);
    }
  }
  for (const Claim& claim : claims) {
    if (!in_baseline.count(claim.id)) result.added.push_back("claim " + claim.id);
  }
}

void RequireBatchOrReport(const std::string& dir) {
  if (!batch::IsBatchFolder(dir) && !IsReportFolder(dir)) {
    throw InputError(dir, 0, "",
                     "neither a batch folder (batch.json) nor a report folder (claims.json)");
  }
}

}  // namespace

CheckResult CheckAgainstBaseline(const std::string& dir, const std::string& baseline_path) {
  RequireBatchOrReport(dir);
  if (!fs::exists(baseline_path)) {
    throw InputError(baseline_path, 0, "",
                     "no such baseline; to make one from this folder (its values, default "
                     "tolerances): lc3sim check " +
                         dir + " --baseline " + baseline_path + " --update");
  }
  const Baseline baseline = ReadBaseline(baseline_path);
  CheckResult result;
  if (batch::IsBatchFolder(dir)) CheckRuns(dir, baseline, baseline_path, result);
  if (IsReportFolder(dir)) CheckClaims(dir, baseline, baseline_path, result);
  return result;
}

namespace {

// The "runs" section from a batch folder, sorted by run id.
Document RunsJson(const std::string& dir) {
  Document runs = Document::object();
  for (const auto& [id, run] : ReadCurrentRuns(dir)) {
    Document chains = Document::object();
    for (const metrics::ChainMetrics& chain : run.chains) {
      Document values = Document::object();
      for (const auto& [metric, value] : metrics::GatedValues(chain))
        values[metric->name] = ValueJson(value);
      chains[chain.chain] = values;
    }
    runs[id] = {{"failed", run.failed}, {"chains", chains}};
  }
  return runs;
}

// The baseline's runs with those of the batch folder `dir` rewritten (and added): a batch
// of some of the runs (a shard, one scenario, an interrupted one) updates those and keeps
// the others, whose ids go to `kept`, so that an update never drops a run's gate unseen.
// In the order of the ids, as RunsJson() writes them.
Document MergedRunsJson(const std::string& dir, const Document& old,
                        std::vector<std::string>& kept) {
  const Document current = RunsJson(dir);
  std::map<std::string, Document> merged;
  if (old.contains("runs") && old.at("runs").is_object()) {
    for (const auto& [id, run] : old.at("runs").items()) {
      merged[id] = run;
      if (!current.contains(id)) kept.push_back(id);
    }
  }
  for (const auto& [id, run] : current.items()) merged[id] = run;
  Document runs = Document::object();
  for (const auto& [id, run] : merged) runs[id] = run;
  return runs;
}

// The "claims" section from a report folder: a claim keeps the tolerance it had, a new one
// takes the report's.
Document ClaimsSectionJson(const std::string& dir, const Baseline& previous) {
  Document claims = Document::object();
  for (const Claim& claim : ReadClaimsFile((fs::path(dir) / "claims.json").string())) {
    Tolerance tolerance{claim.abs_tolerance, claim.rel_tolerance};
    if (previous.claims) {
      for (const auto& [id, old] : *previous.claims) {
        if (id == claim.id) tolerance = old.tolerance;
      }
    }
    claims[claim.id] = {
        {"value", std::isfinite(claim.value) ? Document(claim.value) : Document(nullptr)},
        {"reproduced", claim.reproduced},
        {"abs", tolerance.abs},
        {"rel", tolerance.rel}};
  }
  return claims;
}

}  // namespace

namespace {

constexpr const char* kBaselineComment =
    "lc3sim regression baseline: `lc3sim check DIR --baseline FILE` compares a batch folder's "
    "gated run metrics with 'runs' and a report folder's claims with 'claims'. A tolerance "
    "applies to every run metric it names, or whose dotted name begins with it and a dot "
    "(longest key wins): allowed |actual - baseline| <= abs + rel * |baseline|; each claim "
    "carries its own abs and rel, and its verdict must not change. Regenerate with --update.";

// Serialises the read-modify-write of baselines in one folder (a CI job per shard updates
// one file at once; each had read the old file, and the last rename won): an flock on the
// folder, which the rename does not replace, so a waiter reads the file its predecessor
// wrote. Closing the descriptor releases it. A file system without flock on folders (NFS
// emulates flock with write locks, which a folder opened for reading cannot take) gets the
// update unlocked, and `problem` says so for the caller's warning.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& folder) {
    std::error_code error;
    fs::create_directories(folder, error);
    fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd_ >= 0 && ::flock(fd_, LOCK_EX) == 0) return;
    problem = "could not lock " + folder.string() + " (" + std::strerror(errno) +
              "): an update of the baseline from elsewhere at the same time may be lost";
  }
  ~FolderLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  std::string problem;  ///< why the folder is not locked, or ""

 private:
  int fd_ = -1;
};

// A batch with failed runs would make their failure the baseline, and the gate would pass
// them from then on: refused unless asked for.
void RequireNoFailedRuns(const std::string& dir, const batch::BatchFile& batch) {
  std::vector<const batch::BatchRun*> failed;
  for (const batch::BatchRun& run : batch.runs) {
    if (run.failed) failed.push_back(&run);
  }
  if (failed.empty()) return;
  throw InputError(dir, 0, "failed",
                   "run " + failed.front()->id + " failed (" + failed.front()->failure + ")" +
                       (failed.size() > 1 ? " and " + std::to_string(failed.size() - 1) + " more"
                                          : std::string()) +
                       ": the baseline would take the failure as expected and the gate pass it; "
                       "fix the run, or add --allow-failed when failing is what it should do");
}

// Refuses a batch folder an update must not take its values from.
void RequireUpdatableBatch(const std::string& dir, bool allow_failed) {
  const batch::BatchFile batch = batch::ReadBatchFile(dir);
  // a batch stopped by SIGINT or SIGTERM: its finished runs would update the baseline, and
  // the rest keep their old values, a mixture nobody chose
  if (batch.info.interrupted_of > 0) {
    throw InputError(dir, 0, "interrupted",
                     "was stopped early: " + std::to_string(batch.runs.size()) + " of its " +
                         std::to_string(batch.info.interrupted_of) +
                         " runs finished; run the batch again before updating a baseline from "
                         "it");
  }
  if (!allow_failed) RequireNoFailedRuns(dir, batch);
}

// What the update changes in the baseline `previous`, as check would say it: the values
// that moved and what is new.
CheckResult ChangesOf(const std::string& dir, const Baseline& previous,
                      const std::string& baseline_path) {
  CheckResult result;
  if (batch::IsBatchFolder(dir) && previous.runs) CheckRuns(dir, previous, baseline_path, result);
  if (IsReportFolder(dir) && previous.claims) CheckClaims(dir, previous, baseline_path, result);
  return result;
}

}  // namespace

UpdateResult UpdateBaseline(const std::string& dir, const std::string& baseline_path,
                            bool allow_failed) {
  RequireBatchOrReport(dir);
  if (batch::IsBatchFolder(dir)) RequireUpdatableBatch(dir, allow_failed);
  // a symbolic link's target is rewritten (a link shared by several checkouts stays one)
  std::error_code error;
  const fs::path file = fs::weakly_canonical(fs::absolute(baseline_path), error);
  const FolderLock lock(file.parent_path());
  UpdateResult update;
  update.warning = lock.problem;
  // The sections this folder does not provide, the tolerances and the comment are kept.
  Document old = Document::object();
  if (fs::exists(file)) old = json::ReadFile(baseline_path);
  const Baseline previous = ReadBaselineDocument(old, baseline_path);
  const CheckResult changes = ChangesOf(dir, previous, baseline_path);
  update.changed = changes.moved;
  update.added = changes.added;
  Document baseline;
  baseline["comment"] = old.contains("comment") ? old.at("comment") : Document(kBaselineComment);
  baseline["tolerances"] = old.contains("tolerances") ? old.at("tolerances") : DefaultTolerances();
  baseline["runs"] = batch::IsBatchFolder(dir) ? MergedRunsJson(dir, old, update.kept)
                     : old.contains("runs")    ? old.at("runs")
                                               : Document::object();
  if (IsReportFolder(dir)) {
    baseline["claims"] = ClaimsSectionJson(dir, previous);
  } else if (old.contains("claims")) {
    baseline["claims"] = old.at("claims");
  }
  WriteFileAtomically(file.string(), json::ToText(baseline));
  return update;
}

}  // namespace lc3sim::gate
