#pragma once
/// \file
/// Simulation speed (`lc3sim bench --sim`): for each engine (bullet, kinematic) and robot
/// (UR10; Baxter with both arms driven), the wall time of one physics step and of one
/// step of the whole simulation loop at 1 kHz with robust LC³ on every chain.
///
/// Method. A short built-in scenario (the UR10 of ur10_point, Baxter's two arms of
/// baxter_mirror) is run through runner::ExecuteRun, the loop `lc3sim run` uses: measure,
/// kinematics, controller, recording, physics. Loop step = (wall time of a run of
/// `duration` − wall time of a one-step run of the same scenario) / (steps − 1), so loading
/// and set-up are left out; the median over `repetitions` pairs is reported. Physics step:
/// the run's recorded commands are replayed open loop on a fresh engine from the same start
/// state (the same motion, bit for bit), and every PhysicsEngine::Step() is timed alone.
/// Controller step: the wall time Controller::Step() records of itself in that same timed
/// run (ControllerOutput::step_duration_us, kept in the record), summed over the chains and
/// averaged over the steps, like the loop step. Loop overhead = loop step − mean physics
/// step − controller step: what the loop adds around the two (measurement model,
/// kinematics, reference, recording), as a fraction of the mean physics step (README,
/// "Simulation step"). Means, because the loop step is one (a run's wall time over its
/// steps) and a mean splits into its parts, interruptions included; the physics median
/// would leave the physics step's own interruptions in the overhead.

#include <string>
#include <vector>

#include "lc3sim/bench/bench.h"

namespace lc3sim::bench {

struct SimBenchOptions {
  double duration = 2.0;  ///< simulated time of a timed run [s], ≥ 0.01
  int repetitions = 5;    ///< timed runs per engine and robot, ≥ 1
};

/// Speed of one engine on one robot.
struct SimTiming {
  std::string engine;         ///< "bullet", "kinematic"
  std::string robot;          ///< "ur10", "baxter"
  int chains = 0;             ///< controlled chains (Baxter: both arms)
  int joints = 0;             ///< controlled joints, all chains
  double dt = 0.0;            ///< control and physics period [s]
  Timing physics_step;        ///< PhysicsEngine::Step() [µs], over every step of every repetition
  double loop_step_us = 0.0;  ///< one step of the whole loop, set-up excluded (median) [µs]
  /// Controller::Step() of every chain in one loop step, mean over the timed run's steps
  /// (median over repetitions) [µs]
  double controller_step_us = 0.0;
  /// loop_step_us − physics_step.mean_us − controller_step_us [µs]
  double overhead_us = 0.0;
  double real_time_factor = 0.0;  ///< simulated time / wall time of the loop [-]

  /// loop step / median physics step [-] (0 without a physics time)
  double LoopOverPhysics() const;
  /// loop overhead / mean physics step [-] (0 without a physics time)
  double OverheadOverPhysics() const;
};

struct SimBenchResult {
  SimBenchOptions options;
  std::vector<SimTiming> timings;  ///< per engine, per robot
};

/// Times every engine on every robot. Throws std::invalid_argument for bad options and
/// std::runtime_error if a run fails.
SimBenchResult RunSimBench(const SimBenchOptions& options);

/// {"sim": {"duration_s": …, "repetitions": …, "engines": {"bullet": {"ur10": {…}}}}}.
std::string SimBenchJson(const SimBenchResult& result);

/// The printed table: one row per engine and robot.
std::string SimBenchTable(const SimBenchResult& result);

}  // namespace lc3sim::bench
