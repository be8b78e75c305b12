#pragma once
/// \file
/// Executes one run of a scenario: builds the world, the chains and their controllers,
/// steps them at the control rate, and records every sample once. The trace and the
/// metrics are both computed from this record (README, "Outputs": "from the same samples").

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "lc3sim/control/controller.h"
#include "lc3sim/kinematics/joint_limits.h"
#include "lc3sim/scenario/scenario.h"

namespace lc3sim::runner {

/// Everything recorded about one chain, one entry per control step.
struct ChainRecord {
  std::string name;
  std::string controller;  ///< "lc3" or "dls"
  std::string mode;        ///< "paper", "robust", "custom" or "baseline"
  std::string variant;     ///< controller variant name
  std::vector<std::string> joint_names;
  kinematics::JointLimits limits;
  /// What setting up the controller warned about (e.g. the jerk limit capping the task
  /// gains), recorded in metrics.json after the chain's validation warnings.
  std::vector<std::string> warnings;
  double position_tolerance = 0.0;     ///< [m]
  double orientation_tolerance = 0.0;  ///< [rad]
  /// The task's rows (`task.axes`): with kPosition convergence ignores the orientation,
  /// which the controller leaves free.
  control::TaskAxes task_axes = control::TaskAxes::kPose;
  int dof = 0;

  // Per step k (row-major, k·n + i for joint i):
  std::vector<double> q;       ///< measured q_a as given to the controller [rad]
  std::vector<double> dq;      ///< measured q̇_a as given to the controller [rad/s]
  std::vector<double> dq_cmd;  ///< commanded q̇_u [rad/s]
  /// The simulated state, free of measurement noise and delay [rad], [rad/s]; equal to
  /// q and dq when RunRecord::measurement_is_exact.
  std::vector<double> true_q, true_dq;
  /// The generalised force each joint's motor applied from this sample to the next
  /// (sim::PhysicsEngine::GetJointEffort()) [N·m] ([N]); 0 on the kinematic engine. Empty
  /// for a replay, which steps no engine.
  std::vector<double> effort;
  // The tip, from the simulated (true) state:
  std::vector<double> position_error;        ///< |p_R − p_E| [m]
  std::vector<double> orientation_error;     ///< angle of R_Eᵀ R_R [rad]
  std::vector<Eigen::Vector3d> ee_position;  ///< tip position in world [m]
  std::vector<int> segment;                  ///< index of the active target (or 0 for a circle)
  /// The reference pose X_WR given to the controller, in world: position [m] and unit
  /// quaternion (w, x, y, z) with w ≥ 0 (README, "Outputs": ref_x … ref_qz).
  std::vector<Eigen::Vector3d> reference_position;
  std::vector<Eigen::Vector4d> reference_quaternion;
  std::vector<control::StepStatus> status;
  std::vector<double> controller_time_us;  ///< wall time of Step() [µs] (not deterministic)

  /// Straight-line segments the tip should follow, in world: start (tip position when the
  /// target became active) and end (target position). Empty for a circle reference.
  std::vector<Eigen::Vector3d> segment_start, segment_end;
  /// Convergence may be declared: the run ends on the last target, or follows a circle
  /// (then: within the tolerances of the moving reference from some step to the end).
  bool final_target_is_last_segment = true;
  /// A moving reference (a circle): tracking is measured from `tracking_start_s` [s], when
  /// its angular-speed ramp ends. Otherwise the targets are held in turn.
  bool moving_reference = false;
  double tracking_start_s = 0.0;
  control::ControllerCounters counters;
  /// The smallest singular value of the task Jacobian (its `task_axes` rows) at the last
  /// step's simulated q; NaN where no engine stepped (a replay).
  double final_jacobian_min_singular_value = std::numeric_limits<double>::quiet_NaN();
};

/// One run's record.
struct RunRecord {
  std::string id;
  std::string scenario;
  std::string variant;
  std::string engine;
  double dt = 0.0;
  unsigned seed = 0;
  std::vector<double> t;  ///< [s] per step
  /// No noise, delay or injected fault: the controllers saw the simulated state itself.
  bool measurement_is_exact = true;
  std::vector<ChainRecord> chains;
  bool failed = false;
  std::string failure;  ///< why the run failed, when it did
  double wall_time_s = 0.0;
};

/// Asks every ExecuteRun() in progress to stop at its next step (async-signal-safe: a
/// SIGINT/SIGTERM handler may call it). A stopped run is marked failed, "interrupted".
void RequestStop();
/// True once RequestStop() was called.
bool StopRequested();
/// Withdraws a stop request once the batch it stopped has returned, for a process that
/// runs batch after batch (lc3sim from Python, after a Ctrl-C); the CLI exits instead.
void ClearStopRequest();

/// Runs `run` to the end (or to a run-time failure, recorded in the result: a failing run
/// never throws). Deterministic: the same RunSpec gives the same samples bit for bit
/// (controller_time_us and wall_time_s aside).
RunRecord ExecuteRun(const scenario::RunSpec& run);

}  // namespace lc3sim::runner
