#include "lc3sim/runner/replay.h"

#include <stdexcept>
#include <string>

#include "runner/world.h"

namespace lc3sim::runner {
namespace {

// The run as replayed: started from the first recorded state (the reference's start
// pose and the controllers' first command), on the kinematic engine, which the world
// needs but never steps.
scenario::RunSpec ReplayedSpec(const scenario::RunSpec& run, const RecordedStates& states) {
  scenario::RunSpec replayed = run;
  replayed.scenario.sim.engine = sim::EngineKind::kKinematic;
  for (size_t c = 0; c < replayed.scenario.chains.size(); ++c) {
    scenario::ChainSpec& chain = replayed.scenario.chains[c];
    const size_t n = chain.start_q.size();
    chain.start_q.assign(states.chains[c].q.begin(), states.chains[c].q.begin() + n);
    chain.start_dq.assign(states.chains[c].dq.begin(), states.chains[c].dq.begin() + n);
  }
  return replayed;
}

void ReplayLoop(const RecordedStates& states, internal::World& world, RunRecord& record) {
  const size_t steps = states.t.size();
  record.t.reserve(steps);
  std::vector<Eigen::Isometry3d> X_BR(world.chains.size());
  for (size_t k = 0; k < steps; ++k) {
    const double t = states.t[k];
    if (StopRequested()) throw std::runtime_error("interrupted at t = " + std::to_string(t) + " s");
    record.t.push_back(t);
    for (size_t c = 0; c < world.chains.size(); ++c) {
      internal::ChainRuntime& chain = world.chains[c];
      internal::RobotState& robot = world.robots[chain.robot];
      const RecordedChain& log = states.chains[c];
      const size_t n = chain.urdf_joint.size();
      for (size_t i = 0; i < n; ++i) {
        const int j = chain.urdf_joint[i];
        robot.q[j] = robot.measured_q[j] = log.q[k * n + i];
        robot.dq[j] = robot.measured_dq[j] = log.dq[k * n + i];
      }
      const Eigen::Isometry3d* reference = nullptr;
      if (!log.X_WR.empty()) {
        X_BR[c] = chain.X_WB.inverse() * log.X_WR[k];
        reference = &X_BR[c];
      }
      const control::StepStatus status = internal::ControlChain(t, chain, robot, reference);
      internal::RecordChain(t, true, chain, robot, status, record.chains[c]);
    }
  }
  for (size_t c = 0; c < world.chains.size(); ++c)
    record.chains[c].counters = world.chains[c].controller->counters();
}

}  // namespace

RunRecord ReplayRun(const scenario::RunSpec& run, const RecordedStates& states) {
  return internal::RecordRun(run, "replay", [&](RunRecord& record) {
    record.measurement_is_exact = true;
    if (states.t.empty() || states.chains.size() != run.scenario.chains.size())
      throw std::runtime_error("the recorded states do not fit the scenario's chains");
    const scenario::RunSpec replayed = ReplayedSpec(run, states);
    internal::World world = internal::BuildWorld(replayed, record);
    ReplayLoop(states, world, record);
  });
}

}  // namespace lc3sim::runner
