// A corpus of invalid scenarios: each one exits 2 from `lc3sim run` naming file, line and
// field, and writes no run output (docs/scenarios.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <algorithm>
#include <iterator>
#include <map>

#include "lc3sim/common/input_error.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/scenario/scenario.h"
#include "support/input_error_text.h"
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
    {"a chain base that a joint moves (was accepted, then failed every run)",
     {{7, "    base_link: shoulder_link"}, {9, "    start: {q: [-1.57, 1.57, -1.57, -1.57, 0]}"}},
     ":7: chains[0].base_link: link 'shoulder_link' moves with joint shoulder_pan_joint ("},
    {"unknown nested key",
     {{9, "    start: {q: [0, 0, 0, 0, 0, 0], ddq: [1]}"}},
     ":9: chains[0].start.ddq: unknown key"},
    {"unknown robot", {{4, "  - {name: ur10, model: ur11}"}}, ":4: robots[0].model: unknown robot"},
    {"a negative nullspace weight (it drives the joints away from their centres)",
     {{12, "controllers: [{name: r, type: lc3, nullspace_weight: -1}]"}},
     ":12: controllers[0].nullspace_weight: must be ≥ 0, got -1"},
    {"a negative DLS nullspace gain",
     {{12, "controllers: [{name: d, type: dls, nullspace_gain: -0.5}]"}},
     ":12: controllers[0].nullspace_gain: must be ≥ 0, got -0.5"},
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
    {"jerk_limit on a chain without jerk limits (ran unlimited, silently)",
     {{12, "controllers: [{name: smooth, type: lc3, mode: robust, jerk_limit: true}]"}},
     ":12: controllers[0].jerk_limit: true, but chain 'arm' (chains[0]) has no jerk limit on any "
     "joint"},
    {"a velocity source's tuning with another source (was ignored)",
     {{12, "controllers: [{name: p, type: lc3, mode: paper, velocity_tolerance: 0.1}]"}},
     ":12: controllers[0].velocity_tolerance: has no effect with velocity_source: measured"},
    {"the filter gain without the filtered source (was ignored)",
     {{12, "controllers: [{name: r, type: lc3, velocity_filter_gain: 0.3}]"}},
     ":12: controllers[0].velocity_filter_gain: has no effect with velocity_source: commanded"},
    {"a circle centre offset along its normal (traced a circle of radius 0)",
     {{10, "    circle: {center: [0, 0, 0.1], normal: [0, 0, 1]}"}, {11, "    # no targets"}},
     ":10: chains[0].circle.center: the circle needs a radius: center must differ from the start "
     "position in the circle's plane (normal to normal), got 0 m there (0.1 m along normal)"},
    {"unquoted sweep path in a flow map",
     {{12, "sweep:\n  grid: {chains[0].task.gains: [1.0, 2.0]}"}},
     ":13: malformed YAML: end of map flow not found; a sweep path inside {…} must be quoted"},
    {"duplicate chain",
     {{12, "  - {name: arm, base_link: base_link, tip_link: tool0}"}},
     ":12: chains[1].name: duplicate chain name 'arm'"},
    {"two chains of one robot sharing a moving joint (ran, the first chain's commands "
     "overwritten)",
     {{12, "  - {name: wrist, base_link: base_link, tip_link: wrist_2_link}"}},
     ":12: chains[1].tip_link: joint 'shoulder_pan_joint' is also in chain 'arm': two chains "
     "cannot share a moving joint"},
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
    {"unknown task axes",
     {{12, "    task: {axes: orientation}"}},
     ":12: chains[0].task.axes: expected one of pose, position, got 'orientation'"},
    {"target position not numbers",
     {{11, "      - {position: here}"}},
     ":11: chains[0].targets[0].position: expected 3 numbers, got 'here'"},
    {"no robots", {{3, "robots: []"}, {4, ""}}, ":3: robots: expected at least one robot"},
    {"bad sweep path",
     {{12, "sweep: {grid: {\"chains[0].start.dz\": [0, 1]}}"}},
     ":12: sweep.grid.chains[0].start.dz: the sweep path does not name a field"},
    {"a field swept in the grid and at random (the run recorded the grid's value, not the one "
     "it used)",
     {{12,
       "sweep:\n  grid: {sim.dt: [0.001, 0.002]}\n  random: {count: 2, ranges: {sim.dt: "
       "[0.001, 0.002]}}"}},
     ":14: sweep.random.ranges.sim.dt: sweeps sim.dt, which sweep.grid.sim.dt sweeps already"},
    {"a list and one of its entries swept (the entry's values were never used)",
     {{12,
       "sweep:\n  grid:\n    \"chains[0].start.q[00]\": [0, 0.1]\n    \"chains[0].start.q\": "
       "[[0, -1.57, 1.57, -1.57, -1.57, 0]]"}},
     ":15: sweep.grid.chains[0].start.q: sweeps chains[0].start.q[0], which "
     "sweep.grid.chains[0].start.q[00] sweeps already"},
    {"a second YAML document (it was dropped unread)",
     {{12, "---\nname: second\nno_such_key: 1"}},
     ":13: a second YAML document (after ---): lc3sim reads one per file"},
    {"bad sweep range",
     {{12, "sweep: {random: {count: 3, ranges: {sim.dt: [0.002, 0.001]}}}"}},
     ":12: sweep.random.ranges.sim.dt: range [lo, hi] needs lo ≤ hi"},
    {"sweep count zero",
     {{12, "sweep: {random: {count: 0, ranges: {sim.dt: [0.001, 0.002]}}}"}},
     ":12: sweep.random.count: must be in [1, 100000] runs, got 0"},
    {"swept value out of range",
     {{12, "sweep: {grid: {sim.dt: [0.001, -1]}}"}},
     ":2: sim.dt: must be > 0, got -1"},
    {"a key written twice",
     {{12, "sim: {dt: 0.001, duration: 0.1}"}},
     ":12: sim: duplicate key (also on line 2): write each key once"},
    {"a key written twice in a flow map",
     {{11, "      - {position: [0.1, 0, 0], position: [0.2, 0, 0]}"}},
     ":11: chains[0].targets[0].position: duplicate key (also on line 11)"},
    {"negative hold",
     {{11, "      - {position: [0.1, 0, 0], hold: -1}"}},
     ":11: chains[0].targets[0].hold: must be ≥ 0, got -1"},
    {"start outside the position limits",
     {{9, "    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 7]}"}},
     ":9: chains[0].start.q[5]: joint 5 (wrist_3_joint) starts at 7, outside its position "
     "limits [-6.28319, 6.28319]; start it inside, or write allow_outside_limits: true"},
    {"start outside the velocity limits",
     {{9, "    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [3, 0, 0, 0, 0, 0]}"}},
     ":9: chains[0].start.dq[0]: joint 0 (shoulder_pan_joint) starts at 3, outside its velocity "
     "limits [-2.0944, 2.0944]"},
    {"random start outside the limits names the sweep point",
     {{12, "sweep: {random: {count: 2, ranges: {\"chains[0].start.q[5]\": [7, 8]}}}"}},
     ":9: chains[0].start.q[5]: joint 5 (wrist_3_joint) starts at 7."},
    {"allow_outside_limits not a bool",
     {{1, "name: t\nallow_outside_limits: maybe"}},
     ":2: allow_outside_limits: expected true or false, got 'maybe'"},
    {"missing limits file",
     {{4, "  - {name: ur10, model: ur10, limits_file: nope.yaml}"}},
     ":4: robots[0].limits_file: no such file, got 'nope.yaml'"},
    {"sweep of a field the file does not write says how to fix it",
     {{12, "sweep: {grid: {\"chains[0].start.dq[0]\": [0, 1]}}"}},
     ":12: sweep.grid.chains[0].start.dq[0]: the sweep path does not name a field of the "
     "scenario: 'chains[0].start' has no 'dq' (it has: q); write chains[0].start.dq in the file"},
    {"grid value of a list is a list",
     {{12, "sweep: {grid: {\"chains[0].start.q\": [1, 2]}}"}},
     ":12: sweep.grid.chains[0].start.q[0]: the path names a list of 6 numbers: give each value "
     "as such a list, or name one entry like dq[1], got '1'"},
    {"vector range with the wrong count",
     {{12, "sweep: {random: {count: 2, ranges: {\"chains[0].start.q\": [[0, 1], [0, 1]]}}}"}},
     ":12: sweep.random.ranges.chains[0].start.q: expected one [lo, hi] per entry of the list (6), "
     "got 2"},
    {"offset range with an unknown key",
     {{12, "sweep: {random: {count: 2, ranges: {\"chains[0].start.q\": {around: [0, 1]}}}}"}},
     ":12: sweep.random.ranges.chains[0].start.q.around: unknown key (allowed: offset)"},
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
  // a path that exists but is no file or folder is named for what it is (it was "no such
  // scenario file or folder")
  const auto device = test::RunLc3sim("validate /dev/zero");
  EXPECT_EQ(device.exit_code, 2);
  EXPECT_NE(device.output.find("/dev/zero: the scenario file must be a regular file, got a device"),
            std::string::npos)
      << device.output;
  const auto empty = test::RunLc3sim("validate " + Write("empty.yaml", "\n").string());
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.output.find("empty.yaml: file is empty"), std::string::npos) << empty.output;
  // a missing path among others: every file is still checked (validate stopped at it)
  const std::string good = std::string(LC3SIM_SOURCE_DIR) + "/scenarios/ur10_point.yaml";
  const auto mixed = test::RunLc3sim("validate " + (dir_ / "empty.yaml").string() + " " +
                                     (dir_ / "nope.yaml").string() + " " + good);
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_NE(mixed.output.find("empty.yaml: file is empty"), std::string::npos) << mixed.output;
  EXPECT_NE(mixed.output.find("nope.yaml: no such scenario file or folder"), std::string::npos)
      << mixed.output;
  EXPECT_NE(mixed.output.find("ok: " + good), std::string::npos) << mixed.output;
  EXPECT_NE(mixed.output.find("validate: 2 of 3 scenario files are invalid"), std::string::npos)
      << mixed.output;
}

// A CSV log given as the scenario is one long scalar: the message quoted all 1.2 MB of it.
TEST_F(InvalidScenarioTest, ALongValueIsQuotedShortInAnError) {
  const auto result = test::RunLc3sim(
      "validate " + Write("log.yaml", "t,a.q.j1\n" + std::string(5000, '1') + "\n").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("expected a map, got 't,a.q.j1 1111"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("…' (5009 characters)"), std::string::npos) << result.output;
  EXPECT_LT(result.output.size(), 400u) << result.output;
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

// --- bring your own robot (README, "Bring your own robot") -------------------------------

// The UR10 description under another name, with no limits.yaml beside it.
void CopyUr10Urdf(const fs::path& to) {
  fs::copy_file(fs::path(LC3SIM_SOURCE_DIR) / "robots/ur10/ur10.urdf", to,
                fs::copy_options::overwrite_existing);
}

const char* const kUr10Joints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                   "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

TEST_F(InvalidScenarioTest, MoveItJointLimitsFileGivesVelocityAccelerationJerkAndPosition) {
  CopyUr10Urdf(dir_ / "arm.urdf");
  std::string moveit = "default_velocity_scaling_factor: 0.1\njoint_limits:\n";
  for (const std::string joint : kUr10Joints) {
    moveit += "  " + joint + ":\n";
    if (joint == "elbow_joint") {
      moveit +=
          "    has_velocity_limits: false\n    max_velocity: 0\n"
          "    has_acceleration_limits: true\n    max_acceleration: 2.5\n"
          "    has_deceleration_limits: true\n    max_deceleration: -2.0\n"
          "    has_jerk_limits: true\n    max_jerk: 100\n"
          "    has_position_limits: true\n    min_position: 1.0\n    max_position: 2.5\n";
    } else {
      moveit +=
          "    has_velocity_limits: true\n    max_velocity: 1.5\n"
          "    has_acceleration_limits: true\n    max_acceleration: 4.0\n"
          "    has_jerk_limits: false\n    max_jerk: 0\n";
    }
  }
  Write("joint_limits.yaml", moveit);
  const std::string text =
      Text(InvalidCase{"",
                       {{4, "  - {name: ur10, model: arm.urdf, limits_file: joint_limits.yaml}"},
                        {9, "    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}"}},
                       ""});
  const auto runs = LoadRuns(Write("moveit.yaml", text).string());
  const kinematics::JointLimits& limits = runs[0].scenario.chains[0].joint_limits;
  EXPECT_EQ(limits.dq_max[0], 1.5);
  EXPECT_EQ(limits.dq_min[0], -1.5);
  EXPECT_EQ(limits.ddq_max[0], 4.0);
  EXPECT_TRUE(std::isinf(limits.jerk_max[0]));              // has_jerk_limits: false
  EXPECT_NEAR(limits.dq_max[2], 3.141592653589793, 1e-15);  // the URDF's: flag false
  EXPECT_EQ(limits.ddq_max[2], 2.5);
  EXPECT_EQ(limits.ddq_min[2], -2.0);  // max_deceleration, either sign
  EXPECT_EQ(limits.jerk_max[2], 100.0);
  EXPECT_EQ(limits.q_min[2], 1.0);
  EXPECT_EQ(limits.q_max[2], 2.5);
}

// UR's own joint_limits.yaml writes `max_velocity: !degrees 120.0` (ROS's xacro
// convention): read as degrees; any tag that nothing reads is an error, not dropped.
TEST_F(InvalidScenarioTest, DegreesTagsAreConvertedAndOtherYamlTagsRefused) {
  CopyUr10Urdf(dir_ / "arm.urdf");
  std::string moveit = "joint_limits:\n";
  for (const std::string joint : kUr10Joints) {
    moveit += "  " + joint + ":\n    has_acceleration_limits: true\n";
    moveit += joint != "elbow_joint"
                  ? "    max_acceleration: 4.0\n"
                  : "    max_acceleration: !radians 2.5\n    has_velocity_limits: true\n"
                    "    max_velocity: !degrees 120.0\n    has_position_limits: true\n"
                    "    min_position: !degrees -90\n    max_position: !degrees 180\n";
  }
  Write("joint_limits.yaml", moveit);
  const auto with = [&](const std::string& start, const std::string& sweep = "") {
    InvalidCase c{"",
                  {{4, "  - {name: ur10, model: arm.urdf, limits_file: joint_limits.yaml}"},
                   {9, "    start: {q: " + start + "}"}},
                  ""};
    if (!sweep.empty()) c.lines[12] = sweep;
    return Text(c);
  };
  const auto runs =
      LoadRuns(Write("deg.yaml", with("[0, -1.57, !degrees 90, -1.57, -1.57, 0]")).string());
  const Scenario& scenario = runs[0].scenario;
  const kinematics::JointLimits& limits = scenario.chains[0].joint_limits;
  EXPECT_EQ(limits.dq_max[2], 120.0 * (M_PI / 180.0));
  EXPECT_EQ(limits.ddq_max[2], 2.5);
  EXPECT_EQ(limits.q_min[2], -M_PI / 2);
  EXPECT_EQ(limits.q_max[2], M_PI);
  EXPECT_EQ(scenario.chains[0].start_q[2], M_PI / 2);
  // a sweep of a tagged field: the swept values in their own unit, each converted once
  const auto swept = LoadRuns(
      Write("deg_sweep.yaml", with("[0, -1.57, !degrees 90, -1.57, -1.57, 0]",
                                   "sweep: {grid: {\"chains[0].start.q[2]\": [!degrees 45, 1]}}"))
          .string());
  ASSERT_EQ(swept.size(), 6u);
  EXPECT_EQ(swept.front().scenario.chains[0].start_q[2], M_PI / 4);
  EXPECT_EQ(swept.back().scenario.chains[0].start_q[2], 1.0);
  for (const auto& [start, expected] : std::vector<std::pair<std::string, std::string>>{
           {"[0, -1.57, !!str 0.3, -1.57, -1.57, 0]",
            ":9: chains[0].start.q[2]: YAML tag '!!str' is not read by lc3sim"},
           {"[0, -1.57, !deg 90, -1.57, -1.57, 0]",
            ":9: chains[0].start.q[2]: YAML tag '!deg' is not read by lc3sim (only !degrees and "
            "!radians, on a number)"},
           {"!degrees [0, -1.57, 90, -1.57, -1.57, 0]",
            ":9: chains[0].start.q: YAML tag '!degrees' is not read"}}) {
    const std::string message =
        test::ErrorOf([&] { LoadRuns(Write("tag.yaml", with(start)).string()); });
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
  InvalidCase name{"", {{6, "  - name: !degrees arm"}}, ""};
  EXPECT_NE(test::ErrorOf([&] { LoadRuns(Write("tag_name.yaml", Text(name)).string()); })
                .find(":6: chains[0].name: a !degrees tag is for a number, and this field is a "
                      "string"),
            std::string::npos);
}

// URDF names may hold anything; a trace.csv column named after a joint cannot hold a ',' or
// a line break (the file was written, exit 0, and could not be read back).
TEST_F(InvalidScenarioTest, AChainJointWhoseNameACsvHeaderCannotCarryIsRefused) {
  int file = 0;  // a file name per case: a URDF is loaded once per process
  for (const std::string name : {"elbow,joint", "elbow&#10;joint", "elbow&quot;joint"}) {
    const std::string urdf_name = "odd" + std::to_string(++file) + ".urdf";
    std::ifstream in(fs::path(LC3SIM_SOURCE_DIR) / "robots/ur10/ur10.urdf");
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t at = urdf.find("\"elbow_joint\""); at != std::string::npos;
         at = urdf.find("\"elbow_joint\"", at))
      urdf.replace(at, 13, "\"" + name + "\"");
    Write(urdf_name, urdf);
    const std::string text =
        Text(InvalidCase{"", {{4, "  - {name: ur10, model: " + urdf_name + "}"}}, ""});
    const std::string message = test::ErrorOf([&] { LoadRuns(Write("odd.yaml", text).string()); });
    EXPECT_NE(message.find(":8: chains[0].tip_link: joint 'elbow"), std::string::npos) << message;
    EXPECT_NE(message.find(urdf_name + ":218) has a"), std::string::npos) << message;
    EXPECT_NE(message.find("in its name, which a trace.csv column cannot carry"), std::string::npos)
        << message;
  }
}

// A broken limits.yaml beside the URDF: the error named the limits file alone, so
// `validate FOLDER` did not say which scenario it broke.
TEST_F(InvalidScenarioTest, ALimitsFileErrorIsSaidWhereTheScenarioNamesTheRobot) {
  CopyUr10Urdf(dir_ / "arm.urdf");
  Write("limits.yaml", "joints:\n  elbow_joint: {ddq_max: fast}\n");
  const std::string text = Text(InvalidCase{"", {{4, "  - {name: ur10, model: arm.urdf}"}}, ""});
  const std::string message = test::ErrorOf([&] { LoadRuns(Write("uses.yaml", text).string()); });
  EXPECT_NE(message.find("uses.yaml:4: robots[0].model: its limits file: "), std::string::npos)
      << message;
  EXPECT_NE(message.find("limits.yaml:2: joints.elbow_joint.ddq_max: expected a number, got "
                         "'fast'"),
            std::string::npos)
      << message;
}

TEST_F(InvalidScenarioTest, MoveItLimitsFileErrorsNameItsFileLineAndField) {
  CopyUr10Urdf(dir_ / "arm.urdf");
  const std::string scenario = Text(InvalidCase{
      "", {{4, "  - {name: ur10, model: arm.urdf, limits_file: joint_limits.yaml}"}}, ""});
  Write("moveit.yaml", scenario);
  const std::string file = (dir_ / "joint_limits.yaml").string();
  Write("joint_limits.yaml",
        "joint_limits:\n  shoulder_pan_joint:\n    has_acceleration_limits: true\n");
  auto result = test::RunLc3sim("validate " + (dir_ / "moveit.yaml").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(
      result.output.find(file + ":3: joint_limits.shoulder_pan_joint.max_acceleration: missing "
                                "(has_acceleration_limits is true)"),
      std::string::npos)
      << result.output;
  Write("joint_limits.yaml",
        "joint_limits:\n  shoulder_pan_joint:\n    has_velocity_limits: true\n"
        "    max_velocity: -1\n");
  result = test::RunLc3sim("validate " + (dir_ / "moveit.yaml").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(
      result.output.find(file + ":4: joint_limits.shoulder_pan_joint.max_velocity: must be > 0, "
                                "got -1"),
      std::string::npos)
      << result.output;
}

TEST_F(InvalidScenarioTest, ALimitsFileJointTheRobotDoesNotHaveIsNamed) {
  CopyUr10Urdf(dir_ / "arm.urdf");
  const fs::path scenario =
      Write("limits.yaml_user.yaml",
            Text(InvalidCase{
                "", {{4, "  - {name: ur10, model: arm.urdf, limits_file: mine.yaml}"}}, ""}));
  std::string joints;
  for (const char* joint : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                            "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"})
    joints += std::string("  ") + joint + ": {ddq_max: 5.0}\n";
  // lc3sim's own format: a typo, whose tighter limits were dropped without a word
  Write("mine.yaml", "robot: ur10\njoints:\n" + joints + "  elbow_jiont: {ddq_max: 1.0}\n");
  auto result = test::RunLc3sim("validate " + scenario.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("mine.yaml:9: joints.elbow_jiont: the robot 'ur10' has no joint "
                               "'elbow_jiont'; did you mean 'elbow_joint'?"),
            std::string::npos)
      << result.output;
  // another robot's file: said, and run
  Write("mine.yaml", "robot: panda\njoints:\n" + joints);
  result = test::RunLc3sim("validate " + scenario.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("mine.yaml:1: robot: names 'panda', but the URDF's robot is 'ur10'"),
            std::string::npos)
      << result.output;
  // MoveIt's file may cover a larger description (a gripper): a warning
  std::string moveit = "joint_limits:\n";
  for (const char* joint : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                            "wrist_1_joint", "wrist_2_joint", "wrist_3_joint", "finger_joint"})
    moveit +=
        std::string("  ") + joint + ": {has_acceleration_limits: true, max_acceleration: 5.0}\n";
  Write("mine.yaml", moveit);
  result = test::RunLc3sim("validate " + scenario.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("mine.yaml:8: joint_limits.finger_joint: the robot 'ur10' has no "
                               "joint 'finger_joint'"),
            std::string::npos)
      << result.output;
}

TEST_F(InvalidScenarioTest, SettingsThatCannotActAreWarnedAbout) {
  const fs::path file =
      Write("idle.yaml",
            "name: idle\n"
            "sim:\n  engine: kinematic\n  duration: 0.5004\n  faults:\n"
            "    - {at: 0.1, duration: 0.1, joint: wrist_3_joint}\n"  // in no chain
            "    - {at: 0.9, duration: 0.1, joint: elbow_joint}\n"    // after the end
            "robots: [{name: ur10, model: ur10}]\n"
            "controllers: [{name: paper, type: lc3, mode: paper}, {name: dls, type: dls}]\n"
            "chains:\n  - name: arm\n    base_link: base_link\n    tip_link: wrist_2_link\n"
            "    task: {axes: position, gains: [1, 1, 1, 50, 50, 50], singular_threshold: 0.5}\n"
            "    start: {q: [0, -1.57, 1.57, -1.57, -1.57]}\n"
            "    targets:\n      - {position: [0.05, 0, 0], hold: 2.0}\n"
            "      - {position: [0, 0.05, 0]}\n");
  const auto result = test::RunLc3sim("validate " + file.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const char* expected :
       {":6: sim.faults[0].joint: 'wrist_3_joint' is a joint of no chain",
        ":7: sim.faults[1].at: starts at 0.9 s, when the run (0.5004 s) is over",
        ":4: sim.duration: 0.5004 s is not a whole number of control steps of sim.dt = 0.001 s "
        "(500.4): the run takes 500 steps, to 0.499 s",
        ":14: chains[0].task.gains: its angular gains (the last three) have no effect",
        ":14: chains[0].task.singular_threshold: has no effect here",
        ":18: chains[0].targets[1]: becomes active at 2 s, when the run (0.5004 s) is over"}) {
    EXPECT_NE(result.output.find(expected), std::string::npos) << expected << "\n" << result.output;
  }
}

TEST_F(InvalidScenarioTest, MissingAccelerationLimitNamesTheThreeWaysToGiveOne) {
  CopyUr10Urdf(dir_ / "arm.urdf");  // no limits.yaml beside it
  const fs::path file =
      Write("bare.yaml", Text(InvalidCase{"", {{4, "  - {name: ur10, model: arm.urdf}"}}, ""}));
  const auto result = test::RunLc3sim("validate " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(
                file.string() +
                ":6: chains[0].limits.ddq_max: joint 0 (shoulder_pan_joint) has no acceleration "
                "limit; give it as ddq_max in a limits.yaml beside the URDF (there is none), as "
                "max_acceleration in a MoveIt joint_limits.yaml named by robots[0].limits_file, "
                "or as chains[0].limits.ddq_max in this scenario"),
            std::string::npos)
      << result.output;
  // the third way works
  const std::string text = Text(InvalidCase{"", {{4, "  - {name: ur10, model: arm.urdf}"}}, ""}) +
                           "    limits: {ddq_max: 3.0}\n";
  EXPECT_EQ(LoadRuns(Write("bare.yaml", text).string()).size(), 3u);
}

// One link on a hinge, with or without an inertial, and its effort as given.
std::string HingeUrdf(bool inertial, const std::string& effort) {
  return std::string("<?xml version=\"1.0\"?>\n<robot name=\"hinge\">\n  <link name=\"base\"/>\n") +
         "  <link name=\"arm\">\n" +
         (inertial ? "    <inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                     "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>\n"
                   : "") +
         "  </link>\n  <link name=\"tip\"/>\n"
         "  <joint name=\"hinge\" type=\"revolute\">\n"
         "    <parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/>\n"
         "    <limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"" +
         effort +
         "\"/>\n  </joint>\n"
         "  <joint name=\"tool\" type=\"fixed\">\n"
         "    <parent link=\"arm\"/><child link=\"tip\"/><origin xyz=\"0.5 0 0\"/>\n"
         "  </joint>\n</robot>\n";
}

std::string HingeScenario(const char* engine) {
  return std::string("name: hinge\nsim: {engine: ") + engine +
         ", duration: 0.01}\n"
         "robots:\n  - {name: r, model: hinge.urdf}\n"
         "chains:\n  - {name: arm, base_link: base, tip_link: tip, limits: {ddq_max: 2.0}, task: "
         "{axes: position}}\n";
}

// What keeps a chain from its targets, which the run showed only as "converged: no": a
// joint whose range has zero width (robust LC³ stalled, every step blocked), a pose task on
// fewer than six joints.
TEST_F(InvalidScenarioTest, AJointThatCannotMoveAndAPoseTaskOnTooFewJointsAreWarnedAbout) {
  std::string urdf = HingeUrdf(true, "5");
  urdf.replace(urdf.find("lower=\"-1\""), 10, "lower=\"0.5\" upper=\"0.5\"");
  urdf.erase(urdf.find(" upper=\"1\""), 10);
  Write("locked.urdf", urdf);
  std::string text = HingeScenario("kinematic");
  text.replace(text.find("hinge.urdf"), 10, "locked.urdf");
  text.replace(text.find(", task: {axes: position}"), 24, "");
  text.replace(text.find("tip_link: tip,"), 14, "tip_link: tip, start: {q: [0.5]},");
  const auto validate = test::RunLc3sim("validate " + Write("locked.yaml", text).string());
  EXPECT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find("locked.urdf:8: joint[hinge].limit: joint 'hinge' of chain 'arm' "
                                 "has a position range of zero width [0.5, 0.5]"),
            std::string::npos)
      << validate.output;
  EXPECT_NE(validate.output.find("locked.yaml:6: chains[0]: chain 'arm' has 1 joint for a pose "
                                 "task's 6 axes"),
            std::string::npos)
      << validate.output;
}

TEST_F(InvalidScenarioTest, MasslessLinkSuggestsAnInertialOrTheKinematicEngine) {
  Write("hinge.urdf", HingeUrdf(false, "5"));
  const fs::path bullet = Write("bullet.yaml", HingeScenario("bullet"));
  const auto result = test::RunLc3sim("validate " + bullet.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(
      result.output.find(bullet.string() + ":4: robots[0].model: cannot simulate the robot: "),
      std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("hinge.urdf:4: link[arm].inertial.mass: the body moved by joint "
                               "'hinge' (with the links fixed to it) needs a total mass > 0, got "
                               "0 kg; add an <inertial> (mass > 0, positive definite inertia) to "
                               "that link, or run the robot as it is with sim.engine: kinematic"),
            std::string::npos)
      << result.output;
  // as it says: the kinematic engine runs it
  const fs::path kinematic = Write("kinematic.yaml", HingeScenario("kinematic"));
  EXPECT_EQ(test::RunLc3sim("validate " + kinematic.string()).exit_code, 0);
}

// A chain's joint the kinematics cannot move is the URDF's error: said with its file and
// line (the scenario's message had dropped both). An inertia no rigid body has is warned of.
TEST_F(InvalidScenarioTest, AFloatingJointIsNamedAtItsUrdfLineAndAnOddInertiaIsWarnedOf) {
  std::string urdf = HingeUrdf(true, "5");
  urdf.replace(urdf.find("type=\"revolute\""), 15, "type=\"floating\"");
  Write("hinge.urdf", urdf);
  const fs::path floating = Write("floating.yaml", HingeScenario("kinematic"));
  const auto refused = test::RunLc3sim("validate " + floating.string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(floating.string() +
                                ":6: chains[0].tip_link: " + (dir_ / "hinge.urdf").string() +
                                ":8: joint[hinge].type: unsupported joint type in chain base → "
                                "tip, got floating"),
            std::string::npos)
      << refused.output;
  urdf = HingeUrdf(true, "5");
  urdf.replace(urdf.find("izz=\"0.01\""), 10, "izz=\"0.05\"");
  Write("hinge.urdf", urdf);
  const fs::path odd = Write("odd.yaml", HingeScenario("bullet"));
  const auto warned = test::RunLc3sim("validate " + odd.string());
  EXPECT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_NE(warned.output.find("hinge.urdf:4: link[arm].inertial.inertia: principal moments "
                               "[0.01, 0.01, 0.05] kg m^2 break the triangle inequality"),
            std::string::npos)
      << warned.output;
}

TEST_F(InvalidScenarioTest, ZeroEffortIsAWarningInValidateAndInMetricsJson) {
  Write("hinge.urdf", HingeUrdf(true, "0"));
  const fs::path file = Write("effort.yaml", HingeScenario("bullet"));
  const std::string warning =
      "hinge.urdf:8: joint[hinge].limit.effort: no effort limit (effort 0 or missing): the "
      "Bullet motor of joint 'hinge' is capped at 1e+06 N·m only";
  const auto validate = test::RunLc3sim("validate " + file.string());
  EXPECT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find("warning: " + (dir_ / warning).string()), std::string::npos)
      << validate.output;
  const fs::path out = dir_ / "out";
  const auto run =
      test::RunLc3sim("run " + file.string() + " --controllers lc3_robust -o " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  std::ifstream metrics(out / "hinge-lc3_robust/metrics.json");
  const std::string json((std::istreambuf_iterator<char>(metrics)), {});
  EXPECT_NE(json.find("\"warnings\": [\n        \"" + (dir_ / warning).string()), std::string::npos)
      << json;
  // the kinematic engine has no motors: nothing to warn about
  const auto kinematic =
      test::RunLc3sim("validate " + Write("k.yaml", HingeScenario("kinematic")).string());
  EXPECT_EQ(kinematic.output.find("warning"), std::string::npos) << kinematic.output;
}

TEST_F(InvalidScenarioTest, DampingWithTheSvdPseudoInverseIsAWarning) {
  // e.g. a damping sweep whose runs would all be the same
  const fs::path file =
      Write("svd.yaml", Text(InvalidCase{"",
                                         {{8,
                                           "    tip_link: tool0\n    task: {pseudo_inverse: svd, "
                                           "damping: 0.1}"}},
                                         ""}));
  const auto validate = test::RunLc3sim("validate " + file.string());
  EXPECT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(validate.output.find("warning: " + file.string() +
                                 ":9: chains[0].task.damping: has no effect with pseudo_inverse: "
                                 "svd"),
            std::string::npos)
      << validate.output;
  const fs::path lu = Write(
      "lu.yaml", Text(InvalidCase{"", {{8, "    tip_link: tool0\n    task: {damping: 0.1}"}}, ""}));
  EXPECT_EQ(test::RunLc3sim("validate " + lu.string()).output.find("warning"), std::string::npos);
}

TEST_F(InvalidScenarioTest, APoseErrorWithAPositionTaskIsAWarning) {
  // a position task's error is p_R − p_E whatever pose_error says
  const fs::path file = Write(
      "position.yaml",
      Text(InvalidCase{
          "",
          {{8, "    tip_link: tool0\n    task: {axes: position, pose_error: dual_quaternion_log}"}},
          ""}));
  const auto validate = test::RunLc3sim("validate " + file.string());
  EXPECT_EQ(validate.exit_code, 0) << validate.output;
  EXPECT_NE(
      validate.output.find("warning: " + file.string() +
                           ":9: chains[0].task.pose_error: has no effect with axes: position"),
      std::string::npos)
      << validate.output;
  const fs::path plain =
      Write("plain.yaml",
            Text(InvalidCase{"", {{8, "    tip_link: tool0\n    task: {axes: position}"}}, ""}));
  EXPECT_EQ(test::RunLc3sim("validate " + plain.string()).output.find("warning"),
            std::string::npos);
}

TEST_F(InvalidScenarioTest, AllowOutsideLimitsRunsAStartOutsideTheLimits) {
  const std::string outside =
      "    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 7], dq: [3, 0, 0, 0, 0, 0]}";
  EXPECT_THROW(LoadRuns(Write("out.yaml", Text(InvalidCase{"", {{9, outside}}, ""})).string()),
               InputError);
  const auto runs = LoadRuns(
      Write("out.yaml",
            Text(InvalidCase{"", {{1, "name: t\nallow_outside_limits: true"}, {9, outside}}, ""}))
          .string());
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].scenario.chains[0].start_q[5], 7.0);
}

TEST_F(InvalidScenarioTest, RandomStartOutsideTheLimitsNamesTheSweepPoint) {
  const fs::path file =
      Write("sweep.yaml",
            Text(InvalidCase{
                "",
                {{12, "sweep: {random: {count: 2, ranges: {\"chains[0].start.q[5]\": [7, 8]}}}"}},
                ""}));
  try {
    LoadRuns(file.string());
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 9);
    EXPECT_EQ(error.field(), "chains[0].start.q[5]");
    EXPECT_NE(
        error.problem().find("; the sweep set this value: narrow the sweep's range for "
                             "chains[0].start.q[5] (sweep point r000: chains[0].start.q[5] = 7."),
        std::string::npos)
        << error.what();
  }
}

// An error the file's own values give too (a field no sweep path sets) is the file's: it is
// reported as without a sweep, not as if the sweep point had caused it.
TEST_F(InvalidScenarioTest, AnErrorOfTheFileItselfDoesNotBlameTheSweepPoint) {
  const fs::path file =
      Write("sweep_file_error.yaml",
            Text(InvalidCase{"",
                             {{11, "      - {position: [0.1, 0, 0], hold: -1}"},
                              {12,
                               "sweep: {random: {count: 2, ranges: {\"chains[0].start.q[5]\": "
                               "[0, 0.1]}}}"}},
                             ""}));
  try {
    LoadRuns(file.string());
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 11);
    EXPECT_EQ(error.field(), "chains[0].targets[0].hold");
    EXPECT_EQ(error.problem(), "must be ≥ 0, got -1") << error.what();
  }
}

// Aliases nested ten deep name 10¹⁰ nodes in a few lines ("billion laughs"); the duplicate
// key check visits each collection once, so the file is refused for its unknown key at once
// instead of being walked (its first version would have taken hours).
TEST_F(InvalidScenarioTest, NestedAliasesAreCheckedOnceAndRefused) {
  std::string text = "name: bomb\nx0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string previous = "*a" + std::to_string(level - 1);
    text += "x" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += (i > 0 ? ", " : "") + previous;
    text += "]\n";
  }
  const fs::path file = Write("bomb.yaml", text);
  try {
    LoadRuns(file.string());
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.field(), "x0");
    EXPECT_NE(error.problem().find("unknown key"), std::string::npos) << error.what();
  }
}

TEST_F(InvalidScenarioTest, XacroModelWithoutXacroOnPathNamesTheFieldAndTheCommand) {
  Write("arm.urdf.xacro", "<robot name=\"arm\"/>\n");
  const fs::path file = Write(
      "xacro.yaml", Text(InvalidCase{"", {{4, "  - {name: ur10, model: arm.urdf.xacro}"}}, ""}));
  const std::string path = std::getenv("PATH");
  setenv("PATH", (dir_ / "no_bin").c_str(), 1);  // no xacro anywhere
  try {
    LoadRuns(file.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), file.string());
    EXPECT_EQ(error.line(), 4);
    EXPECT_EQ(error.field(), "robots[0].model");
    EXPECT_NE(error.problem().find("none is on PATH"), std::string::npos) << error.what();
    EXPECT_NE(error.problem().find("`xacro " + (dir_ / "arm.urdf.xacro").string() + " > arm.urdf`"),
              std::string::npos)
        << error.what();
  }
  setenv("PATH", path.c_str(), 1);
}

// --- sweeps -------------------------------------------------------------------------------

TEST_F(InvalidScenarioTest, OffsetRangesDrawAroundTheFileValueAndVectorRangesPerEntry) {
  const std::string start =
      "    start: {q: [0.1, -1.57, 1.57, -1.57, -1.57, 0.2], dq: [0, 0, 0, 0, 0, 0]}";
  const auto runs = LoadRuns(
      Write("offset.yaml",
            Text(InvalidCase{
                "",
                {{9, start},
                 {12,
                  "sweep: {random: {count: 20, seed: 3, ranges: {\"chains[0].start.q\": {offset: "
                  "[-0.05, 0.05]}, \"chains[0].start.dq\": [[0, 0.1], [0, 0], [-1, -0.9], [0, 0], "
                  "[0, 0], [0.5, 0.6]]}}}"}},
                ""}))
          .string());
  ASSERT_EQ(runs.size(), 20u * 3u);
  const std::vector<double> nominal = {0.1, -1.57, 1.57, -1.57, -1.57, 0.2};
  bool moved = false;
  for (const RunSpec& run : runs) {
    const ChainSpec& chain = run.scenario.chains[0];
    for (size_t j = 0; j < 6; ++j) {
      EXPECT_LE(std::abs(chain.start_q[j] - nominal[j]), 0.05 + 1e-15) << run.id;
      moved |= chain.start_q[j] != nominal[j];
    }
    EXPECT_GE(chain.start_dq[0], 0.0);
    EXPECT_LE(chain.start_dq[0], 0.1);
    EXPECT_EQ(chain.start_dq[1], 0.0);
    EXPECT_GE(chain.start_dq[2], -1.0);
    EXPECT_LE(chain.start_dq[2], -0.9);
    EXPECT_GE(chain.start_dq[5], 0.5);
    EXPECT_LE(chain.start_dq[5], 0.6);
    EXPECT_EQ(run.sweep_values.count("chains[0].start.q[3]"), 1u);
  }
  EXPECT_TRUE(moved);
}

TEST_F(InvalidScenarioTest, GridOverAWholeVectorSetsEveryEntry) {
  const auto runs = LoadRuns(
      Write("vector.yaml",
            Text(InvalidCase{"",
                             {{12,
                               "sweep: {grid: {\"chains[0].start.q\": [[0, -1.57, 1.57, -1.57, "
                               "-1.57, 0], [0.2, -1.2, 1.2, -1.2, -1.2, 0.2]]}}"}},
                             ""}))
          .string());
  ASSERT_EQ(runs.size(), 2u * 3u);
  EXPECT_EQ(runs[0].id, "t-g000-lc3_robust");
  const std::vector<double> second = {0.2, -1.2, 1.2, -1.2, -1.2, 0.2};
  EXPECT_EQ(runs.back().id, "t-g001-dls");
  EXPECT_EQ(runs.back().scenario.chains[0].start_q, second);
}

TEST_F(InvalidScenarioTest, ControllerFieldSweepMultipliesOnlyThatControllersRuns) {
  const auto runs = LoadRuns(
      Write(
          "controller.yaml",
          Text(InvalidCase{
              "",
              {{12,
                "controllers: [{name: robust, type: lc3, k_max: 1}, {name: dls, type: dls}]\n"
                "sweep: {grid: {\"controllers[0].k_max\": [0.5, 1, 2], sim.dt: [0.001, 0.002]}}"}},
              ""}))
          .string());
  std::vector<std::string> ids;
  for (const RunSpec& run : runs) ids.push_back(run.id);
  std::sort(ids.begin(), ids.end());
  // robust: 3 × 2 points; dls: one per sim.dt, keeping the first point's suffix
  EXPECT_EQ(ids, (std::vector<std::string>{"t-g000-dls", "t-g000-robust", "t-g001-dls",
                                           "t-g001-robust", "t-g002-robust", "t-g003-robust",
                                           "t-g004-robust", "t-g005-robust"}))
      << ::testing::PrintToString(ids);
  for (const RunSpec& run : runs) {
    if (run.variant == "dls") {
      // robust's k_max is not a sweep value of the DLS runs (no summary column value, no
      // row of its own in statistics by sweep value); sim.dt is
      EXPECT_EQ(run.sweep_values.count("controllers[0].k_max"), 0u) << run.id;
      EXPECT_EQ(run.grid_paths, (std::vector<std::string>{"sim.dt"})) << run.id;
      continue;
    }
    EXPECT_EQ(run.scenario.controllers[0].lc3.k_max, run.sweep_values.at("controllers[0].k_max"));
    EXPECT_EQ(run.grid_paths, (std::vector<std::string>{"controllers[0].k_max", "sim.dt"}));
  }
}

TEST_F(InvalidScenarioTest, AFieldOfAControllerAChainIsPinnedToMultipliesEveryVariantsRuns) {
  // the second chain runs on dls in every run, so dls's gain changes the robust runs too
  const auto runs = LoadRuns(
      Write("pinned.yaml",
            "name: t\nsim: {dt: 0.001, duration: 0.05}\nrobots: [{name: b, model: baxter}]\n"
            "controllers: [{name: robust, type: lc3}, {name: dls, type: dls, nullspace_gain: 1}]\n"
            "chains:\n"
            "  - {name: right, base_link: base, tip_link: right_hand}\n"
            "  - {name: left, base_link: base, tip_link: left_hand, controller: dls}\n"
            "sweep: {grid: {\"controllers[1].nullspace_gain\": [0, 5]}}\n")
          .string());
  std::vector<std::string> ids;
  for (const RunSpec& run : runs) {
    ids.push_back(run.id);
    EXPECT_EQ(run.sweep_values.at("controllers[1].nullspace_gain"),
              run.scenario.controllers[1].dls.nullspace_gain)
        << run.id;
  }
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(
      ids, (std::vector<std::string>{"t-g000-dls", "t-g000-robust", "t-g001-dls", "t-g001-robust"}))
      << ::testing::PrintToString(ids);
}

TEST_F(InvalidScenarioTest, ShippedScenariosAreValid) {
  const auto result = test::RunLc3sim("validate " + std::string(LC3SIM_SOURCE_DIR) + "/scenarios");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  for (const char* name : {"ur10_point", "baxter_mirror", "ur10_fast_start", "baxter_joint_limits",
                           "ur10_singularity", "ur10_waypoints", "panda_point", "rail_arm_point"}) {
    EXPECT_NE(result.output.find(std::string(name) + ".yaml"), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace lc3sim::scenario
