#include "lc3sim/runner/run.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>

#include "lc3sim/control/dls.h"
#include "lc3sim/control/lc3.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/scenario/robot_library.h"
#include "lc3sim/sim/physics_engine.h"
#include "lc3sim/urdf/urdf.h"

namespace lc3sim::runner {
namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "RequestStop() must be async-signal-safe");

// A robot instance in the world and its full joint state.
struct RobotState {
  std::unique_ptr<kinematics::RobotModel> model;
  int engine_index = -1;
  std::vector<double> q, dq;          // true state, indexed like model->joints()
  std::vector<double> measured_q, measured_dq;  // what controllers see this step
  std::vector<double> previous_q, previous_dq;  // for the one-step delay
  std::vector<double> command;
};

// The reference of one chain: piecewise-constant targets or a circle, in the chain base B.
struct Reference {
  std::vector<Eigen::Isometry3d> X_BR;  // targets
  std::vector<double> switch_time;      // target j is active from switch_time[j]
  std::optional<scenario::CircleReference> circle;
  Eigen::Isometry3d X_B_start = Eigen::Isometry3d::Identity();
  Eigen::Vector3d circle_center_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d circle_normal_B = Eigen::Vector3d::UnitZ();

  int ActiveTarget(double t) const {
    int active = 0;
    for (size_t j = 1; j < switch_time.size(); ++j) {
      if (t >= switch_time[j] - 1e-12) active = static_cast<int>(j);
    }
    return active;
  }

  // Pose and feed-forward twist at time t.
  void At(double t, Eigen::Isometry3d& X_BR_out, control::Vector6d& V_ff) const {
    V_ff.setZero();
    if (!circle) {
      X_BR_out = X_BR[ActiveTarget(t)];
      return;
    }
    // Angular speed ramps up linearly over `ramp` seconds, then stays at 2π/period.
    const double omega = 2.0 * M_PI / circle->period;
    const double ramp = circle->ramp;
    const double angle = t < ramp ? 0.5 * omega * t * t / ramp : omega * (t - 0.5 * ramp);
    const double rate = t < ramp ? omega * t / ramp : omega;
    const Eigen::Vector3d arm = X_B_start.translation() - circle_center_B;
    const Eigen::Vector3d rotated = Eigen::AngleAxisd(angle, circle_normal_B) * arm;
    X_BR_out = X_B_start;
    X_BR_out.translation() = circle_center_B + rotated;
    V_ff.head<3>() = rate * circle_normal_B.cross(rotated);
  }
};

struct ChainRuntime {
  const scenario::ChainSpec* spec = nullptr;
  int robot = -1;
  std::unique_ptr<kinematics::ChainModel> chain;
  std::unique_ptr<kinematics::ChainData> data;       // at the measured q
  std::unique_ptr<kinematics::ChainData> true_data;  // at the simulated q
  Eigen::VectorXd true_q;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<control::ControllerInput> input;
  std::unique_ptr<control::ControllerOutput> output;
  std::vector<int> urdf_joint;  // chain joint i → robot joint index
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Reference reference;
};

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

}  // namespace

void RequestStop() { g_stop_requested.store(true, std::memory_order_relaxed); }
bool StopRequested() { return g_stop_requested.load(std::memory_order_relaxed); }

RunRecord ExecuteRun(const scenario::RunSpec& run) {
  const auto wall_start = Clock::now();
  const scenario::Scenario& s = run.scenario;
  RunRecord record;
  record.id = run.id;
  record.scenario = s.name;
  record.variant = run.variant;
  record.engine = scenario::ToString(s.sim.engine);
  record.dt = s.sim.dt;
  record.seed = s.sim.seed;
  try {
    sim::EngineOptions options;
    options.kind = s.sim.engine == scenario::Engine::kBullet ? sim::EngineKind::kBullet
                                                             : sim::EngineKind::kKinematic;
    options.dt = s.sim.dt;
    if (!s.sim.gravity) options.gravity.setZero();
    std::unique_ptr<sim::PhysicsEngine> engine = sim::MakePhysicsEngine(options);

    // world
    std::vector<RobotState> robots(s.robots.size());
    for (size_t r = 0; r < s.robots.size(); ++r) {
      RobotState& robot = robots[r];
      robot.model = std::make_unique<kinematics::RobotModel>(
          urdf::LoadUrdf(scenario::ResolveUrdfPath(s.robots[r].model)));
      robot.engine_index = engine->AddRobot(*robot.model, s.robots[r].X_W_root);
      const size_t joints = robot.model->joints().size();
      robot.q.assign(joints, 0.0);
      robot.dq.assign(joints, 0.0);
      robot.command.assign(joints, 0.0);
    }

    // chains, controllers, start state
    std::vector<ChainRuntime> chains(s.chains.size());
    for (size_t c = 0; c < s.chains.size(); ++c) {
      const scenario::ChainSpec& spec = s.chains[c];
      ChainRuntime& chain = chains[c];
      chain.spec = &spec;
      for (size_t r = 0; r < s.robots.size(); ++r) {
        if (s.robots[r].name == spec.robot) chain.robot = static_cast<int>(r);
      }
      const RobotState& robot = robots[chain.robot];
      chain.chain = std::make_unique<kinematics::ChainModel>(
          kinematics::MakeChain(*robot.model, spec.base_link, spec.tip_link));
      const kinematics::JointLimits limits =
          scenario::ResolveLimits(s.robots[chain.robot], spec, *chain.chain);
      const scenario::ControllerSpec& variant = scenario::ControllerFor(run, spec);
      chain.controller = MakeController(variant, spec.task, limits);
      const int n = chain.chain->dof();
      chain.data = std::make_unique<kinematics::ChainData>(*chain.chain);
      chain.true_data = std::make_unique<kinematics::ChainData>(*chain.chain);
      chain.true_q = Eigen::VectorXd::Zero(n);
      chain.input = std::make_unique<control::ControllerInput>(n);
      chain.output = std::make_unique<control::ControllerOutput>(n);
      for (const kinematics::ChainJoint& joint : chain.chain->joints()) chain.urdf_joint.push_back(joint.urdf_joint);
      chain.X_WB = s.robots[chain.robot].X_W_root * FixedLinkPose(*robot.model, spec.base_link);
      for (int i = 0; i < n; ++i) {
        robots[chain.robot].q[chain.urdf_joint[i]] = spec.start_q[i];
        robots[chain.robot].dq[chain.urdf_joint[i]] = spec.start_dq[i];
      }
      // the motors hold the start velocity when the run begins
      chain.controller->SetCurrentCommand(Eigen::Map<const Eigen::VectorXd>(spec.start_dq.data(), n));

      ChainRecord chain_record;
      chain_record.name = spec.name;
      chain_record.controller = std::string(chain.controller->name());
      chain_record.mode = std::string(chain.controller->mode());
      chain_record.variant = variant.name;
      for (const auto& joint : chain.chain->joints()) chain_record.joint_names.push_back(joint.name);
      chain_record.limits = limits;
      chain_record.position_tolerance = spec.position_tolerance;
      chain_record.orientation_tolerance = spec.orientation_tolerance;
      chain_record.dof = n;
      record.chains.push_back(std::move(chain_record));
    }
    for (RobotState& robot : robots) {
      engine->SetState(robot.engine_index, robot.q, robot.dq);
      robot.previous_q = robot.measured_q = robot.q;
      robot.previous_dq = robot.measured_dq = robot.dq;
    }

    // references, from the start pose
    for (size_t c = 0; c < chains.size(); ++c) {
      ChainRuntime& chain = chains[c];
      const scenario::ChainSpec& spec = *chain.spec;
      Eigen::VectorXd q_start = Eigen::Map<const Eigen::VectorXd>(spec.start_q.data(), spec.start_q.size());
      kinematics::ForwardKinematics(*chain.chain, q_start, *chain.data);
      const Eigen::Isometry3d X_BE0 = chain.data->X_BT;
      const Eigen::Isometry3d X_WE0 = chain.X_WB * X_BE0;
      Reference& reference = chain.reference;
      reference.X_B_start = X_BE0;
      ChainRecord& chain_record = record.chains[c];
      if (spec.circle) {
        reference.circle = spec.circle;
        reference.circle_center_B = chain.X_WB.inverse() * (X_WE0.translation() + spec.circle->center_offset);
        reference.circle_normal_B = chain.X_WB.linear().transpose() * spec.circle->normal;
        chain_record.final_target_is_last_segment = false;
      } else {
        std::vector<scenario::Target> targets = spec.targets;
        if (targets.empty()) targets.push_back(scenario::Target{});  // hold the start pose
        double time = 0.0;
        for (const scenario::Target& target : targets) {
          const Eigen::Isometry3d X_WR = scenario::TargetPose(target, X_WE0);
          reference.X_BR.push_back(chain.X_WB.inverse() * X_WR);
          reference.switch_time.push_back(time);
          chain_record.segment_end.push_back(X_WR.translation());
          time += target.hold;
        }
      }
    }

    // the control loop
    const long steps = std::lround(s.sim.duration / s.sim.dt);
    record.measurement_is_exact =
        s.sim.q_noise == 0.0 && s.sim.dq_noise == 0.0 && s.sim.delay_steps == 0 && s.sim.faults.empty();
    record.t.reserve(steps);
    for (size_t c = 0; c < chains.size(); ++c) {
      const size_t n = record.chains[c].dof;
      ChainRecord& r = record.chains[c];
      r.q.reserve(steps * n);
      r.dq.reserve(steps * n);
      r.dq_cmd.reserve(steps * n);
      r.true_q.reserve(steps * n);
      r.true_dq.reserve(steps * n);
      r.position_error.reserve(steps);
      r.orientation_error.reserve(steps);
      r.ee_position.reserve(steps);
      r.segment.reserve(steps);
      r.status.reserve(steps);
      r.controller_time_us.reserve(steps);
    }
    std::mt19937_64 noise_rng(s.sim.seed);
    std::normal_distribution<double> q_noise(0.0, s.sim.q_noise > 0 ? s.sim.q_noise : 1.0);
    std::normal_distribution<double> dq_noise(0.0, s.sim.dq_noise > 0 ? s.sim.dq_noise : 1.0);
    for (long k = 0; k < steps; ++k) {
      const double t = k * s.sim.dt;
      if (StopRequested()) throw std::runtime_error("interrupted at t = " + std::to_string(t) + " s");
      // measure: true state, plus seeded noise, optionally one step late
      for (RobotState& robot : robots) {
        engine->GetState(robot.engine_index, robot.q, robot.dq);
        for (size_t j = 0; j < robot.q.size(); ++j) {
          if (!std::isfinite(robot.dq[j]) || std::abs(robot.dq[j]) > s.sim.abort_joint_speed) {
            throw std::runtime_error("simulation unstable at t = " + std::to_string(t) + " s: joint '" +
                                     robot.model->joints()[j].name + "' speed " + std::to_string(robot.dq[j]) +
                                     " rad/s exceeds sim.abort_joint_speed " + std::to_string(s.sim.abort_joint_speed));
          }
        }
        const std::vector<double>& source_q = s.sim.delay_steps == 1 ? robot.previous_q : robot.q;
        const std::vector<double>& source_dq = s.sim.delay_steps == 1 ? robot.previous_dq : robot.dq;
        for (size_t j = 0; j < robot.q.size(); ++j) {
          robot.measured_q[j] = source_q[j] + (s.sim.q_noise > 0 ? q_noise(noise_rng) : 0.0);
          robot.measured_dq[j] = source_dq[j] + (s.sim.dq_noise > 0 ? dq_noise(noise_rng) : 0.0);
        }
        robot.previous_q = robot.q;
        robot.previous_dq = robot.dq;
        // injected measurement faults (sim.faults)
        for (const scenario::MeasurementFault& fault : s.sim.faults) {
          if (t < fault.at - 1e-12 || t >= fault.at + fault.duration - 1e-12) continue;
          const int j = robot.model->FindJoint(fault.joint);
          if (j < 0) continue;
          const double bad = fault.infinite ? std::numeric_limits<double>::infinity() : std::nan("");
          robot.measured_q[j] = bad;
          robot.measured_dq[j] = bad;
        }
      }
      record.t.push_back(t);
      for (size_t c = 0; c < chains.size(); ++c) {
        ChainRuntime& chain = chains[c];
        RobotState& robot = robots[chain.robot];
        control::ControllerInput& input = *chain.input;
        control::ControllerOutput& output = *chain.output;
        const int n = chain.chain->dof();
        for (int i = 0; i < n; ++i) {
          input.q[i] = robot.measured_q[chain.urdf_joint[i]];
          input.dq[i] = robot.measured_dq[chain.urdf_joint[i]];
        }
        kinematics::ForwardKinematics(*chain.chain, input.q, *chain.data);
        kinematics::ComputeJacobian(*chain.chain, *chain.data);
        input.X_WE = chain.data->X_BT;
        input.J = chain.data->J_BT_B;
        chain.reference.At(t, input.X_WR, input.V_WR_feedforward);

        const auto start = Clock::now();
        const control::StepStatus status = chain.controller->Step(input, output);
        const auto stop = Clock::now();

        // the tip as it really is: from the simulated state, not the measurement
        const Eigen::Isometry3d* X_BE_true = &chain.data->X_BT;
        if (!record.measurement_is_exact) {
          for (int i = 0; i < n; ++i) chain.true_q[i] = robot.q[chain.urdf_joint[i]];
          kinematics::ForwardKinematics(*chain.chain, chain.true_q, *chain.true_data);
          X_BE_true = &chain.true_data->X_BT;
        }
        const Eigen::Vector3d p_WE_true = (chain.X_WB * *X_BE_true).translation();

        ChainRecord& r = record.chains[c];
        const int segment = chain.reference.circle ? 0 : chain.reference.ActiveTarget(t);
        if (!chain.reference.circle && static_cast<int>(r.segment_start.size()) == segment) {
          r.segment_start.push_back(p_WE_true);
        }
        for (int i = 0; i < n; ++i) {
          r.q.push_back(input.q[i]);
          r.dq.push_back(input.dq[i]);
          r.dq_cmd.push_back(output.dq_command[i]);
          r.true_q.push_back(robot.q[chain.urdf_joint[i]]);
          r.true_dq.push_back(robot.dq[chain.urdf_joint[i]]);
          robot.command[chain.urdf_joint[i]] = output.dq_command[i];
        }
        r.position_error.push_back(control::PositionErrorNorm(*X_BE_true, input.X_WR));
        r.orientation_error.push_back(control::OrientationErrorAngle(*X_BE_true, input.X_WR));
        r.ee_position.push_back(p_WE_true);
        r.segment.push_back(segment);
        r.status.push_back(status);
        r.controller_time_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
      }
      for (RobotState& robot : robots) engine->SetVelocityCommand(robot.engine_index, robot.command);
      engine->Step();
    }
    for (size_t c = 0; c < chains.size(); ++c) record.chains[c].counters = chains[c].controller->counters();
  } catch (const std::exception& error) {
    record.failed = true;
    record.failure = error.what();
  }
  record.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return record;
}

}  // namespace lc3sim::runner
