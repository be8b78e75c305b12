// Hostile inputs and faults, one test per class of misbehaviour (README, "What lc3sim
// guarantees"): nothing escapes -o, small files cannot exhaust the machine, JSON inputs
// are checked against their schema, errors name the file and the field, no data is lost,
// nothing is silently wrong. Each drives the lc3sim executable as a user would.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "support/run_command.h"
#include "support/test_paths.h"

namespace lc3sim {
namespace {

namespace fs = std::filesystem;
using test::RunLc3sim;

constexpr int kExitBadInput = 2;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

// A folder of its own per test, removed afterwards.
class ReliabilityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("lc3sim_reliability_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A short UR10 scenario (one controller, 0.05 s) named `name`, with `replace` applied
  // as (regex, replacement) pairs to its text.
  fs::path Scenario(const std::string& file, const std::string& name,
                    std::vector<std::pair<std::string, std::string>> replace = {}) {
    std::string text = "name: " + name +
                       "\nsim: {dt: 0.001, duration: 0.05}\n"
                       "robots:\n  - {name: ur10, model: ur10}\n"
                       "controllers:\n  - {name: dls, type: dls}\n"
                       "chains:\n  - name: arm\n    robot: ur10\n    base_link: base_link\n"
                       "    tip_link: tool0\n    start: {q: [0, -1.2, 1.2, -1.5, -1.5, 0]}\n"
                       "    targets:\n      - {position: [0.05, 0, 0]}\n";
    if (name.empty()) text = text.substr(text.find('\n') + 1);
    for (const auto& [pattern, replacement] : replace)
      text = std::regex_replace(text, std::regex(pattern), replacement);
    Write(dir_ / file, text);
    return dir_ / file;
  }
  std::string Run(const std::string& arguments) {
    return RunLc3sim(arguments, dir_.string()).output;
  }
  int Exit(const std::string& arguments) { return RunLc3sim(arguments, dir_.string()).exit_code; }

  fs::path dir_;
};

// --- writes outside -o ------------------------------------------------------------------

TEST_F(ReliabilityTest, NamesThatWouldLeaveTheOutputFolderAreRefusedBeforeAnyRun) {
  Scenario("dots.yaml", "\"..\"");
  const auto dots = RunLc3sim("run dots.yaml -o out/x --no-trace", dir_.string());
  EXPECT_EQ(dots.exit_code, kExitBadInput) << dots.output;
  EXPECT_NE(dots.output.find("dots.yaml:1: name:"), std::string::npos) << dots.output;
  // a file "...yaml" without name: its default name ".." is checked like a given one
  Scenario("...yaml", "");
  const auto unnamed = RunLc3sim("run ...yaml -o out/x --no-trace", dir_.string());
  EXPECT_EQ(unnamed.exit_code, kExitBadInput) << unnamed.output;
  EXPECT_NE(unnamed.output.find("give the scenario a name"), std::string::npos) << unnamed.output;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing is written for bad input";
  // an empty -o is not the working folder
  const auto empty = RunLc3sim("run dots.yaml -o '' --no-trace", dir_.string());
  EXPECT_EQ(empty.exit_code, kExitBadInput) << empty.output;
  EXPECT_FALSE(fs::exists("/.lc3sim-write-test"));
}

TEST_F(ReliabilityTest, AnOutputFolderThatIsADanglingLinkIsNamedAsSuch) {
  Scenario("s.yaml", "s");
  fs::create_symlink("nowhere", dir_ / "dangling");
  const auto result = RunLc3sim("run s.yaml -o dangling --no-trace", dir_.string());
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  EXPECT_NE(result.output.find("dangling: -o: is a symbolic link to nowhere, which does not exist"),
            std::string::npos)
      << result.output;  // was "not writable: cannot create it: File exists"
  EXPECT_FALSE(fs::exists(dir_ / "nowhere"));
}

TEST_F(ReliabilityTest, ARunFolderThatIsASymbolicLinkIsNotFollowed) {
  Scenario("s.yaml", "s");
  fs::create_directories(dir_ / "out");
  fs::create_directories(dir_ / "elsewhere");
  fs::create_directory_symlink(dir_ / "elsewhere", dir_ / "out" / "s-dls");
  const auto result = RunLc3sim("run s.yaml -o out --no-trace", dir_.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;  // the run fails, the batch reports it
  EXPECT_NE(result.output.find("symbolic link"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::is_empty(dir_ / "elsewhere"));
}

TEST_F(ReliabilityTest, MergeRefusesARunIdThatLeavesItsFolder) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o shard --no-trace"), 0);
  std::string batch = Read(dir_ / "shard" / "batch.json");
  batch = std::regex_replace(batch, std::regex("\"id\": \"s-dls\""), "\"id\": \"../x\"");
  Write(dir_ / "shard" / "batch.json", batch);
  const auto result = RunLc3sim("merge shard -o merged", dir_.string());
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  // the file, the line of the id and the field
  EXPECT_TRUE(std::regex_search(result.output,
                                std::regex(R"(shard/batch\.json:[1-9][0-9]*: runs\[0\]\.id)")))
      << result.output;
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  EXPECT_FALSE(fs::exists(dir_ / "merged")) << "nothing is written for bad input";
}

TEST_F(ReliabilityTest, ABatchRunIntoAFolderOfAnotherBatchNotesItsRunFolders) {
  // kept (nothing is deleted), but not in this batch's summary: a glob would take them in
  Scenario("a.yaml", "a");
  Scenario("b.yaml", "b");
  ASSERT_EQ(Exit("run a.yaml -o out --no-trace"), 0);
  const std::string again = Run("run a.yaml -o out --no-trace");
  EXPECT_EQ(again.find("note:"), std::string::npos) << again;  // the same batch, run again
  const std::string other = Run("run b.yaml -o out --no-trace");
  EXPECT_NE(other.find("note: out/ also holds 1 run folder of an earlier batch (a-dls); "
                       "summary.csv and batch.json list only this batch's 1 run\n"),
            std::string::npos)
      << other;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a-dls" / "metrics.json"));
}

TEST_F(ReliabilityTest, ARunIdEqualToABatchOutputFileIsRefused) {
  // with every chain pinned to its controller the run id is the scenario name
  Scenario("s.yaml", "summary.csv", {{"tip_link: tool0", "tip_link: tool0\n    controller: dls"}});
  const auto result = RunLc3sim("run s.yaml -o out --no-trace", dir_.string());
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  EXPECT_NE(
      result.output.find("s.yaml:1: name: run id 'summary.csv' is the name of a batch output file"),
      std::string::npos)
      << result.output;
}

// --- resource limits, checked before anything runs --------------------------------------

TEST_F(ReliabilityTest, ValidateRefusesTheRunIdsRunRefusesAndAFileTwiceIsReadOnce) {
  Scenario("a.yaml", "same");
  Scenario("b.yaml", "same");
  const auto validate = RunLc3sim("validate a.yaml b.yaml", dir_.string());
  EXPECT_EQ(validate.exit_code, kExitBadInput) << validate.output;  // ok, ok before
  EXPECT_NE(validate.output.find("b.yaml:1: name: run id 'same-dls' is also produced by a.yaml"),
            std::string::npos)
      << validate.output;
  const auto run = RunLc3sim("run a.yaml b.yaml -o out --no-trace", dir_.string());
  EXPECT_EQ(run.exit_code, kExitBadInput) << run.output;
  EXPECT_NE(run.output.find("is also produced by a.yaml"), std::string::npos) << run.output;
  // one file given twice is not two files of one name
  const auto twice = RunLc3sim("run a.yaml ./a.yaml -o out --no-trace", dir_.string());
  EXPECT_EQ(twice.exit_code, 0) << twice.output;
  EXPECT_NE(twice.output.find("./a.yaml is given twice (also as a.yaml): read once"),
            std::string::npos)
      << twice.output;
}

TEST_F(ReliabilityTest, RunsTooLongToRecordAreRefusedNamingTheDuration) {
  Scenario("long.yaml", "long", {{"duration: 0.05", "duration: 8000"}});
  const auto result = RunLc3sim("validate long.yaml", dir_.string());
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  EXPECT_NE(result.output.find("long.yaml:2: sim.duration:"), std::string::npos) << result.output;
  Scenario("huge.yaml", "huge", {{"duration: 0.05", "duration: 1e5"}});
  EXPECT_EQ(Exit("validate huge.yaml"), kExitBadInput);
  Scenario("short.yaml", "short", {{"duration: 0.05", "duration: 0.0004"}});
  const auto too_short = RunLc3sim("validate short.yaml", dir_.string());
  EXPECT_EQ(too_short.exit_code, kExitBadInput) << too_short.output;
  EXPECT_NE(too_short.output.find("shorter than one control step"), std::string::npos);
}

TEST_F(ReliabilityTest, SweepsAreCountedBeforeTheyAreExpanded) {
  std::string values = "[";
  for (int i = 0; i < 400; ++i) values += (i ? ", " : "") + std::to_string(i * 1e-4);
  values += "]";
  fs::path grid = Scenario("grid.yaml", "grid");
  std::ofstream(grid, std::ios::app) << "sweep:\n  grid:\n    chains[0].start.q[0]: " << values
                                     << "\n    chains[0].start.q[1]: " << values
                                     << "\n    chains[0].start.q[5]: " << values << "\n";
  const auto result = RunLc3sim("validate grid.yaml", dir_.string());
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  EXPECT_NE(result.output.find("sweep.grid: more than 100000 runs"), std::string::npos);
  fs::path random = Scenario("random.yaml", "random");
  std::ofstream(random, std::ios::app)
      << "sweep:\n  random:\n    count: 9223372036854775807\n    ranges:\n"
         "      chains[0].start.q[0]: [0, 1]\n";
  const auto overflow = RunLc3sim("validate random.yaml", dir_.string());
  EXPECT_EQ(overflow.exit_code, kExitBadInput) << overflow.output;
  EXPECT_NE(overflow.output.find("sweep.random.count"), std::string::npos) << overflow.output;
}

TEST_F(ReliabilityTest, HugeDeepOrSpecialInputFilesAreRefusedWithoutReadingThemWhole) {
  Write(dir_ / "big.yaml", "name: big\ndescription: \"" + std::string(5 << 20, 'x') + "\"\n");
  const auto big = RunLc3sim("validate big.yaml", dir_.string());
  EXPECT_EQ(big.exit_code, kExitBadInput) << big.output;
  EXPECT_NE(big.output.find("more than the limit of 4 MB"), std::string::npos) << big.output;
  Write(dir_ / "deep.yaml",
        "name: deep\ndescription: " + std::string(10000, '[') + std::string(10000, ']') + "\n");
  const auto deep = RunLc3sim("validate deep.yaml", dir_.string());
  EXPECT_EQ(deep.exit_code, kExitBadInput) << deep.output;
  EXPECT_NE(deep.output.find("deep.yaml:2: YAML nested deeper than 64"), std::string::npos)
      << deep.output;
  // a FIFO or a device as the robot model would hang or never end
  ASSERT_EQ(::mkfifo((dir_ / "fifo.urdf").c_str(), 0600), 0);
  Scenario("fifo.yaml", "fifo", {{"model: ur10", "model: fifo.urdf"}});
  const auto fifo = RunLc3sim("validate fifo.yaml", dir_.string());
  EXPECT_EQ(fifo.exit_code, kExitBadInput) << fifo.output;
  EXPECT_NE(fifo.output.find("must be a regular file, got a FIFO"), std::string::npos);
  Scenario("zero.yaml", "zero", {{"model: ur10", "model: /dev/zero"}});
  EXPECT_EQ(Exit("validate zero.yaml"), kExitBadInput);
  // thousands of links: the chain and body-tree checks would grow with their square
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"long\">\n";
  for (int i = 0; i <= 1000; ++i) urdf += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  Write(dir_ / "long.urdf", urdf + "</robot>\n");
  const auto links = RunLc3sim("fk long.urdf --tip l1 --q 0", dir_.string());
  EXPECT_EQ(links.exit_code, kExitBadInput) << links.output;
  EXPECT_NE(links.output.find("long.urdf: link: more than 1000 elements"), std::string::npos)
      << links.output;
}

// --- crashes and unclear errors ---------------------------------------------------------

TEST_F(ReliabilityTest, DeeplyNestedJsonInMergeAndCheckIsAnErrorNamingTheFile) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o batch --no-trace"), 0);
  Write(dir_ / "batch" / "s-dls" / "metrics.json",
        std::string(200000, '[') + std::string(200000, ']'));
  const std::string baseline = test::SourceDir() + "/results/baseline.json";
  for (const std::string& command :
       {std::string("merge batch -o merged"), "check batch --baseline " + baseline}) {
    const auto result = RunLc3sim(command, dir_.string());
    EXPECT_EQ(result.exit_code, kExitBadInput) << command << ": " << result.output;
    EXPECT_NE(result.output.find("metrics.json:1:"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("nested deeper than 64"), std::string::npos) << result.output;
  }
  EXPECT_FALSE(fs::exists(dir_ / "merged" / "summary.csv")) << "nothing half-merged";
}

TEST_F(ReliabilityTest, CommandLineMistakesAreNamedBeforeAnyWork) {
  const auto unknown = RunLc3sim("frobnicate", dir_.string());
  EXPECT_EQ(unknown.exit_code, kExitBadInput);
  EXPECT_NE(unknown.output.find("unknown command 'frobnicate'"), std::string::npos);
  const auto hex = RunLc3sim("fk ur10 --tip tool0 --q 0x10,0,0,0,0,0", dir_.string());
  EXPECT_EQ(hex.exit_code, kExitBadInput) << hex.output;
  EXPECT_NE(hex.output.find("--q: entry 0"), std::string::npos) << hex.output;
  Write(dir_ / "a_file", "");
  const auto bench = RunLc3sim("bench -o a_file/x --iterations 100 --states 2", dir_.string());
  EXPECT_EQ(bench.exit_code, kExitBadInput) << bench.output;
  EXPECT_EQ(bench.output.find("LC3"), std::string::npos) << "no timing was done: " << bench.output;
  Write(dir_ / "doctype.urdf",
        "<?xml version=\"1.0\"?>\n<!DOCTYPE robot [<!ENTITY a \"b\">]>\n<robot name=\"r\">"
        "<link name=\"a\"/></robot>\n");
  const auto doctype = RunLc3sim("fk doctype.urdf --tip a --q 0", dir_.string());
  EXPECT_EQ(doctype.exit_code, kExitBadInput) << doctype.output;
  EXPECT_NE(doctype.output.find("doctype.urdf:2: DOCTYPE"), std::string::npos) << doctype.output;
#if LC3SIM_WITH_FIGURES
  const auto render = RunLc3sim("render x -o a_file/x.png", dir_.string());
  EXPECT_EQ(render.exit_code, kExitBadInput) << render.output;
  EXPECT_NE(render.output.find("a_file/x.png: -o"), std::string::npos) << render.output;
  std::string times = "0";
  for (int i = 1; i < 26; ++i) times += "," + std::to_string(i * 0.001);
  const auto at = RunLc3sim("render x --at " + times + " -o x.png", dir_.string());
  EXPECT_EQ(at.exit_code, kExitBadInput) << at.output;
  EXPECT_NE(at.output.find("--at: at most 12 times"), std::string::npos) << at.output;
#endif
}

// --- data kept --------------------------------------------------------------------------

TEST_F(ReliabilityTest, MetricsAreWrittenEvenWhenTheTraceCannotBe) {
  Scenario("s.yaml", "s");
  fs::create_directories(dir_ / "out" / "s-dls" / "trace.csv");  // a folder: cannot be written
  const auto result = RunLc3sim("run s.yaml -o out", dir_.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("trace.csv not written"), std::string::npos) << result.output;
  EXPECT_NE(Read(dir_ / "out" / "s-dls" / "metrics.json").find("\"final_position_error_m\""),
            std::string::npos);
  EXPECT_NE(Read(dir_ / "out" / "summary.csv").find("s-dls"), std::string::npos);
}

TEST_F(ReliabilityTest, ARunWithoutATraceRemovesTheTraceOfAnEarlierRunOfItsId) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  ASSERT_TRUE(fs::exists(dir_ / "out" / "s-dls" / "trace.csv"));
  Scenario("s.yaml", "s", {{"position: \\[0.05, 0, 0\\]", "position: [0, 0.05, 0]"}});
  ASSERT_EQ(Exit("run s.yaml -o out --no-trace"), 0);
  // the old trace would be drawn as the new run's (another target)
  EXPECT_FALSE(fs::exists(dir_ / "out" / "s-dls" / "trace.csv"));
  const auto plot = RunLc3sim("plot out/s-dls -o p.png", dir_.string());
  EXPECT_EQ(plot.exit_code, kExitBadInput) << plot.output;
  EXPECT_NE(plot.output.find("--no-trace"), std::string::npos) << plot.output;
}

TEST_F(ReliabilityTest, AFigureIsNeverWrittenOverAnInputOrAnotherFile) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  const std::string trace = Read(dir_ / "out" / "s-dls" / "trace.csv");
  const std::string batch = Read(dir_ / "out" / "batch.json");
  for (const char* command :
       {"plot out/s-dls -o out/s-dls/trace.csv", "render out/s-dls -o out/batch.json",
        "bench --iterations 100 --states 1 --json out/s-dls/trace.csv"}) {
    const auto result = RunLc3sim(command, dir_.string());
    EXPECT_EQ(result.exit_code, kExitBadInput) << command << "\n" << result.output;
  }
  EXPECT_EQ(Read(dir_ / "out" / "s-dls" / "trace.csv"), trace);
  EXPECT_EQ(Read(dir_ / "out" / "batch.json"), batch);
  const auto refused = RunLc3sim("plot out/s-dls -o out/s-dls/trace.csv", dir_.string());
  if (refused.output.find("without figures") == std::string::npos) {
    EXPECT_NE(refused.output.find("exists and is not a PNG"), std::string::npos) << refused.output;
    EXPECT_EQ(Exit("plot out/s-dls -o p.png"), 0);
    EXPECT_EQ(Exit("plot out/s-dls -o p.png"), 0) << "an earlier figure is replaced";
  }
  // A FIFO (as a device) was replaced by a regular file: as root `-o /dev/null` replaced
  // the machine's. And a folder where no file can be made (/proc, also for root) was found
  // out only after the rendering, with exit 1.
  ASSERT_EQ(::mkfifo((dir_ / "pipe").c_str(), 0600), 0);
  for (const char* command :
       {"plot out/s-dls -o pipe", "render out/s-dls -o pipe", "bench --iterations 100 --json pipe",
        "plot out/s-dls -o /proc/lc3sim.png", "bench --iterations 100 --json /proc/b.json"}) {
    const auto result = RunLc3sim(command, dir_.string());
    EXPECT_EQ(result.exit_code, kExitBadInput) << command << "\n" << result.output;
    if (result.output.find("without figures") != std::string::npos) continue;
    EXPECT_NE(result.output.find(std::string(command).find("pipe") != std::string::npos
                                     ? "is a device, a FIFO or a socket, not a file"
                                     : "its folder is not writable"),
              std::string::npos)
        << command << "\n"
        << result.output;
  }
  EXPECT_TRUE(fs::is_fifo(dir_ / "pipe"));
}

TEST_F(ReliabilityTest, AReplayNeverReplacesItsLogOrASimulatedRun) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  const std::string trace = Read(dir_ / "out" / "s-dls" / "trace.csv");
  // into the batch it came from: the run ids are the same, the log would be replaced
  const auto own = RunLc3sim("replay out/s-dls/trace.csv --scenario s.yaml -o out", dir_.string());
  EXPECT_EQ(own.exit_code, kExitBadInput) << own.output;
  EXPECT_NE(own.output.find("over the log it reads"), std::string::npos) << own.output;
  EXPECT_EQ(Read(dir_ / "out" / "s-dls" / "trace.csv"), trace);
  // a copy of the log, into that batch: the simulated run would be replaced
  fs::copy_file(dir_ / "out" / "s-dls" / "trace.csv", dir_ / "log.csv");
  const auto other = RunLc3sim("replay log.csv --scenario s.yaml -o out", dir_.string());
  EXPECT_EQ(other.exit_code, kExitBadInput) << other.output;
  EXPECT_NE(other.output.find("holds a run of engine 'bullet'"), std::string::npos) << other.output;
  EXPECT_EQ(Read(dir_ / "out" / "s-dls" / "trace.csv"), trace);
  // a replay folder of its own takes the replay again
  EXPECT_EQ(Exit("replay log.csv --scenario s.yaml -o replayed"), 0);
  EXPECT_EQ(Exit("replay log.csv --scenario s.yaml -o replayed"), 0);
}

TEST_F(ReliabilityTest, APlotTimeRangeOutsideTheRunIsRefused) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  const auto outside = RunLc3sim("plot out/s-dls --time 10,20 -o p.png", dir_.string());
  EXPECT_EQ(outside.exit_code, kExitBadInput) << outside.output;  // drew empty axes, exit 0
  EXPECT_FALSE(fs::exists(dir_ / "p.png"));
  if (outside.output.find("without figures") != std::string::npos) return;
  EXPECT_NE(outside.output.find("command line: --time: 10–20 s is outside the trace of run s-dls"),
            std::string::npos)
      << outside.output;
  // a range that overlaps the run but reaches far beyond it drew the run in a corner of
  // the axis: refused too, saying how long the run lasted; one within it is drawn
  const auto beyond = RunLc3sim("plot out/s-dls --time 0.01,20 -o p.png", dir_.string());
  EXPECT_EQ(beyond.exit_code, kExitBadInput) << beyond.output;
  EXPECT_NE(beyond.output.find("the run lasted 0.05 s"), std::string::npos) << beyond.output;
  EXPECT_EQ(Exit("plot out/s-dls --time 0.01,0.05 -o p.png"), 0) << "a range within it";
}

TEST_F(ReliabilityTest, AFigureOfARunFindsItsScenarioFileFromAnyFolderAndRefusesAnother) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);  // metrics.json: "s.yaml", and "../../s.yaml"
  // another folder with another s.yaml (the robot placed elsewhere): from there the path as
  // given finds that file first, and the figure drew the run on it; the path from the run
  // folder finds the run's own
  Scenario("elsewhere/s.yaml", "s", {{"model: ur10\\}", "model: ur10, position: [0, 0, 1]}"}});
  const auto right =
      RunLc3sim("render ../out/s-dls --at 0 -o ../right.png", (dir_ / "elsewhere").string());
  if (right.output.find("without figures") != std::string::npos) return;
  EXPECT_EQ(right.exit_code, 0) << right.output;
  // a run folder moved beside the other file: both paths lead to it, and it is refused
  fs::create_directories(dir_ / "elsewhere" / "moved");
  fs::copy(dir_ / "out" / "s-dls", dir_ / "elsewhere" / "moved" / "s-dls");
  const auto wrong = RunLc3sim("render elsewhere/moved/s-dls --at 0 -o w.png", dir_.string());
  EXPECT_EQ(wrong.exit_code, kExitBadInput) << wrong.output;
  EXPECT_FALSE(fs::exists(dir_ / "w.png"));
  EXPECT_NE(
      wrong.output.find("s.yaml does not describe run s-dls: its chain 'arm' puts the tool 1"),
      std::string::npos)
      << wrong.output;
}

// Shards usually sit at another depth than the merged batch: merge makes each run's path
// to its scenario file again from the run's new folder; the rest of metrics.json is copied.
TEST_F(ReliabilityTest, AMergedRunFindsItsScenarioFileFromItsNewFolder) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml --shard 0/1 -o shards/deep/s0"), 0);
  const std::string shard = Read(dir_ / "shards" / "deep" / "s0" / "s-dls" / "metrics.json");
  EXPECT_NE(shard.find("\"scenario_file_from_run\": \"../../../../s.yaml\""), std::string::npos)
      << shard;
  ASSERT_EQ(Exit("merge shards/deep/s0 -o merged"), 0);
  std::string merged = Read(dir_ / "merged" / "s-dls" / "metrics.json");
  const std::string from_run = "\"scenario_file_from_run\": \"../../s.yaml\"";
  ASSERT_NE(merged.find(from_run), std::string::npos) << merged;
  EXPECT_EQ(merged.replace(merged.find(from_run), from_run.size(),
                           "\"scenario_file_from_run\": \"../../../../s.yaml\""),
            shard);
  fs::create_directories(dir_ / "elsewhere");
  const auto figure =
      RunLc3sim("render ../merged/s-dls --at 0 -o ../m.png", (dir_ / "elsewhere").string());
  if (figure.output.find("without figures") != std::string::npos) return;
  EXPECT_EQ(figure.exit_code, 0) << figure.output;
}

TEST_F(ReliabilityTest, EveryRunFailureIsReportedEvenWhenTheSummaryCannotBeWritten) {
  Scenario("s.yaml", "s");
  fs::create_directories(dir_ / "out" / "s-dls" / "trace.csv");  // the run fails
  fs::create_directories(dir_ / "out" / "summary.csv");          // so does the summary
  const auto result = RunLc3sim("run s.yaml -o out", dir_.string());
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("run s-dls failed: trace.csv not written"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("the batch files were not written"), std::string::npos)
      << result.output;
}

TEST_F(ReliabilityTest, ASecondRunIntoTheSameFolderStopsAtOnce) {
  Scenario("s.yaml", "s");
  fs::create_directories(dir_ / "out");
  const int lock = ::open((dir_ / "out" / ".lc3sim.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(lock, 0);
  ASSERT_EQ(::flock(lock, LOCK_EX | LOCK_NB), 0);  // as a running lc3sim holds it
  const auto result = RunLc3sim("run s.yaml -o out --no-trace", dir_.string());
  ::close(lock);
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  EXPECT_NE(result.output.find("another lc3sim is writing into this folder"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "s-dls"));
  EXPECT_EQ(Exit("run s.yaml -o out --no-trace"), 0) << "the lock is released with its holder";
}

// summary.csv, summary.md, statistics.*, batch.json in -o are replaced only when they are an
// earlier batch's: a robot log kept as session/summary.csv was replaced by the replay's
// summary, exit 0.
TEST_F(ReliabilityTest, ABatchFileOfTheUsersInTheOutputFolderIsRefusedBeforeAnyWork) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  fs::create_directories(dir_ / "session");
  fs::copy_file(dir_ / "out" / "s-dls" / "trace.csv", dir_ / "session" / "summary.csv");
  const std::string log = Read(dir_ / "session" / "summary.csv");
  const auto replay =
      RunLc3sim("replay session/summary.csv --scenario s.yaml -o session", dir_.string());
  EXPECT_EQ(replay.exit_code, kExitBadInput) << replay.output;
  EXPECT_NE(replay.output.find("session/summary.csv: -o: exists and is not a batch file of lc3sim"),
            std::string::npos)
      << replay.output;
  EXPECT_EQ(Read(dir_ / "session" / "summary.csv"), log);
  EXPECT_FALSE(fs::exists(dir_ / "session" / "s-dls"));
  for (const char* name : {"summary.md", "statistics.csv", "statistics.md", "batch.json"}) {
    fs::remove_all(dir_ / "notes");
    Write(dir_ / "notes" / name, "my notes\n");
    EXPECT_EQ(Exit("run s.yaml -o notes"), kExitBadInput) << name;
    EXPECT_EQ(Read(dir_ / "notes" / name), "my notes\n") << name;
  }
  // an earlier batch's files, and empty ones, are replaced
  Write(dir_ / "out" / "statistics.md", "");
  EXPECT_EQ(Exit("run s.yaml -o out"), 0);
  EXPECT_EQ(Exit("replay session/summary.csv --scenario s.yaml -o replayed"), 0);
  EXPECT_EQ(Exit("replay session/summary.csv --scenario s.yaml -o replayed"), 0);
}

TEST_F(ReliabilityTest, TemporaryFilesOfAKilledRunAreRemovedByTheNextOneAndNoOtherFile) {
  Scenario("s.yaml", "s");
  Write(dir_ / "out" / "s-dls" / "metrics.json.lc3sim-tmp.4242", "{half");
  Write(dir_ / "out" / "summary.csv.lc3sim-tmp.17", "half");
  Write(dir_ / "out" / ".staging" / "runs" / "r" / "trace.csv.lc3sim-tmp.9", "half");
  // the user's files: a log named like a temporary (it was removed, and replayed from), and
  // lc3sim's marker deeper than lc3sim writes
  Write(dir_ / "out" / "raw" / "robot_log.tmp.1700000000", "t\n");
  Write(dir_ / "out" / "raw" / "calib.tmp.2", "x");
  Write(dir_ / "out" / "a" / "b" / "c" / "d" / "e.lc3sim-tmp.5", "x");
  ASSERT_EQ(Exit("run s.yaml -o out --no-trace"), 0);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "s-dls" / "metrics.json.lc3sim-tmp.4242"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.csv.lc3sim-tmp.17"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / ".staging" / "runs" / "r" / "trace.csv.lc3sim-tmp.9"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "raw" / "robot_log.tmp.1700000000"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "raw" / "calib.tmp.2"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "a" / "b" / "c" / "d" / "e.lc3sim-tmp.5"));
}

// --- nothing silently wrong -------------------------------------------------------------

TEST_F(ReliabilityTest, MergeRefusesIncompleteOrMismatchedShardsUnlessTold) {
  Scenario(
      "s.yaml", "s",
      {{"  - \\{name: dls, type: dls\\}",
        "  - {name: dls, type: dls}\n  - {name: dls2, type: dls}\n  - {name: dls3, type: dls}"}});
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(Exit("run s.yaml --no-trace --shard " + std::to_string(i) + "/3 -o shard" +
                   std::to_string(i)),
              0);
  }
  const auto incomplete = RunLc3sim("merge shard0 -o merged", dir_.string());
  EXPECT_EQ(incomplete.exit_code, kExitBadInput) << incomplete.output;
  EXPECT_NE(incomplete.output.find("shard 1/3, 2/3 missing"), std::string::npos)
      << incomplete.output;
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
  EXPECT_EQ(Exit("merge shard0 --allow-incomplete -o merged"), 0);

  const std::string shard1_batch = Read(dir_ / "shard1" / "batch.json");
  const std::string shard2_batch = Read(dir_ / "shard2" / "batch.json");
  std::string batch = shard1_batch;
  batch = std::regex_replace(batch, std::regex("\"git_revision\": \"[^\"]*\""),
                             "\"git_revision\": \"0123abcd\"");
  Write(dir_ / "shard1" / "batch.json", batch);
  const auto mismatch = RunLc3sim("merge shard0 shard1 shard2 -o merged2", dir_.string());
  EXPECT_EQ(mismatch.exit_code, kExitBadInput) << mismatch.output;
  EXPECT_NE(mismatch.output.find("shard1: git_revision: is '0123abcd'"), std::string::npos)
      << mismatch.output;
  ASSERT_EQ(Exit("merge shard0 shard1 shard2 --allow-mismatch -o merged2"), 0);
  // the same inputs typed in another order are one batch; different ones are shown
  std::string reordered = Read(dir_ / "shard2" / "batch.json");
  const std::string inputs = "\"inputs\": [\n    \"s.yaml\"\n  ]";
  ASSERT_NE(reordered.find(inputs), std::string::npos) << reordered;
  Write(dir_ / "shard2" / "batch.json",
        std::string(reordered).replace(reordered.find(inputs), inputs.size(),
                                       "\"inputs\": [\"t.yaml\", \"s.yaml\"]"));
  const auto other = RunLc3sim("merge shard0 shard2 --allow-incomplete -o merged3", dir_.string());
  EXPECT_EQ(other.exit_code, kExitBadInput) << other.output;
  EXPECT_NE(other.output.find("inputs: is '[t.yaml, s.yaml (fnv1a64:"), std::string::npos)
      << other.output;
  EXPECT_NE(other.output.find(")]', in shard0 '[s.yaml (fnv1a64:"), std::string::npos)
      << other.output;
  EXPECT_NE(Read(dir_ / "merged2" / "batch.json").find("\"git_revision\": \"mixed\""),
            std::string::npos);
  // a merge --allow-incomplete says what it lacks, and a merge of it without the flag is
  // refused as the shards were (it had looked whole)
  EXPECT_NE(Read(dir_ / "merged" / "summary.md")
                .find("**Incomplete**: merged without shards 1/3, 2/3 (--allow-incomplete)."),
            std::string::npos);
  const auto laundered = RunLc3sim("merge merged -o final", dir_.string());
  EXPECT_EQ(laundered.exit_code, kExitBadInput) << laundered.output;
  EXPECT_NE(laundered.output.find("merged: missing_shards: is a merge made with "
                                  "--allow-incomplete, without shard 1/3 and others"),
            std::string::npos)
      << laundered.output;
  // the missing shards merged in later complete it: the result says nothing is missing (it
  // had kept missing_shards, and was refused by every later merge)
  Write(dir_ / "shard1" / "batch.json", shard1_batch);
  Write(dir_ / "shard2" / "batch.json", shard2_batch);
  const auto partly = RunLc3sim("merge merged shard1 -o partly", dir_.string());
  EXPECT_EQ(partly.exit_code, kExitBadInput) << partly.output;
  EXPECT_NE(partly.output.find("without shard 1/3 and others"), std::string::npos) << partly.output;
  ASSERT_EQ(Exit("merge merged shard1 shard2 -o completed"), 0);
  EXPECT_EQ(Read(dir_ / "completed" / "batch.json").find("missing_shards"), std::string::npos);
  EXPECT_EQ(Read(dir_ / "completed" / "summary.md").find("Incomplete"), std::string::npos);
  EXPECT_EQ(Read(dir_ / "completed" / "summary.csv"), Read(dir_ / "merged2" / "summary.csv"));
  // a missing shard that is no shard of the batch's N is refused, not counted out of range
  std::string merged_batch = Read(dir_ / "merged" / "batch.json");
  const size_t listed = merged_batch.find("\"2/3\"");
  ASSERT_NE(listed, std::string::npos) << merged_batch;
  Write(dir_ / "merged" / "batch.json", merged_batch.replace(listed, 5, "\"7/3\""));
  const auto beyond = RunLc3sim("merge merged shard1 shard2 -o beyond", dir_.string());
  EXPECT_EQ(beyond.exit_code, kExitBadInput) << beyond.output;
  EXPECT_NE(beyond.output.find("merged: missing_shards: holds '7/3', not a shard of 3"),
            std::string::npos)
      << beyond.output;
  // a merge into one of its shards rewrote that shard's batch.json
  const auto into_shard = RunLc3sim("merge shard0 shard1 shard2 -o shard0/", dir_.string());
  EXPECT_EQ(into_shard.exit_code, kExitBadInput) << into_shard.output;
  EXPECT_NE(into_shard.output.find("-o: 'shard0/' is the shard folder shard0"), std::string::npos)
      << into_shard.output;
  EXPECT_EQ(Exit("merge shard0 shard1 shard2 -o shard1/inner --allow-mismatch"), kExitBadInput);
}

// What else makes shards one batch: the robot files the runs load (a limits file edited
// between shards had merged, with one run at the old limits), the trace option, and the
// controller filter as the set of names it is ("dls,lc3" was refused against "lc3,dls").
// A merge with a failed run exits 1, as the unsharded run does.
TEST_F(ReliabilityTest, MergeComparesTheRobotFilesTheTraceOptionAndTheFilterAsASet) {
  Write(dir_ / "arm" / "arm.urdf", Read(fs::path(LC3SIM_SOURCE_DIR) / "robots/ur10/ur10.urdf"));
  Write(dir_ / "arm" / "limits.yaml",
        Read(fs::path(LC3SIM_SOURCE_DIR) / "robots/ur10/limits.yaml"));
  Scenario("s.yaml", "s",
           {{"model: ur10", "model: arm/arm.urdf"},
            {"  - \\{name: dls, type: dls\\}",
             "  - {name: dls, type: dls}\n  - {name: lc3, type: lc3, mode: robust}"}});
  ASSERT_EQ(Exit("run s.yaml --no-trace --controllers lc3,dls --shard 0/2 -o shard0"), 0);
  ASSERT_EQ(Exit("run s.yaml --no-trace --controllers dls,lc3 --shard 1/2 -o shard1"), 0);
  EXPECT_EQ(Exit("merge shard0 shard1 -o same"), 0);
  EXPECT_NE(Read(dir_ / "shard0" / "batch.json").find("\"arm/limits.yaml\": \"fnv1a64:"),
            std::string::npos);
  ASSERT_EQ(Exit("run s.yaml --controllers lc3,dls --shard 1/2 -o traced"), 0);
  const auto traces = RunLc3sim("merge shard0 traced -o mixed", dir_.string());
  EXPECT_EQ(traces.exit_code, kExitBadInput) << traces.output;
  EXPECT_NE(traces.output.find("traced: no_trace: is 'false', in shard0 'true'"), std::string::npos)
      << traces.output;
  Write(dir_ / "arm" / "limits.yaml", Read(dir_ / "arm" / "limits.yaml") + "# edited\n");
  ASSERT_EQ(Exit("run s.yaml --no-trace --controllers lc3,dls --shard 1/2 -o shard1"), 0);
  const auto edited = RunLc3sim("merge shard0 shard1 -o edited", dir_.string());
  EXPECT_EQ(edited.exit_code, kExitBadInput) << edited.output;
  EXPECT_NE(edited.output.find("shard1: model_digests: is '[arm/arm.urdf (fnv1a64:"),
            std::string::npos)
      << edited.output;
  EXPECT_EQ(Exit("merge shard0 shard1 --allow-mismatch -o edited"), 0);
  EXPECT_NE(Read(dir_ / "edited" / "batch.json").find("\"arm/limits.yaml\": \"mixed\""),
            std::string::npos);
  // a failed run: merge exits 1 and names it
  Scenario("f.yaml", "f", {{"duration: 0.05\\}", "duration: 0.05, abort_joint_speed: 0.001}"}});
  ASSERT_EQ(Exit("run f.yaml --shard 0/1 -o failing"), 1);
  const auto failed = RunLc3sim("merge failing -o failing_merged", dir_.string());
  EXPECT_EQ(failed.exit_code, 1) << failed.output;
  EXPECT_NE(failed.output.find("run f-dls failed: simulation unstable"), std::string::npos)
      << failed.output;
}

// A batch killed (SIGKILL) once its first run has begun, in a folder of an earlier batch:
// the earlier batch's summary and batch.json listed its runs over the new runs' files, and
// plot took them. Now the folder has none, and check refuses it until the batch runs again.
TEST_F(ReliabilityTest, ABatchKilledMidwayLeavesNoEarlierBatchsSummary) {
  Scenario("s.yaml", "s");
  Scenario("t.yaml", "t",
           {{"duration: 0.05", "duration: 2.0"},
            {"    targets:", "    targets:\n      - {position: [0, 0, 0.05]}"}});
  Write(
      dir_ / "t.yaml", Read(dir_ / "t.yaml") + "sweep: {grid: {sim.dt: [" + [] {
        std::string dts;
        for (int i = 0; i < 60; ++i) dts += (i ? ", " : "") + std::to_string(0.001 + i * 1e-6);
        return dts;
      }() + "]}}\n");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  ASSERT_TRUE(fs::exists(dir_ / "out" / "batch.json"));
  const std::string script = "cd '" + dir_.string() + "' && (" + LC3SIM_EXECUTABLE +
                             " run t.yaml -o out -j 1 > killed.log 2>&1 & pid=$!; "
                             "while [ ! -d out/t-g000-dls ]; do sleep 0.01; done; "
                             "kill -9 $pid; wait $pid; true)";
  ASSERT_EQ(std::system(script.c_str()), 0);
  for (const char* name : {"batch.json", "summary.csv", "summary.md", "statistics.csv"})
    EXPECT_FALSE(fs::exists(dir_ / "out" / name)) << name;
  EXPECT_EQ(Exit("check out --baseline b.json"), kExitBadInput);
}

// bench --robot with a chain that run refuses: a tip at the base was exit 1 ("controller:
// chain has no joints") with an empty -o made; a base that a joint moves was timed.
TEST_F(ReliabilityTest, BenchRefusesAChainThatRunRefusesBeforeMakingItsOutputFolder) {
  const auto no_joint =
      RunLc3sim("bench --robot ur10 --base base_link --tip base_link -o b1", dir_.string());
  EXPECT_EQ(no_joint.exit_code, kExitBadInput) << no_joint.output;
  EXPECT_NE(no_joint.output.find("tip_link: the chain base_link → base_link has no moving joint"),
            std::string::npos)
      << no_joint.output;
  EXPECT_FALSE(fs::exists(dir_ / "b1"));
  const auto moving =
      RunLc3sim("bench --robot ur10 --base shoulder_link --tip tool0 -o b2", dir_.string());
  EXPECT_EQ(moving.exit_code, kExitBadInput) << moving.output;
  EXPECT_NE(moving.output.find("command line: --base: link 'shoulder_link' moves with joint "
                               "shoulder_pan_joint"),
            std::string::npos)
      << moving.output;
  EXPECT_FALSE(fs::exists(dir_ / "b2"));
}

// A lock file that is a symbolic link is not followed; the message said only "Too many
// levels of symbolic links".
TEST_F(ReliabilityTest, ALockFileThatIsALinkIsNamedAsSuch) {
  Scenario("s.yaml", "s");
  fs::create_directories(dir_ / "out");
  fs::create_symlink(dir_ / "elsewhere.lock", dir_ / "out" / ".lc3sim.lock");
  const auto result = RunLc3sim("run s.yaml -o out", dir_.string());
  EXPECT_EQ(result.exit_code, kExitBadInput) << result.output;
  EXPECT_NE(result.output.find("its lock file .lc3sim.lock is a symbolic link"), std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(dir_ / "elsewhere.lock"));
}

// A trace cut at a line end (a partial copy) was drawn as a run that stopped halfway.
TEST_F(ReliabilityTest, AFigureOfATraceCutShortIsRefused) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml -o out"), 0);
  const std::string trace = Read(dir_ / "out" / "s-dls" / "trace.csv");
  size_t cut = 0;
  for (int line = 0; line < 11; ++line) cut = trace.find('\n', cut) + 1;  // header, 10 rows
  Write(dir_ / "out" / "s-dls" / "trace.csv", trace.substr(0, cut));
  const auto plot = RunLc3sim("plot out/s-dls -o p.png", dir_.string());
  EXPECT_EQ(plot.exit_code, kExitBadInput) << plot.output;
  EXPECT_FALSE(fs::exists(dir_ / "p.png"));
  if (plot.output.find("without figures") != std::string::npos) return;
  EXPECT_NE(plot.output.find("trace.csv:11: the trace has 10 rows, and "), std::string::npos)
      << plot.output;
  EXPECT_NE(plot.output.find("steps: the trace was cut short"), std::string::npos) << plot.output;
}

// An interrupted batch (batch.json `interrupted`) updated a baseline from its finished runs,
// exit 0, keeping the others' old values.
TEST_F(ReliabilityTest, ABaselineIsNotUpdatedFromAnInterruptedBatch) {
  Scenario("s.yaml", "s");
  ASSERT_EQ(Exit("run s.yaml --no-trace -o out"), 0);
  std::string batch = Read(dir_ / "out" / "batch.json");
  const std::string runs = "  \"runs\": [";
  ASSERT_NE(batch.find(runs), std::string::npos) << batch;
  Write(dir_ / "out" / "batch.json",
        batch.replace(batch.find(runs), 0, "  \"interrupted\": {\"runs_planned\": 5},\n"));
  const auto update = RunLc3sim("check out --baseline b.json --update", dir_.string());
  EXPECT_EQ(update.exit_code, kExitBadInput) << update.output;
  EXPECT_NE(update.output.find("out: interrupted: was stopped early: 1 of its 5 runs finished"),
            std::string::npos)
      << update.output;
  EXPECT_FALSE(fs::exists(dir_ / "b.json"));
}

// Shards are compared by what their scenario files held: one edited between two shards
// merged, exit 0, into a batch of two task gains; the same file typed ./s.yaml was refused.
TEST_F(ReliabilityTest, MergeComparesTheShardsScenarioFilesByTheirContent) {
  Scenario("s.yaml", "s",
           {{"  - \\{name: dls, type: dls\\}",
             "  - {name: dls, type: dls}\n  - {name: dls2, type: dls}"}});
  ASSERT_EQ(Exit("run s.yaml --no-trace --shard 0/2 -o shard0"), 0);
  ASSERT_EQ(Exit("run ./s.yaml --no-trace --shard 1/2 -o shard1"), 0);
  EXPECT_EQ(Exit("merge shard0 shard1 -o same"), 0) << "the same file, typed otherwise";
  EXPECT_NE(Read(dir_ / "same" / "batch.json").find("\"inputs\": [\n    \"s.yaml\"\n  ]"),
            std::string::npos)
      << "listed once";
  std::string text = Read(dir_ / "s.yaml");
  Write(dir_ / "s.yaml", text + "# edited\n");
  ASSERT_EQ(Exit("run s.yaml --no-trace --shard 1/2 -o shard1"), 0);
  const auto edited = RunLc3sim("merge shard0 shard1 -o edited", dir_.string());
  EXPECT_EQ(edited.exit_code, kExitBadInput) << edited.output;
  EXPECT_NE(edited.output.find("shard1: inputs: is '[s.yaml (fnv1a64:"), std::string::npos)
      << edited.output;
  EXPECT_FALSE(fs::exists(dir_ / "edited"));
}

}  // namespace
}  // namespace lc3sim
