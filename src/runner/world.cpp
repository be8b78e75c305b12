#include "runner/world.h"

#include <sstream>
#include <stdexcept>

#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"

namespace lc3sim::runner::internal {
namespace {

std::unique_ptr<control::Controller> MakeController(const scenario::ControllerSpec& spec,
                                                    const control::TaskParameters& task,
                                                    const kinematics::JointLimits& limits) {
  if (spec.type == scenario::ControllerSpec::Type::kDls) {
    control::DlsParameters parameters = spec.dls;
    parameters.task = task;
    return std::make_unique<control::DlsController>(parameters, limits);
  }
  control::Lc3Parameters parameters = spec.lc3;
  parameters.task = task;
  return std::make_unique<control::Lc3Controller>(parameters, limits);
}

// Pose of `link` in the robot's root frame; the base link of a chain must be rigidly
// attached to the root so that B does not move.
Eigen::Isometry3d FixedLinkPose(const kinematics::RobotModel& model, const std::string& link) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int l = model.FindLink(link); l >= 0 && model.links()[l].parent_joint >= 0;) {
    const kinematics::Joint& joint = model.joints()[model.links()[l].parent_joint];
    if (joint.type != kinematics::JointType::kFixed) {
      throw std::runtime_error("chain base link '" + link + "' moves with joint '" + joint.name +
                               "'; a base link must be fixed to the robot's root");
    }
    X = joint.X_PJ * X;
    l = joint.parent_link;
  }
  return X;
}

void AddRobots(const scenario::Scenario& s, World& world) {
  world.robots.resize(s.robots.size());
  for (size_t r = 0; r < s.robots.size(); ++r) {
    RobotState& robot = world.robots[r];
    robot.model = s.robots[r].robot_model.get();
    robot.engine_index = world.engine->AddRobot(*robot.model, s.robots[r].X_W_root);
    const size_t joints = robot.model->joints().size();
    robot.q.assign(joints, 0.0);
    robot.dq.assign(joints, 0.0);
    robot.command.assign(joints, 0.0);
    robot.effort.assign(joints, 0.0);
  }
}

// "a, b, c" of `values`.
std::string Listed(const control::Vector6d& values) {
  std::ostringstream text;
  for (int i = 0; i < values.size(); ++i) text << (i ? ", " : "") << values[i];
  return text.str();
}

// The chain's identity and limits as metrics and traces report them.
ChainRecord DescribeChain(const ChainRuntime& chain, const scenario::ControllerSpec& variant) {
  const scenario::ChainSpec& spec = *chain.spec;
  ChainRecord record;
  record.name = spec.name;
  record.controller = std::string(chain.controller->name());
  record.mode = std::string(chain.controller->mode());
  record.variant = variant.name;
  for (const auto& joint : chain.chain->joints()) record.joint_names.push_back(joint.name);
  record.limits = spec.joint_limits;
  record.position_tolerance = spec.position_tolerance;
  record.orientation_tolerance = spec.orientation_tolerance;
  record.task_axes = spec.task.axes;
  record.dof = chain.chain->dof();
  const control::Vector6d& gains = chain.controller->task().gains;
  if (gains != spec.task.gains) {  // the controller changed a gain the user set: say so
    record.warnings.push_back("controller '" + variant.name + "': jerk_limit caps the task " +
                              "gains at 1/(2T) so that the loop stays damped " +
                              "(docs/controllers.md, \"Jerk limit\"): [" + Listed(spec.task.gains) +
                              "] -> [" + Listed(gains) + "] 1/s");
  }
  return record;
}

// The chain's kinematics, controller and start state; the controller starts from the
// start velocity, which the motors hold when the run begins.
ChainRuntime SetUpChain(const scenario::RunSpec& run, const scenario::ChainSpec& spec, World& world,
                        RunRecord& record) {
  const scenario::Scenario& s = run.scenario;
  ChainRuntime chain;
  chain.spec = &spec;
  for (size_t r = 0; r < s.robots.size(); ++r) {
    if (s.robots[r].name == spec.robot) chain.robot = static_cast<int>(r);
  }
  RobotState& robot = world.robots[chain.robot];
  chain.chain = spec.chain_model.get();
  const scenario::ControllerSpec& variant = scenario::ControllerFor(run, spec);
  chain.controller = MakeController(variant, spec.task, spec.joint_limits);
  const int n = chain.chain->dof();
  chain.data = std::make_unique<kinematics::ChainData>(*chain.chain);
  chain.true_data = std::make_unique<kinematics::ChainData>(*chain.chain);
  chain.true_q = Eigen::VectorXd::Zero(n);
  chain.input = std::make_unique<control::ControllerInput>(n);
  chain.output = std::make_unique<control::ControllerOutput>(n);
  for (const kinematics::ChainJoint& joint : chain.chain->joints())
    chain.urdf_joint.push_back(joint.urdf_joint);
  chain.X_WB = s.robots[chain.robot].X_W_root * FixedLinkPose(*robot.model, spec.base_link);
  for (int i = 0; i < n; ++i) {
    robot.q[chain.urdf_joint[i]] = spec.start_q[i];
    robot.dq[chain.urdf_joint[i]] = spec.start_dq[i];
  }
  chain.controller->SetCurrentCommand(Eigen::Map<const Eigen::VectorXd>(spec.start_dq.data(), n));
  record.chains.push_back(DescribeChain(chain, variant));
  return chain;
}

// The reference from the start pose; the straight segments the tip should follow.
void SetUpReference(ChainRuntime& chain, ChainRecord& record) {
  const scenario::ChainSpec& spec = *chain.spec;
  const Eigen::VectorXd q_start =
      Eigen::Map<const Eigen::VectorXd>(spec.start_q.data(), spec.start_q.size());
  kinematics::ForwardKinematics(*chain.chain, q_start, *chain.data);
  chain.reference = Reference(spec, chain.X_WB, chain.data->X_BT);
  // a circle has no last target: a chain converges when it tracks the moving reference
  // within the tolerances from some step to the end (README, "Metrics": converged)
  record.final_target_is_last_segment = true;
  record.moving_reference = chain.reference.is_circle();
  record.tracking_start_s = spec.circle ? spec.circle->ramp : 0.0;
  record.segment_end = chain.reference.target_positions_W();
}

}  // namespace

World BuildWorld(const scenario::RunSpec& run, RunRecord& record) {
  const scenario::Scenario& s = run.scenario;
  sim::EngineOptions options;
  options.kind = s.sim.engine;
  options.dt = s.sim.dt;
  if (!s.sim.gravity) options.gravity.setZero();
  World world;
  world.engine = sim::MakePhysicsEngine(options);
  AddRobots(s, world);
  for (const scenario::ChainSpec& spec : s.chains)
    world.chains.push_back(SetUpChain(run, spec, world, record));
  for (RobotState& robot : world.robots) {
    world.engine->SetState(robot.engine_index, robot.q, robot.dq);
    robot.previous_q = robot.measured_q = robot.q;
    robot.previous_dq = robot.measured_dq = robot.dq;
  }
  for (size_t c = 0; c < world.chains.size(); ++c)
    SetUpReference(world.chains[c], record.chains[c]);
  return world;
}

}  // namespace lc3sim::runner::internal
