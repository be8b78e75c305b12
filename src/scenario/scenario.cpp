// Scenario loading: YAML → validated Scenario → RunSpecs (docs/scenarios.md). Everything that can
// be wrong with a scenario is found here, before any run starts.
#include "lc3sim/scenario/scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <string_view>

#include "lc3sim/common/input_error.h"
#include "lc3sim/common/input_file.h"
#include "lc3sim/common/safe_name.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/sim/body_tree.h"
#include "lc3sim/urdf/urdf.h"
#include "scenario/yaml_reader.h"

namespace lc3sim::scenario {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxRunsPerFile = 100000;
// Limits that keep a small file from exhausting the machine (README, "What lc3sim
// guarantees"): a run records every step in memory (runner::RunRecord), so steps times
// the values recorded per step is bounded (5e7 doubles: 400 MB).
constexpr long long kMaxSteps = 10000000;
constexpr double kMaxRecordedValues = 5e7;
constexpr size_t kMaxRobots = 64;
constexpr size_t kMaxChains = 64;

// A number for a message, to 6 digits.
std::string Brief(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

Eigen::Vector3d Vector3(const YamlReader& reader, const YAML::Node& node,
                        const std::string& field) {
  const std::vector<double> v = reader.Numbers(node, field, 3);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

double Positive(const YamlReader& reader, const YAML::Node& node, const std::string& field) {
  const double value = reader.Number(node, field);
  if (!(value > 0.0)) reader.Fail(node, field, "must be > 0, got " + node.Scalar());
  return value;
}

double NonNegative(const YamlReader& reader, const YAML::Node& node, const std::string& field) {
  const double value = reader.Number(node, field);
  if (value < 0.0) reader.Fail(node, field, "must be ≥ 0, got " + node.Scalar());
  return value;
}

// `node` as the one of `values` whose name (name_of(value)) it spells; an error listing
// every name otherwise.
template <typename Value, typename NameOf>
Value ChooseByName(const YamlReader& reader, const YAML::Node& node, const std::string& field,
                   std::initializer_list<Value> values, NameOf name_of) {
  const std::string value = reader.String(node, field);
  std::string list;
  for (const Value& candidate : values) {
    const std::string_view name = name_of(candidate);
    if (value == name) return candidate;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  reader.Fail(node, field, "expected one of " + list + ", got '" + value + "'");
}

std::string Choice(const YamlReader& reader, const YAML::Node& node, const std::string& field,
                   std::initializer_list<const char*> choices) {
  return ChooseByName(reader, node, field, choices,
                      [](const char* choice) { return std::string_view(choice); });
}

// `node` as one of the controller library's `values`, each spelt as its ToString() says
// (so a name is written once, where the library reports it too).
template <typename Enum>
Enum ChooseEnum(const YamlReader& reader, const YAML::Node& node, const std::string& field,
                std::initializer_list<Enum> values) {
  return ChooseByName(reader, node, field, values, [](Enum value) { return ToString(value); });
}

// A per-joint list, or one number for every joint.
std::vector<double> JointValues(const YamlReader& reader, const YAML::Node& node,
                                const std::string& field, int n) {
  if (node.IsScalar()) return std::vector<double>(n, reader.Number(node, field));
  return reader.Numbers(node, field, n);
}

std::string Name(const YamlReader& reader, const YAML::Node& node, const std::string& field) {
  const std::string name = reader.String(node, field);
  if (!IsSafeName(name))
    reader.Fail(node, field, std::string(SafeNameRule()) + ", got '" + name + "'");
  return name;
}

SimSpec ParseSim(const YamlReader& reader, const YAML::Node& node) {
  SimSpec sim;
  if (!node) return sim;
  reader.AllowKeys(node, "sim",
                   {"engine", "dt", "duration", "seed", "noise", "delay_steps", "abort_joint_speed",
                    "gravity", "faults"});
  if (node["engine"]) {
    sim.engine = Choice(reader, node["engine"], "sim.engine", {"bullet", "kinematic"}) == "bullet"
                     ? sim::EngineKind::kBullet
                     : sim::EngineKind::kKinematic;
  }
  if (node["dt"]) {
    sim.dt = Positive(reader, node["dt"], "sim.dt");
    if (sim.dt > kMaxDt)
      reader.Fail(node["dt"], "sim.dt", "must be ≤ 0.1 s, got " + node["dt"].Scalar());
  }
  if (node["duration"]) sim.duration = Positive(reader, node["duration"], "sim.duration");
  const YAML::Node duration = node["duration"] ? node["duration"] : node;
  if (sim.duration < sim.dt * (1.0 - 1e-9)) {
    reader.Fail(duration, "sim.duration",
                "shorter than one control step (sim.dt = " + Brief(sim.dt) + " s)");
  }
  if (sim.duration / sim.dt > static_cast<double>(kMaxSteps)) {
    reader.Fail(duration, "sim.duration",
                "more than " + std::to_string(kMaxSteps) + " control steps (duration / dt)");
  }
  if (node["seed"]) {
    const long long seed = reader.Integer(node["seed"], "sim.seed");
    if (seed < 0 || seed > 0xffffffffLL)
      reader.Fail(node["seed"], "sim.seed", "must be in [0, 2³²), got " + node["seed"].Scalar());
    sim.seed = static_cast<unsigned>(seed);
  }
  if (const YAML::Node noise = node["noise"]) {
    reader.AllowKeys(noise, "sim.noise", {"q", "dq"});
    if (noise["q"]) sim.q_noise = NonNegative(reader, noise["q"], "sim.noise.q");
    if (noise["dq"]) sim.dq_noise = NonNegative(reader, noise["dq"], "sim.noise.dq");
  }
  if (node["delay_steps"]) {
    const long long delay = reader.Integer(node["delay_steps"], "sim.delay_steps");
    if (delay < 0 || delay > 1)
      reader.Fail(node["delay_steps"], "sim.delay_steps",
                  "must be 0 or 1, got " + node["delay_steps"].Scalar());
    sim.delay_steps = static_cast<int>(delay);
  }
  if (node["abort_joint_speed"])
    sim.abort_joint_speed = Positive(reader, node["abort_joint_speed"], "sim.abort_joint_speed");
  if (node["gravity"]) sim.gravity = reader.Bool(node["gravity"], "sim.gravity");
  if (const YAML::Node faults = node["faults"]) {
    reader.RequireSequence(faults, "sim.faults");
    for (size_t i = 0; i < faults.size(); ++i) {
      const std::string field = Index("sim.faults", i);
      reader.AllowKeys(faults[i], field, {"at", "duration", "joint", "kind", "robot"});
      MeasurementFault fault;
      for (const char* key : {"at", "duration", "joint"}) {
        if (!faults[i][key]) reader.Fail(faults[i], Join(field, key), "missing");
      }
      fault.at = NonNegative(reader, faults[i]["at"], Join(field, "at"));
      fault.duration = Positive(reader, faults[i]["duration"], Join(field, "duration"));
      fault.joint = reader.String(faults[i]["joint"], Join(field, "joint"));
      if (faults[i]["robot"])
        fault.robot_name = reader.String(faults[i]["robot"], Join(field, "robot"));
      if (faults[i]["kind"])
        fault.infinite =
            Choice(reader, faults[i]["kind"], Join(field, "kind"), {"nan", "inf"}) == "inf";
      sim.faults.push_back(fault);
    }
  }
  return sim;
}

std::vector<ControllerSpec> DefaultControllers() {
  ControllerSpec robust{
      "lc3_robust", ControllerSpec::Type::kLc3, control::Lc3Parameters::Robust(), {}};
  ControllerSpec paper{
      "lc3_paper", ControllerSpec::Type::kLc3, control::Lc3Parameters::Paper(), {}};
  ControllerSpec dls{"dls", ControllerSpec::Type::kDls, control::Lc3Parameters::Paper(), {}};
  return {robust, paper, dls};
}

// `controllers[i].nullspace`: damped or exact, `fallback` when absent.
control::NullspaceProjector ParseNullspace(const YamlReader& reader, const YAML::Node& c,
                                           const std::string& field,
                                           control::NullspaceProjector fallback) {
  if (!c["nullspace"]) return fallback;
  return ChooseEnum(reader, c["nullspace"], Join(field, "nullspace"),
                    {control::NullspaceProjector::kDamped, control::NullspaceProjector::kExact});
}

// `controllers[i].velocity_*` of an LC³ controller (docs/controllers.md, "Velocity source").
void ParseVelocitySource(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                         control::Lc3Parameters& lc3) {
  if (c["velocity_source"]) {
    lc3.velocity_source =
        ChooseEnum(reader, c["velocity_source"], Join(field, "velocity_source"),
                   {control::VelocitySource::kMeasured, control::VelocitySource::kCommanded,
                    control::VelocitySource::kFiltered});
  }
  if (c["velocity_tolerance"]) {
    lc3.velocity_tolerance =
        Positive(reader, c["velocity_tolerance"], Join(field, "velocity_tolerance"));
  }
  if (const YAML::Node gain = c["velocity_filter_gain"]) {
    const std::string f = Join(field, "velocity_filter_gain");
    lc3.velocity_filter_gain = Positive(reader, gain, f);
    if (lc3.velocity_filter_gain > 1.0)
      reader.Fail(gain, f, "must be in (0, 1], got " + gain.Scalar());
  }
  // Each tuning belongs to one source: given with another, it would be ignored silently.
  const char* source = control::ToString(lc3.velocity_source);
  if (c["velocity_tolerance"] && lc3.velocity_source != control::VelocitySource::kCommanded) {
    reader.Fail(c["velocity_tolerance"], Join(field, "velocity_tolerance"),
                std::string("has no effect with velocity_source: ") + source +
                    " (it bounds how far velocity_source: commanded trusts the previous "
                    "command)");
  }
  if (c["velocity_filter_gain"] && lc3.velocity_source != control::VelocitySource::kFiltered) {
    reader.Fail(c["velocity_filter_gain"], Join(field, "velocity_filter_gain"),
                std::string("has no effect with velocity_source: ") + source +
                    " (it is the α of velocity_source: filtered)");
  }
}

// The options of an LC³ controller: its mode's parameters with the keys given overriding.
control::Lc3Parameters ParseLc3(const YamlReader& reader, const YAML::Node& c,
                                const std::string& field) {
  const bool paper =
      c["mode"] && Choice(reader, c["mode"], Join(field, "mode"), {"paper", "robust"}) == "paper";
  control::Lc3Parameters lc3 =
      paper ? control::Lc3Parameters::Paper() : control::Lc3Parameters::Robust();
  if (c["recovery"]) lc3.recovery = reader.Bool(c["recovery"], Join(field, "recovery"));
  if (c["viability"]) lc3.viability = reader.Bool(c["viability"], Join(field, "viability"));
  if (c["jerk_limit"]) lc3.jerk_limit = reader.Bool(c["jerk_limit"], Join(field, "jerk_limit"));
  if (c["objective"]) {
    lc3.objective =
        ChooseEnum(reader, c["objective"], Join(field, "objective"),
                   {control::Lc3Objective::kAligned, control::Lc3Objective::kBox,
                    control::Lc3Objective::kDirection, control::Lc3Objective::kLinearFirst});
  }
  if (c["k_max"]) lc3.k_max = NonNegative(reader, c["k_max"], Join(field, "k_max"));
  if (c["nullspace_weight"])
    lc3.nullspace_weight =
        NonNegative(reader, c["nullspace_weight"], Join(field, "nullspace_weight"));
  if (c["lp_backend"]) {
    lc3.lp_backend = Choice(reader, c["lp_backend"], Join(field, "lp_backend"),
                            {"lpsolve", "simplex"}) == "lpsolve"
                         ? control::LpBackend::kLpSolve
                         : control::LpBackend::kSimplex;
    if (!control::HasLpBackend(lc3.lp_backend)) {  // lc3sim::lpsolve not registered
      reader.Fail(c["lp_backend"], Join(field, "lp_backend"),
                  "this build has no lp_solve backend (lc3sim::lpsolve), got 'lpsolve'");
    }
  }
  lc3.nullspace = ParseNullspace(reader, c, field, lc3.nullspace);
  ParseVelocitySource(reader, c, field, lc3);
  if (lc3.jerk_limit && !lc3.recovery) {
    reader.Fail(c["jerk_limit"], Join(field, "jerk_limit"),
                "needs recovery: true (the jerk bound gives way through recovery)");
  }
  return lc3;
}

// `controllers[i]`; `earlier` are the ones before it (names must differ).
ControllerSpec ParseController(const YamlReader& reader, const YAML::Node& c,
                               const std::string& field,
                               const std::vector<ControllerSpec>& earlier) {
  reader.AllowKeys(c, field,
                   {"name", "type", "mode", "recovery", "viability", "objective", "k_max",
                    "nullspace_weight", "lp_backend", "nullspace_gain", "nullspace",
                    "velocity_source", "velocity_tolerance", "velocity_filter_gain", "jerk_limit"});
  ControllerSpec spec;
  spec.line = YamlReader::Line(c);
  if (!c["name"]) reader.Fail(c, Join(field, "name"), "missing");
  spec.name = Name(reader, c["name"], Join(field, "name"));
  for (const ControllerSpec& other : earlier) {
    if (other.name == spec.name)
      reader.Fail(c["name"], Join(field, "name"), "duplicate controller name '" + spec.name + "'");
  }
  if (!c["type"]) reader.Fail(c, Join(field, "type"), "missing (lc3 or dls)");
  const bool lc3 = Choice(reader, c["type"], Join(field, "type"), {"lc3", "dls"}) == "lc3";
  spec.type = lc3 ? ControllerSpec::Type::kLc3 : ControllerSpec::Type::kDls;
  auto only = [&](const char* key, bool allowed) {
    if (c[key] && !allowed)
      reader.Fail(c[key], Join(field, key),
                  std::string("not an option of a ") + (lc3 ? "lc3" : "dls") + " controller");
  };
  for (const char* key :
       {"mode", "recovery", "viability", "objective", "k_max", "nullspace_weight", "lp_backend",
        "velocity_source", "velocity_tolerance", "velocity_filter_gain", "jerk_limit"}) {
    only(key, lc3);
  }
  only("nullspace_gain", !lc3);
  if (lc3) {
    spec.lc3 = ParseLc3(reader, c, field);
  } else {
    if (c["nullspace_gain"])
      spec.dls.nullspace_gain =
          NonNegative(reader, c["nullspace_gain"], Join(field, "nullspace_gain"));
    spec.dls.nullspace = ParseNullspace(reader, c, field, spec.dls.nullspace);
  }
  return spec;
}

std::vector<ControllerSpec> ParseControllers(const YamlReader& reader, const YAML::Node& node) {
  if (!node) return DefaultControllers();
  reader.RequireSequence(node, "controllers");
  if (node.size() == 0) reader.Fail(node, "controllers", "expected at least one controller");
  std::vector<ControllerSpec> controllers;
  for (size_t i = 0; i < node.size(); ++i) {
    controllers.push_back(ParseController(reader, node[i], Index("controllers", i), controllers));
  }
  return controllers;
}

control::TaskParameters ParseTaskParameters(const YamlReader& reader, const YAML::Node& node,
                                            const std::string& field, double dt) {
  control::TaskParameters task;
  task.dt = dt;
  if (!node) return task;
  reader.AllowKeys(
      node, field,
      {"axes", "gains", "pose_error", "pseudo_inverse", "damping", "singular_threshold"});
  if (node["axes"]) {
    task.axes = ChooseEnum(reader, node["axes"], Join(field, "axes"),
                           {control::TaskAxes::kPose, control::TaskAxes::kPosition});
  }
  if (const YAML::Node gains = node["gains"]) {
    const std::string f = Join(field, "gains");
    if (gains.IsScalar()) {
      task.gains.setConstant(NonNegative(reader, gains, f));
    } else {
      const std::vector<double> g = reader.Numbers(gains, f, 6);
      for (int i = 0; i < 6; ++i) {
        if (g[i] < 0) reader.Fail(gains[i], Index(f, i), "must be ≥ 0, got " + gains[i].Scalar());
        task.gains[i] = g[i];
      }
    }
  }
  if (node["pose_error"]) {
    task.pose_error =
        ChooseEnum(reader, node["pose_error"], Join(field, "pose_error"),
                   {control::PoseErrorKind::kDualQuaternionLog, control::PoseErrorKind::kSplit});
  }
  if (node["pseudo_inverse"]) {
    task.pseudo_inverse =
        ChooseEnum(reader, node["pseudo_inverse"], Join(field, "pseudo_inverse"),
                   {control::PseudoInverseMethod::kLu, control::PseudoInverseMethod::kSvd});
  }
  if (node["damping"]) task.damping = Positive(reader, node["damping"], Join(field, "damping"));
  if (node["singular_threshold"])
    task.singular_threshold =
        Positive(reader, node["singular_threshold"], Join(field, "singular_threshold"));
  return task;
}

// Robot models by URDF path, loaded once per process: a sweep parses its scenario for
// every point, and a batch names the same robots in many files. Files do not change
// while lc3sim runs. Failures are not cached, so each bad file reports its own error.
struct CachedRobot {
  std::shared_ptr<const kinematics::RobotModel> model;
  bool checked_for_dynamics = false;
};
struct ModelCache {
  std::mutex mutex;
  std::map<std::string, CachedRobot> robots;
};

ModelCache& SharedModelCache() {
  static ModelCache cache;
  return cache;
}

std::shared_ptr<const kinematics::RobotModel> CachedModel(const std::string& urdf_path,
                                                          bool dynamics) {
  ModelCache& cache = SharedModelCache();
  CachedRobot robot;
  {
    std::lock_guard<std::mutex> lock(cache.mutex);
    if (const auto found = cache.robots.find(urdf_path); found != cache.robots.end())
      robot = found->second;
  }
  if (!robot.model)
    robot.model = std::make_shared<const kinematics::RobotModel>(urdf::LoadUrdf(urdf_path));
  // Dynamics needs positive mass on every moving body: say so now, not mid-batch.
  if (dynamics && !robot.checked_for_dynamics) {
    sim::ValidateForDynamics(*robot.model, sim::BuildBodyTree(*robot.model));
    robot.checked_for_dynamics = true;
  }
  std::lock_guard<std::mutex> lock(cache.mutex);
  CachedRobot& stored = cache.robots[urdf_path];
  if (!stored.model) stored.model = robot.model;
  stored.checked_for_dynamics |= robot.checked_for_dynamics;
  return stored.model;
}

using ModelsByRobot = std::map<std::string, std::shared_ptr<const kinematics::RobotModel>>;

// `robots[i]`: the instance, its model resolved (built-in, or a URDF beside the scenario)
// and loaded through the cache.
RobotSpec ParseRobot(const YamlReader& reader, const YAML::Node& r, const std::string& field,
                     const Scenario& scenario) {
  reader.AllowKeys(r, field, {"name", "model", "position", "rpy", "limits_file"});
  RobotSpec robot;
  robot.line = YamlReader::Line(r);
  if (!r["model"])
    reader.Fail(r, Join(field, "model"), "missing (" + BuiltinRobotNames() + " or a URDF path)");
  const std::string model = reader.String(r["model"], Join(field, "model"));
  robot.name = r["name"] ? Name(reader, r["name"], Join(field, "name")) : model;
  for (const RobotSpec& other : scenario.robots) {
    if (other.name == robot.name)
      reader.Fail(r, Join(field, "name"), "duplicate robot name '" + robot.name + "'");
  }
  const std::vector<std::string> builtins = BuiltinRobots();
  const bool builtin = std::find(builtins.begin(), builtins.end(), model) != builtins.end();
  const fs::path folder = fs::path(reader.file()).parent_path();
  robot.model = builtin || fs::path(model).is_absolute() ? model : (folder / model).string();
  if (!builtin && !fs::exists(robot.model)) {
    reader.Fail(r["model"], Join(field, "model"),
                "unknown robot: not a built-in (" + BuiltinRobotNames() +
                    ") and no such URDF file, got '" + model + "'");
  }
  if (const YAML::Node limits_file = r["limits_file"]) {
    const std::string name = reader.String(limits_file, Join(field, "limits_file"));
    robot.limits_file = fs::path(name).is_absolute() ? name : (folder / name).string();
    std::error_code error;
    if (!fs::is_regular_file(robot.limits_file, error))
      reader.Fail(limits_file, Join(field, "limits_file"), "no such file, got '" + name + "'");
  }
  if (r["position"])
    robot.X_W_root.translation() = Vector3(reader, r["position"], Join(field, "position"));
  if (r["rpy"])
    robot.X_W_root.linear() = RollPitchYaw(Vector3(reader, r["rpy"], Join(field, "rpy")));
  try {
    robot.robot_model =
        CachedModel(ResolveUrdfPath(robot.model), scenario.sim.engine == sim::EngineKind::kBullet);
  } catch (const InputError& error) {
    reader.Fail(r["model"], Join(field, "model"),
                std::string("cannot load the robot: ") + error.what());
  } catch (const std::invalid_argument& error) {
    // a body without mass or inertia: the two ways on (README, "Bring your own robot")
    const bool massless = std::string(error.what()).find(".inertial.") != std::string::npos;
    reader.Fail(r["model"], Join(field, "model"),
                std::string("cannot simulate the robot: ") + error.what() +
                    (massless ? "; add an <inertial> (mass > 0, positive definite inertia) to "
                                "that link, or run the robot as it is with sim.engine: "
                                "kinematic, which integrates the commanded velocities and "
                                "needs no masses"
                              : ""));
  }
  const std::string limits = LimitsFileOf(robot);
  try {
    if (!limits.empty()) robot.warnings = CheckLimitsFileJoints(limits, *robot.robot_model);
  } catch (const InputError& error) {
    // said where the scenario names the robot, so that `validate FOLDER` tells which
    // scenario file the broken limits file breaks
    const char* key = r["limits_file"] ? "limits_file" : "model";
    reader.Fail(r[key], Join(field, key), std::string("its limits file: ") + error.what());
  }
  return robot;
}

// The robot a measurement fault is on: the one it names, else the only one with its joint.
// Two robots with the joint (two of one model) must be told apart: the fault hit both.
void ResolveFaultRobot(const YamlReader& reader, const YAML::Node& node, const std::string& field,
                       const Scenario& scenario, MeasurementFault& fault) {
  std::string having;
  for (size_t r = 0; r < scenario.robots.size(); ++r) {
    const RobotSpec& robot = scenario.robots[r];
    if (!fault.robot_name.empty() && robot.name != fault.robot_name) continue;
    const int joint = robot.robot_model->FindJoint(fault.joint);
    if (joint < 0) continue;
    having += (having.empty() ? "" : " and ") + robot.name;
    if (fault.robot >= 0) {
      reader.Fail(node["joint"], Join(field, "joint"),
                  "robots " + having + " both have a joint '" + fault.joint + "': say which with " +
                      Join(field, "robot"));
    }
    fault.robot = static_cast<int>(r);
    fault.joint_index = joint;
  }
  if (fault.robot >= 0) return;
  if (!fault.robot_name.empty() &&
      std::none_of(scenario.robots.begin(), scenario.robots.end(),
                   [&](const RobotSpec& r) { return r.name == fault.robot_name; })) {
    reader.Fail(node["robot"], Join(field, "robot"), "no robot named '" + fault.robot_name + "'");
  }
  const std::string who =
      fault.robot_name.empty() ? "no robot has a" : "robot '" + fault.robot_name + "' has no";
  reader.Fail(node["joint"], Join(field, "joint"), who + " joint '" + fault.joint + "'");
}

void ParseRobots(const YamlReader& reader, const YAML::Node& root, Scenario& scenario) {
  const YAML::Node robots = root["robots"];
  if (!robots) reader.Fail(root, "robots", "missing: a scenario needs at least one robot");
  reader.RequireSequence(robots, "robots");
  if (robots.size() == 0) reader.Fail(robots, "robots", "expected at least one robot");
  if (robots.size() > kMaxRobots) {
    reader.Fail(robots, "robots",
                "more than " + std::to_string(kMaxRobots) + " robots, got " +
                    std::to_string(robots.size()));
  }
  for (size_t i = 0; i < robots.size(); ++i) {
    scenario.robots.push_back(ParseRobot(reader, robots[i], Index("robots", i), scenario));
  }
  for (size_t i = 0; i < scenario.sim.faults.size(); ++i)
    ResolveFaultRobot(reader, root["sim"]["faults"][i], Index("sim.faults", i), scenario,
                      scenario.sim.faults[i]);
}

// A warning `file:line: chains[i].task.KEY: why` where the chain's task gives KEY, which
// another of its settings makes ineffective.
void WarnIfTaskKeyGiven(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                        const std::string& key, const std::string& why,
                        std::vector<std::string>& warnings) {
  if (!c["task"]) return;  // (a default YAML::Node() is a defined null: it tests true)
  const YAML::Node given = c["task"][key];
  if (!given) return;
  warnings.push_back(
      InputError(reader.file(), YamlReader::Line(given), Join(field, "task." + key), why).what());
}

// Each chain's controller commands every joint of its chain, so a joint in two chains of one
// robot (a moving torso under both arms) would get two commands a step, one overwriting the
// other: the first chain's controller then acts on a state it did not command.
void FailOnSharedJoint(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                       const Scenario& scenario, const std::string& robot,
                       const kinematics::ChainModel& model) {
  for (const ChainSpec& other : scenario.chains) {
    if (other.robot != robot || !other.chain_model) continue;
    for (const kinematics::ChainJoint& joint : model.joints()) {
      for (const kinematics::ChainJoint& taken : other.chain_model->joints()) {
        if (joint.name != taken.name) continue;
        reader.Fail(c["tip_link"], Join(field, "tip_link"),
                    "joint '" + joint.name + "' is also in chain '" + other.name +
                        "': two chains cannot share a moving joint (each chain's controller "
                        "commands all of its joints); give the shared joints to one chain only");
      }
    }
  }
}

// trace.csv names a column after each joint of a chain (`<chain>.q.<joint>`), unquoted as
// lc3sim's and Python's readers read it: a ',' or a line break in a joint's name would
// shift every column after it (URDF allows any name).
std::string JointNameForCsvProblem(const RobotSpec& robot, const kinematics::ChainModel& model) {
  for (const kinematics::ChainJoint& joint : model.joints()) {
    const size_t bad = joint.name.find_first_of(",\"\r\n");
    if (bad == std::string::npos) continue;
    const int line = robot.robot_model->joints().at(joint.urdf_joint).line;
    return "joint '" + joint.name + "' (" + robot.model +
           (line > 0 ? ":" + std::to_string(line) : "") + ") has " +
           (joint.name[bad] == ','   ? "a ','"
            : joint.name[bad] == '"' ? "a '\"'"
                                     : "a line break") +
           " in its name, which a trace.csv column cannot carry; rename it in the URDF";
  }
  return "";
}

// The chain's name, robot, base and tip, cut from the robot's model.
kinematics::ChainModel ParseChainIdentity(const YamlReader& reader, const YAML::Node& c,
                                          const std::string& field, const Scenario& scenario,
                                          ChainSpec& chain) {
  if (!c["name"]) reader.Fail(c, Join(field, "name"), "missing");
  chain.name = Name(reader, c["name"], Join(field, "name"));
  for (const ChainSpec& other : scenario.chains) {
    if (other.name == chain.name)
      reader.Fail(c["name"], Join(field, "name"), "duplicate chain name '" + chain.name + "'");
  }
  if (c["robot"]) {
    chain.robot = reader.String(c["robot"], Join(field, "robot"));
  } else if (scenario.robots.size() == 1) {
    chain.robot = scenario.robots[0].name;
  } else {
    reader.Fail(c, Join(field, "robot"), "missing (the scenario has several robots)");
  }
  const auto robot = std::find_if(scenario.robots.begin(), scenario.robots.end(),
                                  [&](const RobotSpec& r) { return r.name == chain.robot; });
  if (robot == scenario.robots.end())
    reader.Fail(c["robot"], Join(field, "robot"), "no robot named '" + chain.robot + "' in robots");
  for (const char* key : {"base_link", "tip_link"}) {
    if (!c[key]) reader.Fail(c, Join(field, key), "missing");
  }
  chain.base_link = reader.String(c["base_link"], Join(field, "base_link"));
  chain.tip_link = reader.String(c["tip_link"], Join(field, "tip_link"));
  std::optional<kinematics::ChainModel> model;
  try {
    model = kinematics::MakeChain(*robot->robot_model, chain.base_link, chain.tip_link);
  } catch (const InputError& error) {
    const bool on_joint = error.field().rfind("joint[", 0) == 0;
    const char* key = on_joint || error.field() != "base_link" ? "tip_link" : "base_link";
    // a joint's problem is the URDF's: said with its file, line and field
    reader.Fail(on_joint ? c : c[key], Join(field, key), on_joint ? error.what() : error.problem());
  }
  if (model->dof() == 0) {
    reader.Fail(c["tip_link"], Join(field, "tip_link"),
                "the chain " + chain.base_link + " → " + chain.tip_link + " has no moving joint");
  }
  if (const std::string problem = MovingBaseProblem(*robot->robot_model, chain.base_link);
      !problem.empty()) {
    reader.Fail(c["base_link"], Join(field, "base_link"), problem);
  }
  if (const std::string problem = JointNameForCsvProblem(*robot, *model); !problem.empty())
    reader.Fail(c["tip_link"], Join(field, "tip_link"), problem);
  // The same link frame for one robot's chains keeps their world frames consistent.
  for (const ChainSpec& other : scenario.chains) {
    if (other.robot == chain.robot && other.base_link != chain.base_link) {
      reader.Fail(c["base_link"], Join(field, "base_link"),
                  "chains of one robot must share a base link ('" + other.base_link + "')");
    }
  }
  FailOnSharedJoint(reader, c, field, scenario, chain.robot, *model);
  return std::move(*model);
}

void ParseStartAndLimits(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                         int n, ChainSpec& chain) {
  chain.start_q.assign(n, 0.0);
  chain.start_dq.assign(n, 0.0);
  if (const YAML::Node start = c["start"]) {
    reader.AllowKeys(start, Join(field, "start"), {"q", "dq"});
    if (start["q"]) chain.start_q = reader.Numbers(start["q"], Join(field, "start.q"), n);
    if (start["dq"]) chain.start_dq = reader.Numbers(start["dq"], Join(field, "start.dq"), n);
  }
  const YAML::Node limits = c["limits"];
  if (!limits) return;
  const std::string f = Join(field, "limits");
  reader.AllowKeys(limits, f, {"q_min", "q_max", "dq_max", "ddq_max", "jerk_max"});
  if (limits["q_min"])
    chain.limits.q_min = JointValues(reader, limits["q_min"], Join(f, "q_min"), n);
  if (limits["q_max"])
    chain.limits.q_max = JointValues(reader, limits["q_max"], Join(f, "q_max"), n);
  for (const std::string key : {"dq_max", "ddq_max", "jerk_max"}) {
    if (!limits[key]) continue;
    std::vector<double> values = JointValues(reader, limits[key], Join(f, key), n);
    for (size_t j = 0; j < values.size(); ++j) {
      if (!(values[j] > 0.0))
        reader.Fail(limits[key], Join(f, key), "must be > 0, got " + Brief(values[j]));
    }
    (key == "dq_max"    ? chain.limits.dq_max
     : key == "ddq_max" ? chain.limits.ddq_max
                        : chain.limits.jerk_max) = values;
  }
  // min > max is checked once the robot's own limits are merged in (ParseChain).
}

Target ParseTarget(const YamlReader& reader, const YAML::Node& node, const std::string& f) {
  reader.AllowKeys(node, f, {"position", "rpy", "frame", "hold"});
  Target target;
  if (!node["position"]) reader.Fail(node, Join(f, "position"), "missing");
  target.position = Vector3(reader, node["position"], Join(f, "position"));
  if (node["rpy"]) target.rpy = Vector3(reader, node["rpy"], Join(f, "rpy"));
  if (node["frame"]) {
    target.frame = Choice(reader, node["frame"], Join(f, "frame"), {"start", "world"}) == "start"
                       ? Target::Frame::kStart
                       : Target::Frame::kWorld;
  }
  if (node["hold"]) target.hold = NonNegative(reader, node["hold"], Join(f, "hold"));
  return target;
}

CircleReference ParseCircle(const YamlReader& reader, const YAML::Node& circle,
                            const std::string& f) {
  reader.AllowKeys(circle, f, {"center", "normal", "period", "ramp"});
  CircleReference reference;
  if (!circle["center"]) reader.Fail(circle, Join(f, "center"), "missing");
  reference.center_offset = Vector3(reader, circle["center"], Join(f, "center"));
  if (circle["normal"]) {
    reference.normal = Vector3(reader, circle["normal"], Join(f, "normal"));
    if (reference.normal.norm() < 1e-9)
      reader.Fail(circle["normal"], Join(f, "normal"), "must not be zero");
    reference.normal.normalize();
  }
  // The radius is the start's distance from the centre in the circle's plane: a centre
  // offset along the normal only would trace a circle of radius 0 (the tip held still).
  const Eigen::Vector3d& offset = reference.center_offset;
  const double radius = (offset - offset.dot(reference.normal) * reference.normal).norm();
  if (radius < 1e-6) {
    reader.Fail(circle["center"], Join(f, "center"),
                "the circle needs a radius: center must differ from the start position in the "
                "circle's plane (normal to normal), got " +
                    Brief(radius) + " m there (" + Brief(offset.norm()) + " m along normal)");
  }
  if (circle["period"]) reference.period = Positive(reader, circle["period"], Join(f, "period"));
  if (circle["ramp"]) reference.ramp = NonNegative(reader, circle["ramp"], Join(f, "ramp"));
  return reference;
}

// Targets or a circle, and the convergence tolerances.
void ParseTask(const YamlReader& reader, const YAML::Node& c, const std::string& field,
               ChainSpec& chain) {
  if (c["targets"] && c["circle"])
    reader.Fail(c["circle"], Join(field, "circle"), "give targets or circle, not both");
  if (const YAML::Node targets = c["targets"]) {
    reader.RequireSequence(targets, Join(field, "targets"));
    if (targets.size() == 0)
      reader.Fail(targets, Join(field, "targets"), "expected at least one target");
    for (size_t t = 0; t < targets.size(); ++t) {
      chain.targets.push_back(ParseTarget(reader, targets[t], Index(Join(field, "targets"), t)));
    }
  }
  if (const YAML::Node circle = c["circle"])
    chain.circle = ParseCircle(reader, circle, Join(field, "circle"));
  if (const YAML::Node convergence = c["convergence"]) {
    const std::string f = Join(field, "convergence");
    reader.AllowKeys(convergence, f, {"position", "orientation"});
    if (convergence["position"])
      chain.position_tolerance = Positive(reader, convergence["position"], Join(f, "position"));
    if (convergence["orientation"])
      chain.orientation_tolerance =
          Positive(reader, convergence["orientation"], Join(f, "orientation"));
  }
}

// Velocity and acceleration limits exist for every joint of the chain: when one is
// missing, say which joint and the three places to give it (README, "Bring your own robot").
void RequireGivenLimits(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                        const Scenario& scenario, const RobotSpec& robot,
                        const kinematics::ChainModel& model,
                        const kinematics::JointLimits& limits) {
  const size_t r = static_cast<size_t>(&robot - scenario.robots.data());
  const std::string file = LimitsFileOf(robot);
  const std::string beside =
      file.empty() ? "a limits.yaml beside the URDF (there is none)" : "the limits file " + file;
  for (int i = 0; i < model.dof(); ++i) {
    const std::string& name = model.joints()[i].name;
    const bool velocity = std::isfinite(limits.dq_min[i]) && std::isfinite(limits.dq_max[i]);
    const bool acceleration = std::isfinite(limits.ddq_min[i]) && std::isfinite(limits.ddq_max[i]);
    if (velocity && acceleration) continue;
    const char* key = acceleration ? "dq_max" : "ddq_max";
    reader.Fail(
        c["limits"] ? c["limits"] : c, Join(field, std::string("limits.") + key),
        "joint " + std::to_string(i) + " (" + name + ") has no " +
            (acceleration ? "velocity" : "acceleration") + " limit; give it as " + key + " in " +
            beside + ", as " + (acceleration ? "max_velocity" : "max_acceleration") +
            " in a MoveIt joint_limits.yaml named by " + Join(Index("robots", r), "limits_file") +
            ", or as " + Join(field, "limits.") + key + " in this scenario");
  }
}

// The start state is inside the position and velocity limits (to the metrics' tolerance,
// README "Metrics"), unless the scenario says allow_outside_limits: true.
void RequireStartInsideLimits(const YamlReader& reader, const YAML::Node& c,
                              const std::string& field, const kinematics::ChainModel& model,
                              const ChainSpec& chain) {
  const kinematics::JointLimits& L = chain.joint_limits;
  auto beyond = [](double value, double lo, double hi) {
    return value < lo - 1e-9 * std::max(1.0, std::abs(lo)) ||
           value > hi + 1e-9 * std::max(1.0, std::abs(hi));
  };
  struct Check {
    const char* key;
    const std::vector<double>& value;
    const Eigen::VectorXd& lo;
    const Eigen::VectorXd& hi;
  };
  const Check checks[] = {{"q", chain.start_q, L.q_min, L.q_max},
                          {"dq", chain.start_dq, L.dq_min, L.dq_max}};
  const YAML::Node start = c["start"];
  for (int i = 0; i < model.dof(); ++i) {
    for (const Check& check : checks) {
      if (!beyond(check.value[i], check.lo[i], check.hi[i])) continue;
      const char* key = check.key;
      const YAML::Node node = start && start[key] ? YAML::Node(start[key]) : c;
      reader.Fail(node, Index(Join(field, std::string("start.") + key), i),
                  "joint " + std::to_string(i) + " (" + model.joints()[i].name + ") starts at " +
                      Brief(check.value[i]) + ", outside its " +
                      (key[0] == 'q' ? "position" : "velocity") + " limits [" + Brief(check.lo[i]) +
                      ", " + Brief(check.hi[i]) +
                      "]; start it inside, or write allow_outside_limits: true at the top of "
                      "the scenario to run it as it is");
    }
  }
}

// A joint with no effort limit (URDF effort 0 or missing) is driven by a motor of
// sim::kUnlimitedEffort: say so, with the URDF's line.
std::vector<std::string> EffortWarnings(const kinematics::RobotModel& robot,
                                        const kinematics::ChainModel& model,
                                        const kinematics::JointLimits& limits) {
  std::vector<std::string> warnings;
  for (int i = 0; i < model.dof(); ++i) {
    if (std::isfinite(limits.effort[i])) continue;
    const kinematics::ChainJoint& joint = model.joints()[i];
    const int line = robot.joints()[joint.urdf_joint].line;
    warnings.push_back(InputError(robot.source(), line, "joint[" + joint.name + "].limit.effort",
                                  "no effort limit (effort 0 or missing): the Bullet motor of "
                                  "joint '" +
                                      joint.name + "' is capped at " +
                                      Brief(sim::kUnlimitedEffort) +
                                      " N·m only; give the URDF <limit effort> to simulate the "
                                      "actuator")
                           .what());
  }
  return warnings;
}

// What keeps a chain from its targets that the run would only show as "converged: no":
// a joint whose range has zero width (URDF lower = upper, or a <limit> without them, which
// URDF reads as [0, 0]; or limits q_min = q_max) cannot move, and robust LC³ moves no other
// joint that would move it (every step blocked); a pose task on fewer than six joints has
// more axes than joints.
void AppendReachWarnings(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                         const kinematics::RobotModel& robot, const kinematics::ChainModel& model,
                         ChainSpec& chain) {
  const kinematics::JointLimits& limits = chain.joint_limits;
  for (int i = 0; i < model.dof(); ++i) {
    if (limits.q_min[i] != limits.q_max[i]) continue;
    const kinematics::ChainJoint& joint = model.joints()[i];
    const kinematics::Joint& urdf_joint = robot.joints()[joint.urdf_joint];
    const std::string what = "joint '" + joint.name + "' of chain '" + chain.name +
                             "' has a position range of zero width [" + Brief(limits.q_min[i]) +
                             ", " + Brief(limits.q_max[i]) + "]";
    const std::string why = ": it cannot move, and a task that needs it stalls; ";
    chain.warnings.push_back(
        urdf_joint.lower == urdf_joint.upper
            ? InputError(robot.source(), urdf_joint.line, "joint[" + joint.name + "].limit",
                         what +
                             " (lower = upper, or a <limit> without them, which URDF reads as "
                             "0)" +
                             why + "make it a fixed joint in the URDF, or give it a range")
                  .what()
            : InputError(reader.file(), YamlReader::Line(c["limits"] ? c["limits"] : c),
                         Join(field, "limits"),
                         what + " (from the limits file or chains[].limits)" + why +
                             "give it a range, or make it a fixed joint in the URDF")
                  .what());
  }
  if (chain.task.axes == control::TaskAxes::kPose && model.dof() < 6) {
    chain.warnings.push_back(
        InputError(reader.file(), YamlReader::Line(c), field,
                   "chain '" + chain.name + "' has " + std::to_string(model.dof()) +
                       (model.dof() == 1 ? " joint" : " joints") +
                       " for a pose task's 6 axes: most targets are out of its reach "
                       "(it ends short, 'converged: no'); task: {axes: position} controls the "
                       "tip's position alone")
            .what());
  }
}

// Whether a controller the chain runs (its pinned one, else every variant) uses s_ε with
// the lu pseudo-inverse: the exact nullspace projector does.
bool ThresholdUsed(const Scenario& scenario, const ChainSpec& chain) {
  return std::any_of(scenario.controllers.begin(), scenario.controllers.end(),
                     [&](const ControllerSpec& c) {
                       if (!chain.controller.empty() && c.name != chain.controller) return false;
                       const control::NullspaceProjector projector =
                           c.type == ControllerSpec::Type::kLc3 ? c.lc3.nullspace : c.dls.nullspace;
                       return projector == control::NullspaceProjector::kExact;
                     });
}

ChainSpec ParseChain(const YamlReader& reader, const YAML::Node& c, const std::string& field,
                     const Scenario& scenario) {
  reader.AllowKeys(c, field,
                   {"name", "robot", "base_link", "tip_link", "controller", "task", "start",
                    "limits", "targets", "circle", "convergence"});
  ChainSpec chain;
  chain.line = YamlReader::Line(c);
  kinematics::ChainModel model = ParseChainIdentity(reader, c, field, scenario, chain);
  if (c["controller"]) {
    chain.controller = reader.String(c["controller"], Join(field, "controller"));
    const bool known =
        std::any_of(scenario.controllers.begin(), scenario.controllers.end(),
                    [&](const ControllerSpec& s) { return s.name == chain.controller; });
    if (!known)
      reader.Fail(c["controller"], Join(field, "controller"),
                  "no controller named '" + chain.controller + "' in controllers");
  }
  chain.task = ParseTaskParameters(reader, c["task"], Join(field, "task"), scenario.sim.dt);
  ParseStartAndLimits(reader, c, field, model.dof(), chain);
  ParseTask(reader, c, field, chain);
  // Limits as the controller will see them: the robot's own, the limits file, overrides.
  const RobotSpec& robot = *std::find_if(scenario.robots.begin(), scenario.robots.end(),
                                         [&](const RobotSpec& r) { return r.name == chain.robot; });
  try {
    chain.joint_limits = ResolveLimits(robot, chain, model);
  } catch (const InputError& error) {  // the limits file's, said where the robot is named
    const size_t index = static_cast<size_t>(&robot - scenario.robots.data());
    reader.Fail(robot.line,
                Join(Index("robots", index), robot.limits_file.empty() ? "model" : "limits_file"),
                std::string("its limits file: ") + error.what());
  }
  RequireGivenLimits(reader, c, field, scenario, robot, model, chain.joint_limits);
  if (const std::string problem = kinematics::CheckLimits(chain.joint_limits, model);
      !problem.empty()) {
    reader.Fail(c["limits"] ? c["limits"] : c, Join(field, "limits"), problem);
  }
  if (!scenario.allow_outside_limits) RequireStartInsideLimits(reader, c, field, model, chain);
  chain.warnings = robot.warnings;  // its limits file's, said with each chain of the robot
  if (scenario.sim.engine == sim::EngineKind::kBullet) {
    const std::vector<std::string> effort =
        EffortWarnings(*robot.robot_model, model, chain.joint_limits);
    chain.warnings.insert(chain.warnings.end(), effort.begin(), effort.end());
    for (const kinematics::ChainJoint& joint : model.joints()) {
      const int link = robot.robot_model->joints()[joint.urdf_joint].child_link;
      std::string inertia = sim::ImplausibleInertiaWarning(*robot.robot_model, link);
      if (!inertia.empty()) chain.warnings.push_back(std::move(inertia));
    }
  }
  AppendReachWarnings(reader, c, field, *robot.robot_model, model, chain);
  // e.g. a damping sweep whose runs would all be the same
  if (chain.task.pseudo_inverse == control::PseudoInverseMethod::kSvd) {
    WarnIfTaskKeyGiven(reader, c, field, "damping",
                       "has no effect with pseudo_inverse: svd (its J⁺ thresholds the singular "
                       "values at singular_threshold instead)",
                       chain.warnings);
  }
  if (chain.task.axes == control::TaskAxes::kPosition) {
    WarnIfTaskKeyGiven(reader, c, field, "pose_error",
                       "has no effect with axes: position (its error is p_R − p_E)",
                       chain.warnings);
    if (c["task"] && c["task"]["gains"] && c["task"]["gains"].IsSequence()) {
      WarnIfTaskKeyGiven(reader, c, field, "gains",
                         "its angular gains (the last three) have no effect with axes: position",
                         chain.warnings);
    }
  }
  if (chain.task.pseudo_inverse == control::PseudoInverseMethod::kLu &&
      !ThresholdUsed(scenario, chain)) {
    WarnIfTaskKeyGiven(reader, c, field, "singular_threshold",
                       "has no effect here: it is s_ε of pseudo_inverse: svd and of nullspace: "
                       "exact, and every controller this chain runs uses lu with nullspace: damped",
                       chain.warnings);
  }
  chain.chain_model = std::make_shared<const kinematics::ChainModel>(std::move(model));
  return chain;
}

// Faults and targets the run never reaches, or that no controller sees, change nothing:
// said (with every chain, recorded in metrics.json) rather than run as if they had acted.
void WarnAboutWhatNeverActs(const YamlReader& reader, const YAML::Node& root, Scenario& scenario) {
  std::vector<std::string> warnings;
  auto warn = [&](const YAML::Node& node, const std::string& field, const std::string& why) {
    warnings.push_back(InputError(reader.file(), YamlReader::Line(node), field, why).what());
  };
  const double end = scenario.sim.duration;
  // the run takes round(duration / dt) steps, the last at (steps − 1) dt
  const double steps = end / scenario.sim.dt;
  if (std::abs(steps - std::round(steps)) > 1e-6) {  // a millionth of a step: not rounding
    const YAML::Node sim = root["sim"];
    const double taken = std::round(steps);
    warn(sim && sim["duration"] ? sim["duration"] : root, "sim.duration",
         Brief(end) + " s is not a whole number of control steps of sim.dt = " +
             Brief(scenario.sim.dt) + " s (" + Brief(steps) + "): the run takes " + Brief(taken) +
             " steps, to " + Brief((taken - 1.0) * scenario.sim.dt) + " s");
  }
  for (size_t i = 0; i < scenario.sim.faults.size(); ++i) {
    const MeasurementFault& fault = scenario.sim.faults[i];
    const YAML::Node node = root["sim"]["faults"][i];
    if (fault.at >= end - 1e-12)
      warn(node["at"], Join(Index("sim.faults", i), "at"),
           "starts at " + Brief(fault.at) + " s, when the run (" + Brief(end) + " s) is over");
    const bool measured =
        std::any_of(scenario.chains.begin(), scenario.chains.end(), [&](const ChainSpec& chain) {
          if (chain.robot != scenario.robots[static_cast<size_t>(fault.robot)].name) return false;
          const auto& joints = chain.chain_model->joints();
          return std::any_of(joints.begin(), joints.end(), [&](const kinematics::ChainJoint& j) {
            return j.name == fault.joint;
          });
        });
    if (!measured)
      warn(node["joint"], Join(Index("sim.faults", i), "joint"),
           "'" + fault.joint +
               "' is a joint of no chain: no controller measures it, so the "
               "fault changes nothing");
  }
  for (size_t c = 0; c < scenario.chains.size(); ++c) {
    double active_from = 0.0;
    const std::vector<Target>& targets = scenario.chains[c].targets;
    for (size_t k = 0; k < targets.size(); ++k) {
      if (k > 0 && active_from >= end - 1e-12) {
        warn(root["chains"][c]["targets"][k], Index(Join(Index("chains", c), "targets"), k),
             "becomes active at " + Brief(active_from) + " s, when the run (" + Brief(end) +
                 " s) is over: the metrics are against the targets before it");
        break;
      }
      active_from += targets[k].hold;
    }
  }
  for (ChainSpec& chain : scenario.chains)
    chain.warnings.insert(chain.warnings.end(), warnings.begin(), warnings.end());
}

// A run keeps every step in memory (runner::RunRecord: per chain and step q, q̇, q̇_u and
// the true q, q̇ of each joint, and seven scalars), bounded by kMaxRecordedValues.
double RecordedValuesPerStep(const Scenario& scenario) {
  double per_step = 1.0;
  for (const ChainSpec& chain : scenario.chains) per_step += 5.0 * chain.chain_model->dof() + 7.0;
  return per_step;
}

void CheckRecordSize(const YamlReader& reader, const YAML::Node& root, const Scenario& scenario) {
  const double per_step = RecordedValuesPerStep(scenario);
  const double steps = std::ceil(scenario.sim.duration / scenario.sim.dt);
  if (steps * per_step > kMaxRecordedValues) {
    const YAML::Node sim = root["sim"];
    reader.Fail(sim && sim["duration"] ? sim["duration"] : root, "sim.duration",
                Brief(steps) + " steps of " + Brief(per_step) +
                    " recorded values exceed the limit of " + Brief(kMaxRecordedValues) +
                    " per run (400 MB): shorten the run or split it");
  }
}

// A variant with jerk_limit: true has a jerk limit to keep on every chain it runs: without
// a finite jerk_max on some joint of a chain it would run there unlimited, silently.
void RequireJerkLimitsWhereAsked(const YamlReader& reader, const YAML::Node& root,
                                 const Scenario& scenario) {
  for (size_t k = 0; k < scenario.controllers.size(); ++k) {
    const ControllerSpec& variant = scenario.controllers[k];
    if (variant.type != ControllerSpec::Type::kLc3 || !variant.lc3.jerk_limit) continue;
    for (size_t i = 0; i < scenario.chains.size(); ++i) {
      const ChainSpec& chain = scenario.chains[i];
      if (!chain.controller.empty() && chain.controller != variant.name) continue;
      const Eigen::VectorXd& jerk = chain.joint_limits.jerk_max;
      if (jerk.size() > 0 && (jerk.array() < std::numeric_limits<double>::infinity()).any()) {
        continue;
      }
      const std::string field = Join(Index("controllers", k), "jerk_limit");
      const YAML::Node controllers = root["controllers"];
      reader.Fail(controllers && controllers[k] ? controllers[k]["jerk_limit"] : root, field,
                  "true, but chain '" + chain.name + "' (" + Index("chains", i) +
                      ") has no jerk limit on any joint, so it would run without one; give "
                      "jerk_max in its robot's limits file, max_jerk in a MoveIt "
                      "joint_limits.yaml, or " +
                      Join(Index("chains", i), "limits.jerk_max") + " in this scenario");
    }
  }
}

Scenario ParseScenario(const YamlReader& reader, const YAML::Node& root,
                       const std::string& default_name) {
  reader.AllowKeys(root, "",
                   {"name", "description", "sim", "robots", "chains", "controllers", "sweep",
                    "allow_outside_limits"});
  Scenario scenario;
  scenario.file = reader.file();
  scenario.name = root["name"] ? Name(reader, root["name"], "name") : default_name;
  if (root["name"]) scenario.name_line = YamlReader::Line(root["name"]);
  if (!root["name"] && !IsSafeName(default_name)) {
    reader.Fail(root, "name",
                "missing, and the file name '" + default_name + "' is not a valid default (" +
                    SafeNameRule() + "): give the scenario a name");
  }
  if (root["description"]) scenario.description = reader.String(root["description"], "description");
  scenario.sim = ParseSim(reader, root["sim"]);
  if (root["allow_outside_limits"])
    scenario.allow_outside_limits =
        reader.Bool(root["allow_outside_limits"], "allow_outside_limits");
  scenario.controllers = ParseControllers(reader, root["controllers"]);
  ParseRobots(reader, root, scenario);
  const YAML::Node chains = root["chains"];
  if (!chains)
    reader.Fail(root, "chains", "missing: a scenario needs at least one controlled chain");
  reader.RequireSequence(chains, "chains");
  if (chains.size() == 0) reader.Fail(chains, "chains", "expected at least one chain");
  if (chains.size() > kMaxChains) {
    reader.Fail(chains, "chains", "more than " + std::to_string(kMaxChains) + " chains");
  }
  for (size_t i = 0; i < chains.size(); ++i) {
    scenario.chains.push_back(ParseChain(reader, chains[i], Index("chains", i), scenario));
  }
  RequireJerkLimitsWhereAsked(reader, root, scenario);
  CheckRecordSize(reader, root, scenario);
  WarnAboutWhatNeverActs(reader, root, scenario);
  return scenario;
}

// A sweep field path such as chains[0].start.dq[1], split into map keys and indices.
struct PathStep {
  std::string key;  // empty for an index step
  size_t index = 0;
};

std::vector<PathStep> ParsePath(const YamlReader& reader, const YAML::Node& where,
                                const std::string& field, const std::string& path) {
  std::vector<PathStep> steps;
  size_t i = 0;
  auto bad = [&] {
    reader.Fail(where, field, "not a field path like chains[0].start.dq[1], got '" + path + "'");
  };
  while (i < path.size()) {
    size_t end = path.find_first_of(".[", i);
    if (end == std::string::npos) end = path.size();
    if (end == i) bad();
    steps.push_back({path.substr(i, end - i), 0});
    i = end;
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) bad();
      const std::string digits = path.substr(i + 1, close - i - 1);
      if (digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) bad();
      steps.push_back({"", static_cast<size_t>(std::stoul(digits))});
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') bad();
      ++i;
      if (i == path.size()) bad();
    }
  }
  if (steps.empty()) bad();
  return steps;
}

// Why a sweep path stops at `key` under `node` (at `prefix`), and how to fix it: a sweep
// varies a value the file writes, so a field left at its default must be written first.
std::string MissingFieldProblem(const YAML::Node& node, const std::string& prefix,
                                const std::string& key, const std::string& path) {
  const std::string where = prefix.empty() ? "the scenario's top level" : "'" + prefix + "'";
  if (!node.IsMap()) {
    return "the sweep path does not name a field of the scenario: " + where +
           " is not a map, got '" + path + "'";
  }
  std::string keys;
  for (const auto& entry : node) keys += (keys.empty() ? "" : ", ") + entry.first.Scalar();
  return "the sweep path does not name a field of the scenario: " + where + " has no '" + key +
         "' (it has: " + keys + "); write " + Join(prefix, key) +
         " in the file, with its default value if you want that (docs/scenarios.md), so that "
         "the sweep can vary it; got '" +
         path + "'";
}

// The node a path names inside `root` (which must exist), for reading and assigning.
YAML::Node Resolve(const YamlReader& reader, YAML::Node root, const std::vector<PathStep>& steps,
                   const YAML::Node& where, const std::string& field, const std::string& path) {
  YAML::Node node;
  node.reset(root);
  std::string prefix;  // the part of the path resolved so far
  for (const PathStep& step : steps) {
    if (!step.key.empty()) {
      if (!node.IsMap() || !static_cast<const YAML::Node&>(node)[step.key]) {
        reader.Fail(where, field, MissingFieldProblem(node, prefix, step.key, path));
      }
      prefix = Join(prefix, step.key);
      node.reset(node[step.key]);  // reset rebinds; operator= would overwrite the tree
    } else {
      if (!node.IsSequence() || step.index >= node.size()) {
        reader.Fail(where, field, "the sweep path's index is out of range, got '" + path + "'");
      }
      prefix = Index(prefix, step.index);
      node.reset(node[step.index]);
    }
  }
  if (!node.IsScalar() && !node.IsSequence()) {
    reader.Fail(where, field,
                "a sweep must name a number or a list of numbers, got '" + path + "'");
  }
  return node;
}

std::string FormatNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

struct SweepPoint {
  std::string suffix;                                  // -g003, -r017, -g003-r017
  std::vector<std::pair<std::string, double>> values;  // path (with [k] for list entries) → value
  size_t grid_values = 0;                              // the first this many values are the grid's
};

// The values of one `sweep.grid` entry: numbers for a number, or for a list (a vector
// sweep) lists of its length, each setting the whole list.
std::vector<std::vector<double>> GridValues(const YamlReader& reader, const YAML::Node& node,
                                            const std::string& field, const YAML::Node& target) {
  reader.RequireSequence(node, field);
  if (node.size() == 0) reader.Fail(node, field, "expected at least one value");
  std::vector<std::vector<double>> values;
  for (size_t i = 0; i < node.size(); ++i) {
    if (target.IsScalar()) {
      values.push_back({reader.Number(node[i], Index(field, i))});
    } else {
      if (!node[i].IsSequence())
        reader.Fail(node[i], Index(field, i),
                    "the path names a list of " + std::to_string(target.size()) +
                        " numbers: give each value as such a list, or name one entry like "
                        "dq[1], got " +
                        YamlReader::Describe(node[i]));
      values.push_back(reader.Numbers(node[i], Index(field, i), static_cast<int>(target.size())));
    }
  }
  return values;
}

// `sweep.grid`: the cartesian product of every field's values, points -g000, -g001, …
std::vector<SweepPoint> ExpandGrid(const YamlReader& reader, const YAML::Node& root,
                                   const YAML::Node& g) {
  reader.RequireMap(g, "sweep.grid");
  if (g.size() == 0) reader.Fail(g, "sweep.grid", "expected at least one field");
  std::vector<SweepPoint> grid{SweepPoint{}};
  for (const auto& entry : g) {
    const std::string path = entry.first.Scalar();
    const std::string field = Join("sweep.grid", path);
    const auto steps = ParsePath(reader, entry.first, field, path);
    YAML::Node target = Resolve(reader, YAML::Clone(root), steps, entry.first, field, path);
    const std::vector<std::vector<double>> values = GridValues(reader, entry.second, field, target);
    // checked before expanding (both sizes are bounded by the file's, so no overflow)
    if (grid.size() * values.size() > static_cast<size_t>(kMaxRunsPerFile))
      reader.Fail(g, "sweep.grid", "more than " + std::to_string(kMaxRunsPerFile) + " runs");
    std::vector<SweepPoint> next;
    for (const SweepPoint& point : grid) {
      for (const std::vector<double>& value : values) {
        SweepPoint extended = point;
        if (target.IsScalar()) {
          extended.values.emplace_back(path, value[0]);
        } else {
          for (size_t e = 0; e < value.size(); ++e)
            extended.values.emplace_back(path + "[" + std::to_string(e) + "]", value[e]);
        }
        extended.grid_values = extended.values.size();
        next.push_back(extended);
      }
    }
    grid = std::move(next);
  }
  for (size_t i = 0; i < grid.size(); ++i) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "-g%03zu", i);
    grid[i].suffix = suffix;
  }
  return grid;
}

// One `sweep.random.ranges` entry: a number, or a list of this length, drawn per entry
// in [lo, hi], plus the file's own value with the offset form.
struct RandomRange {
  std::string path;
  size_t length;                // 0: a number; else a list of this length
  std::vector<double> lo, hi;   // per entry (one for a number)
  std::vector<double> nominal;  // per entry: the file's value (offset form), else empty
};

// `[lo, hi]` for every entry, or (for a list) `[[lo, hi], ...]` one pair per entry.
void ReadBounds(const YamlReader& reader, const YAML::Node& node, const std::string& field,
                size_t entries, RandomRange& range) {
  reader.RequireSequence(node, field);
  const bool per_entry = node.size() > 0 && node[0].IsSequence();
  if (per_entry && range.length == 0)
    reader.Fail(node, field, "the path names one number: give one range [lo, hi]");
  if (per_entry && node.size() != entries)
    reader.Fail(node, field,
                "expected one [lo, hi] per entry of the list (" + std::to_string(entries) +
                    "), got " + std::to_string(node.size()));
  for (size_t e = 0; e < entries; ++e) {
    const YAML::Node pair = per_entry ? YAML::Node(node[e]) : node;
    const std::string f = per_entry ? Index(field, e) : field;
    const std::vector<double> bounds = reader.Numbers(pair, f, 2);
    if (bounds[0] > bounds[1])
      reader.Fail(pair, f,
                  "range [lo, hi] needs lo ≤ hi, got [" + FormatNumber(bounds[0]) + ", " +
                      FormatNumber(bounds[1]) + "]");
    range.lo.push_back(bounds[0]);
    range.hi.push_back(bounds[1]);
    if (!per_entry) break;
  }
}

std::vector<RandomRange> ParseRandomRanges(const YamlReader& reader, const YAML::Node& root,
                                           const YAML::Node& r) {
  if (!r["ranges"]) reader.Fail(r, "sweep.random.ranges", "missing");
  reader.RequireMap(r["ranges"], "sweep.random.ranges");
  if (r["ranges"].size() == 0)
    reader.Fail(r["ranges"], "sweep.random.ranges", "expected at least one field");
  std::vector<RandomRange> ranges;
  for (const auto& entry : r["ranges"]) {
    const std::string path = entry.first.Scalar();
    const std::string field = Join("sweep.random.ranges", path);
    const auto steps = ParsePath(reader, entry.first, field, path);
    YAML::Node target = Resolve(reader, YAML::Clone(root), steps, entry.first, field, path);
    RandomRange range{path, target.IsSequence() ? target.size() : 0, {}, {}, {}};
    const size_t entries = std::max<size_t>(range.length, 1);
    YAML::Node bounds = entry.second;
    if (entry.second.IsMap()) {  // {offset: ...}: around the file's value
      reader.AllowKeys(entry.second, field, {"offset"});
      if (!entry.second["offset"]) reader.Fail(entry.second, Join(field, "offset"), "missing");
      bounds = entry.second["offset"];
      range.nominal = target.IsSequence() ? reader.Numbers(target, path, -1)
                                          : std::vector<double>{reader.Number(target, path)};
    }
    ReadBounds(reader, bounds, entry.second.IsMap() ? Join(field, "offset") : field, entries,
               range);
    ranges.push_back(std::move(range));
  }
  return ranges;
}

// One draw for entry `e` of `range`, from the raw 64-bit stream so that every platform gets
// the same numbers (the absolute form's arithmetic is unchanged: the same values as before
// the offset form existed).
double Draw(const RandomRange& range, size_t e, std::mt19937_64& rng) {
  const size_t b = range.lo.size() == 1 ? 0 : e;
  const double value =
      range.lo[b] + (range.hi[b] - range.lo[b]) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  return range.nominal.empty() ? value : range.nominal[e] + value;
}

// `sweep.random`: `count` seeded samples of the ranges for each grid point, -r000, -r001, …
std::vector<SweepPoint> ExpandRandom(const YamlReader& reader, const YAML::Node& root,
                                     const YAML::Node& r, const std::vector<SweepPoint>& grid) {
  reader.AllowKeys(r, "sweep.random", {"count", "seed", "ranges"});
  if (!r["count"]) reader.Fail(r, "sweep.random.count", "missing");
  const long long count = reader.Integer(r["count"], "sweep.random.count");
  if (count < 1 || count > kMaxRunsPerFile / static_cast<long long>(grid.size())) {
    reader.Fail(
        r["count"], "sweep.random.count",
        "must be in [1, " + std::to_string(kMaxRunsPerFile) + "] runs, got " + r["count"].Scalar());
  }
  const long long seed = r["seed"] ? reader.Integer(r["seed"], "sweep.random.seed") : 1;
  const std::vector<RandomRange> ranges = ParseRandomRanges(reader, root, r);
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  std::vector<SweepPoint> points;
  for (const SweepPoint& base : grid) {
    for (long long k = 0; k < count; ++k) {
      SweepPoint point = base;
      char suffix[32];
      std::snprintf(suffix, sizeof suffix, "-r%03lld", k);
      point.suffix += suffix;
      for (const RandomRange& range : ranges) {
        if (range.length == 0) {
          point.values.emplace_back(range.path, Draw(range, 0, rng));
        } else {
          for (size_t e = 0; e < range.length; ++e)
            point.values.emplace_back(range.path + "[" + std::to_string(e) + "]",
                                      Draw(range, e, rng));
        }
      }
      points.push_back(point);
    }
  }
  return points;
}

// A path as its steps spell it (chains[0].start.q[0]), however it was written (q[00]).
std::string CanonicalPath(const std::vector<PathStep>& steps) {
  std::string path;
  for (const PathStep& step : steps)
    path = step.key.empty() ? Index(path, step.index) : Join(path, step.key);
  return path;
}

// Each field is swept once: the same path in `grid` and in `random`, or a list and one of
// its entries, would set one value twice, and the run would record a value it did not use
// (and the grid would lose runs to the later assignment). Refused at the second entry.
void CheckEachFieldSweptOnce(const YamlReader& reader, const YAML::Node& root,
                             const YAML::Node& sweep) {
  std::map<std::string, std::string> swept;  // each value set → the entry that sets it
  auto add = [&](const YAML::Node& entries, const std::string& where) {
    if (!entries || !entries.IsMap()) return;  // ExpandGrid()/ExpandRandom() say why
    for (const auto& entry : entries) {
      const std::string path = entry.first.Scalar();
      const std::string field = Join(where, path);
      const auto steps = ParsePath(reader, entry.first, field, path);
      const YAML::Node target = Resolve(reader, YAML::Clone(root), steps, entry.first, field, path);
      const std::string base = CanonicalPath(steps);
      std::vector<std::string> values{base};
      if (target.IsSequence()) {
        values = {};
        for (size_t e = 0; e < target.size(); ++e) values.push_back(Index(base, e));
      }
      for (const std::string& value : values) {
        const auto [it, inserted] = swept.emplace(value, field);
        if (!inserted) {
          reader.Fail(entry.first, field,
                      "sweeps " + value + ", which " + it->second +
                          " sweeps already: sweep each field once (a list whole, or its "
                          "entries), or the runs would record values they did not use");
        }
      }
    }
  };
  add(sweep["grid"], "sweep.grid");
  if (sweep["random"] && sweep["random"].IsMap())
    add(sweep["random"]["ranges"], "sweep.random.ranges");
}

// Expands `sweep:` into the points of its grid × its random samples.
std::vector<SweepPoint> ExpandSweep(const YamlReader& reader, const YAML::Node& root) {
  const YAML::Node sweep = root["sweep"];
  if (!sweep) return {SweepPoint{}};
  reader.AllowKeys(sweep, "sweep", {"grid", "random"});
  if (!sweep["grid"] && !sweep["random"])
    reader.Fail(sweep, "sweep", "expected grid and/or random");
  CheckEachFieldSweptOnce(reader, root, sweep);
  const std::vector<SweepPoint> grid = sweep["grid"] ? ExpandGrid(reader, root, sweep["grid"])
                                                     : std::vector<SweepPoint>{SweepPoint{}};
  return sweep["random"] ? ExpandRandom(reader, root, sweep["random"], grid) : grid;
}

}  // namespace

Eigen::Matrix3d RollPitchYaw(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Isometry3d TargetPose(const Target& target, const Eigen::Isometry3d& X_WE0) {
  Eigen::Isometry3d X_WR = X_WE0;
  if (target.frame == Target::Frame::kStart) {
    X_WR.translation() = X_WE0.translation() + target.position;
    if (target.rpy) X_WR.linear() = RollPitchYaw(*target.rpy) * X_WE0.linear();
  } else {
    X_WR.translation() = target.position;
    if (target.rpy) X_WR.linear() = RollPitchYaw(*target.rpy);
  }
  return X_WR;
}

std::string LimitsFileOf(const RobotSpec& robot) {
  return robot.limits_file.empty() ? LimitsPathFor(robot.model) : robot.limits_file;
}

const char* ToString(ControllerSpec::Type type) {
  return type == ControllerSpec::Type::kLc3 ? "lc3" : "dls";
}

kinematics::JointLimits ResolveLimits(const RobotSpec& robot, const ChainSpec& chain,
                                      const kinematics::ChainModel& model) {
  kinematics::JointLimits limits = kinematics::LimitsFromChain(model);
  const std::string path = LimitsFileOf(robot);
  if (!path.empty()) ApplyLimitsFile(path, model, limits);
  const LimitOverrides& o = chain.limits;
  if (!o.q_min.empty())
    limits.q_min = Eigen::Map<const Eigen::VectorXd>(o.q_min.data(), o.q_min.size());
  if (!o.q_max.empty())
    limits.q_max = Eigen::Map<const Eigen::VectorXd>(o.q_max.data(), o.q_max.size());
  if (!o.dq_max.empty()) {
    limits.dq_max = Eigen::Map<const Eigen::VectorXd>(o.dq_max.data(), o.dq_max.size());
    limits.dq_min = -limits.dq_max;
  }
  if (!o.ddq_max.empty()) {
    limits.ddq_max = Eigen::Map<const Eigen::VectorXd>(o.ddq_max.data(), o.ddq_max.size());
    limits.ddq_min = -limits.ddq_max;
  }
  if (!o.jerk_max.empty())
    limits.jerk_max = Eigen::Map<const Eigen::VectorXd>(o.jerk_max.data(), o.jerk_max.size());
  return limits;
}

namespace {

// The index k of a path under controllers[k], or -1.
long ControllerIndexOf(const std::string& path) {
  const std::string prefix = "controllers[";
  if (path.compare(0, prefix.size(), prefix) != 0) return -1;
  return std::strtol(path.c_str() + prefix.size(), nullptr, 10);
}

// The runs of one sweep point: one per controller variant, or one when every chain is
// pinned to its own. A variant runs once per distinct setting of what affects it: the
// fields of other controllers (controllers[k]...) do not, unless a chain is pinned to that
// controller (it runs in every run), so sweeping one controller's
// field does not repeat the other variants' runs; the run keeps the suffix of the first
// point with its setting. `seen` holds, per variant, the settings already run.
void AppendRuns(const Scenario& scenario, const SweepPoint& point,
                std::map<std::string, std::set<std::string>>& seen, std::vector<RunSpec>& runs) {
  const std::map<std::string, double> values(point.values.begin(), point.values.end());
  std::vector<std::string> grid_paths;
  for (size_t i = 0; i < point.grid_values; ++i) grid_paths.push_back(point.values[i].first);
  std::sort(grid_paths.begin(), grid_paths.end());
  const bool all_pinned = std::all_of(scenario.chains.begin(), scenario.chains.end(),
                                      [](const ChainSpec& c) { return !c.controller.empty(); });
  if (all_pinned) {
    runs.push_back({scenario.name + point.suffix, "", scenario, values, grid_paths});
    return;
  }
  // A controller a chain is pinned to runs in every run that chain is in: its fields
  // affect every variant's runs.
  std::set<size_t> pinned;
  for (const ChainSpec& chain : scenario.chains) {
    for (size_t j = 0; j < scenario.controllers.size(); ++j) {
      if (scenario.controllers[j].name == chain.controller) pinned.insert(j);
    }
  }
  for (size_t k = 0; k < scenario.controllers.size(); ++k) {
    const ControllerSpec& variant = scenario.controllers[k];
    // Another controller's fields are not this variant's sweep values either (unless a
    // chain is pinned to it): its runs record (metrics.json, summary.csv, statistics by
    // sweep value) only what it varied.
    auto applies = [k, &pinned](const std::string& path) {
      const long index = ControllerIndexOf(path);
      return index < 0 || static_cast<size_t>(index) == k ||
             pinned.count(static_cast<size_t>(index));
    };
    std::string setting;
    std::map<std::string, double> own_values;
    for (const auto& [path, value] : values) {
      if (!applies(path)) continue;
      setting += path + "=" + FormatNumber(value) + ";";
      own_values.emplace(path, value);
    }
    if (!seen[variant.name].insert(setting).second) continue;
    std::vector<std::string> own_grid_paths;
    std::copy_if(grid_paths.begin(), grid_paths.end(), std::back_inserter(own_grid_paths), applies);
    runs.push_back({scenario.name + point.suffix + "-" + variant.name, variant.name, scenario,
                    own_values, own_grid_paths});
  }
}

// ParseScenario for one sweep point: an error names the point and its values, since the
// file's line shows only the value the file itself holds.
Scenario ParseScenarioAt(const YamlReader& reader, const YAML::Node& document,
                         const std::string& stem, const SweepPoint& point) {
  try {
    return ParseScenario(reader, document, stem);
  } catch (const InputError& error) {
    if (point.suffix.empty()) throw;
    std::string values, swept;
    for (const auto& [path, value] : point.values) {
      values += (values.empty() ? "" : ", ") + path + " = " + Brief(value);
      // the field is the path or an element of it (chains[0].start.q[3] of chains[0].start.q)
      const bool sets_field =
          error.field().rfind(path, 0) == 0 &&
          (error.field().size() == path.size() || error.field()[path.size()] == '[');
      if (sets_field) swept = path;
    }
    const std::string advice =
        swept.empty() ? "" : "; the sweep set this value: narrow the sweep's range for " + swept;
    throw InputError(
        error.file(), error.line(), error.field(),
        error.problem() + advice + " (sweep point " + point.suffix.substr(1) + ": " + values + ")");
  }
}

// After a sweep point failed with `error`: where the file's own values (the document with
// the sweep's values taken out again) fail on the same field, the error is the file's, and
// it is reported as the file has it, without the sweep point, which did not cause it.
void ThrowIfTheFileAloneFails(const YamlReader& reader, const YAML::Node& document,
                              const std::string& stem, const InputError& error) {
  try {
    ParseScenario(reader, document, stem);
  } catch (const InputError& own) {
    if (own.field() == error.field()) throw;
  } catch (const std::exception&) {
    // anything else of the file alone: the sweep point's error stands as reported
  }
}

std::vector<RunSpec> ParseRunsOf(const std::string& text, const std::string& path, bool sweep) {
  const YamlReader reader(path);
  YAML::Node document = reader.Parse(text);
  reader.RequireMap(document, "");
  const std::string stem = fs::path(path).stem().string();
  const std::vector<SweepPoint> points =
      sweep ? ExpandSweep(reader, document) : std::vector<SweepPoint>{SweepPoint{}};
  document.remove("sweep");
  std::vector<RunSpec> runs;
  std::map<std::string, std::set<std::string>> seen;  // per variant (AppendRuns)
  for (const SweepPoint& point : points) {
    // The point's values go into the one parsed document (its nodes keep their line
    // marks, which errors need) and are taken out again after parsing it.
    // (a swept field's own !degrees tag would convert the swept value, already read
    // in its own unit, again: it is taken off meanwhile)
    struct Original {
      YAML::Node node;
      std::string text, tag;
    };
    std::vector<Original> originals;
    for (const auto& [field_path, value] : point.values) {
      const auto steps = ParsePath(reader, document, "sweep", field_path);
      YAML::Node target = Resolve(reader, document, steps, document, "sweep", field_path);
      originals.push_back({target, target.Scalar(), target.Tag()});
      target = FormatNumber(value);
      target.SetTag("?");
    }
    const auto restore = [&originals] {
      for (auto original = originals.rbegin(); original != originals.rend(); ++original) {
        original->node = original->text;
        original->node.SetTag(original->tag);
      }
    };
    try {
      const Scenario scenario = ParseScenarioAt(reader, document, stem, point);
      restore();
      AppendRuns(scenario, point, seen, runs);
    } catch (const InputError& error) {
      restore();
      ThrowIfTheFileAloneFails(reader, document, stem, error);
      throw;
    }
  }
  return runs;
}

}  // namespace

long long MaxRecordedSteps(const Scenario& scenario) {
  return std::min(kMaxSteps,
                  static_cast<long long>(kMaxRecordedValues / RecordedValuesPerStep(scenario)));
}

std::vector<RunSpec> LoadRuns(const std::string& path) {
  return ParseRuns(YamlReader(path).ReadText(), path);
}

std::vector<RunSpec> ParseRuns(const std::string& text, const std::string& path) {
  return ParseRunsOf(text, path, true);
}

std::vector<RunSpec> LoadRunsWithoutSweep(const std::string& path) {
  return ParseRunsOf(YamlReader(path).ReadText(), path, false);
}

namespace {

// What a .yaml file kept in a folder of scenarios is when it is not a scenario: "a limits
// file" (lc3sim's limits.yaml, `joints` and an optional `robot`, beside the URDF it belongs
// to; MoveIt's joint_limits.yaml) or "a figure file" (`figure:`, for lc3sim render and
// plot); "" otherwise. A scenario has none of those top-level keys. Anything that does not
// read as one of them is left to the scenario parser, which names its problem.
std::string OtherYamlKind(const std::string& path) {
  try {
    const YAML::Node root = YamlReader(path).Load();
    if (!root.IsMap() || root["chains"]) return "";
    if (root["joints"] || root["joint_limits"]) return "a limits file";
    if (root["figure"]) return "a figure file (lc3sim render, plot)";
    return "";
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

namespace {

// `files` with each file once: one given twice (also as a folder's, or by another path)
// would produce its runs twice, which a batch must refuse as two files of one name.
std::vector<std::string> WithoutRepeats(const std::vector<std::string>& files,
                                        std::vector<std::string>* notes) {
  std::vector<std::string> once;
  for (const std::string& file : files) {
    std::error_code error;
    const auto same = std::find_if(once.begin(), once.end(), [&](const std::string& kept) {
      return fs::equivalent(kept, file, error);
    });
    if (same == once.end()) {
      once.push_back(file);
    } else if (notes) {
      notes->push_back(file + " is given twice (also as " + *same + "): read once");
    }
  }
  return once;
}

}  // namespace

std::vector<std::string> CollectScenarioFiles(const std::vector<std::string>& paths,
                                              std::vector<std::string>* notes) {
  std::vector<std::string> files;
  for (const std::string& path : paths) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      std::vector<std::string> found;
      int other_files = 0;
      for (const auto& entry : fs::directory_iterator(path, error)) {
        const std::string extension = entry.path().extension().string();
        if (!entry.is_regular_file() || (extension != ".yaml" && extension != ".yml")) continue;
        const std::string kind = OtherYamlKind(entry.path().string());
        if (!kind.empty()) {
          ++other_files;
          if (notes) {
            notes->push_back(entry.path().string() + " is " + kind +
                             ", not a scenario: skipped (the folder's scenarios are its other "
                             ".yaml files)");
          }
          continue;
        }
        found.push_back(entry.path().string());
      }
      if (found.empty()) {
        throw InputError(path, 0, "",
                         other_files > 0
                             ? "folder holds no .yaml scenario, only limits or figure files"
                             : "folder holds no .yaml scenario");
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(path, error)) {
      files.push_back(path);
    } else if (fs::exists(path, error)) {
      RequireInputFile(path, InputLimits::kScenarioBytes, "scenario");  // names what it is
    } else {
      throw InputError(path, 0, "", "no such scenario file or folder");
    }
  }
  return WithoutRepeats(files, notes);
}

std::vector<std::string> CollectWarnings(const std::vector<RunSpec>& runs) {
  std::vector<std::string> warnings;
  std::set<std::string> seen;
  for (const RunSpec& run : runs) {
    for (const ChainSpec& chain : run.scenario.chains) {
      for (const std::string& warning : chain.warnings) {
        if (seen.insert(warning).second) warnings.push_back(warning);
      }
    }
  }
  return warnings;
}

const ControllerSpec& ControllerFor(const RunSpec& run, const ChainSpec& chain) {
  const std::string& name = chain.controller.empty() ? run.variant : chain.controller;
  for (const ControllerSpec& spec : run.scenario.controllers) {
    if (spec.name == name) return spec;
  }
  return run.scenario.controllers.front();  // unreachable after validation
}

}  // namespace lc3sim::scenario
