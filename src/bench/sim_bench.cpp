#include "lc3sim/bench/sim_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "bench/timing.h"
#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/scenario/scenario.h"
#include "lc3sim/sim/physics_engine.h"

namespace lc3sim::bench {
namespace {

using Clock = std::chrono::steady_clock;

// The UR10 of ur10_point and Baxter's two arms of baxter_mirror, robust LC³ on every
// chain; ENGINE and DURATION are filled in.
constexpr const char* kUr10Scenario = R"(
name: bench_ur10
sim: {engine: ENGINE, dt: 0.001, duration: DURATION}
robots: [{name: ur10, model: ur10}]
controllers: [{name: lc3_robust, type: lc3, mode: robust}]
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    start: {q: [0, 0, 0, 0, 0, 0]}
    targets: [{position: [-0.3, -0.25, 0.35], frame: start}]
)";

constexpr const char* kBaxterScenario = R"(
name: bench_baxter
sim: {engine: ENGINE, dt: 0.001, duration: DURATION}
robots: [{name: baxter, model: baxter}]
controllers: [{name: lc3_robust, type: lc3, mode: robust}]
chains:
  - name: right
    base_link: base
    tip_link: right_hand
    task: {gains: 2.0, damping: 0.02}
    start: {q: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5]}
    targets: [{position: [0.15, -0.2, 0.15], frame: start}]
  - name: left
    base_link: base
    tip_link: left_hand
    task: {gains: 2.0, damping: 0.02}
    start: {q: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]}
    targets: [{position: [0.15, 0.2, 0.15], frame: start}]
)";

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos;
       at = text.find(key, at + value.size())) {
    text.replace(at, key.size(), value);
  }
  return text;
}

scenario::RunSpec BenchRun(const char* scenario_text, const char* engine, double duration) {
  char number[32];
  std::snprintf(number, sizeof number, "%.17g", duration);
  const std::string text = Replace(Replace(scenario_text, "ENGINE", engine), "DURATION", number);
  std::vector<scenario::RunSpec> runs = scenario::ParseRuns(text, "bench.yaml");
  return std::move(runs.front());
}

// Wall time of one whole ExecuteRun [s]; throws if the run fails.
double TimeRun(const scenario::RunSpec& run, runner::RunRecord* record) {
  const auto start = Clock::now();
  runner::RunRecord result = runner::ExecuteRun(run);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (result.failed)
    throw std::runtime_error("bench --sim: run " + run.id + " failed: " + result.failure);
  if (record != nullptr) *record = std::move(result);
  return seconds;
}

// Replays the commands of `record` open loop on a fresh engine of the run's kind, from the
// run's start state, and appends the wall time of every Step() [µs] to `samples`.
void TimePhysicsSteps(const scenario::RunSpec& run, const runner::RunRecord& record,
                      std::vector<double>& samples) {
  const scenario::Scenario& s = run.scenario;
  sim::EngineOptions options;
  options.kind = s.sim.engine;
  options.dt = s.sim.dt;
  std::unique_ptr<sim::PhysicsEngine> engine = sim::MakePhysicsEngine(options);
  const kinematics::RobotModel& model =
      *s.robots.front().robot_model;  // loaded once by the scenario
  const int robot = engine->AddRobot(model, s.robots.front().X_W_root);
  const size_t joints = model.joints().size();
  std::vector<double> q(joints, 0.0), dq(joints, 0.0), command(joints, 0.0);
  // robot joint of each chain joint
  std::vector<std::vector<int>> joint_of(record.chains.size());
  for (size_t c = 0; c < record.chains.size(); ++c) {
    const runner::ChainRecord& chain = record.chains[c];
    for (int i = 0; i < chain.dof; ++i) {
      joint_of[c].push_back(model.FindJoint(chain.joint_names[i]));
      q[joint_of[c][i]] = chain.q[i];  // measured = true state: no noise, no delay
      dq[joint_of[c][i]] = chain.dq[i];
    }
  }
  engine->SetState(robot, q, dq);
  for (size_t k = 0; k < record.t.size(); ++k) {
    for (size_t c = 0; c < record.chains.size(); ++c) {
      const runner::ChainRecord& chain = record.chains[c];
      for (int i = 0; i < chain.dof; ++i) command[joint_of[c][i]] = chain.dq_cmd[k * chain.dof + i];
    }
    engine->SetVelocityCommand(robot, command);
    const auto start = Clock::now();
    engine->Step();
    const auto stop = Clock::now();
    samples.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  engine->GetState(robot, q, dq);
}

// Mean wall time the controllers took per loop step of `record` [µs]: what
// Controller::Step() measured of itself, summed over the chains.
double ControllerStepUs(const runner::RunRecord& record) {
  if (record.t.empty()) return 0.0;
  double total = 0.0;
  for (const runner::ChainRecord& chain : record.chains) {
    for (double us : chain.controller_time_us) total += us;
  }
  return total / static_cast<double>(record.t.size());
}

SimTiming TimeEngine(const char* engine, const char* robot, const char* scenario_text,
                     const SimBenchOptions& options) {
  const scenario::RunSpec timed = BenchRun(scenario_text, engine, options.duration);
  const scenario::RunSpec one_step = BenchRun(scenario_text, engine, timed.scenario.sim.dt);
  const long steps = std::lround(options.duration / timed.scenario.sim.dt);
  TimeRun(timed, nullptr);  // warm-up: file caches, allocator
  std::vector<double> loop_us, controller_us, physics_us;
  runner::RunRecord record;
  for (int r = 0; r < options.repetitions; ++r) {
    const double whole = TimeRun(timed, &record);
    const double setup = TimeRun(one_step, nullptr);
    loop_us.push_back(1e6 * (whole - setup) / static_cast<double>(steps - 1));
    controller_us.push_back(ControllerStepUs(record));
    TimePhysicsSteps(timed, record, physics_us);
  }
  SimTiming timing;
  timing.engine = engine;
  timing.robot = robot;
  timing.chains = static_cast<int>(record.chains.size());
  for (const runner::ChainRecord& chain : record.chains) timing.joints += chain.dof;
  timing.dt = timed.scenario.sim.dt;
  timing.physics_step = internal::Summarise(physics_us);
  timing.loop_step_us = internal::Summarise(loop_us).median_us;
  timing.controller_step_us = internal::Summarise(controller_us).median_us;
  timing.overhead_us =
      timing.loop_step_us - timing.physics_step.mean_us - timing.controller_step_us;
  timing.real_time_factor = timing.loop_step_us > 0.0 ? 1e6 * timing.dt / timing.loop_step_us : 0.0;
  return timing;
}

}  // namespace

double SimTiming::LoopOverPhysics() const {
  return physics_step.median_us > 0.0 ? loop_step_us / physics_step.median_us : 0.0;
}

double SimTiming::OverheadOverPhysics() const {
  return physics_step.mean_us > 0.0 ? overhead_us / physics_step.mean_us : 0.0;
}

SimBenchResult RunSimBench(const SimBenchOptions& options) {
  if (!(options.duration >= 0.01) || !std::isfinite(options.duration)) {
    throw std::invalid_argument("bench --sim: duration must be finite and >= 0.01 s");
  }
  if (options.repetitions < 1) throw std::invalid_argument("bench --sim: repetitions must be >= 1");
  SimBenchResult result;
  result.options = options;
  for (const char* engine : {"bullet", "kinematic"}) {
    result.timings.push_back(TimeEngine(engine, "ur10", kUr10Scenario, options));
    result.timings.push_back(TimeEngine(engine, "baxter", kBaxterScenario, options));
  }
  return result;
}

std::string SimBenchJson(const SimBenchResult& result) {
  nlohmann::ordered_json json;
  json["sim"]["duration_s"] = result.options.duration;
  json["sim"]["repetitions"] = result.options.repetitions;
  for (const SimTiming& t : result.timings) {
    json["sim"]["engines"][t.engine][t.robot] = {{"chains", t.chains},
                                                 {"joints", t.joints},
                                                 {"dt_s", t.dt},
                                                 {"physics_step_us",
                                                  {{"median_us", t.physics_step.median_us},
                                                   {"p99_us", t.physics_step.p99_us},
                                                   {"mean_us", t.physics_step.mean_us},
                                                   {"max_us", t.physics_step.max_us}}},
                                                 {"loop_step_us", t.loop_step_us},
                                                 {"controller_step_us", t.controller_step_us},
                                                 {"overhead_us", t.overhead_us},
                                                 {"loop_over_physics", t.LoopOverPhysics()},
                                                 {"overhead_over_physics", t.OverheadOverPhysics()},
                                                 {"real_time_factor", t.real_time_factor}};
  }
  return json.dump(2) + "\n";
}

std::string SimBenchTable(const SimBenchResult& result) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-8s %6s %10s %8s %8s %9s %9s %9s %9s %9s %9s\n",
                "engine", "robot", "joints", "physics_us", "p99_us", "mean_us", "loop_us",
                "ctrl_us", "over_us", "loop/phys", "over/phys", "realtime");
  text += line;
  for (const SimTiming& t : result.timings) {
    std::snprintf(line, sizeof line,
                  "%-10s %-8s %6d %10.3f %8.3f %8.3f %9.3f %9.3f %9.3f %9.2f %9.2f %8.0fx\n",
                  t.engine.c_str(), t.robot.c_str(), t.joints, t.physics_step.median_us,
                  t.physics_step.p99_us, t.physics_step.mean_us, t.loop_step_us,
                  t.controller_step_us, t.overhead_us, t.LoopOverPhysics(), t.OverheadOverPhysics(),
                  t.real_time_factor);
    text += line;
  }
  text +=
      "physics: PhysicsEngine::Step() (median, p99, mean); loop: one step of runner::ExecuteRun "
      "(measure,\n"
      "kinematics, robust LC3, recording, physics), set-up excluded; ctrl: Controller::Step() of "
      "every chain\n"
      "in that loop (its own timing, mean per step); over: loop - mean physics - ctrl "
      "(measurement,\n"
      "kinematics, reference, recording); loop/phys: loop / median physics; over/phys: over / "
      "mean physics;\n"
      "realtime: simulated / wall time of the loop\n";
  // over is a difference of three medians and means: below their noise it comes out < 0
  for (const SimTiming& t : result.timings) {
    if (t.overhead_us >= 0.0) continue;
    text += "note: over is negative (" + t.engine + ", " + t.robot +
            "): the loop overhead is below the timing noise of this run; a longer "
            "--sim-duration or more --sim-repetitions measure it\n";
    break;
  }
  return text;
}

}  // namespace lc3sim::bench
