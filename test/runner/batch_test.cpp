// The batch runner end to end, through the lc3sim executable: determinism, sharding and
// merge, the regression gate, run-time failures, and the paper's figures as golden runs.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/SVD>

#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/scenario/robot_library.h"
#include "support/run_command.h"

namespace lc3sim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Json Metrics(const fs::path& out, const std::string& run) {
  return Json::parse(Read(out / run / "metrics.json"));
}

// metrics.json without its wall-clock fields.
std::string WithoutTiming(const std::string& text) {
  Json json = Json::parse(text);
  json.erase("wall_time_s");
  for (auto& [name, chain] : json["chains"].items()) chain.erase("controller_time_us");
  return json.dump();
}

fs::path Scenarios() { return fs::path(LC3SIM_SOURCE_DIR) / "scenarios"; }

fs::path Fresh(const std::string& name) {
  // per process: ctest runs each test in its own process, in parallel
  const fs::path dir =
      fs::path(testing::TempDir()) / ("lc3sim_batch_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A short scenario: two variants, a sweep of three, so a batch of six runs.
constexpr const char* kShort = R"(name: short
sim: {duration: 0.3}
robots: [{name: ur10, model: ur10}]
controllers: [{name: lc3_robust, type: lc3, mode: robust}, {name: dls, type: dls}]
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0, 0, 0, 0, 0, 0]}
    targets: [{position: [0.1, 0.05, 0.0]}]
sweep: {random: {count: 3, seed: 9, ranges: {"chains[0].start.dq[0]": [-0.5, 0.5]}}}
)";

fs::path WriteScenario(const fs::path& dir, const std::string& name, const std::string& text) {
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// A grid over the task gain × two random starts × two variants, 0.3 s each: eight runs.
constexpr const char* kGrid = R"(name: grid
sim: {engine: kinematic, duration: 0.3}
robots: [{name: ur10, model: ur10}]
controllers: [{name: lc3_robust, type: lc3, mode: robust}, {name: dls, type: dls}]
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 2.0}
    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0, 0, 0, 0, 0, 0]}
    targets: [{position: [0.1, 0.05, 0.0]}]
sweep:
  grid: {"chains[0].task.gains": [1.0, 4.0]}
  random: {count: 2, seed: 3, ranges: {"chains[0].start.dq[0]": [-0.5, 0.5]}}
)";

// The cells of one CSV line.
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// statistics.csv or summary.csv as rows of column → cell.
std::vector<std::map<std::string, std::string>> ReadCsv(const fs::path& path) {
  std::istringstream text(Read(path));
  std::string line;
  std::getline(text, line);
  const std::vector<std::string> header = Cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(text, line)) {
    const std::vector<std::string> cells = Cells(line);
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(BatchTest, RunWritesStatisticsPerVariantAndGridValueThatMatchTheRunsMetrics) {
  const fs::path dir = Fresh("statistics");
  const fs::path scenario = WriteScenario(dir, "grid.yaml", kGrid);
  const fs::path out = dir / "out";
  setenv("LC3SIM_PROGRESS_INTERVAL", "0", 1);  // a line per run: stderr is not a terminal
  const auto result = test::RunLc3sim("run " + scenario.string() + " -j 2 -o " + out.string());
  unsetenv("LC3SIM_PROGRESS_INTERVAL");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("lc3sim: 8/8 runs done, "), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("elapsed, ETA "), std::string::npos) << result.output;

  // summary.csv: a column per sweep path, booleans true/false
  const auto summary = ReadCsv(out / "summary.csv");
  ASSERT_EQ(summary.size(), 8u);
  for (const auto& row : summary) {
    EXPECT_TRUE(row.at("chains[0].task.gains") == "1" || row.at("chains[0].task.gains") == "4");
    EXPECT_FALSE(row.at("chains[0].start.dq[0]").empty());
    EXPECT_TRUE(row.at("converged") == "true" || row.at("converged") == "false");
  }
  EXPECT_EQ(summary[0].at("run"), "grid-g000-r000-dls");
  const Json first = Metrics(out, "grid-g000-r000-dls");
  EXPECT_NEAR(std::stod(summary[0].at("chains[0].start.dq[0]")),
              first["sweep"]["chains[0].start.dq[0]"].get<double>(), 1e-10);  // 10 digits
  // the simulated state's and the command change's groups are columns too
  const Json& first_arm = first["chains"]["arm"];
  EXPECT_EQ(std::stoll(summary[0].at("true_acceleration_violations")),
            first_arm["violations"]["true"]["acceleration"].get<long long>());
  EXPECT_EQ(std::stoll(summary[0].at("command_change_acceleration_violations")),
            first_arm["violations"]["command_change"]["acceleration"].get<long long>());
  EXPECT_NEAR(std::stod(summary[0].at("joint_centring_final")),
              first_arm["joint_centring"]["final"].get<double>(), 1e-6);  // six digits

  // statistics.csv: two whole groups (variants as they first appear in run id order: dls
  // first), then gains 1 and 4 × the two variants
  const auto statistics = ReadCsv(out / "statistics.csv");
  ASSERT_EQ(statistics.size(), 6u);
  EXPECT_EQ(statistics[0].at("sweep_path"), "");
  EXPECT_EQ(statistics[0].at("variant"), "dls");
  EXPECT_EQ(statistics[0].at("chains"), "4");
  EXPECT_EQ(statistics[2].at("sweep_value"), "1");
  EXPECT_EQ(statistics[5].at("variant"), "lc3_robust");
  const auto& dls_gain4 = statistics[4];
  EXPECT_EQ(dls_gain4.at("variant"), "dls");
  EXPECT_EQ(dls_gain4.at("sweep_path"), "chains[0].task.gains");
  EXPECT_EQ(dls_gain4.at("sweep_value"), "4");
  EXPECT_EQ(dls_gain4.at("chains"), "2");
  // by hand from the two runs' metrics: median of two = their mean, max, step sums
  const Json a = Metrics(out, "grid-g001-r000-dls")["chains"]["arm"];
  const Json b = Metrics(out, "grid-g001-r001-dls")["chains"]["arm"];
  const double deviation_a = a["path"]["max_deviation_m"],
               deviation_b = b["path"]["max_deviation_m"];
  EXPECT_NEAR(std::stod(dls_gain4.at("path_deviation_median_m")), 0.5 * (deviation_a + deviation_b),
              1e-9 * deviation_a);
  EXPECT_NEAR(std::stod(dls_gain4.at("path_deviation_max_m")), std::max(deviation_a, deviation_b),
              1e-9 * deviation_a);
  const double peak_a = a["peak_ratio"]["commanded"]["acceleration"],
               peak_b = b["peak_ratio"]["commanded"]["acceleration"];
  EXPECT_NEAR(std::stod(dls_gain4.at("peak_cmd_acceleration_ratio_max")), std::max(peak_a, peak_b),
              1e-9 * peak_a);
  const long long steps = a["violations"]["commanded"]["acceleration"].get<long long>() +
                          b["violations"]["commanded"]["acceleration"].get<long long>();
  EXPECT_EQ(std::stoll(dls_gain4.at("commanded_acceleration_steps")), steps);
  const int converged = a["converged"].get<bool>() + b["converged"].get<bool>();
  EXPECT_EQ(std::stoi(dls_gain4.at("converged_chains")), converged);
  EXPECT_DOUBLE_EQ(std::stod(dls_gain4.at("converged_percent")), 50.0 * converged);
  EXPECT_NE(Read(out / "statistics.md").find("### by `chains[0].task.gains`"), std::string::npos);

  // per-joint peak ratios: the chain's peak is its largest joint's
  const std::vector<double> joints = a["joint_peak_ratio"]["commanded"]["acceleration"];
  ASSERT_EQ(joints.size(), 6u);
  EXPECT_DOUBLE_EQ(*std::max_element(joints.begin(), joints.end()), peak_a);
  // the metrics.json records which sweep paths are the grid's
  EXPECT_EQ(first["sweep_grid"], Json::array({"chains[0].task.gains"}));
}

// A two-link arm swinging in the vertical plane (the joints turn about y), its shoulder's
// effort given: 1000 N·m holds it, 5 N·m cannot hold 2 kg at 0.5 m (9.8 N·m) up.
std::string TwoLinkUrdf(double shoulder_effort) {
  const std::string link = R"(<inertial><origin xyz="0.25 0 0"/><mass value="2"/>
      <inertia ixx="0.01" iyy="0.05" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>)";
  return R"(<robot name="two_link">
  <link name="base"/>
  <link name="upper">)" +
         link + R"(</link>
  <link name="fore">)" +
         link + R"(</link>
  <link name="tool"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort=")" +
         std::to_string(shoulder_effort) + R"(" velocity="2"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1000" velocity="2"/></joint>
  <joint name="tip" type="fixed"><parent link="fore"/><child link="tool"/>
    <origin xyz="0.5 0 0"/></joint>
</robot>
)";
}

constexpr const char* kTwoLinkLimits = R"(joint_limits:
  shoulder: {has_acceleration_limits: true, max_acceleration: 5.0}
  elbow: {has_acceleration_limits: true, max_acceleration: 5.0}
)";

std::string TwoLinkScenario(const std::string& engine) {
  return R"(name: two_link
sim: {duration: 0.5, engine: )" +
         engine + R"(}
robots: [{name: arm, model: two_link.urdf}]
controllers: [{name: dls, type: dls}, {name: robust, type: lc3, mode: robust}]
chains:
  - name: arm
    base_link: base
    tip_link: tool
    task: {axes: position}
    start: {q: [-0.3, 0.6]}
    targets: [{position: [0.05, 0.0, 0.05], frame: start}]
)";
}

// The effort group end to end: a shoulder too weak to hold the arm saturates under every
// controller, a strong one never does, and the kinematic engine has no motors.
TEST(BatchTest, AMotorTooWeakForItsArmIsCountedAtItsEffortLimit) {
  for (const double effort : {5.0, 1000.0}) {
    for (const std::string engine : {"bullet", "kinematic"}) {
      const fs::path dir = Fresh("effort_" + std::to_string(static_cast<int>(effort)) + engine);
      std::ofstream(dir / "two_link.urdf") << TwoLinkUrdf(effort);
      std::ofstream(dir / "limits.yaml") << kTwoLinkLimits;
      const fs::path scenario = WriteScenario(dir, "two_link.yaml", TwoLinkScenario(engine));
      const fs::path out = dir / "out";
      const auto result = test::RunLc3sim("run " + scenario.string() + " -o " + out.string());
      ASSERT_EQ(result.exit_code, 0) << result.output;
      const auto summary = ReadCsv(out / "summary.csv");
      ASSERT_EQ(summary.size(), 2u);
      for (const auto& row : summary) {
        const Json arm = Metrics(out, row.at("run"))["chains"]["arm"];
        const long long saturated = arm["effort"]["saturated_steps"].get<long long>();
        const double peak = arm["effort"]["peak_ratio"].get<double>();
        EXPECT_EQ(std::stoll(row.at("effort_saturated_steps")), saturated);
        EXPECT_NEAR(std::stod(row.at("peak_effort_ratio")), peak, 1e-6 * std::max(1.0, peak));
        const std::vector<double> joints = arm["joint_peak_ratio"]["effort"];
        ASSERT_EQ(joints.size(), 2u);
        EXPECT_DOUBLE_EQ(std::max(joints[0], joints[1]), peak);
        const std::string what = row.at("run") + " " + engine + " " + std::to_string(effort);
        if (engine == "kinematic") {
          EXPECT_EQ(saturated, 0) << what;
          EXPECT_EQ(peak, 0.0) << what;
        } else if (effort < 10.0) {
          EXPECT_GT(saturated, 100) << what;  // of 500 steps: gravity wins
          EXPECT_NEAR(joints[0], 1.0, 1e-9) << what;
        } else {
          EXPECT_EQ(saturated, 0) << what;
          EXPECT_GT(peak, 0.0) << what;  // the motors do hold the arm
          EXPECT_LT(peak, 0.5) << what;
        }
      }
    }
  }
}

// Two UR10s in one world, each chain pinned to its own controller (as the paper's Fig. 5):
// summary.csv, the totals and statistics.csv name each chain's controller variant (the
// run has none of its own; the statistics lumped both chains into one row before).
TEST(BatchTest, ChainsPinnedToTheirControllersAreReportedWithThem) {
  const fs::path dir = Fresh("pinned");
  const fs::path scenario = WriteScenario(dir, "pair.yaml", R"(name: pair
sim: {engine: kinematic, duration: 0.2}
robots: [{name: a, model: ur10}, {name: b, model: ur10, position: [0, 1.5, 0]}]
controllers: [{name: lc3_robust, type: lc3, mode: robust}, {name: dls, type: dls}]
chains:
  - {name: left, robot: a, base_link: base_link, tip_link: tool0, controller: lc3_robust,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0, 0]}]}
  - {name: right, robot: b, base_link: base_link, tip_link: tool0, controller: dls,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.1, 0, 0]}]}
)");
  const fs::path out = dir / "out";
  const auto result = test::RunLc3sim("run " + scenario.string() + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto summary = ReadCsv(out / "summary.csv");
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].at("chain"), "left");
  EXPECT_EQ(summary[0].at("variant"), "lc3_robust");
  EXPECT_EQ(summary[1].at("variant"), "dls");
  EXPECT_NE(Read(out / "summary.md").find("| pair | dls | right | 1 |"), std::string::npos);
  const auto statistics = ReadCsv(out / "statistics.csv");
  ASSERT_EQ(statistics.size(), 2u);
  EXPECT_EQ(statistics[0].at("variant"), "lc3_robust");
  EXPECT_EQ(statistics[0].at("chains"), "1");
  EXPECT_EQ(statistics[1].at("variant"), "dls");
  EXPECT_EQ(statistics[1].at("controller"), "dls");
}

// A circle of radius 0.1 m about the start position + (0, 0.1, 0), one turn per 2 s.
constexpr const char* kCircle = R"(name: circle
sim: {engine: kinematic, duration: 3.0}
robots: [{name: ur10, model: ur10}]
controllers: [{name: dls, type: dls}]
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 10.0}
    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}
    circle: {center: [0, 0.1, 0], period: 2.0, ramp: 0.5}
    convergence: {position: 0.002, orientation: 0.01}
)";

TEST(BatchTest, ACircleRunTracesItsReferenceAndConvergesOnTheMovingReference) {
  const fs::path dir = Fresh("circle");
  const fs::path out = dir / "out";
  const auto result = test::RunLc3sim("run " + WriteScenario(dir, "circle.yaml", kCircle).string() +
                                      " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::istringstream trace(Read(out / "circle-dls" / "trace.csv"));
  std::string line;
  std::getline(trace, line);
  const std::vector<std::string> header = Cells(line);
  auto column = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), "arm." + name) - header.begin();
  };
  for (const char* name :
       {"ref_x", "ref_y", "ref_z", "ref_qw", "ref_qx", "ref_qy", "ref_qz", "target", "status"})
    ASSERT_LT(column(name), static_cast<long>(header.size())) << name;
  EXPECT_EQ(header.back(), "arm.status");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(trace, line)) rows.push_back(Cells(line));
  ASSERT_EQ(rows.size(), 3000u);
  auto at = [&](size_t k, const std::string& name) { return std::stod(rows[k][column(name)]); };
  // every reference point 0.1 m from the centre, in the plane z = z0; orientation held
  const double cx = at(0, "ref_x"), cy = at(0, "ref_y") + 0.1, z = at(0, "ref_z");
  for (size_t k : {0ul, 700ul, 1500ul, 2999ul}) {
    EXPECT_NEAR(std::hypot(at(k, "ref_x") - cx, at(k, "ref_y") - cy), 0.1, 1e-9) << k;
    EXPECT_NEAR(at(k, "ref_z"), z, 1e-9);
    EXPECT_DOUBLE_EQ(at(k, "ref_qw"), at(0, "ref_qw"));
    EXPECT_GE(at(k, "ref_qw"), 0.0);
    EXPECT_EQ(rows[k][column("target")], "0");
  }
  const double q2 = at(0, "ref_qw") * at(0, "ref_qw") + at(0, "ref_qx") * at(0, "ref_qx") +
                    at(0, "ref_qy") * at(0, "ref_qy") + at(0, "ref_qz") * at(0, "ref_qz");
  EXPECT_NEAR(q2, 1.0, 1e-9);  // a unit quaternion, to the trace's 10 digits
  const Json m = Metrics(out, "circle-dls")["chains"]["arm"];
  EXPECT_TRUE(m["converged"].get<bool>()) << m.dump();
  EXPECT_LT(m["tracking"]["position_rms_m"].get<double>(), 0.002);
  EXPECT_GE(m["tracking"]["position_max_m"].get<double>(),
            m["tracking"]["position_rms_m"].get<double>());
  // a proportional loop with feed-forward trails by a small fraction of the period
  EXPECT_GT(m["tracking"]["mean_lag_s"].get<double>(), -0.02);
  EXPECT_LT(m["tracking"]["mean_lag_s"].get<double>(), 0.02);
}

// The jerk limit caps a task gain above 1/(2T) (docs/controllers.md, "Jerk limit"): the
// run says so in its metrics.json warnings; a variant without the limit keeps the gain.
constexpr const char* kJerkCap = R"(name: jerkcap
sim: {engine: kinematic, duration: 0.05}
robots: [{name: ur10, model: ur10}]
controllers: [{name: jerk, type: lc3, mode: robust, jerk_limit: true},
              {name: robust, type: lc3, mode: robust}]
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 3.0}
    limits: {jerk_max: 10.0}
    start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0, 0, 0, 0, 0, 0]}
    targets: [{position: [0.1, 0.05, 0.0]}]
)";

TEST(BatchTest, AJerkLimitThatCapsTheTaskGainSaysSoInTheRunsWarnings) {
  const fs::path dir = Fresh("jerkcap");
  const fs::path out = dir / "out";
  const auto result = test::RunLc3sim(
      "run " + WriteScenario(dir, "jerkcap.yaml", kJerkCap).string() + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Json capped = Metrics(out, "jerkcap-jerk")["chains"]["arm"]["warnings"];
  ASSERT_EQ(capped.size(), 1u) << capped.dump();
  const std::string warning = capped[0].get<std::string>();
  EXPECT_NE(warning.find("controller 'jerk': jerk_limit caps the task gains"), std::string::npos);
  EXPECT_NE(warning.find("[3, 3, 3, 3, 3, 3] -> [1, 1, 1, 1, 1, 1] 1/s"), std::string::npos)
      << warning;  // T = 5 rad/s² / 10 rad/s³ = 0.5 s
  EXPECT_TRUE(Metrics(out, "jerkcap-robust")["chains"]["arm"]["warnings"].empty());
}

// final_jacobian_min_singular_value is J's smallest singular value at final_q: tells a
// chain stopped at a singularity (a stretched UR10 held where it starts) from one that is not.
TEST(BatchTest, TheFinalJacobiansSmallestSingularValueSaysWhetherTheArmEndsSingular) {
  const fs::path dir = Fresh("singular");
  const fs::path scenario = WriteScenario(dir, "sv.yaml", R"(name: sv
sim: {engine: kinematic, duration: 0.2}
robots: [{name: a, model: ur10}, {name: b, model: ur10, position: [0, 2, 0]}]
controllers: [{name: dls, type: dls}]
chains:
  - {name: arm, robot: a, base_link: base_link, tip_link: tool0,
     start: {q: [0, 0, 0, 0, 0, 0]}, targets: [{position: [0, 0, 0]}]}
  - {name: bent, robot: b, base_link: base_link, tip_link: tool0,
     start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}, targets: [{position: [0.05, 0, 0]}]}
)");
  ASSERT_EQ(test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "out").string()).exit_code,
            0);
  const Json chains = Metrics(dir / "out", "sv-dls")["chains"];
  const scenario::LoadedChain ur10 = scenario::LoadChain("ur10", "base_link", "tool0");
  kinematics::ChainData data(ur10.chain);
  for (const char* name : {"arm", "bent"}) {
    const std::vector<double> q = chains[name]["final_q"].get<std::vector<double>>();
    kinematics::ForwardKinematics(ur10.chain, Eigen::Map<const Eigen::VectorXd>(q.data(), 6), data);
    kinematics::ComputeJacobian(ur10.chain, data);
    const double expected =
        Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(data.J_BT_B)).singularValues().minCoeff();
    EXPECT_NEAR(chains[name]["final_jacobian_min_singular_value"].get<double>(), expected, 1e-12)
        << name;
  }
  EXPECT_LT(chains["arm"]["final_jacobian_min_singular_value"].get<double>(), 1e-9);
  EXPECT_GT(chains["bent"]["final_jacobian_min_singular_value"].get<double>(), 0.05);
}

TEST(BatchTest, TwoRunsGiveByteIdenticalTracesAndMetrics) {
  const fs::path dir = Fresh("determinism");
  const fs::path scenario = WriteScenario(dir, "short.yaml", kShort);
  for (const char* out : {"a", "b"}) {
    const auto result =
        test::RunLc3sim("run " + scenario.string() + " -j 2 -o " + (dir / out).string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(dir / "a")) {
    if (!entry.is_directory()) continue;
    const std::string run = entry.path().filename().string();
    EXPECT_EQ(Read(dir / "a" / run / "trace.csv"), Read(dir / "b" / run / "trace.csv")) << run;
    EXPECT_EQ(WithoutTiming(Read(dir / "a" / run / "metrics.json")),
              WithoutTiming(Read(dir / "b" / run / "metrics.json")))
        << run;
    ++compared;
  }
  EXPECT_EQ(compared, 6);
  EXPECT_EQ(Read(dir / "a" / "summary.csv"), Read(dir / "b" / "summary.csv"));
  // The trace has the columns README "Outputs" lists.
  const std::string header = Read(dir / "a" / "short-r000-dls" / "trace.csv").substr(0, 400);
  for (const char* column :
       {"t,arm.q.shoulder_pan_joint", "arm.dq.wrist_3_joint", "arm.dq_cmd.elbow_joint"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
}

TEST(BatchTest, ThreeShardsMergedEqualOneUnshardedRun) {
  const fs::path dir = Fresh("shards");
  const fs::path scenario = WriteScenario(dir, "short.yaml", kShort);
  ASSERT_EQ(
      test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "whole").string()).exit_code, 0);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const fs::path out = dir / ("shard" + std::to_string(i));
    const auto result = test::RunLc3sim("run " + scenario.string() + " --shard " +
                                        std::to_string(i) + "/3 -o " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    shards += " " + out.string();
  }
  const auto merged = test::RunLc3sim("merge" + shards + " -o " + (dir / "merged").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_EQ(Read(dir / "merged" / "summary.csv"), Read(dir / "whole" / "summary.csv"));
  EXPECT_EQ(Read(dir / "merged" / "summary.md"), Read(dir / "whole" / "summary.md"));
  EXPECT_EQ(Read(dir / "merged" / "short-r002-dls" / "trace.csv"),
            Read(dir / "whole" / "short-r002-dls" / "trace.csv"));
  EXPECT_EQ(test::RunLc3sim("run " + scenario.string() + " --shard 3/3 -o " + (dir / "x").string())
                .exit_code,
            2);
}

TEST(BatchTest, CheckPassesOnItsBaselineAndFailsWithExitThreeWhenAMetricMoves) {
  const fs::path dir = Fresh("check");
  const fs::path scenario = WriteScenario(dir, "short.yaml", kShort);
  const fs::path baseline = dir / "baseline.json";
  ASSERT_EQ(
      test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "base").string()).exit_code, 0);
  ASSERT_EQ(test::RunLc3sim("check " + (dir / "base").string() + " --baseline " +
                            baseline.string() + " --update")
                .exit_code,
            0);
  const auto same =
      test::RunLc3sim("check " + (dir / "base").string() + " --baseline " + baseline.string());
  EXPECT_EQ(same.exit_code, 0) << same.output;
  // a null baseline value against a number: moved, with the tolerance shown as a number
  Json nulled = Json::parse(Read(baseline));
  nulled["runs"]["short-r000-dls"]["chains"]["arm"]["path.length_m"] = nullptr;
  const fs::path nulled_path = dir / "nulled.json";
  std::ofstream(nulled_path) << nulled.dump(2);
  const auto null_moved =
      test::RunLc3sim("check " + (dir / "base").string() + " --baseline " + nulled_path.string());
  EXPECT_EQ(null_moved.exit_code, 3) << null_moved.output;
  EXPECT_NE(null_moved.output.find("short-r000-dls/arm/path.length_m: null → "), std::string::npos)
      << null_moved.output;
  EXPECT_EQ(null_moved.output.find("±nan"), std::string::npos) << null_moved.output;
  // a gate that compared nothing has shown nothing; a chain or a metric the baseline does
  // not hold is named (they had been skipped unsaid)
  Json hollow = Json::parse(Read(baseline));
  hollow["runs"]["short-r000-dls"]["chains"].erase("arm");
  hollow["runs"]["short-r001-lc3_robust"]["chains"]["arm"].erase("jerk_rms");
  std::ofstream(nulled_path) << hollow.dump(2);
  const auto partial =
      test::RunLc3sim("check " + (dir / "base").string() + " --baseline " + nulled_path.string());
  EXPECT_EQ(partial.exit_code, 0) << partial.output;
  EXPECT_NE(partial.output.find("note: chain short-r000-dls/arm is not in the baseline"),
            std::string::npos)
      << partial.output;
  EXPECT_NE(partial.output.find("note: metric jerk_rms (of 1 chain the baseline has) is not in "
                                "the baseline"),
            std::string::npos)
      << partial.output;
  hollow["runs"] = Json::object();
  std::ofstream(nulled_path) << hollow.dump(2);
  const auto nothing =
      test::RunLc3sim("check " + (dir / "base").string() + " --baseline " + nulled_path.string());
  EXPECT_EQ(nothing.exit_code, 3) << nothing.output;
  EXPECT_NE(nothing.output.find("0 metrics compared, 0 moved, 0 missing: REGRESSION: nothing was "
                                "compared"),
            std::string::npos)
      << nothing.output;
  // Perturb the scenario: a different target moves convergence and path metrics.
  std::string perturbed = kShort;
  perturbed.replace(perturbed.find("[0.1, 0.05, 0.0]"), 16, "[0.2, 0.05, 0.0]");
  const fs::path moved_scenario = WriteScenario(dir / "moved", "short.yaml", perturbed);
  ASSERT_EQ(
      test::RunLc3sim("run " + moved_scenario.string() + " -o " + (dir / "moved_out").string())
          .exit_code,
      0);
  const auto moved =
      test::RunLc3sim("check " + (dir / "moved_out").string() + " --baseline " + baseline.string());
  EXPECT_EQ(moved.exit_code, 3) << moved.output;
  EXPECT_NE(moved.output.find("moved: short-r000-dls/arm/path.length_m"), std::string::npos)
      << moved.output;
  EXPECT_NE(moved.output.find("REGRESSION"), std::string::npos);
}

TEST(BatchTest, AnUpdateFromPartOfTheBatchKeepsTheBaselinesOtherRuns) {
  const fs::path dir = Fresh("update_part");
  const fs::path scenario = WriteScenario(dir, "short.yaml", kShort);
  const fs::path baseline = dir / "baseline.json";
  const std::string check =
      "check " + (dir / "whole").string() + " --baseline " + baseline.string();
  ASSERT_EQ(
      test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "whole").string()).exit_code, 0);
  ASSERT_EQ(test::RunLc3sim(check + " --update").exit_code, 0);
  const std::string full = Read(baseline);
  // one shard of the six runs: its runs are rewritten, the others kept and named
  ASSERT_EQ(
      test::RunLc3sim("run " + scenario.string() + " --shard 0/3 -o " + (dir / "part").string())
          .exit_code,
      0);
  const auto update = test::RunLc3sim("check " + (dir / "part").string() + " --baseline " +
                                      baseline.string() + " --update");
  EXPECT_EQ(update.exit_code, 0) << update.output;
  EXPECT_NE(update.output.find("note: kept the baseline's 4 runs that"), std::string::npos)
      << update.output;
  EXPECT_EQ(Read(baseline), full) << "the same values, nothing dropped";
  EXPECT_EQ(test::RunLc3sim(check).exit_code, 0);
}

TEST(BatchTest, ARunThatFailsAtRunTimeDoesNotStopTheOthers) {
  const fs::path dir = Fresh("failure");
  const fs::path good = WriteScenario(dir, "good.yaml", kShort);
  std::string failing = kShort;
  failing.replace(failing.find("name: short"), 11, "name: unstable");
  failing.replace(failing.find("sim: {duration: 0.3}"), 20,
                  "sim: {duration: 0.3, abort_joint_speed: 0.01}");
  const fs::path bad = WriteScenario(dir, "bad.yaml", failing);
  const fs::path out = dir / "out";
  const auto result =
      test::RunLc3sim("run " + good.string() + " " + bad.string() + " -o " + out.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("run unstable-r000-dls failed: simulation unstable"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(Metrics(out, "short-r001-lc3_robust")["failed"].get<bool>());
  EXPECT_TRUE(Metrics(out, "unstable-r001-lc3_robust")["failed"].get<bool>());
  EXPECT_NE(Read(out / "summary.csv").find("failed"), std::string::npos);
  // a baseline would take the failures as expected, and the gate pass them: refused
  const std::string update =
      "check " + out.string() + " --baseline " + (dir / "baseline.json").string() + " --update";
  const auto refused = test::RunLc3sim(update);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(out.string() + ": failed: run unstable-r000-dls failed (simulation "
                                               "unstable"),
            std::string::npos)
      << refused.output;
  EXPECT_FALSE(fs::exists(dir / "baseline.json"));
  EXPECT_EQ(test::RunLc3sim(update + " --allow-failed").exit_code, 0);
}

// Updates from shards at once (a CI job each) had each read the old file, and the last
// rename won: the others' values were lost, with exit 0. They wait for each other now. An
// update says what it changed, keeps the baseline's comment and writes through a link.
TEST(BatchTest, UpdatesFromShardsAtOnceAllLandAndSayWhatTheyChanged) {
  const fs::path dir = Fresh("update_race");
  const fs::path scenario = WriteScenario(dir, "short.yaml", kShort);
  ASSERT_EQ(
      test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "whole").string()).exit_code, 0);
  const fs::path target = dir / "shared.json";
  ASSERT_EQ(test::RunLc3sim("check " + (dir / "whole").string() + " --baseline " + target.string() +
                            " --update")
                .exit_code,
            0);
  Json edited = Json::parse(Read(target));
  edited["comment"] = "our lab's gate";
  for (auto& [id, run] : edited["runs"].items()) run["chains"]["arm"]["path.length_m"] = 9.0;
  std::ofstream(target) << edited.dump(2);
  const fs::path link = dir / "baseline.json";
  fs::create_symlink(target.filename(), link);
  std::string shards;
  for (int i = 0; i < 3; ++i) {
    const std::string out = (dir / ("s" + std::to_string(i))).string();
    ASSERT_EQ(test::RunLc3sim("run " + scenario.string() + " --no-trace --shard " +
                              std::to_string(i) + "/3 -o " + out)
                  .exit_code,
              0);
    shards += "'" + out + "' ";
  }
  const std::string at_once = "for s in " + shards + "; do '" + LC3SIM_EXECUTABLE +
                              "' check \"$s\" --baseline '" + link.string() +
                              "' --update > \"$s.log\" 2>&1 & done; wait";
  ASSERT_EQ(std::system(at_once.c_str()), 0) << at_once;
  EXPECT_TRUE(fs::is_symlink(link));
  const Json updated = Json::parse(Read(target));
  EXPECT_EQ(updated["comment"], "our lab's gate");
  for (const auto& [id, run] : updated["runs"].items())
    EXPECT_NE(run["chains"]["arm"]["path.length_m"], 9.0) << id << ": an update was lost";
  const std::string log = Read(dir / "s0.log");
  EXPECT_NE(log.find("changed: short-r000-dls/arm/path.length_m: 9.0 → "), std::string::npos)
      << log;
  EXPECT_NE(log.find(": 2 values changed, 0 added"), std::string::npos) << log;
}

TEST(BatchTest, UnwritableOutputFolderIsAClearErrorBeforeAnyRun) {
  const fs::path dir = Fresh("unwritable");
  const fs::path scenario = WriteScenario(dir, "short.yaml", kShort);
  std::ofstream(dir / "a_file") << "not a folder";
  const auto result =
      test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "a_file" / "out").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("output folder is not writable"), std::string::npos)
      << result.output;
}

// A full disk, imitated by a file-size limit (write() then fails with EFBIG, as it fails
// with ENOSPC on a full disk): every run whose trace cannot be written fails with the
// reason, the batch exits non-zero, and no partial or temporary file is left behind.
TEST(BatchTest, FullDiskFailsTheRunsWithTheReasonAndLeavesNoPartialFile) {
  const fs::path dir = Fresh("full");
  std::string longer = kShort;
  longer.replace(longer.find("duration: 0.3"), 13, "duration: 2.0");
  const fs::path scenario = WriteScenario(dir, "long.yaml", longer);
  const fs::path out = dir / "out";
  const fs::path log = dir / "log.txt";
  // 64 blocks (32 KiB in dash) holds a summary but not a 2 s trace.
  const std::string command = "trap '' XFSZ; ulimit -f 64; " + std::string(LC3SIM_EXECUTABLE) +
                              " run " + scenario.string() + " -o " + out.string() + " > " +
                              log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  const std::string output = Read(log);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 1) << output;
  EXPECT_NE(output.find("trace.csv: File too large"), std::string::npos) << output;
  size_t traces = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".lc3sim-tmp."), std::string::npos) << entry.path();
    if (entry.path().filename() == "trace.csv") ++traces;
  }
  EXPECT_EQ(traces, 0u) << "a trace that could not be written completely must not exist";
  EXPECT_NE(Read(out / "summary.csv").find("File too large"), std::string::npos);
}

// SIGINT in the middle of a batch: finished runs keep their outputs, the batch files list
// exactly them, and no temporary (half-written) file is left anywhere. The batch is far
// longer than the 3 s before the interrupt on any machine (800 runs of 5 s; 80 runs were
// done in under 3 s on an idle host, and the test then failed for lack of an interrupt).
TEST(BatchTest, InterruptKeepsFinishedRunsAndWritesTheirSummary) {
  const fs::path dir = Fresh("interrupt");
  std::string longer = kShort;
  longer.replace(longer.find("count: 3"), 8, "count: 400");
  longer.replace(longer.find("duration: 0.3"), 13, "duration: 5.0");
  const fs::path scenario = WriteScenario(dir, "long.yaml", longer);
  const fs::path out = dir / "out";
  const std::string command = "timeout --preserve-status -s INT 3 " +
                              std::string(LC3SIM_EXECUTABLE) + " run " + scenario.string() +
                              " -j 1 -o " + out.string() + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const Json batch = Json::parse(Read(out / "batch.json"));
  const size_t listed = batch["runs"].size();
  EXPECT_GT(listed, 0u);
  EXPECT_LT(listed, 800u);
  size_t folders = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".lc3sim-tmp."), std::string::npos) << entry.path();
    if (entry.is_directory()) {
      ++folders;
      EXPECT_TRUE(fs::exists(entry.path() / "metrics.json")) << entry.path();
      EXPECT_TRUE(fs::exists(entry.path() / "trace.csv")) << entry.path();
    }
  }
  EXPECT_EQ(folders, listed);
  // the batch says it was stopped, so that a merge cannot take it for a whole one
  EXPECT_EQ(batch["interrupted"]["runs_planned"].get<size_t>(), 800u);
  EXPECT_EQ(Read(out / "summary.md")
                .find("**Interrupted**: " + std::to_string(listed) + " of the 800 runs finished."),
            Read(out / "summary.md").find("**Interrupted**"));
  const auto merge = test::RunLc3sim("merge " + out.string() + " -o " + (dir / "m").string());
  EXPECT_EQ(merge.exit_code, 2) << merge.output;
  EXPECT_NE(merge.output.find("interrupted: was stopped early: " + std::to_string(listed) +
                              " of its 800 runs finished"),
            std::string::npos)
      << merge.output;
  EXPECT_FALSE(fs::exists(dir / "m"));
  const auto allowed =
      test::RunLc3sim("merge " + out.string() + " --allow-incomplete -o " + (dir / "m").string());
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_NE(Read(dir / "m" / "summary.md").find("of the 800 runs finished"), std::string::npos);
}

// A NaN measured state (an injected sensor fault): the step reports invalid input, brakes
// within the acceleration limits, is counted, and the run continues to the end.
TEST(BatchTest, NanMeasurementsAreCountedAndTheRunContinues) {
  const fs::path dir = Fresh("nan");
  std::string faulty = kShort;
  faulty.replace(faulty.find("sim: {duration: 0.3}"), 20,
                 "sim: {duration: 0.3, faults: [{at: 0.1, duration: 0.01, joint: elbow_joint}]}");
  const fs::path scenario = WriteScenario(dir, "short.yaml", faulty);
  const auto result = test::RunLc3sim("run " + scenario.string() + " -o " + (dir / "out").string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  for (const char* run : {"short-r000-lc3_robust", "short-r000-dls"}) {
    const Json metrics = Metrics(dir / "out", run);
    EXPECT_FALSE(metrics["failed"].get<bool>());
    EXPECT_EQ(metrics["steps"].get<int>(), 300);
    EXPECT_EQ(metrics["chains"]["arm"]["invalid_input_steps"].get<int>(), 10) << run;
  }
  const Json robust = Metrics(dir / "out", "short-r000-lc3_robust")["chains"]["arm"];
  EXPECT_EQ(robust["violations"]["commanded"]["acceleration"].get<int>(), 0);
  EXPECT_TRUE(robust["path"]["length_m"].is_number());
  const fs::path unknown = WriteScenario(
      dir, "bad.yaml",
      std::string(kShort).replace(std::string(kShort).find("sim: {duration: 0.3}"), 20,
                                  "sim: {faults: [{at: 0, duration: 1, joint: knee}]}"));
  const auto rejected = test::RunLc3sim("validate " + unknown.string());
  EXPECT_EQ(rejected.exit_code, 2);
  EXPECT_NE(rejected.output.find(":2: sim.faults[0].joint: no robot has a joint 'knee'"),
            std::string::npos)
      << rejected.output;
}

// Two robots of one model share their joint names: a fault says which robot, and hits
// only that one (it hit both).
TEST(BatchTest, AFaultOnAJointTwoRobotsHaveNamesItsRobot) {
  const fs::path dir = Fresh("fault_robot");
  const std::string two = R"(name: two
sim: {engine: kinematic, dt: 0.01, duration: 0.3, faults: [{at: 0.1, duration: 0.05, joint: elbow_joint FAULT_ROBOT}]}
robots: [{name: left, model: ur10}, {name: right, model: ur10, position: [2, 0, 0]}]
controllers: [{name: dls, type: dls}]
chains:
  - {name: a, robot: left, base_link: base_link, tip_link: tool0, start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}}
  - {name: b, robot: right, base_link: base_link, tip_link: tool0, start: {q: [0, -1.57, 1.57, -1.57, -1.57, 0]}}
)";
  auto with = [&](const std::string& robot) {
    std::string text = two;
    return text.replace(text.find(" FAULT_ROBOT"), 12, robot);
  };
  const auto ambiguous =
      test::RunLc3sim("validate " + WriteScenario(dir, "ambiguous.yaml", with("")).string());
  EXPECT_EQ(ambiguous.exit_code, 2) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("sim.faults[0].joint: robots left and right both have a joint "
                                  "'elbow_joint': say which with sim.faults[0].robot"),
            std::string::npos)
      << ambiguous.output;
  const fs::path right = WriteScenario(dir, "right.yaml", with(", robot: right"));
  ASSERT_EQ(test::RunLc3sim("run " + right.string() + " -o " + (dir / "out").string()).exit_code,
            0);
  const Json metrics = Metrics(dir / "out", "two-dls");
  EXPECT_EQ(metrics["chains"]["a"]["invalid_input_steps"].get<int>(), 0);
  EXPECT_EQ(metrics["chains"]["b"]["invalid_input_steps"].get<int>(), 5);
  const auto unknown =
      test::RunLc3sim("validate " + WriteScenario(dir, "x.yaml", with(", robot: middle")).string());
  EXPECT_NE(unknown.output.find("sim.faults[0].robot: no robot named 'middle'"), std::string::npos)
      << unknown.output;
}

// Golden runs of the paper's figures (scenarios/) with their claims held by tolerance.
class PaperFigureTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new fs::path(Fresh("figures"));
    const auto result = test::RunLc3sim("run " + (Scenarios() / "ur10_point.yaml").string() + " " +
                                        (Scenarios() / "baxter_mirror.yaml").string() + " " +
                                        (Scenarios() / "ur10_fast_start.yaml").string() +
                                        " -j 2 -o " + out_->string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
  }
  static void TearDownTestSuite() { delete out_; }

  // Fig. 4/6: DLS's peak commanded acceleration is many times its limit, LC³'s within it.
  // Robust LC³ (exact nullspace projector) ends on the target; paper LC³ and DLS, whose
  // damped projector lets joint centring push the tool, settle off it (about 1 mm at the
  // default λ = 0.05), and all settle within 1.5× of DLS's time.
  void ExpectFigure(const std::string& scenario, const std::string& chain) {
    const Json dls = Metrics(*out_, scenario + "-dls")["chains"][chain];
    EXPECT_GT(dls["peak_ratio"]["commanded"]["acceleration"].get<double>(), 10.0)
        << scenario << "/" << chain;
    const double dls_settling = dls["settling_time_s"].get<double>();
    for (const char* variant : {"lc3_robust", "lc3_paper"}) {
      const Json lc3 = Metrics(*out_, scenario + "-" + variant)["chains"][chain];
      EXPECT_LE(lc3["peak_ratio"]["commanded"]["acceleration"].get<double>(), 1.0 + 1e-9)
          << variant;
      EXPECT_EQ(lc3["violations"]["commanded"]["acceleration"].get<int>(), 0) << variant;
      EXPECT_LE(lc3["settling_time_s"].get<double>(), 1.5 * dls_settling)
          << scenario << "/" << chain << " " << variant;
    }
    const Json robust = Metrics(*out_, scenario + "-lc3_robust")["chains"][chain];
    ASSERT_TRUE(robust["converged"].get<bool>()) << scenario << "/" << chain;
    EXPECT_LE(robust["final_position_error_m"].get<double>(), 1e-5) << scenario << "/" << chain;
    EXPECT_LE(robust["final_orientation_error_rad"].get<double>(), 1e-5)
        << scenario << "/" << chain;
    for (const char* damped : {"dls", "lc3_paper"}) {
      const double error =
          Metrics(*out_, scenario + "-" + damped)["chains"][chain]["final_position_error_m"]
              .get<double>();
      EXPECT_GT(error, 100 * robust["final_position_error_m"].get<double>())
          << damped << ": the damped projector's offset";
    }
  }
  static fs::path* out_;
};
fs::path* PaperFigureTest::out_ = nullptr;

TEST_F(PaperFigureTest, Ur10PointReproducesFigure4) { ExpectFigure("ur10_point", "arm"); }

TEST_F(PaperFigureTest, BaxterMirrorReproducesFigure6ForBothArms) {
  ExpectFigure("baxter_mirror", "right");
  ExpectFigure("baxter_mirror", "left");
}

TEST_F(PaperFigureTest, RobustLc3NeverViolatesPositionOrAccelerationFromFastStarts) {
  long robust_position = 0, robust_acceleration = 0, paper_position = 0, paper_acceleration = 0,
       runs = 0;
  for (const auto& entry : fs::directory_iterator(*out_)) {
    const std::string run = entry.path().filename().string();
    if (run.rfind("ur10_fast_start-", 0) != 0) continue;
    const Json arm = Metrics(*out_, run)["chains"]["arm"];
    const long position = arm["violations"]["actual"]["position"].get<long>();
    const long acceleration = arm["violations"]["commanded"]["acceleration"].get<long>();
    if (run.find("-lc3_robust") != std::string::npos) {
      robust_position += position;
      robust_acceleration += acceleration;
      ++runs;
    } else if (run.find("-lc3_paper") != std::string::npos) {
      paper_position += position;
      paper_acceleration += acceleration;
    }
  }
  EXPECT_GE(runs, 50);
  EXPECT_EQ(robust_position, 0);
  EXPECT_EQ(robust_acceleration, 0);
  EXPECT_GT(paper_position + paper_acceleration, 0)
      << "the paper's LP should show its weakness here";
  RecordProperty("paper_actual_position_violations", static_cast<int>(paper_position));
  RecordProperty("paper_commanded_acceleration_violations", static_cast<int>(paper_acceleration));
}

}  // namespace
}  // namespace lc3sim
