#include "lc3sim/scenario/robot_library.h"

#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <limits>
#include <optional>

#include "lc3sim/common/edit_distance.h"
#include "lc3sim/common/input_error.h"
#include "lc3sim/urdf/urdf.h"
#include "scenario/yaml_reader.h"

namespace lc3sim::scenario {
namespace fs = std::filesystem;

std::string RobotsDirectory() {
  if (const char* dir = std::getenv("LC3SIM_ROBOTS_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  // An installed lc3sim: PREFIX/bin/lc3sim finds PREFIX/share/lc3sim/robots, wherever
  // PREFIX was put (cmake --install --prefix is chosen after the build).
  std::error_code error;
  const fs::path executable = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    const fs::path installed = executable.parent_path() / LC3SIM_ROBOTS_DIR_FROM_EXECUTABLE;
    if (fs::is_directory(installed, error)) return installed.lexically_normal().string();
  }
  return LC3SIM_SOURCE_ROBOTS_DIR;
}

std::vector<std::string> BuiltinRobots() { return {"baxter", "panda", "ur10"}; }

std::string BuiltinRobotNames() {
  std::string names;
  for (const std::string& name : BuiltinRobots()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

static bool IsBuiltin(const std::string& robot) {
  for (const std::string& name : BuiltinRobots()) {
    if (name == robot) return true;
  }
  return false;
}

std::string ResolveUrdfPath(const std::string& robot) {
  if (IsBuiltin(robot)) return (fs::path(RobotsDirectory()) / robot / (robot + ".urdf")).string();
  return robot;
}

std::string LimitsPathFor(const std::string& robot) {
  const fs::path path = IsBuiltin(robot) ? fs::path(RobotsDirectory()) / robot / "limits.yaml"
                                         : fs::path(robot).parent_path() / "limits.yaml";
  std::error_code error;
  return fs::is_regular_file(path, error) ? path.string() : std::string();
}

namespace {

// The chain index of joint `name`, or -1 (a joint of another chain of the same robot).
int ChainIndex(const kinematics::ChainModel& chain, const std::string& name) {
  for (int i = 0; i < chain.dof(); ++i) {
    if (chain.joints()[i].name == name) return i;
  }
  return -1;
}

// A number of the file that must be > 0.
double PositiveNumber(const YamlReader& reader, const YAML::Node& node, const std::string& field) {
  const double value = reader.Number(node, field);
  if (!(value > 0.0)) reader.Fail(node, field, "must be > 0, got " + node.Scalar());
  return value;
}

// lc3sim's own format: `joints: {NAME: {ddq_max, ddq_min, dq_max, jerk_max}}`.
void ApplyLc3simLimits(const YamlReader& reader, const YAML::Node& root,
                       const kinematics::ChainModel& chain, kinematics::JointLimits& limits) {
  reader.AllowKeys(root, "", {"robot", "joints"});
  const YAML::Node joints = root["joints"];
  if (!joints) reader.Fail(root, "joints", "missing (or joint_limits: for a MoveIt file)");
  reader.RequireMap(joints, "joints");
  for (const auto& entry : joints) {
    const std::string name = entry.first.Scalar();
    const std::string field = Join("joints", name);
    reader.AllowKeys(entry.second, field, {"ddq_max", "ddq_min", "dq_max", "jerk_max"});
    const YAML::Node ddq_max = entry.second["ddq_max"];
    if (!ddq_max) reader.Fail(entry.second, Join(field, "ddq_max"), "missing");
    const double upper = PositiveNumber(reader, ddq_max, Join(field, "ddq_max"));
    double lower = -upper;
    if (const YAML::Node ddq_min = entry.second["ddq_min"]) {
      lower = reader.Number(ddq_min, Join(field, "ddq_min"));
      if (!(lower < 0.0))
        reader.Fail(ddq_min, Join(field, "ddq_min"), "must be < 0, got " + ddq_min.Scalar());
    }
    double velocity = -1.0;
    if (const YAML::Node dq_max = entry.second["dq_max"])
      velocity = PositiveNumber(reader, dq_max, Join(field, "dq_max"));
    double jerk = std::numeric_limits<double>::infinity();
    if (const YAML::Node jerk_max = entry.second["jerk_max"])
      jerk = PositiveNumber(reader, jerk_max, Join(field, "jerk_max"));
    const int index = ChainIndex(chain, name);
    if (index < 0) continue;
    limits.jerk_max[index] = jerk;
    limits.ddq_max[index] = upper;
    limits.ddq_min[index] = lower;
    if (velocity > 0.0) {
      limits.dq_max[index] = velocity;
      limits.dq_min[index] = -velocity;
    }
  }
}

// One `has_X_limits` / `max_X` pair of a MoveIt entry: the value when the flag is true
// (the value is then required), nothing when it is false or absent.
std::optional<double> MoveItLimit(const YamlReader& reader, const YAML::Node& entry,
                                  const std::string& field, const char* flag, const char* value) {
  if (!entry[flag] || !reader.Bool(entry[flag], Join(field, flag))) return std::nullopt;
  if (!entry[value])
    reader.Fail(entry, Join(field, value), std::string("missing (") + flag + " is true)");
  return PositiveNumber(reader, entry[value], Join(field, value));
}

// The limits one MoveIt entry gives (absent: the flag is false or missing).
struct MoveItEntry {
  std::optional<double> velocity, acceleration, deceleration, jerk;  // magnitudes
  std::optional<std::pair<double, double>> position;                 // [min, max]
};

MoveItEntry ReadMoveItEntry(const YamlReader& reader, const YAML::Node& e,
                            const std::string& field) {
  reader.AllowKeys(
      e, field,
      {"has_position_limits", "min_position", "max_position", "has_velocity_limits", "max_velocity",
       "has_acceleration_limits", "max_acceleration", "has_deceleration_limits", "max_deceleration",
       "has_jerk_limits", "max_jerk", "has_effort_limits", "max_effort", "angle_wraparound"});
  MoveItEntry out;
  out.velocity = MoveItLimit(reader, e, field, "has_velocity_limits", "max_velocity");
  out.acceleration = MoveItLimit(reader, e, field, "has_acceleration_limits", "max_acceleration");
  // ros2_control writes max_deceleration as a magnitude, MoveIt 1 as a negative number
  const std::string decel = Join(field, "max_deceleration");
  if (e["has_deceleration_limits"] &&
      reader.Bool(e["has_deceleration_limits"], Join(field, "has_deceleration_limits"))) {
    if (!e["max_deceleration"]) reader.Fail(e, decel, "missing (has_deceleration_limits is true)");
    out.deceleration = std::abs(reader.Number(e["max_deceleration"], decel));
    if (!(*out.deceleration > 0.0)) reader.Fail(e["max_deceleration"], decel, "must not be 0");
  }
  out.jerk = MoveItLimit(reader, e, field, "has_jerk_limits", "max_jerk");
  MoveItLimit(reader, e, field, "has_effort_limits", "max_effort");  // checked, not used
  if (e["has_position_limits"] &&
      reader.Bool(e["has_position_limits"], Join(field, "has_position_limits"))) {
    for (const char* key : {"min_position", "max_position"}) {
      if (!e[key]) reader.Fail(e, Join(field, key), "missing (has_position_limits is true)");
    }
    out.position = {reader.Number(e["min_position"], Join(field, "min_position")),
                    reader.Number(e["max_position"], Join(field, "max_position"))};
    if (out.position->first > out.position->second)
      reader.Fail(e["min_position"], Join(field, "min_position"),
                  "must be ≤ max_position, got " + e["min_position"].Scalar() + " > " +
                      e["max_position"].Scalar());
  }
  if (e["angle_wraparound"]) reader.Bool(e["angle_wraparound"], Join(field, "angle_wraparound"));
  return out;
}

// MoveIt's joint_limits.yaml: `joint_limits: {NAME: {has_velocity_limits, max_velocity,
// has_acceleration_limits, max_acceleration, has_jerk_limits, max_jerk, ...}}`.
// Position limits replace the URDF's when has_position_limits is true; effort stays the
// URDF's (max_effort is checked only).
void ApplyMoveItLimits(const YamlReader& reader, const YAML::Node& root,
                       const kinematics::ChainModel& chain, kinematics::JointLimits& limits) {
  reader.AllowKeys(root, "",
                   {"joint_limits", "default_velocity_scaling_factor",
                    "default_acceleration_scaling_factor", "cartesian_limits"});
  const YAML::Node joints = root["joint_limits"];
  reader.RequireMap(joints, "joint_limits");
  for (const auto& entry : joints) {
    const std::string name = entry.first.Scalar();
    const MoveItEntry e = ReadMoveItEntry(reader, entry.second, Join("joint_limits", name));
    const int index = ChainIndex(chain, name);
    if (index < 0) continue;  // a joint of another chain of the same robot
    if (e.velocity) {
      limits.dq_max[index] = *e.velocity;
      limits.dq_min[index] = -*e.velocity;
    }
    if (e.acceleration) {
      limits.ddq_max[index] = *e.acceleration;
      limits.ddq_min[index] = -*e.acceleration;
    }
    if (e.deceleration) limits.ddq_min[index] = -*e.deceleration;
    if (e.jerk) limits.jerk_max[index] = *e.jerk;
    if (e.position) {
      limits.q_min[index] = e.position->first;
      limits.q_max[index] = e.position->second;
    }
  }
}

}  // namespace

void ApplyLimitsFile(const std::string& path, const kinematics::ChainModel& chain,
                     kinematics::JointLimits& limits) {
  const YamlReader reader(path);
  const YAML::Node root = reader.Load();
  reader.RequireMap(root, "");
  if (root["joint_limits"])
    ApplyMoveItLimits(reader, root, chain, limits);
  else
    ApplyLc3simLimits(reader, root, chain, limits);
}

namespace {

// The robot's joint names, for a message, and the one nearest `name` (a typo's fix).
std::string JointsAndNearest(const kinematics::RobotModel& robot, const std::string& name) {
  std::vector<std::string> names;
  std::string joints;
  for (const kinematics::Joint& joint : robot.joints()) {
    names.push_back(joint.name);
    joints += (joints.empty() ? "" : ", ") + joint.name;
  }
  const std::string nearest = NearestName(name, names);
  return (nearest.empty() ? "" : "; did you mean '" + nearest + "'?") + " (its joints: " + joints +
         ")";
}

}  // namespace

std::vector<std::string> CheckLimitsFileJoints(const std::string& path,
                                               const kinematics::RobotModel& robot) {
  const YamlReader reader(path);
  const YAML::Node root = reader.Load();
  std::vector<std::string> warnings;
  if (!root.IsMap()) return warnings;  // ApplyLimitsFile() names what is wrong with it
  const bool moveit = static_cast<bool>(root["joint_limits"]);
  const YAML::Node joints = moveit ? root["joint_limits"] : root["joints"];
  if (joints && joints.IsMap()) {
    for (const auto& entry : joints) {
      const std::string name = entry.first.Scalar();
      if (robot.FindJoint(name) >= 0) continue;
      const std::string field = Join(moveit ? "joint_limits" : "joints", name);
      const std::string problem = "the robot '" + robot.name() + "' has no joint '" + name + "'" +
                                  JointsAndNearest(robot, name);
      if (!moveit) reader.Fail(entry.first, field, problem);
      warnings.push_back(InputError(path, YamlReader::Line(entry.first), field,
                                    problem + "; its limits are not used")
                             .what());
    }
  }
  if (!moveit && root["robot"] && root["robot"].IsScalar() &&
      root["robot"].Scalar() != robot.name()) {
    warnings.push_back(InputError(path, YamlReader::Line(root["robot"]), "robot",
                                  "names '" + root["robot"].Scalar() +
                                      "', but the URDF's robot is '" + robot.name() +
                                      "': the limits file of another robot?")
                           .what());
  }
  return warnings;
}

std::string MovingBaseProblem(const kinematics::RobotModel& model, const std::string& base_link) {
  std::string moving, above;  // the moving joints on the way up; the link above the last
  for (int l = model.FindLink(base_link); l >= 0 && model.links()[l].parent_joint >= 0;) {
    const kinematics::Joint& joint = model.joints()[model.links()[l].parent_joint];
    l = joint.parent_link;
    if (joint.type == kinematics::JointType::kFixed) continue;
    moving += (moving.empty() ? "" : ", ") + joint.name + " (" + model.source() + ":" +
              std::to_string(joint.line) + ")";
    above = model.links()[l].name;
  }
  if (moving.empty()) return "";
  return "link '" + base_link + "' moves with joint " + moving +
         ", and a chain's base must be fixed to the robot's root (its frame is the task's "
         "frame); start the chain at '" +
         above + "', with those joints in it";
}

LoadedChain LoadChain(const std::string& robot, const std::string& base_link,
                      const std::string& tip_link, const std::string& limits_file) {
  const std::string urdf = ResolveUrdfPath(robot);
  if (!IsBuiltin(robot) && !fs::exists(urdf)) {
    throw InputError(robot, 0, "",
                     "no such URDF file, and not a built-in robot (" + BuiltinRobotNames() + ")");
  }
  kinematics::RobotModel model = urdf::LoadUrdf(urdf);
  const std::string base = base_link.empty() && model.root_link() >= 0
                               ? model.links()[model.root_link()].name
                               : base_link;
  kinematics::ChainModel chain = kinematics::MakeChain(model, base, tip_link);
  if (chain.dof() == 0) {  // a controller would refuse it, naming nothing of the chain
    throw InputError(urdf, 0, "tip_link",
                     "the chain " + base + " → " + tip_link + " has no moving joint");
  }
  kinematics::JointLimits limits = kinematics::LimitsFromChain(chain);
  std::vector<std::string> warnings;
  const std::string limits_path = limits_file.empty() ? LimitsPathFor(robot) : limits_file;
  if (!limits_path.empty()) {
    ApplyLimitsFile(limits_path, chain, limits);
    warnings = CheckLimitsFileJoints(limits_path, model);
  }
  return LoadedChain{std::move(model), std::move(chain), std::move(limits), std::move(warnings)};
}

}  // namespace lc3sim::scenario
