#pragma once
// The simulated world of one run (private to runner/): the engine, each robot's state and
// each controlled chain with its controller, built from a validated scenario.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lc3sim/control/controller.h"
#include "lc3sim/kinematics/chain.h"
#include "lc3sim/runner/run.h"
#include "lc3sim/scenario/scenario.h"
#include "lc3sim/sim/physics_engine.h"
#include "runner/reference.h"

namespace lc3sim::runner::internal {

// A robot instance in the world and its full joint state, indexed like its model's joints.
struct RobotState {
  const kinematics::RobotModel* model = nullptr;  // owned by the scenario
  int engine_index = -1;
  std::vector<double> q, dq;                    // the simulated (true) state
  std::vector<double> measured_q, measured_dq;  // what the controllers see this step
  std::vector<double> previous_q, previous_dq;  // for the one-step delay
  std::vector<double> command;
  std::vector<double> effort;  // the motors' effort over the last step [N·m]
};

// One controlled chain: its kinematics at the measured and at the true state, its
// controller with caller-owned input/output, and its reference.
struct ChainRuntime {
  const scenario::ChainSpec* spec = nullptr;
  int robot = -1;                                    // index into World::robots
  const kinematics::ChainModel* chain = nullptr;     // owned by the scenario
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

struct World {
  std::unique_ptr<sim::PhysicsEngine> engine;
  std::vector<RobotState> robots;
  std::vector<ChainRuntime> chains;
};

// Builds the engine, adds every robot at its start state and sets up every chain's
// controller and reference; fills record.chains with each chain's identity and limits.
// Throws std::exception for what validation cannot know (an engine that rejects a model).
World BuildWorld(const scenario::RunSpec& run, RunRecord& record);

// One control step of one chain (run.cpp): kinematics at the measured state, the reference
// at t (or `X_BR`, held, when given), the controller's command into robot.command.
control::StepStatus ControlChain(double t, ChainRuntime& chain, RobotState& robot,
                                 const Eigen::Isometry3d* X_BR = nullptr);

// Appends the step's samples of one chain (run.cpp); the tip as it really is, from the
// simulated state (the measured one when they agree).
void RecordChain(double t, bool measurement_exact, ChainRuntime& chain, const RobotState& robot,
                 control::StepStatus status, ChainRecord& r);

// The record of one run (run.cpp): `run`'s identity on `engine`, filled by `body`; an
// exception from it marks the run failed with its message (the batch goes on), and the
// wall time covers the body. The one frame of ExecuteRun and ReplayRun.
RunRecord RecordRun(const scenario::RunSpec& run, const std::string& engine,
                    const std::function<void(RunRecord&)>& body);

}  // namespace lc3sim::runner::internal
