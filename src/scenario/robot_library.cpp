#include "lc3sim/scenario/robot_library.h"

#include <cstdlib>
#include <filesystem>
#include <limits>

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

void ApplyLimitsFile(const std::string& path, const kinematics::ChainModel& chain,
                     kinematics::JointLimits& limits) {
  const YamlReader reader(path);
  const YAML::Node root = reader.Load();
  reader.AllowKeys(root, "", {"robot", "joints"});
  const YAML::Node joints = root["joints"];
  if (!joints) reader.Fail(root, "joints", "missing");
  reader.RequireMap(joints, "joints");
  for (const auto& entry : joints) {
    const std::string name = entry.first.Scalar();
    const std::string field = Join("joints", name);
    reader.AllowKeys(entry.second, field, {"ddq_max", "ddq_min", "dq_max", "jerk_max"});
    int index = -1;
    for (int i = 0; i < chain.dof(); ++i) {
      if (chain.joints()[i].name == name) index = i;
    }
    const YAML::Node ddq_max = entry.second["ddq_max"];
    if (!ddq_max) reader.Fail(entry.second, Join(field, "ddq_max"), "missing");
    const double upper = reader.Number(ddq_max, Join(field, "ddq_max"));
    if (!(upper > 0.0))
      reader.Fail(ddq_max, Join(field, "ddq_max"), "must be > 0, got " + ddq_max.Scalar());
    double lower = -upper;
    if (const YAML::Node ddq_min = entry.second["ddq_min"]) {
      lower = reader.Number(ddq_min, Join(field, "ddq_min"));
      if (!(lower < 0.0))
        reader.Fail(ddq_min, Join(field, "ddq_min"), "must be < 0, got " + ddq_min.Scalar());
    }
    double velocity = -1.0;
    if (const YAML::Node dq_max = entry.second["dq_max"]) {
      velocity = reader.Number(dq_max, Join(field, "dq_max"));
      if (!(velocity > 0.0))
        reader.Fail(dq_max, Join(field, "dq_max"), "must be > 0, got " + dq_max.Scalar());
    }
    double jerk = std::numeric_limits<double>::infinity();
    if (const YAML::Node jerk_max = entry.second["jerk_max"]) {
      jerk = reader.Number(jerk_max, Join(field, "jerk_max"));
      if (!(jerk > 0.0))
        reader.Fail(jerk_max, Join(field, "jerk_max"), "must be > 0, got " + jerk_max.Scalar());
    }
    if (index < 0) continue;  // a joint of another chain of the same robot
    limits.jerk_max[index] = jerk;
    limits.ddq_max[index] = upper;
    limits.ddq_min[index] = lower;
    if (velocity > 0.0) {
      limits.dq_max[index] = velocity;
      limits.dq_min[index] = -velocity;
    }
  }
}

LoadedChain LoadChain(const std::string& robot, const std::string& base_link,
                      const std::string& tip_link) {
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
  kinematics::JointLimits limits = kinematics::LimitsFromChain(chain);
  if (const std::string limits_path = LimitsPathFor(robot); !limits_path.empty()) {
    ApplyLimitsFile(limits_path, chain, limits);
  }
  return LoadedChain{std::move(model), std::move(chain), std::move(limits)};
}

}  // namespace lc3sim::scenario
