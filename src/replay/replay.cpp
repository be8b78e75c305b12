#include "lc3sim/replay/replay.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/input_file.h"
#include "lc3sim/common/quantile.h"
#include "lc3sim/metrics/metrics_json.h"

namespace lc3sim::replay {

namespace {

// The intervals between the log's rows (t strictly increases: ReadJointLog()).
std::vector<double> RowIntervals(const std::vector<double>& t) {
  std::vector<double> intervals(t.size() - 1);
  for (size_t k = 1; k < t.size(); ++k) intervals[k - 1] = t[k] - t[k - 1];
  return intervals;
}

// The log's period: the median interval, which a dropped sample or a pause does not move
// as it moves the mean.
double Period(std::vector<double> intervals) {
  std::sort(intervals.begin(), intervals.end());
  return QuantileOfSorted(intervals, 0.5);
}

// A warning when some rows are not about one period apart (dropped samples, a pause, a
// burst): each row is one controller step of sim.dt however far apart the rows are.
std::string IrregularRowsWarning(const JointLog& log, const std::vector<double>& intervals,
                                 double period) {
  int irregular = 0;
  size_t worst = 0;
  for (size_t k = 0; k < intervals.size(); ++k) {
    const double ratio = intervals[k] / period;
    if (ratio > 1.5 || ratio < 0.5) ++irregular;
    if (std::fabs(std::log(ratio)) > std::fabs(std::log(intervals[worst] / period))) worst = k;
  }
  if (irregular == 0) return "";
  std::ostringstream text;
  text.precision(3);
  text << log.file << ": " << irregular << " of the " << intervals.size()
       << " intervals between its rows " << (irregular == 1 ? "is" : "are")
       << " not within half of their median " << period * 1e3
       << " ms (the furthest: " << intervals[worst] * 1e3 << " ms, line " << log.line[worst + 1]
       << " after line " << log.line[worst]
       << "); each row is one controller step of sim.dt, so a gap or a burst of rows is "
          "replayed as if the rows were sim.dt apart";
  return text.str();
}

// A period no sim.dt can have: most likely t is not in seconds (ROS time stamps in
// nanoseconds, a logger's microseconds). Refused rather than warned about, because the
// log's t becomes the traces' t and every time in metrics.json (convergence_time_s, a
// target's hold), which would all be off by the unit's factor.
[[noreturn]] void ThrowTimeUnitError(const JointLog& log, double period) {
  std::ostringstream text;
  text.precision(3);
  text << "its rows are " << period << " s apart (the median interval), more than any "
       << "sim.dt may be (" << scenario::kMaxDt
       << " s): t must be in seconds; divide time stamps in nanoseconds or microseconds by "
          "1e9 or 1e6";
  throw InputError(log.file, log.line.size() > 1 ? log.line[1] : 0, "t", text.str());
}

// Recorded positions this far beyond a joint's limits [rad] ([m]), or velocities this many
// times a joint's velocity limit, are no excursion a robot makes: most likely the log is in
// other units (degrees, millimetres). The shipped batch's own traces reach 6.3× (DLS on
// baxter_joint_limits, which ignores the limits), a log in degrees/s 57× at full speed.
constexpr double kImplausibleExcess = 0.5;
constexpr double kImplausibleSpeedRatio = 20.0;

// The recorded value (rows × n, row-major) whose `badness` is largest, if above `threshold`.
struct Outlier {
  bool found = false;
  size_t row = 0, joint = 0;
  double badness = 0.0;
};
template <typename Badness>
Outlier FurthestOutlier(const std::vector<double>& values, size_t n, double threshold,
                        Badness badness) {
  Outlier worst;
  worst.badness = threshold;
  for (size_t k = 0; k * n < values.size(); ++k) {
    for (size_t i = 0; i < n; ++i) {
      const double b = badness(values[k * n + i], i);
      if (b > worst.badness) worst = {true, k, i, b};
    }
  }
  return worst;
}

// A warning for the chain's joint whose recorded q lies furthest beyond its limits, by more
// than kImplausibleExcess, else for the one whose q̇ is the largest multiple of its velocity
// limit, above kImplausibleSpeedRatio; "" when neither is.
std::string RangeWarning(const JointLog& log, const scenario::ChainSpec& chain, size_t c) {
  const kinematics::JointLimits& L = chain.joint_limits;
  const runner::RecordedChain& recorded = log.states.chains[c];
  const size_t n = static_cast<size_t>(L.size());
  auto speed_limit = [&](size_t i) {
    return std::max(std::fabs(L.dq_min[i]), std::fabs(L.dq_max[i]));
  };
  const Outlier q = FurthestOutlier(recorded.q, n, kImplausibleExcess, [&](double v, size_t i) {
    return std::max(v - L.q_max[i], L.q_min[i] - v);
  });
  const Outlier dq =
      FurthestOutlier(recorded.dq, n, kImplausibleSpeedRatio,
                      [&](double v, size_t i) { return std::fabs(v) / speed_limit(i); });
  const Outlier& worst = q.found ? q : dq;
  if (!worst.found) return "";
  const auto& joint = chain.chain_model->joints()[worst.joint];
  const bool prismatic = joint.type == kinematics::JointType::kPrismatic;
  const size_t at = worst.row * n + worst.joint;
  std::ostringstream text;
  text.precision(4);
  text << log.file << ":" << log.line[worst.row] << ": " << chain.name;
  if (q.found) {
    text << ".q." << joint.name << " is " << recorded.q[at] << ", " << worst.badness
         << (prismatic ? " m" : " rad") << " beyond its limits [" << L.q_min[worst.joint] << ", "
         << L.q_max[worst.joint] << "]: is q in "
         << (prismatic ? "m (not mm)" : "rad (not degrees)") << "?";
  } else {
    text << ".dq." << joint.name << " is " << recorded.dq[at] << ", " << worst.badness
         << "× its velocity limit " << speed_limit(worst.joint) << ": is dq in "
         << (prismatic ? "m/s (not mm/s)" : "rad/s (not degrees/s)") << "?";
  }
  return text.str();
}

// What a log of time stamps (t0 ≠ 0) must be told: its times are shifted.
std::string TimeOriginNote(const JointLog& log) {
  std::ostringstream text;
  text.precision(17);
  text << log.file << ": its t starts at " << log.t0
       << " s; the replay counts time from its first row: the traces' t, the scenario's "
          "reference and the metrics' times are the log's t "
       << (log.t0 < 0 ? "+ " : "- ") << std::abs(log.t0) << " s";
  return text.str();
}

}  // namespace

std::vector<std::string> LogRangeWarnings(const JointLog& log, const scenario::Scenario& scenario) {
  std::vector<std::string> warnings;
  for (size_t c = 0; c < scenario.chains.size(); ++c) {
    if (std::string warning = RangeWarning(log, scenario.chains[c], c); !warning.empty())
      warnings.push_back(std::move(warning));
  }
  return warnings;
}

std::vector<std::string> LogRateWarnings(const JointLog& log,
                                         const std::vector<scenario::RunSpec>& runs) {
  const std::vector<double>& t = log.states.t;
  if (t.size() < 2) return {};
  const std::vector<double> intervals = RowIntervals(t);
  const double period = Period(intervals);
  if (period > scenario::kMaxDt) ThrowTimeUnitError(log, period);
  std::set<double> warned;
  std::vector<std::string> warnings;
  for (const scenario::RunSpec& run : runs) {
    const double dt = run.scenario.sim.dt;
    if (std::fabs(period - dt) <= 0.01 * dt || !warned.insert(dt).second) continue;
    std::ostringstream text;
    text.precision(3);
    text << log.file << ": its rows are " << period * 1e3 << " ms apart (the median interval), "
         << run.scenario.file << "'s sim.dt is " << dt * 1e3
         << " ms: each controller takes its command to act for sim.dt, so its acceleration "
            "bounds and commands are those of "
         << dt * 1e3 << " ms steps; set sim.dt: " << period
         << " in the scenario to replay at the log's rate";
    warnings.push_back(text.str());
  }
  if (std::string irregular = IrregularRowsWarning(log, intervals, period); !irregular.empty()) {
    warnings.push_back(std::move(irregular));
  }
  return warnings;
}

namespace {

// Whether a replay uses the scenario field at sweep path `path`: it starts from the log's
// first row (not chains[i].start), runs as long as the log and steps no engine
// (runner::ReplayRun), so none of the simulation's own settings act.
bool ReplayIgnores(const std::string& path) {
  for (const std::string prefix :
       {"sim.engine", "sim.duration", "sim.seed", "sim.noise", "sim.delay_steps",
        "sim.abort_joint_speed", "sim.gravity", "sim.faults"}) {
    if (path.compare(0, prefix.size(), prefix) == 0 &&
        (path.size() == prefix.size() || path[prefix.size()] == '.' || path[prefix.size()] == '['))
      return true;
  }
  const size_t start = path.find("].start.");
  return path.compare(0, 7, "chains[") == 0 && start != std::string::npos &&
         path.find('.') == start + 1;
}

// The first line from `sweep:` on that holds `text` (0 when none does).
int SweepLineHolding(const std::string& file, const std::string& text) {
  std::istringstream lines(ReadInputFile(file, InputLimits::kScenarioBytes, "YAML"));
  bool in_sweep = false;
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    in_sweep = in_sweep || line.compare(0, 6, "sweep:") == 0;
    if (in_sweep && line.find(text) != std::string::npos) return number;
  }
  return 0;
}

// A sweep over what a replay ignores would give runs that are one and the same, each
// labelled with its own sweep value: refused, naming the path and its line.
void RequireSweepsThatAReplayUses(const std::string& scenario_path,
                                  const std::vector<scenario::RunSpec>& runs) {
  for (const scenario::RunSpec& run : runs) {
    for (const auto& [path, value] : run.sweep_values) {
      if (!ReplayIgnores(path)) continue;
      const std::string written = path.substr(0, path.find('[', path.find('.')));
      throw InputError(scenario_path, SweepLineHolding(scenario_path, written), "sweep",
                       "sweeps " + path +
                           ", which a replay does not use (it starts from the log's first row, "
                           "runs as long as the log and simulates nothing): its runs would be "
                           "one and the same; remove it from the sweep to replay the file");
    }
  }
}

// The run the log's recorded commands are measured in: the file's own limits and targets,
// not one sweep point's (the first of a grid over ddq_max judged them against its 0.5).
scenario::RunSpec RecordedRunSpec(const std::string& scenario_path) {
  std::vector<scenario::RunSpec> runs = scenario::LoadRunsWithoutSweep(scenario_path);
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  scenario::RunSpec recorded = runs.front();
  recorded.id = recorded.scenario.name + "-" + kRecordedVariant;
  recorded.variant = kRecordedVariant;
  return recorded;
}

}  // namespace

ReplayPlan PlanReplay(const std::string& log_path, const std::string& scenario_path,
                      bool log_reference) {
  ReplayPlan plan;
  plan.scenario_file = scenario_path;
  plan.runs = batch::ExpandScenarioFiles({scenario_path});
  RequireSweepsThatAReplayUses(scenario_path, plan.runs);
  // every run of a file has the same chains and joints; sweeps change numbers only
  plan.log = ReadJointLog(log_path, plan.runs.front().scenario, log_reference);
  plan.warnings = LogRateWarnings(plan.log, plan.runs);
  for (std::string& warning : LogRangeWarnings(plan.log, plan.runs.front().scenario))
    plan.warnings.push_back(std::move(warning));
  plan.notes = plan.log.notes;
  if (plan.log.t0 != 0.0) plan.notes.push_back(TimeOriginNote(plan.log));
  if (!plan.log.has_commands()) return plan;
  scenario::RunSpec recorded = RecordedRunSpec(scenario_path);
  for (const scenario::RunSpec& run : plan.runs) {
    if (run.id == recorded.id) {
      const auto& controllers = run.scenario.controllers;
      const auto variant = std::find_if(controllers.begin(), controllers.end(),
                                        [&](const auto& c) { return c.name == run.variant; });
      throw InputError(scenario_path, variant != controllers.end() ? variant->line : 0,
                       "controllers",
                       "run id '" + run.id + "' is the one of the log's recorded commands; " +
                           "rename the controller variant");
    }
  }
  plan.recorded_run = recorded.id;
  plan.runs.push_back(std::move(recorded));
  return plan;
}

runner::RunRecord RecordedRun(const ReplayPlan& plan, const scenario::RunSpec& base) {
  runner::RunRecord record = runner::ReplayRun(base, plan.log.states);
  record.id = plan.recorded_run;
  record.variant = kRecordedVariant;
  for (size_t c = 0; c < record.chains.size(); ++c) {
    runner::ChainRecord& chain = record.chains[c];
    chain.controller = chain.mode = chain.variant = kRecordedVariant;
    chain.dq_cmd.assign(plan.log.dq_cmd[c].begin(),
                        plan.log.dq_cmd[c].begin() + chain.dq_cmd.size());
    std::fill(chain.status.begin(), chain.status.end(), control::StepStatus::kOk);
    std::fill(chain.controller_time_us.begin(), chain.controller_time_us.end(), 0.0);
    chain.counters = control::ControllerCounters{};
    chain.counters.steps = static_cast<std::int64_t>(chain.status.size());
  }
  return record;
}

void CheckReplayOutputFolder(const ReplayPlan& plan, const std::string& output_dir,
                             const std::string& field) {
  namespace fs = std::filesystem;
  std::error_code error;
  for (const scenario::RunSpec& run : plan.runs) {
    const fs::path folder = fs::path(output_dir) / run.id;
    if (fs::equivalent(plan.log.file, folder / "trace.csv", error)) {
      throw InputError(output_dir, 0, field,
                       "the replay would write run " + run.id + " over the log it reads (" +
                           plan.log.file + "); choose another output folder");
    }
    const fs::path metrics = folder / "metrics.json";
    if (!fs::is_regular_file(metrics, error)) continue;
    std::string engine;
    try {
      engine = metrics::ReadMetricsJson(metrics.string()).engine;
    } catch (const std::exception&) {
      continue;  // not a run's readable outputs: as `run` does, the replay replaces it
    }
    if (engine != "replay") {
      throw InputError(output_dir, 0, field,
                       folder.string() + " holds a run of engine '" + engine +
                           "' (a simulation) with the id of this replay's run, which would "
                           "replace it; choose another output folder");
    }
  }
}

batch::BatchResult ExecuteReplay(const ReplayPlan& plan, batch::BatchOptions options) {
  batch::BatchInfo info;
  batch::SetInputs(info, {plan.scenario_file, plan.log.file});
  batch::SetModelFiles(info, plan.runs);
  options.execute = [&plan](const scenario::RunSpec& run) {
    if (run.id == plan.recorded_run) return RecordedRun(plan, plan.runs.front());
    return runner::ReplayRun(run, plan.log.states);
  };
  return batch::ExecuteBatch(plan.runs, options, info);
}

}  // namespace lc3sim::replay
