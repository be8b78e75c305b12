// lc3sim report: the report command's input checks (its statistics are the batch's,
// test/batch/statistics_test.cpp).
// (The whole report is generated, and checked against results/baseline.json, by the
// README's test command: it takes minutes, too long for a unit test.)
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/report/claims.h"
#include "support/run_command.h"

namespace lc3sim::report {
namespace {

namespace fs = std::filesystem;

fs::path Fresh(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("lc3sim_report_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(ReportCommandTest, AnUnwritableOutputFolderFailsBeforeAnythingRuns) {
  // Run from the repository root, where the report finds scenarios/ and render/.
  const fs::path dir = Fresh("unwritable");
  std::ofstream(dir / "a_file") << "not a folder";
  const auto result =
      test::RunLc3sim("report -o " + (dir / "a_file" / "report").string(), LC3SIM_SOURCE_DIR);
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("output folder is not writable"), std::string::npos)
      << result.output;
}

TEST(ReportCommandTest, AMistakeInTheClaimsFileFailsWithItsLineBeforeAnythingRuns) {
  // A copy of the repository's inputs with a claims file whose first claim has a typo.
  const fs::path dir = Fresh("claims_file");
  for (const char* input : {"scenarios", "render"})
    fs::create_directory_symlink(fs::path(LC3SIM_SOURCE_DIR) / input, dir / input);
  fs::create_directories(dir / "report");
  std::ifstream shipped(fs::path(LC3SIM_SOURCE_DIR) / "report" / "claims.yaml");
  std::stringstream text;
  text << shipped.rdbuf();
  std::string claims = text.str();
  const size_t at = claims.find("    statement:");
  ASSERT_NE(at, std::string::npos);
  claims.replace(at, 14, "    statment:");
  std::ofstream(dir / "report" / "claims.yaml") << claims;
  const int line = 1 + static_cast<int>(std::count(claims.begin(), claims.begin() + at, '\n'));

  const auto result = test::RunLc3sim("report -o out", dir.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("report/claims.yaml:" + std::to_string(line) +
                               ": claims[0].statment: unknown key"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "bench.json"));
}

TEST(ReportCommandTest, AnInterruptedReportKeepsTheEarlierOne) {
  const fs::path dir = Fresh("interrupted");
  std::ofstream(dir / "report.md") << "the earlier report\n";
  std::ofstream(dir / "claims.json") << "{}\n";
  // SIGTERM 1.5 s in: while the controllers are timed or the first runs run
  const std::string command = "cd '" + std::string(LC3SIM_SOURCE_DIR) +
                              "' && timeout -s TERM 1.5 " + LC3SIM_EXECUTABLE + " report -o '" +
                              dir.string() + "' > '" + (dir.string() + ".log") + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_NE(status, 0);
  std::ifstream log(dir.string() + ".log");
  std::stringstream output;
  output << log.rdbuf();
  EXPECT_NE(output.str().find("an earlier one in"), std::string::npos) << output.str();
  std::ifstream kept(dir / "report.md");
  std::stringstream text;
  text << kept.rdbuf();
  EXPECT_EQ(text.str(), "the earlier report\n");
  EXPECT_TRUE(fs::exists(dir / "claims.json"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log");
}

}  // namespace
}  // namespace lc3sim::report
