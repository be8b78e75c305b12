// Figures of finished runs: trace and run loading, snapshots, plots, figure files and the
// render / plot / bench commands. Runs come from a tiny scenario of this file, run through
// the CLI (0.5 s, kinematic engine), so the whole binary stays fast.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/utf8.h"
#include "lc3sim/figures/bench_chart.h"
#include "lc3sim/figures/comparison.h"
#include "lc3sim/figures/figure.h"
#include "lc3sim/figures/joint_plot.h"
#include "lc3sim/figures/run_data.h"
#include "lc3sim/figures/snapshot.h"
#include "lc3sim/figures/trace.h"
#include "lc3sim/metrics/metrics_json.h"
#include "lc3sim/render/image.h"
#include "support/csv_text.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace lc3sim::figures {
namespace {

namespace fs = std::filesystem;
using render::Image;
using test::RunLc3sim;

const render::Colour kWhite{1.0, 1.0, 1.0, 1.0};

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A folder of this test process, removed with the process's TempDir.
fs::path WorkDir() {
  static const fs::path dir = [] {
    const fs::path d =
        fs::path(testing::TempDir()) / ("lc3sim_figures_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// A UR10 from a bent pose to a point, LC³ (robust), the same with a jerk limit (its mode
// name is robust too) and DLS, 0.5 s.
constexpr const char* kScenario = R"(name: tiny_ur10
sim: {engine: kinematic, duration: 0.5}
robots:
  - {name: ur10, model: ur10}
controllers:
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: robust_jerk, type: lc3, mode: robust, jerk_limit: true}
  - {name: dls, type: dls}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 2.0}
    limits: {jerk_max: 50.0}
    start: {q: [0, -1.2, 1.5, -1.6, -1.5, 0]}
    targets:
      - {position: [-0.3, -0.25, 0.35], frame: start}
)";

// The batch folder of the tiny scenario, run once per test process through the CLI.
fs::path Runs() {
  static const fs::path runs = [] {
    const fs::path scenario = WorkDir() / "tiny_ur10.yaml";
    WriteText(scenario, kScenario);
    const fs::path out = WorkDir() / "runs";
    const auto result = RunLc3sim("run " + scenario.string() + " -o " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return out;
  }();
  return runs;
}

std::string RunDir(const std::string& variant) {
  return (Runs() / ("tiny_ur10-" + variant)).string();
}

// `text` with its first `from` replaced by `to`.
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// Writes scenario `text` as WorkDir()/<stem>.yaml and runs its DLS variant through the CLI
// into WorkDir()/<stem>_runs, the folder returned; the command's outcome in `result`.
fs::path RunDlsOnly(const std::string& text, const std::string& stem, test::CommandResult& result) {
  const fs::path scenario = WorkDir() / (stem + ".yaml");
  WriteText(scenario, text);
  const fs::path out = WorkDir() / (stem + "_runs");
  result = RunLc3sim("run " + scenario.string() + " --controllers dls -o " + out.string());
  return out;
}

// The tiny scenario on the Bullet engine (its motors' effort in the trace), DLS only.
std::string BulletRunDir() {
  static const fs::path run = [] {
    test::CommandResult result;
    const fs::path out = RunDlsOnly(Replaced(kScenario, "engine: kinematic", "engine: bullet"),
                                    "tiny_ur10_bullet", result);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return out / "tiny_ur10-dls";
  }();
  return run.string();
}

// The tiny scenario's DLS run aborted after its first step (its first command is faster
// than sim.abort_joint_speed): metrics.json `failed: true`, one trace row.
std::string FailedRunDir() {
  static const fs::path run = [] {
    test::CommandResult result;
    const fs::path out =
        RunDlsOnly(Replaced(kScenario, "duration: 0.5}", "duration: 0.5, abort_joint_speed: 0.3}"),
                   "tiny_ur10_failed", result);
    EXPECT_EQ(result.exit_code, 1) << result.output;  // a failed run: exit 1, its folder kept
    return out / "tiny_ur10-dls";
  }();
  return run.string();
}

// Fraction of pixels dark enough to be text or a plotted line.
double DarkFraction(const Image& image) {
  size_t dark = 0;
  for (size_t i = 0; i < image.rgba.size(); i += 4) {
    if (0.30 * image.rgba[i] + 0.59 * image.rgba[i + 1] + 0.11 * image.rgba[i + 2] < 110.0) ++dark;
  }
  return static_cast<double>(dark) / (static_cast<double>(image.width) * image.height);
}

// The robots of one run alone at time t (no ground: only the robot differs from white).
Image RenderRobotsAt(const RunData& run, double t, int width, int height,
                     const render::Camera* camera = nullptr) {
  Snapshot snapshot = BuildSnapshot({SnapshotRobot{&run, 0, Eigen::Isometry3d::Identity(), {}, ""}},
                                    t, SnapshotOptions{false, false, 0});
  snapshot.scene.ground.visible = false;
  render::Renderer renderer(width, height);
  const render::Camera view = camera ? *camera : renderer.FitCamera(snapshot.scene, -50.0, 20.0);
  return renderer.Render(snapshot.scene, view);
}

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no InputError)";
}

// --- trace and run folders --------------------------------------------------------------

TEST(TraceTest, ReadsColumnsByNameAndFindsRowsByTime) {
  const fs::path file = WorkDir() / "trace_ok.csv";
  WriteText(file, "t,a.q.j1,a.status\n0,1.5,ok\n0.001,2.5,ok\n0.002,3.5,recovered\n");
  const Trace trace = Trace::Load(file.string());
  ASSERT_EQ(trace.rows(), 3u);
  EXPECT_EQ(trace.Column("a.q.j1"), (std::vector<double>{1.5, 2.5, 3.5}));
  EXPECT_FALSE(trace.has_column("a.status"));  // text is not kept
  EXPECT_DOUBLE_EQ(trace.step(), 0.001);
  EXPECT_EQ(trace.FindRow(0.0), 0u);
  EXPECT_EQ(trace.FindRow(0.0014), 1u);
  EXPECT_EQ(trace.FindRow(0.003), 2u);  // up to one step past the end
  EXPECT_FALSE(trace.FindRow(0.0035));
  EXPECT_FALSE(trace.FindRow(-0.1));
}

// A joint named `status` has the number column `<chain>.q.status`; the step status column
// `<chain>.status` (here of a chain whose name ends in `.q`) holds words.
TEST(TraceTest, AJointNamedStatusIsANumberColumnAndTheStepStatusIsText) {
  const fs::path file = WorkDir() / "trace_status_joint.csv";
  WriteText(file,
            "t,arm.q.status,arm.dq.status,arm.status,arm.q.status2,b.q.status\n"
            "0,0.25,-1,ok,3,recovered\n0.001,0.5,-2,lp_infeasible,4,ok\n");
  const Trace trace = Trace::Load(file.string());
  EXPECT_EQ(trace.Column("arm.q.status"), (std::vector<double>{0.25, 0.5}));
  EXPECT_EQ(trace.Column("arm.dq.status"), (std::vector<double>{-1, -2}));
  EXPECT_FALSE(trace.has_column("arm.status"));
  EXPECT_FALSE(trace.has_column("b.q.status"));  // chain "b.q"'s step status
  // a later row's word in a number column is still an error naming its line
  const fs::path bad = WorkDir() / "trace_status_joint_bad.csv";
  WriteText(bad, "t,arm.q.status\n0,0.25\n0.001,ok\n");
  EXPECT_NE(ErrorOf([&] {
              Trace::Load(bad.string());
            }).find(":3: arm.q.status: expected a number, got 'ok'"),
            std::string::npos);
}

TEST(TraceTest, MissingColumnNamesTheFileTheColumnAndWhatTheChainHas) {
  const fs::path file = WorkDir() / "trace_columns.csv";
  WriteText(file, "t,arm.q.j1,arm.dq.j1\n0,1,2\n");
  const Trace trace = Trace::Load(file.string());
  const std::string message = ErrorOf([&] { trace.Column("arm.q.j2"); });
  EXPECT_NE(message.find(file.string() + ":1: arm.q.j2: no such column"), std::string::npos)
      << message;
  EXPECT_NE(message.find("arm.q.j1, arm.dq.j1"), std::string::npos) << message;
}

TEST(TraceTest, BadCellsAndRaggedRowsNameFileAndLine) {
  const fs::path bad = WorkDir() / "trace_bad.csv";
  WriteText(bad, "t,x\n0,1\n0.001,abc\n");
  const std::string message = ErrorOf([&] { Trace::Load(bad.string()); });
  EXPECT_NE(message.find(bad.string() + ":3: x: expected a number, got 'abc'"), std::string::npos)
      << message;
  const fs::path ragged = WorkDir() / "trace_ragged.csv";
  WriteText(ragged, "t,x\n0,1\n0.001\n");
  EXPECT_NE(ErrorOf([&] { Trace::Load(ragged.string()); }).find(":3: expected 2 cells, got 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              Trace::Load((WorkDir() / "none.csv").string());
            }).find("none.csv: cannot open"),
            std::string::npos);
  // a run folder made with --no-trace: its metrics.json is there, its trace is not
  const fs::path untraced = WorkDir() / "untraced_run";
  fs::create_directories(untraced);
  WriteText(untraced / "metrics.json", "{}\n");
  EXPECT_NE(ErrorOf([&] {
              Trace::Load((untraced / "trace.csv").string());
            }).find("trace.csv: no trace: the run was made with --no-trace"),
            std::string::npos);
}

TEST(RunDataTest, LoadsMetricsTraceAndTheRunSpec) {
  const auto run = LoadRun(RunDir("dls"));
  EXPECT_EQ(run->id, "tiny_ur10-dls");
  ASSERT_EQ(run->robots.size(), 1u);
  ASSERT_EQ(run->chains.size(), 1u);
  const RunChain& arm = run->chain("arm");
  EXPECT_EQ(arm.metrics.controller, "dls");
  EXPECT_EQ(arm.metrics.joints.size(), 6u);
  EXPECT_EQ(arm.metrics.joints[0], "shoulder_pan_joint");
  EXPECT_EQ(run->trace.rows(), 500u);
  // the start pose from the trace is the scenario's
  const std::vector<double> q = RobotJointPositions(*run, 0, 0);
  EXPECT_DOUBLE_EQ(q[run->robots[0].FindJoint("shoulder_lift_joint")], -1.2);
  EXPECT_DOUBLE_EQ(q[run->robots[0].FindJoint("elbow_joint")], 1.5);
  // the target is 0.3, 0.25, 0.35 m from the start tip position, and the tip ends near it
  const std::vector<Eigen::Isometry3d> targets = TargetPoses(*run, arm);
  ASSERT_EQ(targets.size(), 1u);
  const Trace& trace = run->trace;
  const Eigen::Vector3d start(trace.Column("arm.ee_x")[0], trace.Column("arm.ee_y")[0],
                              trace.Column("arm.ee_z")[0]);
  EXPECT_NEAR((targets[0].translation() - start - Eigen::Vector3d(-0.3, -0.25, 0.35)).norm(), 0.0,
              1e-6);
  EXPECT_NE(ErrorOf([&] { run->chain("left"); }).find("has no chain 'left' (it has arm)"),
            std::string::npos);
}

TEST(RunDataTest, MissingRunFolderOrFilesAreInputErrors) {
  EXPECT_NE(ErrorOf([] { LoadRun("/no/such/run"); }).find("/no/such/run: no such run folder"),
            std::string::npos);
  const fs::path empty = WorkDir() / "empty_run";
  fs::create_directories(empty);
  EXPECT_NE(ErrorOf([&] { LoadRun(empty.string()); }).find("metrics.json: cannot open"),
            std::string::npos);
}

// --- snapshots ------------------------------------------------------------------------

// A run folder whose scenario file cannot be found: the message says where
// scenario_file_from_run pointed, the path that is wrong when a folder was moved.
TEST(RunDataTest, AScenarioFileNotFoundSaysWhereScenarioFileFromRunPointed) {
  const fs::path copy = WorkDir() / "lost" / "tiny_ur10-dls";
  fs::create_directories(copy);
  fs::copy(RunDir("dls"), copy, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ifstream in(copy / "metrics.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const metrics::RunMetrics recorded = metrics::ReadMetricsJson((copy / "metrics.json").string());
  text = Replaced(text, "\"" + recorded.scenario_file_from_run + "\"", "\"../gone/s.yaml\"");
  text = Replaced(text, "\"" + recorded.scenario_file + "\"", "\"gone.yaml\"");
  WriteText(copy / "metrics.json", text);
  const std::string message = ErrorOf([&] { LoadRun(copy.string()); });
  EXPECT_NE(
      message.find("scenario_file_from_run '../gone/s.yaml' points to " +
                   (copy / "../gone/s.yaml").lexically_normal().string() + ", which is not a file"),
      std::string::npos)
      << message;
  EXPECT_NE(message.find("got 'gone.yaml'"), std::string::npos) << message;
}

TEST(SnapshotTest, RobotCoversAPlausibleAreaOfEachPanel) {
  const auto run = LoadRun(RunDir("lc3_robust"));
  for (double t : {0.0, 0.25, 0.499}) {
    const Image image = RenderRobotsAt(*run, t, 480, 270);
    const double covered = render::FractionOfPixelsDifferentFrom(image, kWhite);
    EXPECT_GT(covered, 0.02) << "t = " << t;
    EXPECT_LT(covered, 0.60) << "t = " << t;
  }
}

TEST(SnapshotTest, LcAndDlsPanelsAreEqualAtTheStartAndDifferAtTheSpike) {
  const auto lc3 = LoadRun(RunDir("lc3_robust"));
  const auto dls = LoadRun(RunDir("dls"));
  // one camera for all four images
  Snapshot all = BuildSnapshot({SnapshotRobot{lc3.get(), 0, Eigen::Isometry3d::Identity(), {}, ""}},
                               0.0, SnapshotOptions{false, false, 0});
  render::Renderer fitter(320, 180);
  const render::Camera camera = fitter.FitCamera(all.scene, -50.0, 20.0);
  EXPECT_LT(render::ImageDifference(RenderRobotsAt(*lc3, 0.0, 320, 180, &camera),
                                    RenderRobotsAt(*dls, 0.0, 320, 180, &camera)),
            0.01);
  const double spike = render::ImageDifference(RenderRobotsAt(*lc3, 0.15, 320, 180, &camera),
                                               RenderRobotsAt(*dls, 0.15, 320, 180, &camera));
  EXPECT_GT(spike, 1.0) << "DLS's start spike should have moved its arm visibly further by 0.15 s";
}

TEST(SnapshotTest, SceneHasTargetPathAndGhostsAndChecksTheTime) {
  const auto run = LoadRun(RunDir("dls"));
  SnapshotOptions options;
  options.ghosts = 3;
  options.ghost_spacing_s = 0.05;
  const Snapshot s = BuildSnapshot(
      {SnapshotRobot{run.get(), 0, Eigen::Isometry3d::Identity(), {}, "DLS"}}, 0.2, options);
  EXPECT_EQ(s.scene.robots.size(), 4u);  // 3 ghosts and the robot
  EXPECT_LT(s.scene.robots[0].alpha, 1.0);
  EXPECT_EQ(s.scene.robots.back().alpha, 1.0);
  ASSERT_EQ(s.scene.frames.size(), 1u);
  ASSERT_EQ(s.scene.polylines.size(), 1u);
  EXPECT_TRUE(s.scene.polylines[0].dotted);
  EXPECT_GT(s.scene.polylines[0].points_W.size(), 10u);
  ASSERT_EQ(s.labels.size(), 1u);
  const std::string message = ErrorOf([&] {
    BuildSnapshot({SnapshotRobot{run.get(), 0, Eigen::Isometry3d::Identity(), {}, ""}}, 3.0);
  });
  EXPECT_NE(message.find("trace.csv: t: time 3 s is outside run tiny_ur10-dls (0–0.499 s)"),
            std::string::npos)
      << message;
}

// A robot the scenario places away from the origin: its target and path are in the run's
// world already (metrics and trace), so the snapshot must not move them by the placement
// again (it did: both stood 1.5 m beyond the arm).
TEST(SnapshotTest, TargetAndPathOfARobotPlacedAwayFromTheOriginStayAtItsTip) {
  const std::string placed = Replaced(
      Replaced(kScenario, "  - {name: ur10, model: ur10}",
               "  - {name: ur10, model: ur10, position: [1.5, 0.5, 0.2], rpy: [0, 0, 0.7]}"),
      "name: tiny_ur10", "name: placed_ur10");
  test::CommandResult result;
  const fs::path out = RunDlsOnly(placed, "placed_ur10", result);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const auto run = LoadRun((out / "placed_ur10-dls").string());
  const Eigen::Isometry3d X_WS = Eigen::Isometry3d(Eigen::Translation3d(0.0, -2.0, 0.0));
  const Snapshot s = BuildSnapshot({SnapshotRobot{run.get(), 0, X_WS, {}, ""}}, 0.1);
  const Trace& trace = run->trace;
  const Eigen::Vector3d tip_start_S(trace.Column("arm.ee_x")[0], trace.Column("arm.ee_y")[0],
                                    trace.Column("arm.ee_z")[0]);
  ASSERT_EQ(s.scene.polylines.size(), 1u);
  EXPECT_LT((s.scene.polylines[0].points_W.front() - X_WS * tip_start_S).norm(), 1e-12);
  ASSERT_EQ(s.scene.frames.size(), 1u);  // the start pose moved by the offset, in world axes
  const Eigen::Vector3d target_S = tip_start_S + Eigen::Vector3d(-0.3, -0.25, 0.35);
  EXPECT_LT((s.scene.frames[0].X_WF.translation() - X_WS * target_S).norm(), 1e-9);
}

TEST(SnapshotTest, ProjectsLikeTheRenderer) {
  render::Camera camera;
  camera.eye = {3.0, 0.0, 0.0};
  camera.target = {0.0, 0.0, 0.0};
  const auto centre = ProjectToImage(camera, 640, 360, Eigen::Vector3d::Zero());
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 320.0, 1e-9);
  EXPECT_NEAR(centre->y(), 180.0, 1e-9);
  // looking along −x, +y is to the right and +z up
  const auto right_up = ProjectToImage(camera, 640, 360, Eigen::Vector3d(0.0, 0.5, 0.5));
  EXPECT_GT(right_up->x(), 320.0);
  EXPECT_LT(right_up->y(), 180.0);
  EXPECT_FALSE(ProjectToImage(camera, 640, 360, Eigen::Vector3d(5.0, 0.0, 0.0)));
}

// A fixed run state written by hand (not simulated), so the reference image depends on
// the figures and the renderer only.
fs::path FixedRun() {
  const fs::path batch = WorkDir() / "fixed";
  const fs::path scenario = batch / "fixed_ur10.yaml";
  WriteText(scenario, R"(name: fixed_ur10
robots: [{name: ur10, model: ur10}]
controllers: [{name: dls, type: dls}]
chains:
  - {name: arm, base_link: base_link, tip_link: tool0,
     start: {q: [0, -1.57, 0, -1.57, 0, 0]},
     targets: [{position: [0.69, 0.22, -1.12], frame: start}]}
)");
  const fs::path run = batch / "fixed_ur10-dls";
  metrics::RunMetrics run_metrics;
  run_metrics.run = "fixed_ur10-dls";
  run_metrics.scenario = "fixed_ur10";
  run_metrics.scenario_file = scenario.string();
  run_metrics.variant = "dls";
  run_metrics.engine = "bullet";
  run_metrics.steps = 3;
  metrics::ChainMetrics arm;
  arm.chain = "arm";
  arm.controller = "dls";
  arm.mode = "baseline";
  arm.variant = "dls";
  arm.dt = 0.1;
  arm.joints = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  arm.q_min = {-6.28, -6.28, -3.14, -6.28, -6.28, -6.28};
  arm.q_max = {6.28, 6.28, 3.14, 6.28, 6.28, 6.28};
  arm.dq_max = {2.09, 2.09, 3.14, 3.14, 3.14, 3.14};
  arm.dq_min = {-2.09, -2.09, -3.14, -3.14, -3.14, -3.14};
  arm.ddq_max = {5, 5, 5, 5, 5, 5};
  arm.ddq_min = {-5, -5, -5, -5, -5, -5};
  run_metrics.chains.push_back(arm);
  metrics::WriteMetricsJson((run / "metrics.json").string(), run_metrics);
  std::string trace = "t";
  const char* joints[] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  for (const char* field : {"q", "dq", "dq_cmd"}) {
    for (const char* joint : joints) trace += std::string(",arm.") + field + "." + joint;
  }
  trace += ",arm.pos_err,arm.ori_err,arm.ee_x,arm.ee_y,arm.ee_z,arm.status\n";
  trace += "0,0,-1.57,0,-1.57,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1.3,0,0.0011,0.2561,1.4273,ok\n";
  trace +=
      "0.1,0.2,-1.3,0.75,-1.4,-0.75,0.15,0,0,0,0,0,0,0,0,0,0,0,0,0.5,0,0.7208,0.3822,1.0006,ok\n";
  trace += "0.2,0.4,-1.1,1.5,-1.2,-1.5,0.3,0,0,0,0,0,0,0,0,0,0,0,0,0.0,0,0.6922,0.4777,0.3033,ok\n";
  WriteText(run / "trace.csv", trace);
  return run;
}

// Ground, shadow, target frame, ghosts and the dotted path of a fixed run state at a small
// size, against a committed image. LC3SIM_UPDATE_REFERENCE=1 rewrites the reference.
TEST(SnapshotTest, MatchesTheReferenceImage) {
  const std::string reference = test::SourceDir() + "/test/figures/reference/ur10_fixed_run.png";
  const auto run = LoadRun(FixedRun().string());
  SnapshotOptions options;
  options.ghosts = 2;
  options.ghost_spacing_s = 0.1;
  options.path_sample_s = 0.1;
  const Snapshot snapshot = BuildSnapshot(
      {SnapshotRobot{run.get(), 0, Eigen::Isometry3d::Identity(), {}, ""}}, 0.2, options);
  render::Renderer renderer(320, 180);
  const render::Camera camera = FitCameraToSnapshots(renderer, {snapshot}, -55.0, 20.0, 35.0);
  const Image image = renderer.Render(snapshot.scene, camera);
  const std::string written = (WorkDir() / "ur10_fixed_run.png").string();
  render::WritePng(written, image);

  const char* update = std::getenv("LC3SIM_UPDATE_REFERENCE");
  if (update != nullptr && std::string(update) == "1") {
    render::WritePng(reference, image);
    GTEST_SKIP() << "rewrote " << reference;
  }
  ASSERT_TRUE(fs::exists(reference))
      << reference << " is missing; run with LC3SIM_UPDATE_REFERENCE=1";
  const double difference = render::ImageDifference(image, render::DecodePng(reference));
  EXPECT_LE(difference, 3.0) << "render differs from " << reference << "; see " << written
                             << " (LC3SIM_UPDATE_REFERENCE=1 accepts it)";
  EXPECT_LT(fs::file_size(reference), 30u * 1024u);
}

// One 1280 × 720 snapshot (2× supersampled) of a run, as the figures draw it; prints the
// time so it can be quoted (docs/figures.md sizes).
TEST(SnapshotTest, Renders1280x720PanelsAndReportsTheTime) {
  const auto run = LoadRun(RunDir("dls"));
  const Snapshot snapshot =
      BuildSnapshot({SnapshotRobot{run.get(), 0, Eigen::Isometry3d::Identity(), {}, "DLS"}}, 0.2);
  render::Renderer renderer(1280, 720);
  const render::Camera camera = FitCameraToSnapshots(renderer, {snapshot}, -50.0, 22.0, 35.0);
  std::vector<double> ms;
  for (int i = 0; i < 5; ++i) {
    const Image image = renderer.Render(snapshot.scene, camera);
    ASSERT_EQ(image.width, 1280);
    ASSERT_EQ(image.height, 720);
    ms.push_back(renderer.stats().last_render_ms);
  }
  const double first = ms.front();
  std::sort(ms.begin(), ms.end());
  std::printf(
      "[ figures ] 1280 × 720 snapshot, 2× supersampled: first %.0f ms, median of 5 %.0f ms\n",
      first, ms[2]);
}

// --- plots and charts -------------------------------------------------------------------

TEST(JointPlotTest, TwoByTwoGridHasTextAndLines) {
  const auto dls = LoadRun(RunDir("dls"));
  const auto lc3 = LoadRun(RunDir("lc3_robust"));
  JointPlotOptions options;
  options.title = "test";
  options.width = 1280;
  options.height = 800;
  const Image image = RenderJointPlot({{dls.get(), "arm", "DLS"}, {lc3.get(), "arm", ""}}, options);
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 800);
  EXPECT_GT(DarkFraction(image), 0.003);
  EXPECT_GT(render::FractionOfPixelsDifferentFrom(image, kWhite), 0.03);
  EXPECT_EQ(ControllerLabel(lc3->chain("arm").metrics), "LC³ (robust)");
  EXPECT_EQ(ControllerLabel(dls->chain("arm").metrics), "DLS");
}

// Two variants of one mode share a controller label; each is then named by its run id
// (the first one only, before: the count was taken after it had been renamed).
TEST(JointPlotTest, ColumnsOfTheSameControllerLabelAreEachNamedByTheirRun) {
  const auto lc3 = LoadRun(RunDir("lc3_robust"));
  const auto jerk = LoadRun(RunDir("robust_jerk"));
  const auto dls = LoadRun(RunDir("dls"));
  EXPECT_EQ(JointPlotColumnLabels({{dls.get(), "arm", ""}, {lc3.get(), "arm", ""}}),
            (std::vector<std::string>{"DLS", "LC³ (robust)"}));
  EXPECT_EQ(JointPlotColumnLabels(
                {{dls.get(), "arm", ""}, {lc3.get(), "arm", ""}, {jerk.get(), "arm", ""}}),
            (std::vector<std::string>{"DLS", "tiny_ur10-lc3_robust (LC³ (robust))",
                                      "tiny_ur10-robust_jerk (LC³ (robust))"}));
  // a column's own label is kept, and then no name is shared
  EXPECT_EQ(JointPlotColumnLabels({{lc3.get(), "arm", ""}, {jerk.get(), "arm", "jerk-limited"}}),
            (std::vector<std::string>{"LC³ (robust)", "jerk-limited"}));
}

TEST(JointPlotTest, ErrorAndAccelerationRatioRowsAndAnOverlay) {
  const auto dls = LoadRun(RunDir("dls"));
  const auto lc3 = LoadRun(RunDir("lc3_robust"));
  JointPlotOptions options;
  options.rows = {JointQuantity::kPositionError, JointQuantity::kOrientationError,
                  JointQuantity::kCommandedAccelerationRatio};
  options.width = 1000;
  options.height = 1200;
  options.overlay = true;
  const Image overlay = RenderJointPlot({{dls.get(), "arm", ""}, {lc3.get(), "arm", ""}}, options);
  EXPECT_EQ(overlay.width, 1000);
  EXPECT_EQ(overlay.height, 1200);
  EXPECT_GT(DarkFraction(overlay), 0.003);
  options.overlay = false;
  const Image columns = RenderJointPlot({{dls.get(), "arm", ""}, {lc3.get(), "arm", ""}}, options);
  EXPECT_GT(render::FractionOfPixelsDifferentFrom(columns, kWhite), 0.03);
  EXPECT_NE(overlay.rgba, columns.rgba);
}

// The two acceleration rows from the trace, by hand: (q̇_u[k] − q̇_a[k]) / (q̈_max Δt) and
// (q̇_u[k] − q̇_u[k−1]) / (q̈_max Δt), the first change from the start velocity q̇_a[0].
TEST(JointPlotTest, TheAccelerationRowsAreTheCommandAgainstTheMeasurementAndItsOwnChange) {
  const auto run = LoadRun(RunDir("lc3_robust"));
  const metrics::ChainMetrics& m = run->chain("arm").metrics;
  const auto commanded = JointRowValues(*run, "arm", JointQuantity::kCommandedAccelerationRatio);
  const auto change = JointRowValues(*run, "arm", JointQuantity::kCommandChangeRatio);
  ASSERT_EQ(commanded.size(), m.joints.size());
  ASSERT_EQ(change.size(), m.joints.size());
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const std::vector<double>& dq_cmd = run->trace.Column("arm.dq_cmd." + m.joints[j]);
    const std::vector<double>& dq = run->trace.Column("arm.dq." + m.joints[j]);
    const double per_limit = 1.0 / (m.dt * m.ddq_max.at(j));
    for (size_t k : {size_t{0}, size_t{1}, size_t{7}, dq.size() - 1}) {
      EXPECT_DOUBLE_EQ(commanded[j][k], (dq_cmd[k] - dq[k]) * per_limit) << j << " " << k;
      const double before = k == 0 ? dq[0] : dq_cmd[k - 1];
      EXPECT_DOUBLE_EQ(change[j][k], (dq_cmd[k] - before) * per_limit) << j << " " << k;
    }
    // robust LC³ keeps the command's change within the limit on every step
    for (double ratio : change[j]) EXPECT_LE(std::abs(ratio), 1.0 + 1e-9) << m.joints[j];
  }
  JointPlotOptions options;
  options.rows = {JointQuantity::kCommandChangeRatio};
  const Image image = RenderJointPlot({{run.get(), "arm", ""}}, options);
  EXPECT_GT(DarkFraction(image), 0.002);
}

// With asymmetric limits (a limits file's ddq_min, dq_min) the ratio rows divide by the
// limit on the value's side, as the metrics' ratios do: a joint braking at ddq_min is at
// −1, not at ddq_min / ddq_max (the red team's j3 at its −0.5 limit was drawn at −0.125).
TEST(JointPlotTest, RatioRowsDivideByTheLimitOnTheValuesSide) {
  auto run = LoadRun(RunDir("dls"));
  metrics::ChainMetrics& m = run->chains[0].metrics;
  const size_t n = m.joints.size();
  m.ddq_min.assign(n, -0.5);
  m.ddq_max.assign(n, 4.0);
  const auto commanded = JointRowValues(*run, "arm", JointQuantity::kCommandedAccelerationRatio);
  const auto change = JointRowValues(*run, "arm", JointQuantity::kCommandChangeRatio);
  int negative = 0, positive = 0;
  for (size_t j = 0; j < n; ++j) {
    const std::vector<double>& dq_cmd = run->trace.Column("arm.dq_cmd." + m.joints[j]);
    const std::vector<double>& dq = run->trace.Column("arm.dq." + m.joints[j]);
    for (size_t k = 0; k < dq.size(); ++k) {
      const double acceleration = (dq_cmd[k] - dq[k]) / m.dt;
      const double limit = acceleration >= 0.0 ? 4.0 : 0.5;
      EXPECT_DOUBLE_EQ(commanded[j][k], acceleration / limit) << j << " " << k;
      const double changed = (dq_cmd[k] - (k == 0 ? dq[0] : dq_cmd[k - 1])) / m.dt;
      EXPECT_DOUBLE_EQ(change[j][k], changed / (changed >= 0.0 ? 4.0 : 0.5)) << j << " " << k;
      negative += acceleration < 0.0;
      positive += acceleration > 0.0;
    }
  }
  EXPECT_GT(negative, 0);
  EXPECT_GT(positive, 0);
  // a side without a finite limit (metrics.json's null) draws no point rather than 0
  m.ddq_min.assign(n, std::nan(""));
  const auto unlimited_below =
      JointRowValues(*run, "arm", JointQuantity::kCommandedAccelerationRatio);
  for (double ratio : unlimited_below[0]) EXPECT_TRUE(ratio >= 0.0 || std::isnan(ratio)) << ratio;
  // the velocity rows' dashed lower limits are dq_min, not −dq_max
  JointPlotOptions options;
  options.rows = {JointQuantity::kCommandedVelocity};
  const Image symmetric = RenderJointPlot({{run.get(), "arm", ""}}, options);
  m.dq_min.assign(n, -0.01);
  EXPECT_NE(RenderJointPlot({{run.get(), "arm", ""}}, options).rgba, symmetric.rgba);
}

// The jerk row from the trace, by hand: (q̇_u[k] − 2q̇_u[k−1] + q̇_u[k−2]) / Δt², none for
// the first two steps; its RMS over steps and joints is the run's jerk_rms.
TEST(JointPlotTest, TheJerkRowIsTheCommandsSecondDifferenceWhoseRmsIsJerkRms) {
  const auto run = LoadRun(RunDir("lc3_robust"));
  const metrics::ChainMetrics& m = run->chain("arm").metrics;
  const auto jerk = JointRowValues(*run, "arm", JointQuantity::kCommandedJerk);
  ASSERT_EQ(jerk.size(), m.joints.size());
  double sum_of_squares = 0.0;
  size_t samples = 0;
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const std::vector<double>& dq_cmd = run->trace.Column("arm.dq_cmd." + m.joints[j]);
    ASSERT_EQ(jerk[j].size(), dq_cmd.size());
    EXPECT_TRUE(std::isnan(jerk[j][0]) && std::isnan(jerk[j][1]));
    for (size_t k : {size_t{2}, size_t{9}, dq_cmd.size() - 1}) {
      EXPECT_DOUBLE_EQ(jerk[j][k],
                       (dq_cmd[k] - 2.0 * dq_cmd[k - 1] + dq_cmd[k - 2]) / (m.dt * m.dt))
          << j << " " << k;
    }
    for (size_t k = 2; k < jerk[j].size(); ++k, ++samples)
      sum_of_squares += jerk[j][k] * jerk[j][k];
  }
  EXPECT_NEAR(std::sqrt(sum_of_squares / samples), m.jerk_rms, 1e-9 * m.jerk_rms);
  // with a jerk limit on one joint (its dashed lines, the axis cut at 4× it) and without
  JointPlotOptions options;
  options.rows = {JointQuantity::kCommandedJerk};
  const Image unlimited = RenderJointPlot({{run.get(), "arm", ""}}, options);
  EXPECT_GT(DarkFraction(unlimited), 0.002);
  auto limited = LoadRun(RunDir("lc3_robust"));
  limited->chains[0].metrics.jerk_max.assign(m.joints.size(), std::nan(""));
  limited->chains[0].metrics.jerk_max[2] = 1.0;
  EXPECT_NE(RenderJointPlot({{limited.get(), "arm", ""}}, options).rgba, unlimited.rgba);
}

// The effort row from the trace, by hand: each motor's effort over its joint's URDF effort;
// never beyond ±1 (the motor's cap), its per-joint peak the metrics' joint_peak_ratio.effort.
// A trace without effort (a replay, or an older lc3sim) says so.
TEST(JointPlotTest, TheEffortRowIsEachMotorsEffortOverItsLimit) {
  const auto run = LoadRun(BulletRunDir());
  const RunChain& chain = run->chain("arm");
  const metrics::ChainMetrics& m = chain.metrics;
  const auto ratio = JointRowValues(*run, "arm", JointQuantity::kEffortRatio);
  ASSERT_EQ(ratio.size(), m.joints.size());
  ASSERT_EQ(m.joint_peak_ratio.effort.size(), m.joints.size());
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const std::vector<double>& effort = run->trace.Column("arm.effort." + m.joints[j]);
    const double limit = chain.model.joints()[j].effort;
    ASSERT_TRUE(std::isfinite(limit) && limit > 0.0) << m.joints[j];
    double peak = 0.0;
    for (size_t k = 0; k < effort.size(); ++k) {
      EXPECT_DOUBLE_EQ(ratio[j][k], effort[k] / limit) << j << " " << k;
      EXPECT_LE(std::abs(ratio[j][k]), 1.0 + 1e-9) << j << " " << k;
      peak = std::max(peak, std::abs(ratio[j][k]));
    }
    EXPECT_GT(peak, 0.0) << m.joints[j];  // gravity: every motor works
    EXPECT_NEAR(peak, m.joint_peak_ratio.effort[j], 1e-12 * std::max(1.0, peak)) << m.joints[j];
  }
  JointPlotOptions options;
  options.rows = {JointQuantity::kEffortRatio};
  EXPECT_GT(DarkFraction(RenderJointPlot({{run.get(), "arm", ""}}, options)), 0.002);

  // the same run folder with a trace without the effort columns
  const fs::path copy = WorkDir() / "no_effort" / "tiny_ur10-dls";
  fs::create_directories(copy);
  fs::copy(BulletRunDir(), copy,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ifstream in(copy / "trace.csv");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  WriteText(copy / "trace.csv", test::WithoutColumns(text, ".effort."));
  const auto older = LoadRun(copy.string());
  EXPECT_NE(ErrorOf([&] {
              JointRowValues(*older, "arm", JointQuantity::kEffortRatio);
            }).find("trace.csv:1: arm.effort.shoulder_pan_joint: no motor effort in this trace"),
            std::string::npos);
}

// The kinematic engine has no motors: its trace's effort is 0 throughout, which would be
// drawn as an arm that needs no torque; the row is refused, naming the engine.
TEST(JointPlotTest, TheEffortRowOfAKinematicRunIsRefused) {
  const auto run = LoadRun(RunDir("dls"));
  ASSERT_TRUE(run->trace.has_column("arm.effort.shoulder_pan_joint"));
  const std::string error =
      ErrorOf([&] { JointRowValues(*run, "arm", JointQuantity::kEffortRatio); });
  EXPECT_EQ(error.rfind(run->metrics_file + ":", 0), 0u) << error;
  EXPECT_NE(error.find(": engine: run tiny_ur10-dls ran on the kinematic engine, which has no "
                       "motors"),
            std::string::npos)
      << error;
  const fs::path out = WorkDir() / "out" / "never_effort.png";
  const auto result =
      RunLc3sim("plot " + RunDir("dls") + " --rows effort_ratio -o " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("kinematic engine, which has no motors"), std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out));
}

// The shipped rail arm (a prismatic rail joint, then six revolute ones), DLS, 0.1 s at a
// 10 ms step on the kinematic engine.
std::string RailRunDir() {
  static const fs::path run = [] {
    test::CommandResult result;
    const fs::path runs = RunDlsOnly(R"(name: rail
sim: {engine: kinematic, dt: 0.01, duration: 0.1}
robots:
    - {name: rail_arm, model: )" + test::SourceDir() +
                                         R"(/robots/rail_arm/rail_arm.urdf}
chains:
    - name: arm
      base_link: base_link
      tip_link: tool0
      start: {q: [-0.4, 0, 0.5, 1.2, 0.6, 0, 0]}
      targets: [{position: [0.9, 0.0, -0.1], frame: start}]
)",
                                     "rail", result);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return runs / "rail-dls";
  }();
  return run.string();
}

// A prismatic joint's values are m and m/s (README, "Outputs"): a chain of revolute joints
// and a prismatic rail is drawn on "[rad, m]" axes with the rail's legend entry "[m]", a
// revolute chain on "[rad]"; ratio rows stay "[-]".
TEST(JointPlotTest, APrismaticJointIsDrawnInMetres) {
  const auto rail = LoadRun(RailRunDir());
  const auto ur10 = LoadRun(RunDir("dls"));
  const std::vector<const RunChain*> mixed = {&rail->chain("arm")};
  const std::vector<const RunChain*> revolute = {&ur10->chain("arm")};
  EXPECT_EQ(JointRowAxisLabel(JointQuantity::kPosition, mixed), "q_{a} [rad, m]");
  EXPECT_EQ(JointRowAxisLabel(JointQuantity::kCommandedVelocity, mixed),
            "q\u0307_{u} [rad/s, m/s]");
  EXPECT_NE(
      JointRowAxisLabel(JointQuantity::kCommandedJerk, mixed).find("[rad/s\u00b3, m/s\u00b3]"),
      std::string::npos);
  EXPECT_EQ(JointRowAxisLabel(JointQuantity::kPosition, revolute), "q_{a} [rad]");
  EXPECT_EQ(JointRowAxisLabel(JointQuantity::kVelocity, revolute), "q\u0307_{a} [rad/s]");
  EXPECT_EQ(JointRowAxisLabel(JointQuantity::kCommandedAccelerationRatio, mixed),
            "q\u0308_{u} / q\u0308_{max} [-]");
  const std::vector<std::string> names = JointRowNames(*rail, "arm", JointQuantity::kPosition);
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), rail->chain("arm").metrics.joints.front() + " [m]");
  for (size_t j = 1; j < names.size(); ++j)
    EXPECT_EQ(names[j].find("[m]"), std::string::npos) << names[j];
  for (const std::string& name : JointRowNames(*ur10, "arm", JointQuantity::kPosition))
    EXPECT_EQ(name.find("[m]"), std::string::npos) << name;
}

// Columns of different joints (a Baxter's two arms; here the UR10 and the rail arm) get
// the legend under the title, as one chain's plot does, not one inside each panel over
// its curves: the legend's coloured samples are in the figure's top rows.
TEST(JointPlotTest, ColumnsOfDifferentJointsShareTheLegendUnderTheTitle) {
  const auto ur10 = LoadRun(RunDir("dls"));
  const auto rail = LoadRun(RailRunDir());
  JointPlotOptions options;
  options.width = 1600;
  options.height = 900;
  const Image image =
      RenderJointPlot({{ur10.get(), "arm", "UR10"}, {rail.get(), "arm", "rail"}}, options);
  size_t coloured = 0;  // saturated pixels: legend samples, not the dark title text
  for (int y = 0; y < 60; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = &image.rgba[4 * (static_cast<size_t>(y) * image.width + x)];
      coloured += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 80;
    }
  }
  EXPECT_GT(coloured, 200u);
}

TEST(JointPlotTest, TheRowsAreDescribedInWordsForTitles) {
  EXPECT_EQ(DescribeRows({JointQuantity::kPosition}), "joint positions");
  EXPECT_EQ(DescribeRows(JointPlotOptions{}.rows), "joint positions and commanded velocities");
  EXPECT_EQ(DescribeRows({JointQuantity::kPosition, JointQuantity::kCommandedVelocity,
                          JointQuantity::kPositionError}),
            "joint positions, commanded velocities and position error");
  EXPECT_EQ(PlotFigureForRun(RunDir("dls")).title,
            "tiny_ur10-dls: joint positions and commanded velocities");
}

TEST(JointPlotTest, EveryRowHasANameThatParsesBack) {
  for (JointQuantity q :
       {JointQuantity::kPosition, JointQuantity::kVelocity, JointQuantity::kCommandedVelocity,
        JointQuantity::kCommandedAccelerationRatio, JointQuantity::kCommandChangeRatio,
        JointQuantity::kCommandedJerk, JointQuantity::kEffortRatio, JointQuantity::kPositionError,
        JointQuantity::kOrientationError}) {
    EXPECT_EQ(ParseJointQuantity(ToString(q)), q) << ToString(q);
    EXPECT_NE(JointQuantityNames().find(ToString(q)), std::string::npos) << ToString(q);
  }
  EXPECT_EQ(std::string(ToString(JointQuantity::kCommandedJerk)), "jerk_cmd");
  EXPECT_EQ(std::string(ToString(JointQuantity::kCommandedAccelerationRatio)), "ddq_cmd_ratio");
  EXPECT_EQ(std::string(ToString(JointQuantity::kCommandChangeRatio)), "ddq_change_ratio");
  EXPECT_FALSE(ParseJointQuantity("ddq"));
}

// A failed run (metrics.json `failed`) says so in every title and label of its figures:
// the plot's column labels and title, the snapshot figure's title and robot label; the
// reason is cut at 60 characters so that a title keeps room.
TEST(JointPlotTest, AFailedRunIsMarkedInTitlesAndLabels) {
  const auto failed = LoadRun(FailedRunDir());
  ASSERT_TRUE(failed->failed);
  EXPECT_EQ(failed->failure.rfind("simulation unstable at t = 0.001000 s", 0), 0u)
      << failed->failure;
  const std::string note = FailedNote(*failed);
  EXPECT_EQ(note.rfind(" (failed: simulation unstable at t = 0.001000 s: joint", 0), 0u) << note;
  EXPECT_EQ(note.substr(note.size() - 4), "\u2026)") << note;
  EXPECT_EQ(Utf8Length(note), std::string(" (failed: )").size() + 60) << note;
  const auto finished = LoadRun(RunDir("dls"));
  EXPECT_EQ(FailedNote(*finished), "");
  EXPECT_EQ(JointPlotColumnLabels({{finished.get(), "arm", ""}, {failed.get(), "arm", "X"}}),
            (std::vector<std::string>{"DLS", "X" + note}));
  EXPECT_EQ(SnapshotFigureForRun(FailedRunDir()).title, "tiny_ur10-dls" + note + " (arm: DLS)");
  // a run of one step cannot be plotted over time: refused, saying it failed
  const fs::path out = WorkDir() / "out" / "never_failed.png";
  auto result = RunLc3sim("plot " + FailedRunDir() + " -o " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("steps: run tiny_ur10-dls (failed: simulation unstable"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("recorded 1 step(s): a plot over time needs at least 2"),
            std::string::npos)
      << result.output;
  // render draws its one row once, not three identical panels of t = 0
  const fs::path render = WorkDir() / "out" / "failed_render.png";
  result = RunLc3sim("render " + FailedRunDir() + " -o " + render.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find(": 1 panel of 1280 × 720"), std::string::npos) << result.output;
}

// A gains sweep of two variants, five chains each per value, with made-up deviations.
std::vector<metrics::RunMetrics> ComparisonRuns() {
  std::vector<metrics::RunMetrics> runs;
  for (double gain : {1.0, 4.0}) {
    for (const char* variant : {"lc3_robust", "dls"}) {
      for (int i = 1; i <= 5; ++i) {
        metrics::RunMetrics run;
        run.run = "s-" + std::to_string(i) + "-" + variant;
        run.variant = variant;
        run.sweep = {{"chains[0].task.gains", gain}};
        run.grid_paths = {"chains[0].task.gains"};
        metrics::ChainMetrics chain;
        chain.path.max_deviation_m = (std::string(variant) == "dls" ? 10.0 : 1.0) * gain * i;
        run.chains.push_back(chain);
        runs.push_back(run);
      }
    }
  }
  return runs;
}

TEST(ComparisonTest, OneBoxPerSweepValueAndVariantWithItsQuartiles) {
  const std::vector<ComparisonBox> boxes =
      ComparisonBoxes(ComparisonRuns(), "path.max_deviation_m");
  ASSERT_EQ(boxes.size(), 4u);
  EXPECT_EQ(boxes[0].category, "1");
  EXPECT_EQ(boxes[0].variant, "lc3_robust");
  EXPECT_EQ(boxes[1].variant, "dls");
  EXPECT_EQ(boxes[2].category, "4");
  // DLS at gain 4: 40, 80, 120, 160, 200: quartiles 80, 120, 160
  EXPECT_DOUBLE_EQ(boxes[3].q1, 80.0);
  EXPECT_DOUBLE_EQ(boxes[3].median, 120.0);
  EXPECT_DOUBLE_EQ(boxes[3].q3, 160.0);
  EXPECT_EQ(boxes[3].values.size(), 5u);
  const Image image = RenderComparison(ComparisonRuns(), "path.max_deviation_m", 900, 600);
  EXPECT_EQ(image.width, 900);
  EXPECT_GT(DarkFraction(image), 0.003);
  EXPECT_NE(ErrorOf([] { ComparisonBoxes(ComparisonRuns(), "final_q"); }).find("--compare"),
            std::string::npos);
}

// A name that is no scalar metric gets what was probably meant: the nearest name for a
// typo, a group's scalar metrics, or why a per-joint metric cannot be drawn.
TEST(ComparisonTest, ANameThatIsNoScalarMetricGetsASuggestion) {
  const auto error_of = [](const char* name) {
    return ErrorOf([&] { ComparisonBoxes(ComparisonRuns(), name); });
  };
  EXPECT_NE(error_of("path.max_deviaton_m").find("; did you mean 'path.max_deviation_m'?"),
            std::string::npos);
  EXPECT_NE(error_of("convergence_time").find("did you mean 'convergence_time_s'?"),
            std::string::npos);
  EXPECT_NE(error_of("peak_ratio")
                .find("'peak_ratio' is a group, its scalar metrics are "
                      "peak_ratio.commanded.velocity, "),
            std::string::npos);
  EXPECT_NE(error_of("final_q").find("final_q holds one value per joint"), std::string::npos);
  const std::string unrelated = error_of("foo.bar");
  EXPECT_EQ(unrelated.find("did you mean"), std::string::npos) << unrelated;
}

TEST(ComparisonTest, ChainsWithoutAValueAreCountedAndAVariantWithNoneKeepsItsSlot) {
  std::vector<metrics::RunMetrics> runs = ComparisonRuns();
  int converged = 0;
  for (metrics::RunMetrics& run : runs) {
    // lc3_robust converges in i seconds except in run 5 of each gain; DLS never does
    if (run.variant == "lc3_robust" && run.run[2] != '5') {
      run.chains[0].convergence_time_s = static_cast<double>(run.run[2] - '0');
      ++converged;
    }
  }
  ASSERT_EQ(converged, 8);
  const std::vector<ComparisonBox> boxes = ComparisonBoxes(runs, "convergence_time_s");
  ASSERT_EQ(boxes.size(), 4u);
  EXPECT_EQ(boxes[0].variant, "lc3_robust");
  EXPECT_EQ(boxes[0].values, (std::vector<double>{1.0, 2.0, 3.0, 4.0}));
  EXPECT_EQ(boxes[0].without_value, 1);
  EXPECT_EQ(boxes[1].variant, "dls");
  EXPECT_TRUE(boxes[1].values.empty());
  EXPECT_EQ(boxes[1].without_value, 5);
  EXPECT_GT(DarkFraction(RenderComparison(runs, "convergence_time_s", 900, 600)), 0.003);
  for (metrics::RunMetrics& run : runs) run.chains[0].convergence_time_s = std::nan("");
  EXPECT_NE(ErrorOf([&] {
              RenderComparison(runs, "convergence_time_s", 900, 600);
            }).find("no chain of the batch has a value of 'convergence_time_s'"),
            std::string::npos);
}

// Failed runs are left out of the boxes and counted (per box, in the legend and in the
// figure's note); several scenarios or grid paths pooled into one box are said so.
TEST(ComparisonTest, FailedRunsAreLeftOutAndWhatIsPooledIsSaid) {
  std::vector<metrics::RunMetrics> runs = ComparisonRuns();
  runs[0].failed = runs[1].failed = true;  // two lc3_robust runs at gain 1
  runs[0].chains[0].path.max_deviation_m = runs[1].chains[0].path.max_deviation_m = 1e6;
  const std::vector<ComparisonBox> boxes = ComparisonBoxes(runs, "path.max_deviation_m");
  ASSERT_EQ(boxes.size(), 4u);
  EXPECT_EQ(boxes[0].variant, "lc3_robust");
  EXPECT_EQ(boxes[0].values, (std::vector<double>{3.0, 4.0, 5.0}));
  EXPECT_EQ(boxes[0].failed_runs, 2);
  EXPECT_EQ(boxes[1].failed_runs, 0);
  EXPECT_EQ(ComparisonNotes(runs), (std::vector<std::string>{"2 failed runs left out"}));
  EXPECT_TRUE(ComparisonNotes(ComparisonRuns()).empty());
  EXPECT_NE(RenderComparison(runs, "path.max_deviation_m", 900, 600).rgba,
            RenderComparison(ComparisonRuns(), "path.max_deviation_m", 900, 600).rgba);
  // every run failed: no box, and the error says why
  for (metrics::RunMetrics& run : runs) run.failed = true;
  EXPECT_NE(ErrorOf([&] {
              RenderComparison(runs, "path.max_deviation_m", 900, 600);
            }).find("every run of the batch failed"),
            std::string::npos);
  // two scenarios and two grid paths: one box per controller, pooled, and said so
  runs = ComparisonRuns();
  for (size_t i = 0; i < runs.size(); ++i) {
    runs[i].scenario = i % 2 ? "ur10_point" : "baxter_mirror";
    if (i % 3 == 0) runs[i].grid_paths.push_back("sim.noise.dq");
  }
  EXPECT_EQ(ComparisonNotes(runs),
            (std::vector<std::string>{
                "2 scenarios pooled into each box (baxter_mirror, ur10_point)",
                "2 sweep paths pooled into one box per controller (chains[0].task.gains, "
                "sim.noise.dq)"}));
  EXPECT_EQ(ComparisonBoxes(runs, "path.max_deviation_m").size(), 2u);
  // two scenarios, only one of them swept (the shipped batch: ur10_circle's gains): still
  // one box per controller, holding every run of it, as the note says
  runs = ComparisonRuns();
  for (size_t i = 0; i < runs.size(); ++i) {
    if (i % 2) {
      runs[i].scenario = "ur10_point";
      runs[i].sweep.clear();
      runs[i].grid_paths.clear();
    }
  }
  const std::vector<ComparisonBox> pooled = ComparisonBoxes(runs, "path.max_deviation_m");
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(pooled[0].category, "");
  EXPECT_EQ(pooled[0].values.size() + pooled[1].values.size(), runs.size());
  EXPECT_EQ(ComparisonNotes(runs).size(), 1u);
}

// More variants than the palette's ten colours: the later ones are darker and dashed, so no
// two boxes look alike; names too long for their slot become numbers the legend explains.
TEST(ComparisonTest, ManyVariantsGetDistinctStylesAndNumberedLabels) {
  std::vector<metrics::RunMetrics> runs;
  for (int v = 0; v < 12; ++v) {
    metrics::RunMetrics run;
    run.run = "s-" + std::to_string(v);
    run.variant = "robust_variant_with_a_long_name_" + std::to_string(v);
    metrics::ChainMetrics chain;
    chain.path.max_deviation_m = 1.0 + v;
    run.chains.push_back(chain);
    runs.push_back(run);
  }
  const Image many = RenderComparison(runs, "path.max_deviation_m", 1400, 800);
  // the 11th variant drawn in the 1st's colour and style would look like it
  std::vector<metrics::RunMetrics> alike = runs;
  alike[10].variant = alike[0].variant;
  EXPECT_NE(many.rgba, RenderComparison(alike, "path.max_deviation_m", 1400, 800).rgba);
  EXPECT_GT(DarkFraction(many), 0.003);
}

TEST(BenchChartTest, NormalisesToDlsLuAndNeedsIt) {
  auto timing = [](const char* method, double median_us) {
    bench::MethodTiming t;
    t.robot = "ur10";
    t.dof = 6;
    t.method = method;
    t.timing.median_us = median_us;
    return t;
  };
  const Image image =
      RenderBenchChart({timing("dls_lu", 1.0), timing("dls_svd", 3.0), timing("lc3_lu", 20.0),
                        timing("lc3_svd", 22.0), timing("lc3_robust_lu", 9.0)});
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 720);
  EXPECT_GT(DarkFraction(image), 0.002);
  EXPECT_THROW(RenderBenchChart({timing("lc3_lu", 20.0)}), std::invalid_argument);
}

// --- figure files and the commands ----------------------------------------------------

std::string FigureFile(const std::string& name, const std::string& text) {
  const fs::path path = WorkDir() / "render" / name;
  WriteText(path, text);
  return path.string();
}

constexpr const char* kSideBySide = R"(figure: snapshots
title: "LC³ and DLS"
size: [1280, 720]
supersampling: 1
times:
  - {t: 0.15, label: "(a) spike"}
  - 0.45
camera: {azimuth: -90, elevation: 20}
robots:
  - {run: tiny_ur10-lc3_robust, position: [-0.8, 0, 0], label: "LC³"}
  - {run: tiny_ur10-dls, position: [0.8, 0, 0], label: "DLS"}
)";

TEST(FigureFileTest, LoadsEveryKey) {
  const FigureSpec figure = LoadFigure(FigureFile("every.yaml", R"(figure: snapshots
title: T
batch: sub
size: [1600, 900]
supersampling: 3
panels_per_row: 1
times: [{t: 0.1, label: A}, 0.2]
camera: {eye: [3, 0, 1], target: [0, 0, 0.5], up: [0, 0, 1], fov: 30}
show: {targets: false, paths: false, ghosts: 2, ghost_spacing: 0.02}
robots:
  - run: r1
    robot: ur10
    position: [0, 1, 0]
    rpy: [0, 0, 1.5707963267948966]
    label: L
    chains: [{chain: arm, run: r2, label: C}]
)"));
  EXPECT_EQ(figure.kind, FigureSpec::Kind::kSnapshots);
  EXPECT_EQ(figure.batch, "sub");
  const SnapshotFigureSpec& s = figure.snapshots;
  EXPECT_EQ(s.width, 1600);
  EXPECT_EQ(s.supersampling, 3);
  ASSERT_EQ(s.times.size(), 2u);
  EXPECT_EQ(s.times[0].label, "A");
  EXPECT_EQ(s.times[1].origin.line, 7);
  ASSERT_TRUE(s.camera.fixed);
  EXPECT_EQ(s.show.ghosts, 2);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_NEAR((s.robots[0].X_WS * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 2, 0)).norm(), 0.0,
              1e-12);
  ASSERT_EQ(s.robots[0].chains.size(), 1u);
  EXPECT_EQ(s.robots[0].chains[0].run, "r2");

  const FigureSpec plot = LoadFigure(FigureFile("plot_every.yaml", R"(figure: plot
size: [1280, 720]
rows: [q, dq, dq_cmd]
time: [0, 0.3]
columns: [{run: a, chain: arm, label: X}, {run: b, chain: arm}]
)"));
  EXPECT_EQ(plot.kind, FigureSpec::Kind::kPlot);
  EXPECT_EQ(plot.plot.options.rows.size(), 3u);
  EXPECT_EQ(plot.plot.columns.size(), 2u);
}

TEST(FigureFileTest, BadFilesNameFileLineAndField) {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"figure: snapshots\ntimes: [0]\nrobots:\n  - {run: x, colour: red}\n",
       ":4: robots[0].colour: unknown key"},
      {"figure: snapshots\ntimes: [0]\nsize: [640, 360]\nrobots: [{run: x}]\n",
       ":3: size: expected at least 1280 × 720"},
      {"figure: snapshots\ntimes: [0, abc]\nrobots: [{run: x}]\n",
       ":2: times[1]: expected a number, got 'abc'"},
      {"figure: snapshots\ntimes: [0]\ncamera: {azimuth: 10, eye: [1, 2, 3]}\nrobots: [{run: x}]\n",
       ":3: camera: give either"},
      {"figure: snapshots\ntimes: [0]\n", "robots: missing"},
      {"figure: movie\n", ":1: figure: expected snapshots or plot, got 'movie'"},
      {"figure: plot\ncolumns: [{run: x, chain: arm}]\nrows: [q, ddq]\n",
       ":3: rows[1]: expected q, dq, dq_cmd, ddq_cmd_ratio, ddq_change_ratio, jerk_cmd, "
       "effort_ratio, pos_err or ori_err, got 'ddq'"},
      {"figure: plot\ncolumns: [{run: x}]\n", ":2: columns[0].chain: missing"},
  };
  for (size_t i = 0; i < std::size(cases); ++i) {
    const std::string file = FigureFile("bad" + std::to_string(i) + ".yaml", cases[i].text);
    const std::string message = ErrorOf([&] { LoadFigure(file); });
    EXPECT_NE(message.find(file), std::string::npos) << message;
    EXPECT_NE(message.find(cases[i].expected), std::string::npos)
        << "case " << i << ": " << message;
  }
}

TEST(FigureCommandTest, RendersAFigureFileWithTwoLabelledRobots) {
  const std::string figure = FigureFile("side_by_side.yaml", kSideBySide);
  const fs::path out = WorkDir() / "out" / "side_by_side.png";
  const auto result =
      RunLc3sim("render " + figure + " --runs " + Runs().string() + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("wrote " + out.string()), std::string::npos) << result.output;
  const Image image = render::DecodePng(out.string());
  EXPECT_GE(image.width, 2 * 1280);  // two panels side by side
  EXPECT_GE(image.height, 720);
  EXPECT_GT(DarkFraction(image), 0.001);  // labels and title
}

TEST(FigureCommandTest, RendersARunFolderAtGivenTimes) {
  const fs::path out = WorkDir() / "out" / "run_at.png";
  const auto result = RunLc3sim("render " + RunDir("dls") + " --at 0,0.2 -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("2 panels of 1280 × 720"), std::string::npos) << result.output;
  const Image image = render::DecodePng(out.string());
  EXPECT_GE(image.width, 2 * 1280);
}

TEST(FigureCommandTest, PlotsARunFolderAndAPlotFile) {
  const fs::path out = WorkDir() / "out" / "plot_run.png";
  auto result = RunLc3sim("plot " + RunDir("lc3_robust") + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  Image image = render::DecodePng(out.string());
  EXPECT_EQ(image.width, 1280);  // one chain: one column
  EXPECT_EQ(image.height, 1000);
  EXPECT_GT(DarkFraction(image), 0.003);

  const std::string figure = FigureFile("pair.yaml", R"(figure: plot
size: [1400, 900]
columns:
  - {run: tiny_ur10-dls, chain: arm, label: DLS}
  - {run: tiny_ur10-lc3_robust, chain: arm, label: "LC³"}
)");
  const fs::path pair = WorkDir() / "out" / "plot_pair.png";
  result = RunLc3sim("plot " + figure + " --runs " + Runs().string() + " -o " + pair.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  image = render::DecodePng(pair.string());
  EXPECT_EQ(image.width, 1400);
  EXPECT_EQ(image.height, 900);
  EXPECT_GT(DarkFraction(image), 0.003);
  // a batch folder given as a run says so, and what to pass instead
  result = RunLc3sim("plot " + Runs().string() + " -o " + (WorkDir() / "out" / "b.png").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(Runs().string() + ": a batch folder, not a run: pass one of its "),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("`plot DIR --compare METRIC` compares a metric across it"),
            std::string::npos)
      << result.output;
  // a chain the run does not have is named at the column's `chain` (it was named `run`)
  const std::string bad_chain = FigureFile("bad_chain.yaml", R"(figure: plot
columns:
  - {run: tiny_ur10-dls,
     chain: armm}
)");
  result = RunLc3sim("plot " + bad_chain + " --runs " + Runs().string() + " -o " +
                     (WorkDir() / "out" / "bad_chain.png").string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(bad_chain + ":4: columns[0].chain: run tiny_ur10-dls has no chain "
                                           "'armm' (it has arm)"),
            std::string::npos)
      << result.output;
}

TEST(FigureCommandTest, PlotsErrorRowsOverlaidAndComparesAMetricAcrossABatch) {
  const fs::path overlay = WorkDir() / "out" / "plot_overlay.png";
  auto result = RunLc3sim("plot " + RunDir("dls") + " " + RunDir("lc3_robust") +
                          " --overlay --rows pos_err,ori_err,ddq_cmd_ratio -o " + overlay.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  Image image = render::DecodePng(overlay.string());
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 320 + 3 * 300);
  // --time draws a window of the runs: another picture of the same size
  const fs::path window = WorkDir() / "out" / "plot_window.png";
  result = RunLc3sim("plot " + RunDir("dls") + " " + RunDir("lc3_robust") +
                     " --overlay --rows pos_err,ori_err,ddq_cmd_ratio --time 0,0.1 -o " +
                     window.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Image windowed = render::DecodePng(window.string());
  EXPECT_EQ(windowed.width, image.width);
  EXPECT_EQ(windowed.height, image.height);
  EXPECT_NE(windowed.rgba, image.rgba);
  const fs::path compare = WorkDir() / "out" / "compare.png";
  result = RunLc3sim("plot " + Runs().string() + " --compare path.max_deviation_m -o " +
                     compare.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  image = render::DecodePng(compare.string());
  EXPECT_GT(DarkFraction(image), 0.003);
  for (const std::string& bad : {"plot " + RunDir("dls") + " --rows q,bogus -o ",
                                 "plot " + Runs().string() + " --compare no_such_metric -o ",
                                 "plot " + RunDir("dls") + " --compare path.max_deviation_m -o "}) {
    const fs::path never = WorkDir() / "out" / "never_compare.png";
    result = RunLc3sim(bad + never.string());
    EXPECT_EQ(result.exit_code, 2) << bad << "\n" << result.output;
    EXPECT_FALSE(fs::exists(never)) << bad;
  }
}

TEST(FigureCommandTest, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = WorkDir() / "out" / "never.png";
  struct Case {
    std::string arguments;
    std::string expected;
  };
  std::string unknown_key = FigureFile("unknown_key.yaml", std::string(kSideBySide) + "zoom: 2\n");
  std::string late = FigureFile("late.yaml", R"(figure: snapshots
times: [0.1, 9]
robots: [{run: tiny_ur10-dls}]
)");
  std::string missing_run = FigureFile("missing_run.yaml", R"(figure: snapshots
times: [0.1]
robots:
  - {run: tiny_ur10-dls}
  - {run: tiny_ur10-lc3_paper}
)");
  const std::string runs = " --runs " + Runs().string();
  const Case cases[] = {
      {"render " + unknown_key + runs, unknown_key + ":12: zoom: unknown key"},
      {"render " + late + runs,
       late + ":2: times[1]: 9 s is outside the trace of run tiny_ur10-dls (0–0.499 s)"},
      {"render " + missing_run + runs, missing_run + ":5: robots[1].run: no run folder"},
      {"render " + RunDir("dls") + " --at 0.1,x", "--at: entry 1 is not a time"},
      {"render " + RunDir("dls") + " --at 2", "--at: 2 s is outside the trace"},
      {"render /no/such/run", "/no/such/run: no such figure file or run folder"},
      {"plot /no/such/run", "/no/such/run: no such figure file or run folder"},
      {"plot " + late + runs, "is a snapshot figure; make it with `lc3sim render`"},
      {"plot " + RunDir("dls") + " --time 0.4,0.1", "--time: expected T0,T1 [s] with T0 < T1"},
      {"plot " + RunDir("dls") + " --time 0.1", "--time: expected T0,T1 [s] with T0 < T1"},
      {"plot " + RunDir("dls") + " --time 0,x", "--time: entry 1 is not a time"},
  };
  for (const Case& c : cases) {
    const auto result = RunLc3sim(c.arguments + " -o " + out.string());
    EXPECT_EQ(result.exit_code, 2) << c.arguments << "\n" << result.output;
    EXPECT_NE(result.output.find(c.expected), std::string::npos) << c.arguments << "\n"
                                                                 << result.output;
    EXPECT_FALSE(fs::exists(out)) << c.arguments;
  }
}

// docs/figures.md: a snapshots file's `times` defaults to the first robot's run's start,
// middle and end, as `render RUN-DIR` without --at does (such a file was refused).
TEST(FigureCommandTest, ASnapshotFileWithoutTimesDrawsStartMiddleAndEnd) {
  const std::string figure = FigureFile("no_times.yaml", R"(figure: snapshots
supersampling: 1
robots: [{run: tiny_ur10-dls}]
)");
  EXPECT_TRUE(LoadFigure(figure).snapshots.times.empty());
  const fs::path out = WorkDir() / "out" / "no_times.png";
  const auto result =
      RunLc3sim("render " + figure + " --runs " + Runs().string() + " -o " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("3 panels of 1280 × 720"), std::string::npos) << result.output;
}

// A panel is labelled with the time of the trace row it draws (the nearest to the one
// asked for), and many panels wrap into rows of four rather than one row of 15 000 px.
TEST(FigureCommandTest, RenderLabelsTheRowDrawnAndWrapsManyPanels) {
  // 10 ms steps: --at 0.024 draws the row at 0.02 s, the same picture as --at 0.02
  const fs::path asked = WorkDir() / "out" / "at_0.024.png";
  const fs::path row = WorkDir() / "out" / "at_0.02.png";
  ASSERT_EQ(RunLc3sim("render " + RailRunDir() + " --at 0.024 -o " + asked.string()).exit_code, 0);
  ASSERT_EQ(RunLc3sim("render " + RailRunDir() + " --at 0.02 -o " + row.string()).exit_code, 0);
  EXPECT_EQ(render::DecodePng(asked.string()).rgba, render::DecodePng(row.string()).rgba);
  const fs::path many = WorkDir() / "out" / "six_panels.png";
  const auto result =
      RunLc3sim("render " + RunDir("dls") + " --at 0,0.1,0.2,0.3,0.4,0.45 -o " + many.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const Image image = render::DecodePng(many.string());
  EXPECT_GE(image.width, 4 * 1280);
  EXPECT_LT(image.width, 5 * 1280);
  EXPECT_GE(image.height, 2 * 720);
}

// --time beyond the run by more than a step draws the run in a corner of an empty axis:
// refused with the run's duration, as a range before its start is.
TEST(FigureCommandTest, ATimeRangeBeyondTheRunIsRefused) {
  const fs::path out = WorkDir() / "out" / "never_time.png";
  auto result = RunLc3sim("plot " + RunDir("dls") + " --time 0,100 -o " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("--time: 0–100 s is outside the trace of run tiny_ur10-dls "
                               "(0–0.499 s): the run lasted 0.5 s"),
            std::string::npos)
      << result.output;
  EXPECT_FALSE(fs::exists(out));
  // within a step of the end is the whole run
  result = RunLc3sim("plot " + RunDir("dls") + " --time 0,0.5 -o " + out.string());
  EXPECT_EQ(result.exit_code, 0) << result.output;
}

// --compare on a folder that is not there says so, not "expects one batch folder".
TEST(FigureCommandTest, CompareOnAMissingFolderSaysItDoesNotExist) {
  const fs::path out = WorkDir() / "out" / "never_compare_missing.png";
  const auto result = RunLc3sim("plot " + (WorkDir() / "no_such_batch").string() +
                                " --compare jerk_rms -o " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("no_such_batch: no such batch folder"), std::string::npos)
      << result.output;
}

TEST(FigureCommandTest, EveryCommandHasHelp) {
  for (const char* command : {"render --help", "plot --help"}) {
    const auto result = RunLc3sim(command);
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("-o,--output"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("--runs"), std::string::npos) << result.output;
  }
}

TEST(FigureCommandTest, BenchWritesTheBarChart) {
  const fs::path dir = WorkDir() / "bench";
  const auto result = RunLc3sim("bench --iterations 200 --states 16 -o " + dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("wrote " + (dir / "bench.png").string()), std::string::npos)
      << result.output;
  const Image image = render::DecodePng((dir / "bench.png").string());
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 720);
  EXPECT_GT(DarkFraction(image), 0.002);
  EXPECT_TRUE(fs::exists(dir / "bench.json"));
}

}  // namespace
}  // namespace lc3sim::figures
