#include "lc3sim/replay/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "lc3sim/common/input_error.h"

namespace lc3sim::replay {

std::vector<std::string> LogRateWarnings(const JointLog& log,
                                         const std::vector<scenario::RunSpec>& runs) {
  const std::vector<double>& t = log.states.t;
  if (t.size() < 2) return {};
  const double interval = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  std::set<double> warned;
  std::vector<std::string> warnings;
  for (const scenario::RunSpec& run : runs) {
    const double dt = run.scenario.sim.dt;
    if (std::fabs(interval - dt) <= 0.01 * dt || !warned.insert(dt).second) continue;
    std::ostringstream text;
    text.precision(3);
    text << log.file << ": its rows are " << interval * 1e3 << " ms apart on average, "
         << run.scenario.file << "'s sim.dt is " << dt * 1e3
         << " ms: each controller takes its command to act for sim.dt, so its acceleration "
            "bounds and commands are those of "
         << dt * 1e3 << " ms steps; set sim.dt: " << interval
         << " in the scenario to replay at the log's rate";
    warnings.push_back(text.str());
  }
  return warnings;
}

ReplayPlan PlanReplay(const std::string& log_path, const std::string& scenario_path,
                      bool log_reference) {
  ReplayPlan plan;
  plan.runs = batch::ExpandScenarioFiles({scenario_path});
  // every run of a file has the same chains and joints; sweeps change numbers only
  plan.log = ReadJointLog(log_path, plan.runs.front().scenario, log_reference);
  plan.warnings = LogRateWarnings(plan.log, plan.runs);
  if (!plan.log.has_commands()) return plan;
  scenario::RunSpec recorded = plan.runs.front();
  recorded.id = recorded.scenario.name + "-" + kRecordedVariant;
  recorded.variant = kRecordedVariant;
  recorded.sweep_values.clear();
  for (const scenario::RunSpec& run : plan.runs) {
    if (run.id == recorded.id) {
      throw InputError(scenario_path, 0, "controllers",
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

batch::BatchResult ExecuteReplay(const ReplayPlan& plan, batch::BatchOptions options,
                                 const batch::BatchInfo& info) {
  options.execute = [&plan](const scenario::RunSpec& run) {
    if (run.id == plan.recorded_run) return RecordedRun(plan, plan.runs.front());
    return runner::ReplayRun(run, plan.log.states);
  };
  return batch::ExecuteBatch(plan.runs, options, info);
}

}  // namespace lc3sim::replay
