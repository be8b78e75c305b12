#include "lc3sim/bench/bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>

#include "lc3sim/common/input_error.h"
#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/urdf/urdf.h"
#include "bench/timing.h"

namespace lc3sim::bench {
namespace {

using control::Controller;
using control::ControllerInput;
using control::ControllerOutput;
using control::PseudoInverseMethod;

struct BenchMethod {
  const char* key;
  const char* label;
  std::function<std::unique_ptr<Controller>(const kinematics::JointLimits&)> make;
};

std::vector<BenchMethod> Methods() {
  auto dls = [](PseudoInverseMethod method) {
    return [method](const kinematics::JointLimits& limits) -> std::unique_ptr<Controller> {
      control::DlsParameters parameters;
      parameters.task.pseudo_inverse = method;
      return std::make_unique<control::DlsController>(parameters, limits);
    };
  };
  auto lc3 = [](PseudoInverseMethod method, control::Lc3Parameters parameters) {
    return
        [method, parameters](const kinematics::JointLimits& limits) -> std::unique_ptr<Controller> {
          control::Lc3Parameters p = parameters;
          p.task.pseudo_inverse = method;
          return std::make_unique<control::Lc3Controller>(p, limits);
        };
  };
  const control::Lc3Parameters paper_simplex = control::Lc3Parameters::Paper();  // simplex
  control::Lc3Parameters paper = paper_simplex;
  paper.lp_backend = control::LpBackend::kLpSolve;  // as the paper; needs lc3sim::lpsolve
  const control::Lc3Parameters robust = control::Lc3Parameters::Robust();  // simplex
  control::Lc3Parameters linear_first = robust;
  linear_first.objective = control::Lc3Objective::kLinearFirst;  // four-column LP
  // The first four are the paper's Fig. 3 (LC³ on lp_solve, as the paper); then the same
  // LP on the project's simplex, then robust LC³, then robust LC³ with the opt-in
  // linear-first objective (docs/controllers.md).
  return {
      {"dls_lu", "DLS-LU", dls(PseudoInverseMethod::kLu)},
      {"dls_svd", "DLS-SVD", dls(PseudoInverseMethod::kSvd)},
      {"lc3_lu", "LC3-LU", lc3(PseudoInverseMethod::kLu, paper)},
      {"lc3_svd", "LC3-SVD", lc3(PseudoInverseMethod::kSvd, paper)},
      {"lc3_lu_simplex", "LC3-LU-simplex", lc3(PseudoInverseMethod::kLu, paper_simplex)},
      {"lc3_svd_simplex", "LC3-SVD-simplex", lc3(PseudoInverseMethod::kSvd, paper_simplex)},
      {"lc3_robust_lu", "LC3-robust-LU", lc3(PseudoInverseMethod::kLu, robust)},
      {"lc3_robust_svd", "LC3-robust-SVD", lc3(PseudoInverseMethod::kSvd, robust)},
      {"lc3_linear_first_lu", "LC3-linfirst-LU", lc3(PseudoInverseMethod::kLu, linear_first)},
  };
}

// Seeded random servo states: q inside the limits, q̇ up to half the velocity limit,
// a reference pose reached by moving every joint up to 0.3 rad.
std::vector<ControllerInput> RandomStates(const scenario::LoadedChain& loaded, int count,
                                          unsigned seed) {
  const int n = loaded.chain.dof();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  kinematics::ChainData data(loaded.chain);
  std::vector<ControllerInput> states;
  for (int s = 0; s < count; ++s) {
    ControllerInput input(n);
    Eigen::VectorXd q_reference(n);
    for (int i = 0; i < n; ++i) {
      const double lo = std::max(loaded.limits.q_min[i], -M_PI);
      const double hi = std::min(loaded.limits.q_max[i], M_PI);
      input.q[i] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
      input.dq[i] = 0.5 * loaded.limits.dq_max[i] * unit(rng);
      q_reference[i] = std::clamp(input.q[i] + 0.3 * unit(rng), lo, hi);
    }
    kinematics::ForwardKinematics(loaded.chain, q_reference, data);
    input.X_BR = data.X_BT;
    kinematics::ForwardKinematics(loaded.chain, input.q, data);
    kinematics::ComputeJacobian(loaded.chain, data);
    input.X_BE = data.X_BT;
    input.J = data.J_BT_B;
    states.push_back(input);
  }
  return states;
}

// Consecutive states of a servo loop: from each of the first `segments` random states,
// `steps` control steps of robust LC³ integrated kinematically (q ← q + q̇_u Δt, q̇ ← q̇_u),
// so that each step's LP differs little from the one before, as in `lc3sim run`.
std::vector<ControllerInput> ServoStates(const scenario::LoadedChain& loaded,
                                         const std::vector<ControllerInput>& starts, int segments,
                                         int steps) {
  const control::Lc3Parameters parameters = control::Lc3Parameters::Robust();
  control::Lc3Controller driver(parameters, loaded.limits);
  ControllerOutput output(driver.dof());
  kinematics::ChainData data(loaded.chain);
  std::vector<ControllerInput> states;
  for (int segment = 0; segment < segments && segment < static_cast<int>(starts.size());
       ++segment) {
    ControllerInput input = starts[segment];
    for (int k = 0; k < steps; ++k) {
      kinematics::ForwardKinematics(loaded.chain, input.q, data);
      kinematics::ComputeJacobian(loaded.chain, data);
      input.X_BE = data.X_BT;
      input.J = data.J_BT_B;
      states.push_back(input);
      driver.Step(input, output);
      input.q += parameters.task.dt * output.dq_command;
      input.dq = output.dq_command;
    }
  }
  return states;
}

// A synthetic serial arm of n revolute joints (axes cycling z, y, x; 0.1 m links), for
// the growth of the step cost with n.
scenario::LoadedChain SyntheticChain(int n) {
  std::string urdf = "<robot name=\"chain" + std::to_string(n) + "\"><link name=\"link0\"/>";
  const char* axes[] = {"0 0 1", "0 1 0", "1 0 0"};
  for (int i = 1; i <= n; ++i) {
    urdf += "<link name=\"link" + std::to_string(i) +
            "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
            "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
            "<joint name=\"j" +
            std::to_string(i) + "\" type=\"revolute\"><parent link=\"link" + std::to_string(i - 1) +
            "\"/><child link=\"link" + std::to_string(i) +
            "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"" + axes[i % 3] +
            "\"/><limit lower=\"-2.5\" upper=\"2.5\" velocity=\"2\" effort=\"100\"/></joint>";
  }
  urdf += "</robot>";
  kinematics::RobotModel robot = urdf::ParseUrdf(urdf, "synthetic chain");
  kinematics::ChainModel chain = kinematics::MakeChain(robot, "link0", "link" + std::to_string(n));
  kinematics::JointLimits limits = kinematics::LimitsFromChain(chain);
  limits.ddq_max.setConstant(5.0);
  limits.ddq_min.setConstant(-5.0);
  return scenario::LoadedChain{std::move(robot), std::move(chain), std::move(limits), {}};
}

// Thrown out of the timing loops when a stop is requested; RunBench catches it.
struct StopTiming {};

// One controller being timed on its own input sequence: the states it cycles through, where
// it is in them, and the step times taken so far [µs].
struct TimingLane {
  std::unique_ptr<Controller> controller;
  const std::vector<ControllerInput>* states = nullptr;
  std::size_t next = 0;
  std::vector<double> samples;  ///< one per step, the states in turn
};

// Steps one lane `count` times, each step timed on its own.
void TimeSteps(TimingLane& lane, ControllerOutput& output, int count) {
  using Clock = std::chrono::steady_clock;
  const std::vector<ControllerInput>& states = *lane.states;
  for (int i = 0; i < count; ++i) {
    const ControllerInput& input = states[lane.next++ % states.size()];
    const auto start = Clock::now();
    lane.controller->Step(input, output);
    const auto stop = Clock::now();
    lane.samples.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
}

// Times every lane for `iterations` steps, interleaved: round after round, each lane takes
// its next kStepsPerRound steps. A change of the machine's load during the bench (other
// work, a busy host) then falls on every method alike, so the ratios of one run stay
// comparable; each lane still steps through its own states in order (warm starts apply
// across rounds as in one uninterrupted run).
void TimeInterleaved(std::vector<TimingLane>& lanes, int iterations) {
  constexpr int kStepsPerRound = 500;
  const int warmup = std::min(iterations, 2000);
  for (TimingLane& lane : lanes) {
    ControllerOutput output(lane.controller->dof());
    for (int i = 0; i < warmup; ++i) {
      lane.controller->Step((*lane.states)[lane.next++ % lane.states->size()], output);
    }
    lane.samples.reserve(static_cast<std::size_t>(iterations));
  }
  for (int done = 0; done < iterations; done += kStepsPerRound) {
    if (runner::StopRequested()) throw StopTiming{};  // outside the timed spans
    const int count = std::min(kStepsPerRound, iterations - done);
    for (TimingLane& lane : lanes) {
      ControllerOutput output(lane.controller->dof());  // outside the timed spans
      TimeSteps(lane, output, count);
    }
  }
}

}  // namespace

namespace internal {

Timing Summarise(std::vector<double> samples_us) {
  Timing timing{};
  if (samples_us.empty()) return timing;
  for (double s : samples_us) timing.mean_us += s / static_cast<double>(samples_us.size());
  std::sort(samples_us.begin(), samples_us.end());
  timing.median_us = samples_us[samples_us.size() / 2];
  timing.p99_us = samples_us[std::min(samples_us.size() - 1, samples_us.size() * 99 / 100)];
  timing.max_us = samples_us.back();
  return timing;
}

void SummarisePerState(const std::vector<double>& samples_us, std::size_t state_count,
                       Timing& timing) {
  if (state_count == 0) return;
  std::vector<std::vector<double>> per_state(state_count);
  for (std::size_t k = 0; k < samples_us.size(); ++k) {
    per_state[k % state_count].push_back(samples_us[k]);
  }
  std::vector<double> state_medians;
  for (std::vector<double>& samples : per_state) {
    if (samples.empty()) continue;
    std::sort(samples.begin(), samples.end());
    state_medians.push_back(samples[samples.size() / 2]);
  }
  if (state_medians.empty()) return;
  const Timing over_states = Summarise(state_medians);
  timing.state_median_us = over_states.median_us;
  timing.state_p99_us = over_states.p99_us;
}

}  // namespace internal

namespace {
void TimeRobots(const BenchOptions& options, BenchResult& result);
void TimeGrowth(const BenchOptions& options, BenchResult& result);
}  // namespace

BenchResult RunBench(const BenchOptions& options) {
  BenchResult result;
  result.options = options;
  try {
    TimeRobots(options, result);
    if (options.growth) TimeGrowth(options, result);
  } catch (const StopTiming&) {
    result.interrupted = true;
  }
  return result;
}

std::vector<BenchChain> PaperBenchChains() {
  return {{"ur10", "ur10", "base_link", "tool0", ""},
          {"baxter", "baxter", "base", "right_hand", ""}};
}

namespace {

// `chain` with its limits; InputError (the URDF's or the limits file's, a base that a
// joint moves, which `run` refuses too, or a joint without a finite velocity or
// acceleration limit, naming the ways to give one).
scenario::LoadedChain LoadCheckedChain(const BenchChain& chain) {
  scenario::LoadedChain loaded =
      scenario::LoadChain(chain.robot, chain.base, chain.tip, chain.limits_file);
  if (const std::string moving =
          scenario::MovingBaseProblem(loaded.robot, loaded.chain.base_link());
      !moving.empty())
    throw InputError("command line", 0, "--base", moving);
  const std::string problem = kinematics::CheckLimits(loaded.limits, loaded.chain);
  if (!problem.empty()) {
    throw InputError(chain.limits_file.empty() ? chain.robot : chain.limits_file, 0, "limits",
                     problem +
                         "; give them with --limits-file (lc3sim's limits.yaml or MoveIt's "
                         "joint_limits.yaml) or a limits.yaml beside the URDF");
  }
  return loaded;
}

scenario::LoadedChain LoadBenchChain(const BenchChain& chain) {
  scenario::LoadedChain loaded = LoadCheckedChain(chain);
  for (const std::string& warning : loaded.warnings)
    std::fprintf(stderr, "lc3sim: warning: %s\n", warning.c_str());
  return loaded;
}

Timing SummariseLane(const TimingLane& lane) {
  Timing timing = internal::Summarise(lane.samples);
  internal::SummarisePerState(lane.samples, lane.states->size(), timing);
  return timing;
}

// The robots' rows: every method on the random states (and the servo sequence).
void TimeRobots(const BenchOptions& options, BenchResult& result) {
  const std::vector<BenchMethod> methods = Methods();
  // every chain loaded and checked before any is timed: a bad one costs no timing
  std::vector<scenario::LoadedChain> chains;
  for (const BenchChain& robot : options.chains) chains.push_back(LoadBenchChain(robot));
  for (size_t c = 0; c < chains.size(); ++c) {
    const BenchChain& robot = options.chains[c];
    const scenario::LoadedChain& loaded = chains[c];
    const std::vector<ControllerInput> states = RandomStates(loaded, options.states, options.seed);
    const std::vector<ControllerInput> servo_states =
        options.servo ? ServoStates(loaded, states, options.servo_segments, options.servo_steps)
                      : std::vector<ControllerInput>{};
    // lanes [0, m): the random states; [m, 2m): the servo sequence, each with its own
    // controller (no warm start across the two sets)
    std::vector<TimingLane> lanes;
    for (const std::vector<ControllerInput>* set : {&states, &servo_states}) {
      if (set->empty()) continue;
      for (const BenchMethod& method : methods) {
        lanes.push_back(TimingLane{method.make(loaded.limits), set, 0, {}});
      }
    }
    TimeInterleaved(lanes, options.iterations);
    const std::size_t m = methods.size();
    const bool servo = lanes.size() > m;
    const double reference_median = internal::Summarise(lanes[0].samples).median_us;  // DLS-LU
    const double servo_reference_median =
        servo ? internal::Summarise(lanes[m].samples).median_us : 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      MethodTiming timing{
          robot.key, loaded.chain.dof(), methods[k].key, methods[k].label, {}, 0.0, {}, 0.0};
      timing.timing = SummariseLane(lanes[k]);
      timing.ratio_to_dls_lu = timing.timing.median_us / reference_median;
      if (servo) {
        timing.servo = SummariseLane(lanes[m + k]);
        timing.servo_ratio_to_dls_lu = timing.servo.median_us / servo_reference_median;
      }
      result.methods.push_back(timing);
    }
  }
}

// The growth rows: cost against the number of joints, on synthetic chains.
void TimeGrowth(const BenchOptions& options, BenchResult& result) {
  const std::vector<BenchMethod> methods = Methods();
  const int growth_iterations = std::max(100, options.iterations / 4);
  for (int n : {6, 7, 12, 24, 48}) {
    const scenario::LoadedChain loaded = SyntheticChain(n);
    const std::vector<ControllerInput> states = RandomStates(loaded, options.states, options.seed);
    std::vector<TimingLane> lanes;
    std::vector<std::string> keys;
    for (const BenchMethod& method : methods) {
      const std::string key = method.key;
      if (key != "dls_lu" && key != "lc3_lu" && key != "lc3_lu_simplex" && key != "lc3_robust_lu")
        continue;
      lanes.push_back(TimingLane{method.make(loaded.limits), &states, 0, {}});
      keys.push_back(key);
    }
    TimeInterleaved(lanes, growth_iterations);
    for (std::size_t k = 0; k < lanes.size(); ++k) {
      result.growth.push_back({n, keys[k], internal::Summarise(lanes[k].samples)});
    }
  }
}

}  // namespace

void CheckBenchChain(const BenchChain& chain) { LoadCheckedChain(chain); }

const MethodTiming& Find(const BenchResult& result, const std::string& robot,
                         const std::string& method) {
  for (const MethodTiming& m : result.methods) {
    if (m.robot == robot && m.method == method) return m;
  }
  throw std::out_of_range("bench: no timing of " + method + " on " + robot);
}

std::string BenchJson(const BenchResult& result) {
  nlohmann::ordered_json json;
  json["iterations"] = result.options.iterations;
  json["states"] = result.options.states;
  json["seed"] = result.options.seed;
  for (const MethodTiming& m : result.methods) {
    json["robots"][m.robot]["dof"] = m.dof;
    json["robots"][m.robot][m.method] = {{"median_us", m.timing.median_us},
                                         {"p99_us", m.timing.p99_us},
                                         {"state_median_us", m.timing.state_median_us},
                                         {"state_p99_us", m.timing.state_p99_us},
                                         {"mean_us", m.timing.mean_us},
                                         {"max_us", m.timing.max_us},
                                         {"ratio_to_dls_lu", m.ratio_to_dls_lu}};
    if (m.servo.median_us > 0.0) {
      json["robots"][m.robot][m.method]["servo"] = {{"median_us", m.servo.median_us},
                                                    {"p99_us", m.servo.p99_us},
                                                    {"state_median_us", m.servo.state_median_us},
                                                    {"state_p99_us", m.servo.state_p99_us},
                                                    {"mean_us", m.servo.mean_us},
                                                    {"max_us", m.servo.max_us},
                                                    {"ratio_to_dls_lu", m.servo_ratio_to_dls_lu}};
    }
  }
  for (const GrowthTiming& g : result.growth) {
    json["growth"][std::to_string(g.joints)][g.method] = {{"median_us", g.timing.median_us},
                                                          {"p99_us", g.timing.p99_us}};
  }
  return json.dump(2) + "\n";
}

std::string BenchTables(const BenchResult& result) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "%-8s %-16s %10s %10s %10s %10s %8s %8s %10s %10s %8s\n",
                "robot", "method", "median_us", "p99_us", "mean_us", "max_us", "state*", "ratio",
                "servo_us", "servo_p99", "ratio");
  text += line;
  for (const MethodTiming& m : result.methods) {
    const double state_spread =
        m.timing.state_median_us > 0.0 ? m.timing.state_p99_us / m.timing.state_median_us : 0.0;
    std::snprintf(line, sizeof line,
                  "%-8s %-16s %10.3f %10.3f %10.3f %10.3f %8.2f %8.2f %10.3f %10.3f %8.2f\n",
                  m.robot.c_str(), m.label.c_str(), m.timing.median_us, m.timing.p99_us,
                  m.timing.mean_us, m.timing.max_us, state_spread, m.ratio_to_dls_lu,
                  m.servo.median_us, m.servo.p99_us, m.servo_ratio_to_dls_lu);
    text += line;
  }
  text +=
      "median..ratio: random states (paper Fig. 3); servo: consecutive control steps (warm start "
      "applies)\n"
      "* p99 / median over the random states of each state's median time: the spread the "
      "inputs cause, without the host's interruptions\n";
  if (result.growth.empty()) return text;
  // Growth with n on synthetic chains (README "Performance").
  std::snprintf(line, sizeof line, "\n%-8s %10s %10s %16s %16s %10s\n", "joints", "DLS-LU",
                "LC3-LU", "LC3-LU-simplex", "LC3-robust-LU", "ratio*");
  text += line;
  for (size_t i = 0; i + 3 < result.growth.size(); i += 4) {
    const GrowthTiming* g = &result.growth[i];  // dls_lu, lc3_lu, lc3_lu_simplex, lc3_robust_lu
    std::snprintf(line, sizeof line, "%-8d %10.3f %10.3f %16.3f %16.3f %10.2f\n", g[0].joints,
                  g[0].timing.median_us, g[1].timing.median_us, g[2].timing.median_us,
                  g[3].timing.median_us, g[2].timing.median_us / g[0].timing.median_us);
    text += line;
  }
  text += "* LC3-LU-simplex / DLS-LU\n";
  return text;
}

}  // namespace lc3sim::bench
