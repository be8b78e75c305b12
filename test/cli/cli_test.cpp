#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_command.h"

namespace lc3sim {
namespace {

using test::RunLc3sim;

std::vector<std::vector<double>> ParseMatrix(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream numbers(line);
    std::vector<double> row;
    double value;
    while (numbers >> value) row.push_back(value);
    rows.push_back(row);
  }
  return rows;
}

TEST(CliTest, FkPrintsTheUr10ZeroPoseAsFourRowsOfFour) {
  const auto result = RunLc3sim("fk ur10 --tip tool0 --q 0,0,0,0,0,0");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto T = ParseMatrix(result.output);
  ASSERT_EQ(T.size(), 4u) << result.output;
  for (const auto& row : T) ASSERT_EQ(row.size(), 4u) << result.output;
  // UR10 at zero in the DH base frame: (a2 + a3, −(d4 + d6), d1 − d5); base_link is
  // turned π about z from it: (1.1843, 0.256141, 0.0116).
  EXPECT_NEAR(T[0][3], 1.1843, 1e-12);
  EXPECT_NEAR(T[1][3], 0.256141, 1e-12);
  EXPECT_NEAR(T[2][3], 0.1273 - 0.1157, 1e-12);
  EXPECT_EQ(T[3], (std::vector<double>{0, 0, 0, 1}));
  // %.17g: 17 significant digits, enough to round-trip a double.
  std::istringstream tokens(result.output);
  std::string token;
  size_t longest = 0;
  while (tokens >> token) longest = std::max(longest, token.size());
  EXPECT_GE(longest, 17u) << result.output;
}

TEST(CliTest, FkReadsAListWithSpacesAroundItsEntries) {
  const auto spaced = RunLc3sim("fk ur10 --tip tool0 --q '0, 0.1 ,0,0,0,0'");
  ASSERT_EQ(spaced.exit_code, 0) << spaced.output;
  EXPECT_EQ(spaced.output, RunLc3sim("fk ur10 --tip tool0 --q 0,0.1,0,0,0,0").output);
}

TEST(CliTest, FkOfBaxterRightHand) {
  const auto result =
      RunLc3sim("fk baxter --tip right_hand --q 0.08,-1.0,1.19,1.94,-0.67,1.03,0.5");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(ParseMatrix(result.output).size(), 4u);
}

TEST(CliTest, FkOfPandaFlangeAtZeroFromTheRootLink) {
  const auto result = RunLc3sim("fk panda --tip panda_link8 --q 0,0,0,0,0,0,0");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto T = ParseMatrix(result.output);
  ASSERT_EQ(T.size(), 4u) << result.output;
  // upright: (a7, 0, d1 + d3 + d5 − d_flange), flange pointing down
  EXPECT_NEAR(T[0][3], 0.088, 1e-12);
  EXPECT_NEAR(T[1][3], 0.0, 1e-12);
  EXPECT_NEAR(T[2][3], 0.926, 1e-12);
  EXPECT_NEAR(T[2][2], -1.0, 1e-12);
}

TEST(CliTest, FkHelpListsTheBuiltInRobots) {
  const auto result = RunLc3sim("fk --help");
  EXPECT_NE(result.output.find("baxter, panda, ur10"), std::string::npos) << result.output;
}

TEST(CliTest, FkWithWrongJointCountExitsTwoNamingTheField) {
  const auto result = RunLc3sim("fk ur10 --tip tool0 --q 0,0,0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--q: expected 6 numbers (shoulder_pan_joint"), std::string::npos)
      << result.output;
}

TEST(CliTest, FkWithUnknownLinkExitsTwo) {
  const auto result = RunLc3sim("fk ur10 --tip hand --q 0,0,0,0,0,0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("unknown link 'hand'"), std::string::npos) << result.output;
}

TEST(CliTest, FkWithMissingUrdfExitsTwo) {
  const auto result = RunLc3sim("fk /no/such.urdf --tip x --q 0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("/no/such.urdf"), std::string::npos) << result.output;
}

TEST(CliTest, FkWithNonNumericJointValueExitsTwo) {
  const auto result = RunLc3sim("fk ur10 --tip tool0 --q 0,0,abc,0,0,0");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("entry 2 is not a finite number, got 'abc'"), std::string::npos)
      << result.output;
}

TEST(CliTest, UnknownCommandAndMissingArgumentsExitTwo) {
  EXPECT_EQ(RunLc3sim("frobnicate").exit_code, 2);
  EXPECT_EQ(RunLc3sim("fk ur10").exit_code, 2);
  EXPECT_EQ(RunLc3sim("").exit_code, 2);
}

// The README's scenario example is what a new user copies first: it must validate (its
// sweep paths were once unquoted inside {…}, which YAML cannot parse).
TEST(CliTest, TheReadmesScenarioExampleValidates) {
  std::ifstream readme(std::string(LC3SIM_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << readme.rdbuf();
  const std::string all = text.str();
  const std::size_t start = all.find("```yaml\n");
  ASSERT_NE(start, std::string::npos) << "README.md has no ```yaml block";
  const std::size_t body = start + 8;
  const std::size_t end = all.find("```", body);
  ASSERT_NE(end, std::string::npos);
  const std::string example = all.substr(body, end - body);
  ASSERT_NE(example.find("chains:"), std::string::npos) << example;
  const auto path = std::filesystem::temp_directory_path() / "lc3sim_readme_example.yaml";
  std::ofstream(path) << example;
  const auto result = RunLc3sim("validate " + path.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("(180 runs)"), std::string::npos) << result.output;
  std::filesystem::remove(path);
}

// A user's project folder: the URDF with its limits.yaml beside it, a MoveIt
// joint_limits.yaml, a figure file and the scenario. `run FOLDER` takes the scenario and
// skips the others, saying so (it failed on limits.yaml: "robot: unknown key").
TEST(CliTest, AFolderOfScenariosSkipsTheLimitsFilesBesideThem) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "project";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string robots = std::string(LC3SIM_SOURCE_DIR) + "/robots/ur10/";
  fs::copy_file(robots + "ur10.urdf", dir / "arm.urdf");
  fs::copy_file(robots + "limits.yaml", dir / "limits.yaml");
  std::ofstream(dir / "joint_limits.yaml")
      << "joint_limits:\n  elbow_joint: {has_acceleration_limits: true, max_acceleration: 2}\n";
  // lc3sim's format as the README gives it, without the optional `robot:`
  std::ofstream(dir / "own_limits.yaml") << "joints:\n  elbow_joint: {ddq_max: 3}\n";
  // a figure file kept beside the scenarios it draws
  std::ofstream(dir / "fig.yaml") << "figure: snapshots\nbatch: out\n";
  std::ofstream(dir / "point.yaml")
      << "name: point\nsim: {duration: 0.05}\nrobots:\n  - {name: arm, model: arm.urdf}\n"
         "chains:\n  - {name: arm, base_link: base_link, tip_link: tool0,\n"
         "     start: {q: [0, -1.2, 1.2, -1.5, -1.5, 0]}, targets: [{position: [0.05, 0, 0]}]}\n";
  const auto result = RunLc3sim("validate " + dir.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("ok: " + (dir / "point.yaml").string() + " (3 runs)"),
            std::string::npos)
      << result.output;
  for (const char* file : {"limits.yaml", "joint_limits.yaml", "own_limits.yaml"}) {
    EXPECT_NE(result.output.find("note: " + (dir / file).string() +
                                 " is a limits file, not a scenario: skipped"),
              std::string::npos)
        << file << "\n"
        << result.output;
  }
  EXPECT_NE(result.output.find("note: " + (dir / "fig.yaml").string() +
                               " is a figure file (lc3sim render, plot), not a scenario: skipped"),
            std::string::npos)
      << result.output;
  // named on its own, a file is always read as a scenario
  const auto named = RunLc3sim("validate " + (dir / "limits.yaml").string());
  EXPECT_EQ(named.exit_code, 2) << named.output;
}

// validate checks every file: one bad scenario does not hide the next one's problems or
// the good ones' ok lines, and any bad one makes the exit code 2.
TEST(CliTest, ValidateReportsEveryBadFileOfAFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / "validate_all";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scenario =
      "name: NAME\nsim: {duration: 0.05}\nrobots:\n  - {name: ur10, model: ur10}\n"
      "chains:\n  - {name: arm, base_link: base_link, tip_link: TIP,\n"
      "     start: {q: [0, -1.2, 1.2, -1.5, -1.5, 0]}, targets: [{position: [0.05, 0, 0]}]}\n";
  const auto write = [&](const std::string& name, const std::string& tip) {
    std::string text = scenario;
    text.replace(text.find("NAME"), 4, name);
    text.replace(text.find("TIP"), 3, tip);
    std::ofstream(dir / (name + ".yaml")) << text;
  };
  write("a_bad", "tool9");
  write("b_good", "tool0");
  write("c_bad", "flange9");
  const auto result = RunLc3sim("validate " + dir.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  for (const std::string& expected :
       std::vector<std::string>{"a_bad.yaml:6: chains[0].tip_link: unknown link 'tool9'",
                                "ok: " + (dir / "b_good.yaml").string() + " (3 runs)",
                                "c_bad.yaml:6: chains[0].tip_link: unknown link 'flange9'",
                                "validate: 2 of 3 scenario files are invalid"}) {
    EXPECT_NE(result.output.find(expected), std::string::npos) << expected << "\n" << result.output;
  }
}

TEST(CliTest, HelpOnEveryCommandExitsZero) {
  for (const char* command :
       {"--help", "fk --help", "bench --help", "run --help", "check --help", "merge --help",
        "validate --help", "render --help", "plot --help", "report --help"}) {
    const auto result = RunLc3sim(command);
    EXPECT_EQ(result.exit_code, 0) << command << "\n" << result.output;
    EXPECT_NE(result.output.find("Usage"), std::string::npos) << command;
  }
}

// A bad command line is exit 2, said as every other error is ("lc3sim: …"), with the
// command's help to read.
TEST(CliTest, ABadCommandLineIsSaidLikeEveryOtherError) {
  auto result = RunLc3sim("run -j 0");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("lc3sim: --jobs: Value 0 not in range 1 to 1024 (see lc3sim run "
                               "--help)"),
            std::string::npos)
      << result.output;
  result = RunLc3sim("validate x.yaml --bogus");
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("lc3sim: The following argument was not expected: --bogus (see "
                               "lc3sim validate --help)"),
            std::string::npos)
      << result.output;
}

TEST(CliTest, BenchPrintsTheFourMethodTableAndWritesJson) {
  if (!LC3SIM_WITH_LPSOLVE)
    GTEST_SKIP() << "this build has no lp_solve, on which bench times the paper's LC³";
  const std::string json = testing::TempDir() + "/bench.json";
  std::filesystem::remove(json);
  const auto result = RunLc3sim("bench --iterations 300 --json " + json);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("wrote " + json), std::string::npos) << result.output;
  for (const char* label : {"DLS-LU", "DLS-SVD", "LC3-LU", "LC3-SVD", "ur10", "baxter"}) {
    EXPECT_NE(result.output.find(label), std::string::npos) << label;
  }
  std::ifstream in(json);
  ASSERT_TRUE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  for (const char* key :
       {"\"robots\"", "\"ur10\"", "\"baxter\"", "\"dls_lu\"", "\"dls_svd\"", "\"lc3_lu\"",
        "\"lc3_svd\"", "\"median_us\"", "\"p99_us\"", "\"mean_us\""}) {
    EXPECT_NE(text.str().find(key), std::string::npos) << key;
  }
}

// bench --robot: the user's own arm instead of UR10 and Baxter; a URDF without
// acceleration limits is exit 2 before any timing, naming the ways to give them.
TEST(CliTest, BenchTimesTheUsersOwnRobotWithItsLimitsFile) {
  if (!LC3SIM_WITH_LPSOLVE)
    GTEST_SKIP() << "this build has no lp_solve, on which bench times the paper's LC³";
  const std::string dir = testing::TempDir() + "/bench_robot";
  std::filesystem::create_directories(dir);
  const std::string urdf = dir + "/my_arm.urdf";  // the UR10 without its limits.yaml
  std::filesystem::copy_file(std::string(LC3SIM_SOURCE_DIR) + "/robots/ur10/ur10.urdf", urdf,
                             std::filesystem::copy_options::overwrite_existing);
  const auto no_limits = RunLc3sim("bench --robot " + urdf + " --tip tool0 --iterations 100");
  EXPECT_EQ(no_limits.exit_code, 2) << no_limits.output;
  EXPECT_NE(no_limits.output.find(urdf + ": limits: joint 0 (shoulder_pan_joint): acceleration "
                                         "limit must be finite"),
            std::string::npos)
      << no_limits.output;
  EXPECT_NE(no_limits.output.find("give them with --limits-file"), std::string::npos);
  EXPECT_EQ(no_limits.output.find("DLS-LU"), std::string::npos);  // nothing timed
  std::ofstream(dir + "/joint_limits.yaml") << "joint_limits:\n"
                                               "  shoulder_pan_joint: {has_acceleration_limits: "
                                               "true, max_acceleration: 4}\n";
  const auto one_limit = RunLc3sim("bench --robot " + urdf + " --tip tool0 --limits-file " + dir +
                                   "/joint_limits.yaml --iterations 100");
  EXPECT_EQ(one_limit.exit_code, 2) << one_limit.output;
  EXPECT_NE(one_limit.output.find("joint 1 (shoulder_lift_joint): acceleration limit"),
            std::string::npos)
      << one_limit.output;
  const std::string all = std::string(LC3SIM_SOURCE_DIR) + "/robots/ur10/limits.yaml";
  const auto timed = RunLc3sim("bench --robot " + urdf + " --base base_link --tip tool0 " +
                               "--limits-file " + all + " --iterations 100 --states 4");
  ASSERT_EQ(timed.exit_code, 0) << timed.output;
  EXPECT_NE(timed.output.find("my_arm   DLS-LU"), std::string::npos) << timed.output;
  EXPECT_NE(timed.output.find("my_arm   LC3-robust-LU"), std::string::npos) << timed.output;
  EXPECT_EQ(timed.output.find("baxter"), std::string::npos) << timed.output;
  EXPECT_EQ(RunLc3sim("bench --tip tool0").exit_code, 2);  // --tip needs --robot
}

// The configuration-specific behaviour: each test runs in the build it describes
// (scripts/figures_off_test.sh and README "Building without figures").
TEST(CliTest, WithoutFiguresRenderPlotAndReportExitTwoSayingSo) {
  if (LC3SIM_WITH_FIGURES) GTEST_SKIP() << "this build has figures";
  const auto help = RunLc3sim("--help");
  EXPECT_NE(help.output.find("[not in this build: lc3sim was built without figures]"),
            std::string::npos)
      << help.output;
  for (const char* command :
       {"render render/fig5.yaml -o x.png", "plot render/fig4.yaml -o x.png", "report -o x"}) {
    const auto result = RunLc3sim(command);
    EXPECT_EQ(result.exit_code, 2) << command;
    EXPECT_NE(result.output.find("this lc3sim was built without figures"), std::string::npos)
        << result.output;
  }
}

TEST(CliTest, WithoutLpSolveBenchExitsTwoSayingSo) {
  if (LC3SIM_WITH_LPSOLVE) GTEST_SKIP() << "this build has lp_solve";
  const auto result = RunLc3sim("bench --iterations 300");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("this lc3sim was built without lp_solve"), std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace lc3sim
