// lc3sim replay: a trace lc3sim wrote, replayed, gives that run's commands bit for bit; the
// recorded commands' run; the command line's outputs and its refusal of bad logs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lc3sim/batch/outputs.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/metrics/metrics.h"
#include "lc3sim/replay/replay.h"
#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/scenario.h"
#include "support/csv_text.h"
#include "support/input_error_text.h"
#include "support/run_command.h"

namespace lc3sim {
namespace {

namespace fs = std::filesystem;

// Bullet, every controller mode, a target from the start pose and one in world axes.
constexpr const char* kScenario = R"(name: replayed
sim: {duration: 0.4}
robots: [{name: ur10, model: ur10}]
controllers:
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: dls, type: dls}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0.3, 0, -0.2, 0, 0, 0.1]}
    targets:
      - {position: [0.1, 0.05, 0.0], hold: 0.2}
      - {position: [0.6, 0.2, 0.5], rpy: [3.14159, 0, 0], frame: world}
)";

fs::path Fresh(const std::string& name) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("lc3sim_replay_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path Write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ReplayTest, ReplayingAnLc3simTraceReproducesEveryControllersCommandsBitForBit) {
  const fs::path dir = Fresh("exact");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  const std::vector<scenario::RunSpec> runs = scenario::LoadRuns(scenario.string());
  ASSERT_EQ(runs.size(), 3u);
  for (const scenario::RunSpec& run : runs) {
    const runner::RunRecord simulated = runner::ExecuteRun(run);
    ASSERT_FALSE(simulated.failed) << simulated.failure;
    const replay::JointLog log =
        replay::ParseJointLog(batch::TraceCsv(simulated), "trace.csv", run.scenario, false);
    ASSERT_TRUE(log.has_commands());
    const runner::RunRecord replayed = runner::ReplayRun(run, log.states);
    ASSERT_FALSE(replayed.failed) << replayed.failure;
    ASSERT_EQ(replayed.t, simulated.t) << run.id;
    EXPECT_EQ(replayed.chains[0].dq_cmd, simulated.chains[0].dq_cmd) << run.id;
    EXPECT_EQ(replayed.chains[0].dq_cmd, log.dq_cmd[0]) << run.id;
    EXPECT_EQ(replayed.chains[0].status, simulated.chains[0].status) << run.id;
    EXPECT_EQ(replayed.engine, "replay");
  }
}

// A log of time stamps (ROS time) is replayed from t = 0: the reference's schedule and the
// metrics' times are those of the run itself, and the caller is told of the shift. The
// stamps 1.7e9 s + t hold t to their ulp, 2.4e-7 s.
TEST(ReplayTest, ALogOfTimeStampsIsReplayedFromItsFirstRow) {
  const fs::path dir = Fresh("stamps");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  const std::vector<scenario::RunSpec> runs = scenario::LoadRuns(scenario.string());
  const runner::RunRecord robust = runner::ExecuteRun(runs.front());
  ASSERT_EQ(robust.variant, "lc3_robust");
  std::string stamped;
  std::istringstream rows(batch::TraceCsv(robust));
  for (std::string row; std::getline(rows, row);) {
    if (stamped.empty()) {
      stamped = row + "\n";  // the header
      continue;
    }
    const size_t comma = row.find(',');
    std::ostringstream t;
    t.precision(17);
    t << 1.7e9 + std::stod(row.substr(0, comma));
    stamped += t.str() + row.substr(comma) + "\n";
  }
  const fs::path log = Write(dir / "stamped.csv", stamped);
  const replay::ReplayPlan plan = replay::PlanReplay(log.string(), scenario.string(), false);
  EXPECT_EQ(plan.log.t0, 1.7e9);
  EXPECT_EQ(plan.log.states.t.front(), 0.0);
  ASSERT_EQ(plan.notes.size(), 1u);
  EXPECT_NE(plan.notes[0].find("stamped.csv: its t starts at 1700000000 s; the replay counts "
                               "time from its first row"),
            std::string::npos)
      << plan.notes[0];
  EXPECT_NE(plan.notes[0].find("the log's t - 1700000000 s"), std::string::npos) << plan.notes[0];
  // a log that starts before 0 (it read "t - -5 s")
  std::string early = stamped;
  early.replace(early.find("\n1700000000") + 1, 10, "-5");
  const replay::ReplayPlan before = replay::PlanReplay(
      Write(dir / "early.csv", early.substr(0, early.find('\n', early.find('\n') + 1) + 1))
          .string(),
      scenario.string(), false);
  ASSERT_EQ(before.notes.size(), 1u);
  EXPECT_NE(before.notes[0].find("the log's t + 5 s"), std::string::npos) << before.notes[0];
  const scenario::RunSpec* robust_run = nullptr;
  for (const scenario::RunSpec& run : plan.runs) {
    if (run.variant == "lc3_robust") robust_run = &run;
  }
  ASSERT_NE(robust_run, nullptr);
  const runner::RunRecord replayed = runner::ReplayRun(*robust_run, plan.log.states);
  ASSERT_EQ(replayed.t.size(), robust.t.size());
  for (size_t k = 0; k < robust.t.size(); ++k) ASSERT_NEAR(replayed.t[k], robust.t[k], 3e-7);
  const metrics::RunMetrics from_log = metrics::ComputeRunMetrics(*robust_run, replayed);
  const metrics::RunMetrics from_run = metrics::ComputeRunMetrics(runs.front(), robust);
  // the second target follows the first after its hold, at the same step (before, a t of
  // 1.7e9 s had every hold over at once); the error is the recorded motion's
  EXPECT_NEAR(from_log.chains[0].settling_time_s, from_run.chains[0].settling_time_s, 3e-7);
  EXPECT_GT(from_run.chains[0].settling_time_s, 0.2);
  const std::vector<double>& command = replayed.chains[0].dq_cmd;
  double largest = 0.0, largest_command = 0.0;
  for (size_t i = 0; i < command.size(); ++i) {
    largest = std::max(largest, std::fabs(command[i] - robust.chains[0].dq_cmd[i]));
    largest_command = std::max(largest_command, std::fabs(command[i]));
  }
  // to the bit: t − t₀ rounds to the same step index for every schedule change here (a
  // stamp rounded below a hold's end would switch the target one step later)
  EXPECT_EQ(largest, 0.0) << "of commands up to " << largest_command << " rad/s";
}

TEST(ReplayTest, TheRecordedRunHoldsTheLogsCommandsAndTheirLimitUsage) {
  const fs::path dir = Fresh("recorded");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  const std::vector<scenario::RunSpec> runs = scenario::LoadRuns(scenario.string());
  const runner::RunRecord dls = runner::ExecuteRun(runs.back());  // ids sorted: dls last
  ASSERT_EQ(dls.variant, "dls");
  const fs::path log = Write(dir / "dls.csv", batch::TraceCsv(dls));
  const replay::ReplayPlan plan = replay::PlanReplay(log.string(), scenario.string(), false);
  ASSERT_EQ(plan.recorded_run, "replayed-recorded");
  ASSERT_EQ(plan.runs.size(), 4u);
  const runner::RunRecord recorded = replay::RecordedRun(plan, plan.runs.front());
  EXPECT_EQ(recorded.chains[0].dq_cmd, dls.chains[0].dq_cmd);
  EXPECT_EQ(recorded.chains[0].controller, "recorded");
  const metrics::RunMetrics from_log = metrics::ComputeRunMetrics(plan.runs.back(), recorded);
  const metrics::RunMetrics from_run = metrics::ComputeRunMetrics(runs.back(), dls);
  // DLS's start spike, the same from the log as from the run itself
  EXPECT_GT(from_log.chains[0].commanded.peak_ratio.acceleration, 10.0);
  EXPECT_EQ(from_log.chains[0].commanded.peak_ratio.acceleration,
            from_run.chains[0].commanded.peak_ratio.acceleration);
  EXPECT_EQ(from_log.chains[0].commanded.violations.acceleration,
            from_run.chains[0].commanded.violations.acceleration);
  // a variant of that name would write over it: refused at its line
  std::string text = kScenario;
  text.replace(text.find("name: dls, type: dls"), 9, "name: recorded");
  const fs::path clash = Write(dir / "clash.yaml", text);
  EXPECT_EQ(test::ErrorOf([&] { replay::PlanReplay(log.string(), clash.string(), false); }),
            clash.string() +
                ":7: controllers: run id 'replayed-recorded' is the one of the log's recorded "
                "commands; rename the controller variant");
}

// A sweep of a replayed scenario: each point's controllers replay the log, the recorded
// commands are measured against the file's own limits (they were against the grid's first
// point: 0.5 instead of 3), and a sweep over what a replay does not use is refused.
TEST(ReplayTest, ASweptScenarioMeasuresTheRecordedCommandsOnTheFilesOwnLimits) {
  const fs::path dir = Fresh("swept");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  const std::vector<scenario::RunSpec> runs = scenario::LoadRuns(scenario.string());
  const fs::path log = Write(dir / "dls.csv", batch::TraceCsv(runner::ExecuteRun(runs.back())));
  std::string text = kScenario;
  text.replace(text.find("    targets:"), 0, "    limits: {ddq_max: [3, 3, 3, 3, 3, 3]}\n");
  const fs::path swept =
      Write(dir / "swept.yaml", text +
                                    "sweep: {grid: {\"chains[0].limits.ddq_max\": "
                                    "[[0.5, 0.5, 0.5, 0.5, 0.5, 0.5], "
                                    "[10, 10, 10, 10, 10, 10]]}}\n");
  const replay::ReplayPlan plan = replay::PlanReplay(log.string(), swept.string(), false);
  ASSERT_EQ(plan.runs.size(), 7u);  // 2 points × 3 variants, and the recorded commands
  const scenario::RunSpec& recorded = plan.runs.back();
  ASSERT_EQ(recorded.id, "replayed-recorded");
  EXPECT_EQ(recorded.scenario.chains[0].joint_limits.ddq_max[0], 3.0);
  EXPECT_TRUE(recorded.sweep_values.empty());
  EXPECT_EQ(plan.runs.front().scenario.chains[0].joint_limits.ddq_max[0], 0.5);
  for (const std::string& sweep :
       {std::string("sweep: {random: {count: 2, ranges: {\"chains[0].start.dq\": [-1, 1]}}}"),
        std::string("sweep:\n  grid:\n    sim.duration: [0.3, 0.4]\n")}) {
    const fs::path ignored = Write(dir / "ignored.yaml", std::string(kScenario) + sweep + "\n");
    try {
      replay::PlanReplay(log.string(), ignored.string(), false);
      ADD_FAILURE() << "a sweep a replay ignores was accepted: " << sweep;
    } catch (const InputError& error) {
      const std::string line = sweep.rfind("sweep: {", 0) == 0
                                   ? ":16: sweep: sweeps chains[0].start.dq"
                                   : ":18: sweep: sweeps sim.duration";
      EXPECT_NE(std::string(error.what()).find(ignored.string() + line), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find("which a replay does not use"), std::string::npos);
    }
  }
}

// A replay records every row of its log as a run records its steps, within the same bound:
// 5·10⁷ values (400 MB), here 1 + 5 · 6 + 7 = 38 per step of a UR10 chain. A 2·10⁶-row log
// took 1.2 GB before.
TEST(ReplayTest, ALogHasAtMostTheRowsARunOfItsScenarioMayRecord) {
  const fs::path dir = Fresh("rows");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  EXPECT_EQ(scenario::MaxRecordedSteps(scenario::LoadRuns(scenario.string()).front().scenario),
            static_cast<long long>(5e7 / 38));
}

TEST(ReplayTest, TheCommandWritesTheOutputsOfRunForEveryVariantAndTheRecordedCommands) {
  const fs::path dir = Fresh("command");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  const auto run = test::RunLc3sim("run " + scenario.string() + " --controllers lc3_robust -o " +
                                   (dir / "run").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const fs::path trace = dir / "run" / "replayed-lc3_robust" / "trace.csv";
  const auto replay = test::RunLc3sim("replay " + trace.string() + " --scenario " +
                                      scenario.string() + " -j 2 -o " + (dir / "out").string());
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  for (const char* file : {"summary.csv", "summary.md", "batch.json"})
    EXPECT_TRUE(fs::exists(dir / "out" / file)) << file;
  for (const char* id :
       {"replayed-lc3_robust", "replayed-lc3_paper", "replayed-dls", "replayed-recorded"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / id / "trace.csv")) << id;
    EXPECT_TRUE(fs::exists(dir / "out" / id / "metrics.json")) << id;
  }
  // the replayed robust LC³ commands what the run commanded, column for column; the run's
  // motor effort (an engine's) is the one column a replay, which steps none, does not have
  const std::string run_trace = Read(trace);
  EXPECT_NE(run_trace.find(",arm.effort.shoulder_pan_joint,"), std::string::npos);
  const std::string ran = test::WithoutColumns(run_trace, ".effort."),
                    replayed = Read(dir / "out" / "replayed-lc3_robust" / "trace.csv");
  EXPECT_EQ(replayed.find(".effort."), std::string::npos);
  EXPECT_EQ(replayed.substr(0, replayed.find('\n')), ran.substr(0, ran.find('\n')));
  EXPECT_EQ(replayed, ran);
  EXPECT_NE(Read(dir / "out" / "summary.csv").find("replayed-recorded"), std::string::npos);
}

TEST(ReplayTest, ABadLogIsExitTwoNamingFileLineAndColumnWithNothingWritten) {
  const fs::path dir = Fresh("bad");
  const fs::path scenario = Write(dir / "replayed.yaml", kScenario);
  const std::string header =
      "t,arm.q.shoulder_pan_joint,arm.q.shoulder_lift_joint,arm.q.elbow_joint,arm.q.wrist_1_joint,"
      "arm.q.wrist_2_joint,arm.q.wrist_3_joint,arm.dq.shoulder_pan_joint,"
      "arm.dq.shoulder_lift_joint,arm.dq.elbow_joint,arm.dq.wrist_1_joint,arm.dq.wrist_2_joint,"
      "arm.dq.wrist_3_joint\n";
  const fs::path log =
      Write(dir / "bad.csv", header + "0,0,-1.57,1.57,-1.57,-1.57,0,0,0,0,0,0,0\n" +
                                 "0.001,0,-1.57,1.57,-1.57,-1.57,0,0,0,nan,0,0,0\n");
  const fs::path out = dir / "out";
  const auto result = test::RunLc3sim("replay " + log.string() + " --scenario " +
                                      scenario.string() + " -o " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(log.string() + ":3: column 10 (arm.dq.elbow_joint): not a finite "
                                              "number, got 'nan'"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace lc3sim
