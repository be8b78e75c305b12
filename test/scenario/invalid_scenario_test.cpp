// A corpus of invalid scenarios: each one exits 2 from `lc3sim run` naming file, line and
// field, and writes no run output (docs/scenarios.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <map>

#include "lc3sim/common/input_error.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/scenario/scenario.h"
#include "support/run_command.h"

namespace lc3sim::scenario {
namespace {

namespace fs = std::filesystem;

// A valid scenario; each case changes some of its lines (1-based).
const std::vector<std::string> kValid = {
    "name: t",                                            // 1
    "sim: {dt: 0.001, duration: 0.05}",                   // 2
    "robots:",                                            // 3
    "  - {name: ur10, model: ur10}",                      // 4
    "chains:",                                            // 5
    "  - name: arm",                                      // 6
    "    base_link: base_link",                           // 7
    "    tip_link: tool0",                                // 8
    "    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}",  // 9
    "    targets:",                                       // 10
    "      - {position: [0.1, 0, 0]}",                    // 11
};

struct InvalidCase {
  const char* kind;
  std::map<int, std::string>
      lines;             // line number → replacement ("" deletes nothing; appended past the end)
  std::string expected;  // ":LINE: field: problem" substring
};

const std::vector<InvalidCase> kCases = {
    {"wrong type",
     {{2, "sim: {dt: fast, duration: 0.05}"}},
     ":2: sim.dt: expected a number, got 'fast'"},
    {"wrong length",
     {{9, "    start: {q: [0, 0, 0]}"}},
     ":9: chains[0].start.q: expected 6 numbers, got 3"},
    {"unknown top-level key", {{1, "colour: red"}}, ":1: colour: unknown key"},
    {"unknown nested key",
     {{9, "    start: {q: [0, 0, 0, 0, 0, 0], ddq: [1]}"}},
     ":9: chains[0].start.ddq: unknown key"},
    {"unknown robot", {{4, "  - {name: ur10, model: ur11}"}}, ":4: robots[0].model: unknown robot"},
    {"unknown robot names the built-ins",
     {{4, "  - {name: ur10, model: ur11}"}},
     ":4: robots[0].model: unknown robot: not a built-in (baxter, panda, ur10)"},
    {"unknown link", {{8, "    tip_link: tool9"}}, ":8: chains[0].tip_link: unknown link 'tool9'"},
    {"negative dt",
     {{2, "sim: {dt: -0.001, duration: 0.05}"}},
     ":2: sim.dt: must be > 0, got -0.001"},
    {"min > max limits",
     {{12, "    limits: {q_min: [1, 0, 0, 0, 0, 0], q_max: [0, 1, 1, 1, 1, 1]}"}},
     ":12: chains[0].limits: joint 0 (shoulder_pan_joint): q_min 1 > q_max 0"},
    {"NaN",
     {{12, "    limits: {ddq_max: .nan}"}},
     ":12: chains[0].limits.ddq_max: expected a finite number, got '.nan'"},
    {"zero jerk limit",
     {{12, "    limits: {jerk_max: 0}"}},
     ":12: chains[0].limits.jerk_max: must be > 0"},
    {"infinity",
     {{2, "sim: {dt: 0.001, duration: .inf}"}},
     ":2: sim.duration: expected a finite number, got '.inf'"},
    {"bad engine",
     {{2, "sim: {engine: ode}"}},
     ":2: sim.engine: expected one of bullet, kinematic, got 'ode'"},
    {"malformed YAML", {{9, "    start: {q: [0, 0"}}, "malformed YAML"},
    {"duplicate chain",
     {{12, "  - {name: arm, base_link: base_link, tip_link: tool0}"}},
     ":12: chains[1].name: duplicate chain name 'arm'"},
    {"unknown robot instance",
     {{7, "    robot: ur5\n    base_link: base_link"}},
     ":7: chains[0].robot: no robot named 'ur5'"},
    {"unknown pinned controller",
     {{7, "    controller: mpc\n    base_link: base_link"}},
     ":7: chains[0].controller: no controller named 'mpc'"},
    {"targets and circle",
     {{12, "    circle: {center: [0.1, 0, 0]}"}},
     ":12: chains[0].circle: give targets or circle, not both"},
    {"delay out of range",
     {{2, "sim: {delay_steps: 2}"}},
     ":2: sim.delay_steps: must be 0 or 1, got 2"},
    {"bad controller type",
     {{12, "controllers: [{name: x, type: pid}]"}},
     ":12: controllers[0].type: expected one of lc3, dls, got 'pid'"},
    {"lc3 option on dls",
     {{12, "controllers: [{name: x, type: dls, k_max: 2}]"}},
     ":12: controllers[0].k_max: not an option of a dls controller"},
    {"negative noise", {{2, "sim: {noise: {q: -0.1}}"}}, ":2: sim.noise.q: must be ≥ 0, got -0.1"},
    {"gains wrong length",
     {{12, "    task: {gains: [1, 2, 3, 4, 5]}"}},
     ":12: chains[0].task.gains: expected 6 numbers, got 5"},
    {"target position not numbers",
     {{11, "      - {position: here}"}},
     ":11: chains[0].targets[0].position: expected 3 numbers, got 'here'"},
    {"no robots", {{3, "robots: []"}, {4, ""}}, ":3: robots: expected at least one robot"},
    {"bad sweep path",
     {{12, "sweep: {grid: {\"chains[0].start.dz\": [0, 1]}}"}},
     ":12: sweep.grid.chains[0].start.dz: the sweep path does not name a field"},
    {"bad sweep range",
     {{12, "sweep: {random: {count: 3, ranges: {sim.dt: [0.002, 0.001]}}}"}},
     ":12: sweep.random.ranges.sim.dt: range [lo, hi] needs lo ≤ hi"},
    {"sweep count zero",
     {{12, "sweep: {random: {count: 0, ranges: {sim.dt: [0.001, 0.002]}}}"}},
     ":12: sweep.random.count: must be in [1, 100000] runs, got 0"},
    {"swept value out of range",
     {{12, "sweep: {grid: {sim.dt: [0.001, -1]}}"}},
     ":2: sim.dt: must be > 0, got -1"},
    {"negative hold",
     {{11, "      - {position: [0.1, 0, 0], hold: -1}"}},
     ":11: chains[0].targets[0].hold: must be ≥ 0, got -1"},
};

std::string Text(const InvalidCase& c) {
  std::string text;
  const int last =
      std::max(static_cast<int>(kValid.size()), c.lines.empty() ? 0 : c.lines.rbegin()->first);
  for (int line = 1; line <= last; ++line) {
    const auto replaced = c.lines.find(line);
    if (replaced != c.lines.end()) {
      text += replaced->second + "\n";
    } else if (line <= static_cast<int>(kValid.size())) {
      text += kValid[line - 1] + "\n";
    }
  }
  return text;
}

class InvalidScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) / ("lc3sim_invalid_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  fs::path dir_;
};

TEST_F(InvalidScenarioTest, ValidBaseScenarioLoads) {
  const auto runs = LoadRuns(Write("valid.yaml", Text(InvalidCase{"", {}, ""})).string());
  EXPECT_EQ(runs.size(), 3u);  // the three default controller variants
}

TEST_F(InvalidScenarioTest, EveryKindOfInvalidScenarioExitsTwoNamingFileLineAndField) {
  ASSERT_GE(kCases.size(), 20u);
  for (const InvalidCase& c : kCases) {
    const fs::path file = Write("bad.yaml", Text(c));
    const fs::path out = dir_ / "out";
    fs::remove_all(out);
    const auto result = test::RunLc3sim("run " + file.string() + " -o " + out.string());
    EXPECT_EQ(result.exit_code, 2) << c.kind << "\n" << result.output;
    EXPECT_NE(result.output.find(file.string() + (c.expected[0] == ':' ? "" : "")),
              std::string::npos)
        << c.kind << "\n"
        << result.output;
    EXPECT_NE(result.output.find(c.expected), std::string::npos)
        << c.kind << ": expected '" << c.expected << "'\n"
        << result.output;
    EXPECT_FALSE(fs::exists(out)) << c.kind << ": a failed validation must write nothing";
  }
}

TEST_F(InvalidScenarioTest, MissingAndEmptyFilesExitTwo) {
  const auto missing = test::RunLc3sim("validate " + (dir_ / "nope.yaml").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("nope.yaml: no such scenario file or folder"), std::string::npos)
      << missing.output;
  const auto empty = test::RunLc3sim("validate " + Write("empty.yaml", "\n").string());
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.output.find("empty.yaml: file is empty"), std::string::npos) << empty.output;
}

TEST_F(InvalidScenarioTest, SweepsExpandWithStableIds) {
  InvalidCase grid{
      "",
      {{9, "    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0, 0, 0, 0, 0, 0]}"},
       {12,
        "sweep: {grid: {sim.dt: [0.001, 0.002]}, random: {count: 2, seed: 5, ranges: "
        "{\"chains[0].start.dq\": [-1, 1]}}}"}},
      ""};
  const auto runs = LoadRuns(Write("sweep.yaml", Text(grid)).string());
  ASSERT_EQ(runs.size(), 2u * 2u * 3u);
  EXPECT_EQ(runs[0].id, "t-g000-r000-lc3_robust");
  EXPECT_EQ(runs.back().id, "t-g001-r001-dls");
  EXPECT_DOUBLE_EQ(runs.back().scenario.sim.dt, 0.002);
  // The same file expands to the same values every time.
  const auto again = LoadRuns((dir_ / "sweep.yaml").string());
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].id, again[i].id);
    EXPECT_EQ(runs[i].scenario.chains[0].start_dq, again[i].scenario.chains[0].start_dq);
  }
  EXPECT_NE(runs[0].scenario.chains[0].start_dq, runs[3].scenario.chains[0].start_dq);
}

TEST_F(InvalidScenarioTest, JerkLimitsComeFromTheLimitsFileThenTheChainOverride) {
  // A URDF given by path reads the limits.yaml beside it (docs/scenarios.md, "Limits files").
  fs::copy_file(fs::path(LC3SIM_SOURCE_DIR) / "robots/ur10/ur10.urdf", dir_ / "arm.urdf");
  Write("limits.yaml",
        "joints:\n"
        "  shoulder_pan_joint: {ddq_max: 5.0, jerk_max: 300.0}\n"
        "  shoulder_lift_joint: {ddq_max: 5.0}\n"
        "  elbow_joint: {ddq_max: 5.0}\n"
        "  wrist_1_joint: {ddq_max: 5.0}\n"
        "  wrist_2_joint: {ddq_max: 5.0}\n"
        "  wrist_3_joint: {ddq_max: 5.0}\n");
  std::string text = Text(InvalidCase{"", {{4, "  - {name: ur10, model: arm.urdf}"}}, ""});
  const auto from_file = LoadRuns(Write("jerk.yaml", text).string());
  ASSERT_FALSE(from_file.empty());
  const RunSpec& run = from_file[0];
  const auto loaded = LoadChain((dir_ / "arm.urdf").string(), "base_link", "tool0");
  kinematics::JointLimits limits =
      ResolveLimits(run.scenario.robots[0], run.scenario.chains[0], loaded.chain);
  ASSERT_EQ(limits.jerk_max.size(), 6);
  EXPECT_EQ(limits.jerk_max[0], 300.0);
  EXPECT_TRUE(std::isinf(limits.jerk_max[2]));  // no jerk_max: no limit

  text += "    limits: {jerk_max: 250}\n";
  const auto overridden = LoadRuns(Write("jerk.yaml", text).string());
  limits = ResolveLimits(overridden[0].scenario.robots[0], overridden[0].scenario.chains[0],
                         loaded.chain);
  EXPECT_EQ(limits.jerk_max, Eigen::VectorXd::Constant(6, 250.0));
  EXPECT_EQ(kinematics::CheckLimits(limits, loaded.chain), "");
}

TEST_F(InvalidScenarioTest, ShippedScenariosAreValid) {
  const auto result = test::RunLc3sim("validate " + std::string(LC3SIM_SOURCE_DIR) + "/scenarios");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"ur10_point", "baxter_mirror", "ur10_fast_start", "baxter_joint_limits",
                           "ur10_singularity", "ur10_waypoints", "panda_point"}) {
    EXPECT_NE(result.output.find(std::string(name) + ".yaml"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace lc3sim::scenario
