#include "lc3sim/figures/run_data.h"

#include <algorithm>
#include <filesystem>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/utf8.h"
#include "lc3sim/json/reader.h"
#include "lc3sim/metrics/metrics_json.h"
#include "lc3sim/replay/replay.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/urdf/urdf.h"

namespace lc3sim::figures {
namespace {

namespace fs = std::filesystem;

// metrics.json `scenario_file_from_run` is the scenario file's path from the run folder;
// `scenario_file` is the path as given to `lc3sim run`, relative to the folder it ran in.
// Try the first, then the second from the current folder, then from each folder above the
// run folder (results/run/<id> sits in the project; metrics.json of earlier versions has
// no `scenario_file_from_run`).
std::string FindScenarioFile(const std::string& metrics_file, const std::string& run_dir,
                             const metrics::RunMetrics& metrics) {
  std::error_code error;
  const fs::path from_run = fs::path(run_dir) / metrics.scenario_file_from_run;
  if (!metrics.scenario_file_from_run.empty() && fs::is_regular_file(from_run, error))
    return from_run.lexically_normal().string();
  const std::string& recorded = metrics.scenario_file;
  const fs::path path(recorded);
  if (path.is_absolute()) {
    if (fs::is_regular_file(path, error)) return recorded;
  } else {
    if (fs::is_regular_file(path, error)) return recorded;
    for (fs::path folder = fs::absolute(run_dir, error); !folder.empty();
         folder = folder.parent_path()) {
      if (fs::is_regular_file(folder / path, error))
        return (folder / path).lexically_normal().string();
      if (folder == folder.parent_path()) break;
    }
  }
  // every place looked, the first being where scenario_file_from_run pointed: the path
  // that is wrong when a run folder was moved
  const std::string tried = metrics.scenario_file_from_run.empty()
                                ? "metrics.json has no scenario_file_from_run; "
                                : "scenario_file_from_run '" + metrics.scenario_file_from_run +
                                      "' points to " + from_run.lexically_normal().string() +
                                      ", which is not a file; ";
  throw InputError(metrics_file, json::FieldLine(metrics_file, "scenario_file"), "scenario_file",
                   "the scenario file of the run is not found (" + tried +
                       "then looked for scenario_file in the current folder and above the run "
                       "folder), got '" +
                       recorded + "'");
}

}  // namespace

int RunData::FindRobot(const std::string& name) const {
  const auto& robots_spec = spec.scenario.robots;
  if (name.empty() && robots_spec.size() == 1) return 0;
  std::string names;
  for (size_t r = 0; r < robots_spec.size(); ++r) {
    if (robots_spec[r].name == name) return static_cast<int>(r);
    names += (names.empty() ? "" : ", ") + robots_spec[r].name;
  }
  throw InputError(scenario_file, 0, "robots",
                   name.empty()
                       ? "run " + id + " has several robots (" + names + "); name one"
                       : "run " + id + " has no robot '" + name + "' (it has " + names + ")");
}

const RunChain& RunData::chain(const std::string& name) const {
  std::string names;
  for (const RunChain& c : chains) {
    if (c.spec->name == name) return c;
    names += (names.empty() ? "" : ", ") + c.spec->name;
  }
  throw InputError(metrics_file, json::FieldLine(metrics_file, "chains"), "chains",
                   "run " + id + " has no chain '" + name + "' (it has " + names + ")");
}

namespace {

// The chain `spec` of `run`: its model cut from the robot's, its metrics checked against
// the model's joints and the trace's columns (fail now, naming the column, rather than in
// the middle of a figure).
RunChain LoadChain(const RunData& run, const metrics::RunMetrics& metrics,
                   const scenario::ChainSpec& spec) {
  const std::string& file = run.metrics_file;
  const std::string field = "chains." + spec.name;
  const metrics::ChainMetrics* found = metrics.FindChain(spec.name);
  if (found == nullptr) throw InputError(file, json::FieldLine(file, "chains"), field, "missing");
  const scenario::Scenario& s = run.spec.scenario;
  int robot = -1;
  for (size_t r = 0; r < s.robots.size(); ++r) {
    if (s.robots[r].name == spec.robot) robot = static_cast<int>(r);
  }
  kinematics::ChainModel model =
      kinematics::MakeChain(run.robots[robot], spec.base_link, spec.tip_link);
  const metrics::ChainMetrics& m = *found;
  const size_t n = model.joints().size();
  if (m.joints.size() != n || m.q_min.size() != n || m.q_max.size() != n || m.dq_max.size() != n) {
    throw InputError(file, json::FieldLine(file, field + ".joints"), field + ".joints",
                     "expected " + std::to_string(n) + " joints with limits as in " +
                         run.scenario_file + ", got " + std::to_string(m.joints.size()));
  }
  for (size_t i = 0; i < n; ++i) {
    if (m.joints[i] != model.joints()[i].name) {
      const std::string joint = field + ".joints[" + std::to_string(i) + "]";
      throw InputError(file, json::FieldLine(file, joint), joint,
                       "expected '" + model.joints()[i].name + "' as in " + run.scenario_file +
                           ", got '" + m.joints[i] + "'");
    }
    for (const char* kind : {"q", "dq", "dq_cmd"})
      run.trace.Column(spec.name + "." + kind + "." + m.joints[i]);
  }
  for (const char* column : {"ee_x", "ee_y", "ee_z"}) run.trace.Column(spec.name + "." + column);
  return RunChain{&spec, robot, std::move(model), m};
}

// The scenario file found for a run must be the one it ran (the file may have changed since,
// or FindScenarioFile() may have found another file of that name, from the current folder,
// for a run folder that was moved): the trace's first tool position is the true state's,
// so the file's robot placement and kinematics at the trace's first (true) q must give it,
// to 1 mm (a trace written by hand may round; another placement is metres off).
void RequireScenarioOfTheTrace(const RunData& run) {
  if (run.trace.rows() == 0) return;
  for (const RunChain& chain : run.chains) {
    const kinematics::RobotModel& robot = run.robots.at(chain.robot);
    std::vector<double> q(robot.joints().size(), 0.0);
    for (const kinematics::ChainJoint& joint : chain.model.joints()) {
      const std::string name = chain.spec->name + ".q_true." + joint.name;
      const std::string column =
          run.trace.has_column(name) ? name : chain.spec->name + ".q." + joint.name;
      q.at(joint.urdf_joint) = run.trace.Column(column).front();
    }
    const Eigen::Vector3d computed =
        (run.spec.scenario.robots.at(chain.robot).X_W_root *
         kinematics::ComputeLinkPoses(robot, q).at(robot.FindLink(chain.spec->tip_link)))
            .translation();
    const std::string prefix = chain.spec->name + ".ee_";
    const Eigen::Vector3d traced(run.trace.Column(prefix + "x").front(),
                                 run.trace.Column(prefix + "y").front(),
                                 run.trace.Column(prefix + "z").front());
    const double apart = (computed - traced).norm();
    if (apart <= 1e-3) continue;
    throw InputError(run.metrics_file, json::FieldLine(run.metrics_file, "scenario_file"),
                     "scenario_file",
                     run.scenario_file + " does not describe run " + run.id + ": its chain '" +
                         chain.spec->name + "' puts the tool " + std::to_string(apart) +
                         " m from where the trace has it at its first row (the file changed "
                         "since the run, or another file of that name was found: a run "
                         "folder that was moved is looked up by its relative scenario_file, "
                         "from the current folder first; start from the folder the batch ran "
                         "in)");
  }
}

}  // namespace

std::string FailedNote(const RunData& run) {
  if (!run.failed) return "";
  constexpr size_t kShort = 60;  // characters of the reason a title has room for
  std::string why = run.failure.empty() ? "no reason recorded" : run.failure;
  if (Utf8Length(why) > kShort) why = Utf8Prefix(why, kShort - 1) + "\u2026";
  return " (failed: " + why + ")";
}

std::unique_ptr<RunData> LoadRun(const std::string& run_dir) {
  std::error_code error;
  if (!fs::is_directory(run_dir, error)) {
    throw InputError(run_dir, 0, "", "no such run folder (run `lc3sim run … -o DIR` first)");
  }
  auto run = std::make_unique<RunData>();
  run->dir = run_dir;
  run->metrics_file = (fs::path(run_dir) / "metrics.json").string();
  const std::string& file = run->metrics_file;
  if (!fs::exists(file, error)) {
    std::vector<std::string> runs;  // a batch folder: its run folders, to name a few
    for (const auto& entry : fs::directory_iterator(run_dir, error)) {
      if (fs::exists(entry.path() / "metrics.json", error))
        runs.push_back(entry.path().filename().string());
    }
    if (runs.empty())
      throw InputError(file, 0, "", "cannot open (is this a run folder of `lc3sim run`?)");
    std::sort(runs.begin(), runs.end());
    std::string shown;
    for (size_t i = 0; i < runs.size() && i < 3; ++i) shown += (i ? ", " : "") + runs[i];
    throw InputError(run_dir, 0, "",
                     "a batch folder, not a run: pass one of its " + std::to_string(runs.size()) +
                         " run folders (" + shown + (runs.size() > 3 ? ", \u2026" : "") +
                         "); `plot DIR --compare METRIC` compares a metric across it");
  }
  const metrics::RunMetrics metrics = metrics::ReadMetricsJson(file);
  run->id = metrics.run;
  run->failed = metrics.failed;
  run->failure = metrics.failure;
  run->engine = metrics.engine;
  run->scenario_file = FindScenarioFile(file, run_dir, metrics);

  // the run as its scenario file expands it; a replay's recorded commands (README,
  // "Replaying a robot log") have the robots and chains of the scenario's first run
  const bool recorded = metrics.variant == replay::kRecordedVariant;
  bool found = false;
  for (scenario::RunSpec& spec : scenario::LoadRuns(run->scenario_file)) {
    if (spec.id == run->id || recorded) {
      run->spec = std::move(spec);
      found = true;
      break;
    }
  }
  if (!found) {
    throw InputError(file, json::FieldLine(file, "run"), "run",
                     "scenario file " + run->scenario_file +
                         " no longer expands to this run, got '" + run->id + "'");
  }
  for (const scenario::RobotSpec& robot : run->spec.scenario.robots) {
    run->robots.push_back(urdf::LoadUrdf(scenario::ResolveUrdfPath(robot.model)));
  }
  run->trace = Trace::Load((fs::path(run_dir) / "trace.csv").string());
  // lc3sim writes a trace whole or not at all; a copy cut at a line end would be drawn as a
  // run that stopped early
  if (static_cast<std::int64_t>(run->trace.rows()) != metrics.steps) {
    throw InputError(run->trace.file(), static_cast<int>(run->trace.rows()) + 1, "",
                     "the trace has " + std::to_string(run->trace.rows()) + " rows, and " + file +
                         " says the run recorded " + std::to_string(metrics.steps) +
                         " steps: the trace was cut short (a partial copy?); copy it again, or "
                         "run again");
  }
  for (const scenario::ChainSpec& spec : run->spec.scenario.chains)
    run->chains.push_back(LoadChain(*run, metrics, spec));
  RequireScenarioOfTheTrace(*run);
  return run;
}

void SetChainJointPositions(const RunData& run, const RunChain& chain, size_t row,
                            std::vector<double>& q) {
  const std::string prefix = chain.spec->name + ".q.";
  for (const kinematics::ChainJoint& joint : chain.model.joints()) {
    q.at(joint.urdf_joint) = run.trace.Column(prefix + joint.name).at(row);
  }
}

std::vector<double> RobotJointPositions(const RunData& run, int robot, size_t row) {
  std::vector<double> q(run.robots.at(robot).joints().size(), 0.0);
  for (const RunChain& chain : run.chains) {
    if (chain.robot == robot) SetChainJointPositions(run, chain, row, q);
  }
  return q;
}

std::vector<Eigen::Isometry3d> TargetPoses(const RunData& run, const RunChain& chain) {
  const scenario::ChainSpec& spec = *chain.spec;
  if (spec.circle) return {};
  const kinematics::RobotModel& robot = run.robots.at(chain.robot);
  // start pose of the tip, from the start state the runner sets
  std::vector<double> q(robot.joints().size(), 0.0);
  for (size_t i = 0; i < chain.model.joints().size() && i < spec.start_q.size(); ++i) {
    q[chain.model.joints()[i].urdf_joint] = spec.start_q[i];
  }
  const int tip = robot.FindLink(spec.tip_link);
  const Eigen::Isometry3d X_WE0 = run.spec.scenario.robots.at(chain.robot).X_W_root *
                                  kinematics::ComputeLinkPoses(robot, q).at(tip);
  std::vector<scenario::Target> targets = spec.targets;
  if (targets.empty()) targets.push_back(scenario::Target{});  // the start pose is held
  std::vector<Eigen::Isometry3d> poses;
  for (const scenario::Target& target : targets)
    poses.push_back(scenario::TargetPose(target, X_WE0));
  return poses;
}

}  // namespace lc3sim::figures
