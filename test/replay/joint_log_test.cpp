// Joint-state logs: what a log must hold, and each kind of bad log named by file, line and
// column before anything runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lc3sim/replay/joint_log.h"
#include "lc3sim/replay/replay.h"
#include "lc3sim/scenario/scenario.h"
#include "support/input_error_text.h"

namespace lc3sim {
namespace {

using test::ErrorOf;

// A two-joint planar arm, so that a log fits on a line.
constexpr const char* kScenario = R"(name: planar
sim: {engine: kinematic, duration: 0.01}
robots: [{name: arm, model: planar.urdf}]
controllers: [{name: dls, type: dls}]
chains:
  - name: arm
    base_link: base
    tip_link: tip
    start: {q: [0.1, 0.2], dq: [0, 0]}
    limits: {ddq_max: 2.0}
)";

constexpr const char* kUrdf = R"(<robot name="planar">
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="tip"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="10"/></joint>
</robot>
)";

class JointLogTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = testing::TempDir() + "/lc3sim_joint_log_" + std::to_string(getpid());
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/planar.urdf") << kUrdf;
    runs_ = scenario::ParseRuns(kScenario, dir + "/planar.yaml");
  }
  static replay::JointLog Parse(const std::string& text, bool reference = false) {
    return replay::ParseJointLog(text, "log.csv", runs_.front().scenario, reference);
  }
  static inline std::vector<scenario::RunSpec> runs_;
};

constexpr const char* kHeader = "t,arm.q.j1,arm.q.j2,arm.dq.j1,arm.dq.j2\n";

TEST_F(JointLogTest, ReadsTimeStatesAndOptionalCommandsByColumnNameInAnyOrder) {
  const replay::JointLog log = Parse(
      "arm.dq.j2,status,t,arm.q.j2,arm.dq_cmd.j1,arm.q.j1,arm.dq.j1,arm.dq_cmd.j2\r\n"
      "0.5,ok,0,0.2,1.5,0.1,0.25,2.5\n"
      "0.75,ok,0.001,0.3,3.5,0.4,0.125,4.5\n");
  EXPECT_EQ(log.states.t, (std::vector<double>{0, 0.001}));
  EXPECT_EQ(log.states.chains[0].q, (std::vector<double>{0.1, 0.2, 0.4, 0.3}));
  EXPECT_EQ(log.states.chains[0].dq, (std::vector<double>{0.25, 0.5, 0.125, 0.75}));
  ASSERT_TRUE(log.has_commands());
  EXPECT_EQ(log.dq_cmd[0], (std::vector<double>{1.5, 2.5, 3.5, 4.5}));
  EXPECT_EQ(log.line, (std::vector<int>{2, 3}));
  EXPECT_FALSE(Parse(std::string(kHeader) + "0,1,2,3,4\n").has_commands());
}

TEST_F(JointLogTest, TheLogsReferenceIsAWorldPoseFromRefColumnsWhenAskedFor) {
  const replay::JointLog log = Parse(
      "t,arm.q.j1,arm.q.j2,arm.dq.j1,arm.dq.j2,arm.ref_x,arm.ref_y,arm.ref_z,arm.ref_qw,"
      "arm.ref_qx,arm.ref_qy,arm.ref_qz\n0,0,0,0,0,0.5,0.25,0,0,0,0,1\n",
      true);
  ASSERT_EQ(log.states.chains[0].X_WR.size(), 1u);
  const Eigen::Isometry3d& X = log.states.chains[0].X_WR[0];
  EXPECT_EQ(X.translation(), Eigen::Vector3d(0.5, 0.25, 0));
  EXPECT_NEAR(
      (X.linear() - Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()))).norm(), 0.0,
      1e-15);
  EXPECT_EQ(ErrorOf([] { Parse(std::string(kHeader) + "0,0,0,0,0\n", true); }),
            "log.csv:1: header: missing column 'arm.ref_x' (--reference log)");
}

// Rows `interval` apart, with ±0.4 % jitter on every other one.
std::string LogWithRowsApart(double interval, int rows) {
  std::string text = kHeader;
  for (int k = 0; k < rows; ++k) {
    const double t = k * interval + (k % 2 == 1 ? 0.004 * interval : 0.0);
    text += std::to_string(t) + ",0.1,0.2,0,0\n";
  }
  return text;
}

TEST_F(JointLogTest, ALogWhoseRowsAreNotSimDtApartIsWarnedAbout) {
  // sim.dt is the default 1 ms
  EXPECT_TRUE(replay::LogRateWarnings(Parse(LogWithRowsApart(0.001, 50)), runs_).empty());
  const std::vector<std::string> warnings =
      replay::LogRateWarnings(Parse(LogWithRowsApart(0.01, 50)), runs_);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("log.csv: its rows are 10 ms apart (the median interval)"),
            std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find("set sim.dt: 0.01 in the scenario"), std::string::npos) << warnings[0];
  std::vector<scenario::RunSpec> at_log_rate = runs_;
  at_log_rate.front().scenario.sim.dt = 0.01;
  EXPECT_TRUE(replay::LogRateWarnings(Parse(LogWithRowsApart(0.01, 50)), at_log_rate).empty());
  EXPECT_TRUE(replay::LogRateWarnings(Parse(LogWithRowsApart(0.01, 1)), runs_).empty());
  // nanosecond time stamps: refused, at the second row (line 3), since every time in the
  // outputs would be in the log's unit
  EXPECT_EQ(ErrorOf([&] { replay::LogRateWarnings(Parse(LogWithRowsApart(1e7, 50)), runs_); }),
            "log.csv:3: t: its rows are 1e+07 s apart (the median interval), more than any "
            "sim.dt may be (0.1 s): t must be in seconds; divide time stamps in nanoseconds or "
            "microseconds by 1e9 or 1e6");
}

// A 100 Hz log that dropped rows: the period is the median interval, not the mean, and the
// gap is named by its lines. Rows 0–9 are 10 ms apart, then 200 ms to row 10 (file line
// 12 after line 11), then 10 ms again.
TEST_F(JointLogTest, ALogWithAGapIsWarnedAboutByItsLines) {
  std::string text = kHeader;
  for (int k = 0; k < 30; ++k) {
    const double t = k < 10 ? 0.01 * k : 0.01 * k + 0.19;
    text += std::to_string(t) + ",0.1,0.2,0,0\n";
  }
  std::vector<scenario::RunSpec> at_log_rate = runs_;
  at_log_rate.front().scenario.sim.dt = 0.01;
  const std::vector<std::string> warnings = replay::LogRateWarnings(Parse(text), at_log_rate);
  ASSERT_EQ(warnings.size(), 1u);  // no rate warning: the median is sim.dt
  EXPECT_EQ(warnings[0],
            "log.csv: 1 of the 29 intervals between its rows is not within half of their "
            "median 10 ms (the furthest: 200 ms, line 12 after line 11); each row is one "
            "controller step of sim.dt, so a gap or a burst of rows is replayed as if the rows "
            "were sim.dt apart");
  // ±0.4 % jitter is no gap
  EXPECT_TRUE(replay::LogRateWarnings(Parse(LogWithRowsApart(0.01, 50)), at_log_rate).empty());
}

// The planar arm's joints are limited to ±3 rad; a log in degrees lies far beyond.
TEST_F(JointLogTest, ALogFarBeyondTheLimitsIsAskedAboutItsUnits) {
  const scenario::Scenario& planar = runs_.front().scenario;
  EXPECT_TRUE(
      replay::LogRangeWarnings(Parse(std::string(kHeader) + "0,3.2,-3.4,0,0\n"), planar).empty())
      << "0.2 and 0.4 rad beyond are excursions, not units";
  const std::vector<std::string> degrees = replay::LogRangeWarnings(
      Parse(std::string(kHeader) + "0,5.7,11.5,0,0\n0.001,5.8,-120,0,0\n"), planar);
  ASSERT_EQ(degrees.size(), 1u);
  EXPECT_EQ(degrees[0],
            "log.csv:3: arm.q.j2 is -120, 117 rad beyond its limits [-3, 3]: is q in rad (not "
            "degrees)?");
  // velocities in degrees/s, positions in range (the limit is 2 rad/s)
  EXPECT_TRUE(
      replay::LogRangeWarnings(Parse(std::string(kHeader) + "0,0.1,0.2,39,-39\n"), planar).empty())
      << "19.5× the limit is a spike (DLS's reach 6.3× in the shipped batch), not units";
  const std::vector<std::string> speed =
      replay::LogRangeWarnings(Parse(std::string(kHeader) + "0,0.1,0.2,57.3,-28.6\n"), planar);
  ASSERT_EQ(speed.size(), 1u);
  EXPECT_EQ(speed[0],
            "log.csv:2: arm.dq.j1 is 57.3, 28.65× its velocity limit 2: is dq in rad/s (not "
            "degrees/s)?");
}

TEST_F(JointLogTest, AMissingColumnIsNamed) {
  EXPECT_EQ(ErrorOf([] { Parse("t,arm.q.j1,arm.dq.j1,arm.dq.j2\n0,0,0,0\n"); }),
            "log.csv:1: header: missing column 'arm.q.j2'");
  EXPECT_EQ(ErrorOf([] { Parse("arm.q.j1,arm.q.j2,arm.dq.j1,arm.dq.j2\n0,0,0,0\n"); }),
            "log.csv:1: header: missing column 't'");
  EXPECT_EQ(ErrorOf([] {
              Parse("t,arm.q.j1,arm.q.j2,arm.dq.j1,arm.dq.j2,arm.dq_cmd.j2\n0,0,0,0,0,0\n");
            }),
            "log.csv:1: header: missing column 'arm.dq_cmd.j1' (a chain's recorded command needs "
            "every joint)");
  // a driver that logs positions only
  EXPECT_EQ(ErrorOf([] { Parse("t,arm.q.j1,arm.q.j2\n0,0,0\n"); }),
            "log.csv:1: header: missing column 'arm.dq.j1' (the controllers need the measured "
            "velocities; a log of positions only can estimate them by central differences of q, "
            "e.g. numpy.gradient(q, t, axis=0))");
}

TEST_F(JointLogTest, AWrongJointOrChainNameIsNamedWithItsColumn) {
  EXPECT_EQ(ErrorOf([] { Parse("t,arm.q.j1,arm.q.j2,arm.q.elbow,arm.dq.j1,arm.dq.j2\n"); }),
            "log.csv:1: column 4 (arm.q.elbow): chain 'arm' has no joint 'elbow' (its joints: j1, "
            "j2)");
  // the other arm of a two-arm log is not replayed, and said so; a misspelt chain is then
  // named by its own missing columns
  const replay::JointLog two_arms =
      Parse("t,left.q.j1,left.dq.j1,arm.q.j1,arm.q.j2,arm.dq.j1,arm.dq.j2\n0,9,9,0.1,0.2,0,0\n");
  EXPECT_EQ(two_arms.notes,
            std::vector<std::string>{"log.csv:1: header: the columns of chain 'left' (2), which "
                                     "the scenario does not have (its chains: arm), are not "
                                     "replayed"});
  EXPECT_EQ(two_arms.states.chains[0].q, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(ErrorOf([] { Parse("t,amr.q.j1,amr.q.j2,amr.dq.j1,amr.dq.j2\n0,0,0,0,0\n"); }),
            ErrorOf([] { Parse("t\n0\n"); }));
  EXPECT_EQ(ErrorOf([] { Parse("t,t,arm.q.j1\n"); }),
            "log.csv:1: column 2 (t): the column appears twice");
}

TEST_F(JointLogTest, TimeThatDoesNotIncreaseIsNamedWithBothLines) {
  EXPECT_EQ(
      ErrorOf([] { Parse(std::string(kHeader) + "0,0,0,0,0\n0.002,0,0,0,0\n0.001,0,0,0,0\n"); }),
      "log.csv:4: column 1 (t): time does not increase: 0.001 s after 0.002 s on line 3");
  EXPECT_EQ(ErrorOf([] { Parse(std::string(kHeader) + "0,0,0,0,0\n0,0,0,0,0\n"); }),
            "log.csv:3: column 1 (t): time does not increase: 0 s after 0 s on line 2 (a clock "
            "coarser than the log's rate? every row needs its own time)");
  // a step of 1 µs below the last: the digits show it
  EXPECT_EQ(ErrorOf([] {
              Parse(std::string(kHeader) + "1700000000.002001,0,0,0,0\n1700000000.002,0,0,0,0\n");
            }),
            "log.csv:3: column 1 (t): time does not increase: 1700000000.002 s after "
            "1700000000.002001 s on line 2");
}

TEST_F(JointLogTest, ANonFiniteOrMalformedNumberIsNamedWithLineAndColumn) {
  for (const char* bad : {"nan", "inf", "-inf", "0x10", "", "1.2.3"}) {
    EXPECT_EQ(
        ErrorOf([&] { Parse(std::string(kHeader) + "0,0,0," + bad + ",0\n"); }),
        std::string("log.csv:2: column 4 (arm.dq.j1): not a finite number, got '") + bad + "'");
  }
}

// numpy.savetxt(…, header=…, delimiter=',') writes "# t,…": skipped as a comment, its first
// row was read as the header ("column 2 (0): the column appears twice"), with no hint.
TEST_F(JointLogTest, AHeaderWrittenAsACommentIsPointedAt) {
  const std::string message =
      ErrorOf([] { Parse("# " + std::string(kHeader) + "0,0,0,0,0\n0.001,0,0,0,0\n"); });
  EXPECT_NE(message.find("log.csv:2: "), std::string::npos) << message;
  EXPECT_NE(message.find("(line 1 looks like the header, written as a comment, as numpy.savetxt "
                         "writes it: remove its '# ')"),
            std::string::npos)
      << message;
  // a comment that is no header gives the error alone
  EXPECT_EQ(ErrorOf([] { Parse("# robot log\n0,0,0,0,0\n"); }).find("looks like the header"),
            std::string::npos);
}

TEST_F(JointLogTest, RowsOfTheWrongLengthEmptyLinesAndEmptyLogsAreRefused) {
  EXPECT_EQ(ErrorOf([] { Parse(std::string(kHeader) + "0,0,0,0\n"); }),
            "log.csv:2: row: expected 5 fields like the header, got 4");
  EXPECT_EQ(ErrorOf([] { Parse(std::string(kHeader) + "0,0,0,0,0\n\n0.1,0,0,0,0\n"); }),
            "log.csv:3: row: empty line");
  EXPECT_EQ(ErrorOf([] { Parse(kHeader); }), "log.csv:2: row: no rows after the header");
  EXPECT_EQ(ErrorOf([] { Parse(""); }),
            "log.csv:1: header: no header: the file is empty or holds only comments");
  EXPECT_EQ(ErrorOf([] { Parse("# only a comment\n\n"); }),
            "log.csv:1: header: no header: the file is empty or holds only comments");
  EXPECT_EQ(ErrorOf([] {
              replay::ReadJointLog("/no/such/log.csv", runs_.front().scenario, false);
            }).rfind("/no/such/log.csv", 0),
            0u);
}

// What spreadsheets, R, pandas and loggers write: a byte-order mark, comment lines,
// quoted and padded fields, tabs or semicolons, empty lines at the end. Each reads as the
// plain comma-separated log does.
TEST_F(JointLogTest, CommonCsvDialectsReadAsThePlainLog) {
  const std::string plain = std::string(kHeader) + "0,0.1,0.2,0.3,0.4\n0.001,0.5,0.6,0.7,0.8\n";
  const replay::JointLog expected = Parse(plain);
  const std::vector<std::string> dialects{
      "\xEF\xBB\xBF" + plain,
      "# exported from a bag\n" + plain + "# end\n",
      plain + "\n\n \r\n",
      "\"t\",\"arm.q.j1\",\"arm.q.j2\",\"arm.dq.j1\",\"arm.dq.j2\"\n"
      "0,0.1,0.2,0.3,0.4\n\"0.001\",0.5,0.6,0.7,0.8\n",
      "t, arm.q.j1, arm.q.j2, arm.dq.j1, arm.dq.j2\n0, 0.1, 0.2, 0.3, 0.4\n0.001, 0.5, 0.6, 0.7, "
      "0.8\n",
      "t\tarm.q.j1\tarm.q.j2\tarm.dq.j1\tarm.dq.j2\n0\t0.1\t0.2\t0.3\t0.4\n0.001\t0.5\t0.6\t0.7\t0."
      "8\n",
      "t;arm.q.j1;arm.q.j2;arm.dq.j1;arm.dq.j2\n0;0.1;0.2;0.3;0.4\n0.001;0.5;0.6;0.7;0.8\n"};
  for (const std::string& text : dialects) {
    const replay::JointLog log = Parse(text);
    EXPECT_EQ(log.states.t, expected.states.t) << text;
    EXPECT_EQ(log.states.chains[0].q, expected.states.chains[0].q) << text;
    EXPECT_EQ(log.states.chains[0].dq, expected.states.chains[0].dq) << text;
  }
  // lines are counted as the file has them, comments too
  EXPECT_EQ(ErrorOf([] { Parse("# a comment\nt,arm.q.j1\n"); }),
            "log.csv:2: header: missing column 'arm.q.j2'");
  EXPECT_EQ(Parse("# a comment\n" + plain).line, (std::vector<int>{3, 4}));
  // an empty line before the last row is still refused
  EXPECT_EQ(ErrorOf([&] { Parse(std::string(kHeader) + "0,0,0,0,0\n\n0.1,0,0,0,0\n\n"); }),
            "log.csv:3: row: empty line");
  EXPECT_EQ(ErrorOf([] { Parse("t;arm.q.j1;arm.q.j2;arm.dq.j1;arm.dq.j2\n0;0,1;0;0;0\n"); }),
            "log.csv:2: column 2 (arm.q.j1): not a finite number, got '0,1' (a decimal comma? "
            "write numbers with a point)");
}

TEST_F(JointLogTest, ANonUnitReferenceQuaternionIsRefused) {
  EXPECT_EQ(ErrorOf([] {
              Parse(
                  "t,arm.q.j1,arm.q.j2,arm.dq.j1,arm.dq.j2,arm.ref_x,arm.ref_y,arm.ref_z,"
                  "arm.ref_qw,arm.ref_qx,arm.ref_qy,arm.ref_qz\n0,0,0,0,0,0,0,0,1,1,0,0\n",
                  true);
            }),
            "log.csv:2: column 9 (arm.ref_qw): ref_qw … ref_qz is not a unit quaternion, its norm "
            "is 1.414214");
}

}  // namespace
}  // namespace lc3sim
