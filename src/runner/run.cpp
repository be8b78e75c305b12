#include "lc3sim/runner/run.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

#include "runner/measurement.h"
#include "runner/world.h"

namespace lc3sim::runner {
namespace {

using Clock = std::chrono::steady_clock;
using internal::ChainRuntime;
using internal::ControlChain;
using internal::RecordChain;
using internal::RobotState;
using internal::World;

std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "RequestStop() must be async-signal-safe");

void ReserveRecord(RunRecord& record, long steps) {
  record.t.reserve(steps);
  for (ChainRecord& r : record.chains) {
    const size_t n = r.dof;
    for (std::vector<double>* joint_values :
         {&r.q, &r.dq, &r.dq_cmd, &r.true_q, &r.true_dq, &r.effort}) {
      joint_values->reserve(steps * n);
    }
    r.position_error.reserve(steps);
    r.orientation_error.reserve(steps);
    r.ee_position.reserve(steps);
    r.segment.reserve(steps);
    r.reference_position.reserve(steps);
    r.reference_quaternion.reserve(steps);
    r.status.reserve(steps);
    r.controller_time_us.reserve(steps);
  }
}

// Reads the simulated state back and ends the run if it has blown up.
void ReadState(const World& world, const scenario::SimSpec& sim, double t, RobotState& robot) {
  world.engine->GetState(robot.engine_index, robot.q, robot.dq);
  for (size_t j = 0; j < robot.q.size(); ++j) {
    if (!std::isfinite(robot.dq[j]) || std::abs(robot.dq[j]) > sim.abort_joint_speed) {
      throw std::runtime_error(
          "simulation unstable at t = " + std::to_string(t) + " s: joint '" +
          robot.model->joints()[j].name + "' speed " + std::to_string(robot.dq[j]) +
          " rad/s exceeds sim.abort_joint_speed " + std::to_string(sim.abort_joint_speed));
    }
  }
}

// The motors' effort over the step just taken, one sample per control step.
void RecordEffort(World& world, RunRecord& record) {
  for (RobotState& robot : world.robots)
    world.engine->GetJointEffort(robot.engine_index, robot.effort);
  for (size_t c = 0; c < world.chains.size(); ++c) {
    const internal::ChainRuntime& chain = world.chains[c];
    const RobotState& robot = world.robots[chain.robot];
    for (const int joint : chain.urdf_joint) record.chains[c].effort.push_back(robot.effort[joint]);
  }
}

}  // namespace

namespace internal {

control::StepStatus ControlChain(double t, ChainRuntime& chain, RobotState& robot,
                                 const Eigen::Isometry3d* X_BR) {
  control::ControllerInput& input = *chain.input;
  const int n = chain.chain->dof();
  for (int i = 0; i < n; ++i) {
    input.q[i] = robot.measured_q[chain.urdf_joint[i]];
    input.dq[i] = robot.measured_dq[chain.urdf_joint[i]];
  }
  kinematics::ForwardKinematics(*chain.chain, input.q, *chain.data);
  kinematics::ComputeJacobian(*chain.chain, *chain.data);
  input.X_BE = chain.data->X_BT;
  input.J = chain.data->J_BT_B;
  if (X_BR) {  // a replayed log's own reference pose, held (no feed-forward)
    input.X_BR = *X_BR;
    input.V_BR_feedforward.setZero();
  } else {
    chain.reference.At(t, input.X_BR, input.V_BR_feedforward);
  }
  const control::StepStatus status = chain.controller->Step(input, *chain.output);
  for (int i = 0; i < n; ++i) robot.command[chain.urdf_joint[i]] = chain.output->dq_command[i];
  return status;
}

// Appends the reference pose in world; a held target's is the previous step's.
void RecordReference(const ChainRuntime& chain, int segment, ChainRecord& r) {
  if (!chain.reference.is_circle() && !r.segment.empty() && r.segment.back() == segment) {
    r.reference_position.push_back(r.reference_position.back());
    r.reference_quaternion.push_back(r.reference_quaternion.back());
    return;
  }
  const Eigen::Isometry3d X_WR = chain.X_WB * chain.input->X_BR;
  Eigen::Quaterniond q(X_WR.linear());
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one of the two signs, so plots do not jump
  r.reference_position.push_back(X_WR.translation());
  r.reference_quaternion.emplace_back(q.w(), q.x(), q.y(), q.z());
}

// Appends the step's samples of one chain; the tip as it really is, from the simulated
// state (the measured one when they agree).
void RecordChain(double t, bool measurement_exact, ChainRuntime& chain, const RobotState& robot,
                 control::StepStatus status, ChainRecord& r) {
  const control::ControllerInput& input = *chain.input;
  const int n = chain.chain->dof();
  const Eigen::Isometry3d* X_BE_true = &chain.data->X_BT;
  if (!measurement_exact) {
    for (int i = 0; i < n; ++i) chain.true_q[i] = robot.q[chain.urdf_joint[i]];
    kinematics::ForwardKinematics(*chain.chain, chain.true_q, *chain.true_data);
    X_BE_true = &chain.true_data->X_BT;
  }
  const Eigen::Vector3d p_WE_true = (chain.X_WB * *X_BE_true).translation();
  const int segment = chain.reference.ActiveTarget(t);
  if (!chain.reference.is_circle() && static_cast<int>(r.segment_start.size()) == segment) {
    r.segment_start.push_back(p_WE_true);
  }
  // whole rows at once: one capacity check and a copy each instead of one per joint
  r.q.insert(r.q.end(), input.q.data(), input.q.data() + n);
  r.dq.insert(r.dq.end(), input.dq.data(), input.dq.data() + n);
  const Eigen::VectorXd& dq_command = chain.output->dq_command;
  r.dq_cmd.insert(r.dq_cmd.end(), dq_command.data(), dq_command.data() + n);
  for (int i = 0; i < n; ++i) {
    r.true_q.push_back(robot.q[chain.urdf_joint[i]]);
    r.true_dq.push_back(robot.dq[chain.urdf_joint[i]]);
  }
  r.position_error.push_back(control::PositionErrorNorm(*X_BE_true, input.X_BR));
  r.orientation_error.push_back(control::OrientationErrorAngle(*X_BE_true, input.X_BR));
  r.ee_position.push_back(p_WE_true);
  RecordReference(chain, segment, r);
  r.segment.push_back(segment);
  r.status.push_back(status);
  r.controller_time_us.push_back(chain.output->step_duration_us);
}

RunRecord RecordRun(const scenario::RunSpec& run, const std::string& engine,
                    const std::function<void(RunRecord&)>& body) {
  const auto wall_start = Clock::now();
  RunRecord record;
  record.id = run.id;
  record.scenario = run.scenario.name;
  record.variant = run.variant;
  record.engine = engine;
  record.dt = run.scenario.sim.dt;
  record.seed = run.scenario.sim.seed;
  try {
    body(record);
  } catch (const std::exception& error) {
    record.failed = true;
    record.failure = error.what();
  }
  record.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  return record;
}

}  // namespace internal

namespace {

// ChainRecord::final_jacobian_min_singular_value, from the last recorded simulated q.
void RecordFinalSingularValue(ChainRuntime& chain, ChainRecord& r) {
  const int n = chain.chain->dof();
  if (r.true_q.size() < static_cast<size_t>(n)) return;  // no step
  chain.true_q = Eigen::Map<const Eigen::VectorXd>(r.true_q.data() + r.true_q.size() - n, n);
  kinematics::ForwardKinematics(*chain.chain, chain.true_q, *chain.true_data);
  kinematics::ComputeJacobian(*chain.chain, *chain.true_data);
  const int rows = control::TaskRows(r.task_axes);
  const Eigen::MatrixXd task = chain.true_data->J_BT_B.topRows(rows);
  // fewer joints than task rows: J Jᵀ is singular, the task has a direction no joint moves
  r.final_jacobian_min_singular_value =
      n < rows ? 0.0 : Eigen::JacobiSVD<Eigen::MatrixXd>(task).singularValues().minCoeff();
}

void RunLoop(const scenario::Scenario& s, World& world, RunRecord& record) {
  internal::MeasurementModel measurement(s.sim);
  record.measurement_is_exact = measurement.exact();
  const long steps = std::lround(s.sim.duration / s.sim.dt);
  ReserveRecord(record, steps);
  for (long k = 0; k < steps; ++k) {
    const double t = k * s.sim.dt;
    if (StopRequested()) throw std::runtime_error("interrupted at t = " + std::to_string(t) + " s");
    for (size_t r = 0; r < world.robots.size(); ++r) {
      ReadState(world, s.sim, t, world.robots[r]);
      measurement.Measure(t, static_cast<int>(r), world.robots[r]);
    }
    record.t.push_back(t);
    for (size_t c = 0; c < world.chains.size(); ++c) {
      ChainRuntime& chain = world.chains[c];
      RobotState& robot = world.robots[chain.robot];
      const control::StepStatus status = ControlChain(t, chain, robot);
      RecordChain(t, measurement.exact(), chain, robot, status, record.chains[c]);
    }
    for (RobotState& robot : world.robots)
      world.engine->SetVelocityCommand(robot.engine_index, robot.command);
    world.engine->Step();
    RecordEffort(world, record);
  }
  for (size_t c = 0; c < world.chains.size(); ++c) {
    record.chains[c].counters = world.chains[c].controller->counters();
    RecordFinalSingularValue(world.chains[c], record.chains[c]);
  }
}

}  // namespace

void RequestStop() { g_stop_requested.store(true, std::memory_order_relaxed); }
bool StopRequested() { return g_stop_requested.load(std::memory_order_relaxed); }
void ClearStopRequest() { g_stop_requested.store(false, std::memory_order_relaxed); }

RunRecord ExecuteRun(const scenario::RunSpec& run) {
  return internal::RecordRun(run, sim::ToString(run.scenario.sim.engine), [&](RunRecord& record) {
    World world = internal::BuildWorld(run, record);
    RunLoop(run.scenario, world, record);
  });
}

}  // namespace lc3sim::runner
