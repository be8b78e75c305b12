#pragma once
/// \file
/// Scenarios (docs/scenarios.md): what to simulate, loaded from YAML, validated before any run, and
/// expanded (sweeps × controller variants) into runs with stable ids. Plain data: no
/// yaml-cpp type appears here. See scenarios/ur10_point.yaml for the annotated format.

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/kinematics/robot_model.h"
#include "lc3sim/sim/physics_engine.h"

namespace lc3sim::scenario {

/// `sim.faults[i]`: a measurement fault injected for robustness studies: from `at` for
/// `duration` seconds the measured position and velocity of `joint` read NaN (or Inf).
struct MeasurementFault {
  double at = 0.0;         ///< [s]
  double duration = 0.0;   ///< [s]
  std::string joint;       ///< a joint name of some robot of the scenario
  bool infinite = false;   ///< Inf instead of NaN
  std::string robot_name;  ///< `robot:` as written (needed where robots share joint names)
  int robot = -1;          ///< index into Scenario::robots of the robot whose joint it is
  int joint_index = -1;    ///< and the joint's index in that robot's model (RobotModel::joints())
};

/// The largest `sim.dt` a scenario may set [s]: the controllers' bound on their period.
constexpr double kMaxDt = control::kMaxDt;

/// `sim:` block.
struct SimSpec {
  sim::EngineKind engine = sim::EngineKind::kBullet;  ///< `sim.engine`: bullet or kinematic
  double dt = 1e-3;                                   ///< control = physics period [s]
  double duration = 5.0;                              ///< [s]
  unsigned seed = 1;                                  ///< seeds measurement noise
  double q_noise = 0.0;   ///< std. dev. of Gaussian noise on measured q [rad]
  double dq_noise = 0.0;  ///< std. dev. on measured q̇ [rad/s]
  int delay_steps = 0;    ///< the controller sees the state of this many steps ago (0 or 1)
  double abort_joint_speed = 100.0;  ///< a measured |q̇| above this ends the run as failed [rad/s]
  bool gravity = true;
  std::vector<MeasurementFault> faults;
};

/// `robots[i]`: a robot instance in the world.
struct RobotSpec {
  std::string name;   ///< instance name, unique in the scenario
  std::string model;  ///< built-in name or URDF path (resolved against the scenario's folder)
  Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();  ///< root link pose in world
  /// `robots[i].limits_file`: a limits file (lc3sim's or MoveIt's joint_limits.yaml),
  /// resolved against the scenario's folder; empty: LimitsPathFor(model).
  std::string limits_file;
  int line = 0;
  /// The loaded description, shared by every run that names the same URDF (loaded once
  /// per process).
  std::shared_ptr<const kinematics::RobotModel> robot_model;
  /// What its limits file gives that the robot cannot use (CheckLimitsFileJoints()),
  /// reported with each of its chains.
  std::vector<std::string> warnings;
};

/// A pose target of a chain, held for `hold` seconds (the last one until the end).
struct Target {
  enum class Frame { kStart, kWorld };
  Frame frame = Frame::kStart;  ///< kStart: offsets from the start pose, in world axes
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
  std::optional<Eigen::Vector3d> rpy;  ///< roll-pitch-yaw [rad]; absent: keep the start orientation
  double hold = 0.0;                   ///< [s]
};

/// A time-parameterised reference: the tip circles around `center` (offset from the start
/// position) in the plane normal to `normal`, starting at the start pose, orientation held.
struct CircleReference {
  Eigen::Vector3d center_offset = Eigen::Vector3d::Zero();  ///< [m], world axes
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double period = 4.0;  ///< [s]
  double ramp = 1.0;    ///< [s] of smooth angular-speed ramp-up
};

/// Joint-limit overrides of a chain; empty vectors keep the robot's values.
struct LimitOverrides {
  std::vector<double> q_min, q_max, dq_max, ddq_max, jerk_max;  ///< (n) each, or one for all
};

/// A controller variant: `controllers[i]`.
struct ControllerSpec {
  std::string name;  ///< e.g. lc3_robust, lc3_paper, dls
  enum class Type { kLc3, kDls } type = Type::kLc3;
  control::Lc3Parameters lc3 = control::Lc3Parameters::Robust();  ///< task part unused
  control::DlsParameters dls;                                     ///< task part unused
  int line = 0;  ///< line of its `controllers[i]` entry, for error messages
};
const char* ToString(ControllerSpec::Type type);

/// `chains[i]`: one controlled chain.
struct ChainSpec {
  std::string name;
  std::string robot;  ///< instance name
  std::string base_link, tip_link;
  std::string controller;                 ///< pinned variant name; empty: the run's variant
  control::TaskParameters task;           ///< dt is the scenario's
  std::vector<double> start_q, start_dq;  ///< (n) [rad], [rad/s]
  LimitOverrides limits;
  std::vector<Target> targets;
  std::optional<CircleReference> circle;
  double position_tolerance = 1e-3;     ///< convergence [m]
  double orientation_tolerance = 1e-2;  ///< convergence [rad]
  int line = 0;
  /// Resolved while validating: the chain cut from the robot, and the limits its
  /// controller uses (URDF, limits file, then `limits` overrides; see ResolveLimits()).
  std::shared_ptr<const kinematics::ChainModel> chain_model;
  kinematics::JointLimits joint_limits;
  /// What validation found worth saying but not refusing, each `file:line: field: text`
  /// (a joint the Bullet engine drives with unlimited effort); printed by validate and
  /// run, recorded in metrics.json (`warnings`).
  std::vector<std::string> warnings;
};

/// The limits file a robot's chains use: `limits_file`, else LimitsPathFor(model); "" for
/// none.
std::string LimitsFileOf(const RobotSpec& robot);

/// A whole scenario after validation.
struct Scenario {
  std::string name;
  int name_line = 0;  ///< line of `name:`; 0 when the name is the file's stem
  std::string file;
  std::string description;
  SimSpec sim;
  std::vector<RobotSpec> robots;
  std::vector<ChainSpec> chains;
  std::vector<ControllerSpec> controllers;
  /// `allow_outside_limits`: a start state outside the position or velocity limits is
  /// run as it is instead of refused (fast-start studies).
  bool allow_outside_limits = false;
};

/// One run: a scenario with its sweep values applied and one controller variant.
struct RunSpec {
  std::string id;       ///< stable: <scenario>[-g<i>|-r<i>]-<variant>
  std::string variant;  ///< controller variant of unpinned chains ("" when all are pinned)
  Scenario scenario;
  /// field path → value: the sweep point's, without the fields of other controllers
  std::map<std::string, double> sweep_values;
  std::vector<std::string> grid_paths;  ///< the sweep_values paths of `sweep.grid`, sorted
};

/// Loads, validates and expands one scenario file. Throws InputError
/// `file:line: field.path: problem, got value` for anything wrong, before any run.
std::vector<RunSpec> LoadRuns(const std::string& path);

/// The same for scenario text that `path` names (relative URDF paths resolve against its
/// folder). Throws InputError only.
std::vector<RunSpec> ParseRuns(const std::string& text, const std::string& path);

/// The runs of `path` with the file's own values, as if it had no `sweep:` (a replay's
/// recorded commands are measured against them). Throws InputError as LoadRuns.
std::vector<RunSpec> LoadRunsWithoutSweep(const std::string& path);

/// The most steps a run of `scenario` may record: 10⁷, and at most 5·10⁷ recorded values
/// (400 MB) over its chains' joints (README, "What lc3sim guarantees"); a replay's log rows
/// too.
long long MaxRecordedSteps(const Scenario& scenario);

/// Every distinct warning of `runs`' chains (ChainSpec::warnings), in order.
std::vector<std::string> CollectWarnings(const std::vector<RunSpec>& runs);

/// The .yaml files named by `paths` (files, or folders searched non-recursively), sorted.
/// In a folder, a limits file (a limits.yaml beside a URDF, MoveIt's joint_limits.yaml) is
/// no scenario: it is skipped, with a line in `notes` (when given) saying so. A file named
/// on its own is always read as a scenario. Throws InputError for a path that does not
/// exist or holds no scenario.
std::vector<std::string> CollectScenarioFiles(const std::vector<std::string>& paths,
                                              std::vector<std::string>* notes = nullptr);

/// The limits a chain's controller uses: the URDF's, then the robot's limits file, then the
/// scenario's overrides (the one place they are merged).
kinematics::JointLimits ResolveLimits(const RobotSpec& robot, const ChainSpec& chain,
                                      const kinematics::ChainModel& model);

/// Roll-pitch-yaw as scenario files write it: R = Rz(yaw) Ry(pitch) Rx(roll). [rad]
Eigen::Matrix3d RollPitchYaw(const Eigen::Vector3d& rpy);

/// World pose of a target, given the tip's world pose at the start X_WE0 (docs/scenarios.md,
/// `chains[i].targets`: kStart offsets the start position in world axes and turns the start
/// orientation).
Eigen::Isometry3d TargetPose(const Target& target, const Eigen::Isometry3d& X_WE0);

/// The controller variant a chain uses in a run.
const ControllerSpec& ControllerFor(const RunSpec& run, const ChainSpec& chain);

}  // namespace lc3sim::scenario
